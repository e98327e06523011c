// Spectrum-compatible synthetic records (issue 19): five seeds of the
// Eurocode 8 type 1 spectrum, ground B, a_g = 0.3 g, 20 s; each must be
// within 10 % of the target at 120 log-spaced periods over 0.1-2 s by the
// exact response spectrum at 5 % damping, have a PGA within 25 % of S a_g
// (the spectrum's value at T = 0), end at rest and be the same for the
// same seed. The design spectrum is checked against the values of EN
// 1998-1, table 3.2 and eq. 3.2-3.5, worked by hand.

#include <fdem/analysis/design_spectrum.h>
#include <fdem/analysis/intensity_measures.h>
#include <fdem/analysis/synthetic_record.h>

#include <cmath>
#include <cstdio>

#include "tests.h"

using namespace fdem;
using namespace fdem::analysis;

int
main()
{
  fdem_test::Log log;
  const double   g  = standard_gravity;
  const double   ag = 0.3 * g;

  // Type 1, ground B: S 1.2, T_B 0.15, T_C 0.5, T_D 2.0 s; at 5 % eta = 1.
  const DesignSpectrum ec8(SpectrumType::type_1, GroundType::B, ag);
  log.check_relative("EC8 1B: S", ec8.soil_factor(), 1.2, 1e-12);
  log.check_relative("EC8 1B: T_B", ec8.tb(), 0.15, 1e-12);
  log.check_relative("EC8 1B: T_C", ec8.tc(), 0.5, 1e-12);
  log.check_relative("EC8 1B: T_D", ec8.td(), 2.0, 1e-12);
  log.check_relative("EC8 1B: S_e(0) = S a_g", ec8(0), 1.2 * ag, 1e-12);
  log.check_relative("EC8 1B: S_e(0.075) = S a_g (1 + 0.5 * 1.5)",
                     ec8(0.075),
                     1.2 * ag * 1.75,
                     1e-12);
  log.check_relative("EC8 1B: plateau 2.5 S a_g eta",
                     ec8(0.3),
                     2.5 * 1.2 * ag,
                     1e-12);
  log.check_relative("EC8 1B: S_e(1) = plateau T_C / T",
                     ec8(1.0),
                     2.5 * 1.2 * ag * 0.5,
                     1e-12);
  log.check_relative("EC8 1B: S_e(3) = plateau T_C T_D / T^2",
                     ec8(3.0),
                     2.5 * 1.2 * ag * 0.5 * 2.0 / 9,
                     1e-12);
  // 10 % damping: eta = sqrt(10 / 15); type 2, ground C: S 1.5, T_C 0.25.
  const DesignSpectrum ec8_10(SpectrumType::type_1, GroundType::B, ag, 0.1);
  log.check_relative("EC8 1B 10 %: eta",
                     ec8_10.damping_correction(),
                     std::sqrt(10. / 15),
                     1e-12);
  const DesignSpectrum t2c(SpectrumType::type_2, GroundType::C, ag);
  log.check_relative("EC8 2C: plateau", t2c(0.2), 2.5 * 1.5 * ag, 1e-12);
  log.check_relative("EC8 2C: S_e(0.5)",
                     t2c(0.5),
                     2.5 * 1.5 * ag * 0.25 / 0.5,
                     1e-12);

  const auto periods = log_spaced_periods(0.1, 2.0, 120);
  const auto target  = [&](const double T) { return ec8(T); };
  for (std::uint64_t seed = 1; seed <= 5; ++seed)
    {
      SyntheticRecordSettings s;
      s.seed         = seed;
      const auto r   = synthetic_record(target, s);
      const auto sp  = response_spectrum(r.acceleration, periods);
      double     err = 0;
      for (std::size_t i = 0; i < periods.size(); ++i)
        err = std::max(err, std::abs(sp[i].psa / ec8(periods[i]) - 1));
      const std::string name = "seed " + std::to_string(seed);
      std::printf("%s: max error %.4f over 0.1-2 s, %u iterations\n",
                  name.c_str(),
                  err,
                  r.iterations);
      log.check_true(name + ": max error over 0.1-2 s < 10 %", err < 0.1);
      // The value itself goes to the console only: its rounding would
      // tie the expected output to this machine's floating point.
      log.check_relative(name + ": PGA / (S a_g)",
                         r.acceleration.peak_abs() / (1.2 * ag),
                         1.,
                         0.25);
      const auto v = r.acceleration.integrated();
      const auto d = v.integrated();
      log.check_below(name + ": |final velocity| [m/s]",
                      std::abs(v.sample_values().back()),
                      1e-9);
      log.check_below(name + ": |final displacement| [m]",
                      std::abs(d.sample_values().back()),
                      1e-9);
      if (seed == 3)
        log.check_true(
          name + ": same samples when generated again",
          synthetic_record(target, s).acceleration.sample_values() ==
            r.acceleration.sample_values());
    }
}
