// Intensity measures and the response spectrum against closed forms: a
// sine record (PGA, Arias intensity, D5-95 from the Husid curve of sin^2),
// a one-period velocity pulse inside a long quiet record (PGV), the step
// response of a damped oscillator (peak overshoot 1 + exp(-zeta pi /
// sqrt(1 - zeta^2)), Chopra 2012, sec. 4.3) and the resonant steady state
// (S_d = a / (2 zeta omega^2)). El Centro 1940's measures are a regression
// check.

#include <fdem/analysis/intensity_measures.h>

#include <cmath>
#include <vector>

#include "tests.h"

using namespace fdem;

namespace
{
  // t at which integral_0^t sin^2(w s) ds = target (bisection).
  double
  husid_time(const double w, const double target, const double t_max)
  {
    double lo = 0, hi = t_max;
    for (int i = 0; i < 200; ++i)
      {
        const double t         = 0.5 * (lo + hi);
        const double H         = t / 2 - std::sin(2 * w * t) / (4 * w);
        (H < target ? lo : hi) = t;
      }
    return 0.5 * (lo + hi);
  }
} // namespace

int
main()
{
  fdem_test::Log log;
  const double   g = standard_gravity;

  // A 2 Hz sine of 0.3 g for 10 s, 100 samples a period.
  {
    const double A = 0.3 * g, f = 2, w = 2 * M_PI * f, Td = 10, dt = 0.005;
    std::vector<double> a;
    for (int i = 0; i <= std::lround(Td / dt); ++i)
      a.push_back(A * std::sin(w * i * dt));
    const auto im =
      analysis::intensity_measures(TimeHistory::from_samples(0, dt, a));
    log.check_relative("sine: PGA", im.pga, A, 1e-9);
    log.check_relative("sine: Arias intensity",
                       im.arias,
                       M_PI / (2 * g) * A * A * Td / 2,
                       1e-6);
    const double t5  = husid_time(w, 0.05 * Td / 2, Td);
    const double t95 = husid_time(w, 0.95 * Td / 2, Td);
    log.check_relative("sine: D5-95", im.d5_95, t95 - t5, 1e-3);
  }

  // Velocity pulse v = V sin(w (t - t1)) for one period in the middle of a
  // record 40 periods long: a = V w cos(w (t - t1)) there.
  {
    const double        V = 0.4, Tp = 0.5, w = 2 * M_PI / Tp, dt = 0.001;
    const double        t1 = 20 * Tp, L = 40 * Tp;
    std::vector<double> a;
    for (int i = 0; i <= std::lround(L / dt); ++i)
      {
        const double t = i * dt;
        a.push_back(t >= t1 && t <= t1 + Tp ? V * w * std::cos(w * (t - t1)) :
                                              0.);
      }
    const auto im =
      analysis::intensity_measures(TimeHistory::from_samples(0, dt, a));
    log.check_relative("velocity pulse: PGV", im.pgv, V, 0.01);
  }

  // Step of ground acceleration A from rest, T = 0.5 s, zeta = 0.05: the
  // first peak at t = pi / omega_d falls on a sample.
  {
    const double              zeta = 0.05, T = 0.5, w = 2 * M_PI / T;
    const double              wd = w * std::sqrt(1 - zeta * zeta), A = 2.;
    const double              dt = M_PI / wd / 200;
    const std::vector<double> a(std::lround(10 * T / dt), A);
    const auto                o =
      analysis::spectral_ordinate(TimeHistory::from_samples(0, dt, a), T, zeta);
    const double sd =
      A / (w * w) * (1 + std::exp(-zeta * M_PI / std::sqrt(1 - zeta * zeta)));
    log.check_relative("step: S_d", o.sd, sd, 1e-9);
    log.check_relative("step: PSA = omega^2 S_d", o.psa, w * w * sd, 1e-9);
  }

  // Resonance: a = A sin(omega t) for 60 periods, T = 1 s, zeta = 0.05.
  {
    const double        zeta = 0.05, T = 1, w = 2 * M_PI / T, A = 1.;
    const double        dt = T / 100;
    std::vector<double> a;
    for (int i = 0; i <= 6000; ++i)
      a.push_back(A * std::sin(w * i * dt));
    const auto o =
      analysis::response_spectrum(TimeHistory::from_samples(0, dt, a),
                                  {T},
                                  zeta)[0];
    log.check_relative("resonance: S_d", o.sd, A / (2 * zeta * w * w), 0.01);
    log.check_relative("resonance: PSV = omega S_d", o.psv, w * o.sd, 1e-12);
  }

  // El Centro 1940, 180 component (PEER NGA-West2 RSN6): regression values.
  {
    const auto a = TimeHistory::from_at2_file(
      FDEM_SOURCE_DIR "/prm/records/RSN6_IMPVALL.I_I-ELC180-hor1.AT2");
    const auto im = analysis::intensity_measures(a);
    const auto sa = analysis::spectral_ordinate(a, 1.0, 0.05);
    log.line("El Centro 180: PGA " + log.round(im.pga / g) + " g, PGV " +
             log.round(im.pgv) + " m/s, Arias " + log.round(im.arias) +
             " m/s, D5-95 " + log.round(im.d5_95) + " s, Sa(1 s) " +
             log.round(sa.psa / g) + " g");
  }
  return 0;
}
