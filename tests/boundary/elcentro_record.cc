// The El Centro 1940 records (PEER NGA-West2, NS and UP components) are read
// from their AT2 files, and the velocity obtained with baseline correction is
// checked against the raw trapezoidal integral computed here: the peak ground
// velocity must stay, and the ground must end at rest. The published figures
// (NPTS, DT, PGA and its time, raw PGV) are those of prm/records/SOURCES.md.
// Expressions, CSV records, the velocity spec and the error messages of bad
// files are checked too.

#include <fdem/scene/time_history.h>

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "../tests.h"

#ifndef FDEM_SOURCE_DIR
#  error "FDEM_SOURCE_DIR must be defined as the repository root"
#endif

namespace
{
  const std::string records_dir = std::string(FDEM_SOURCE_DIR) + "/prm/records";

  // Trapezoidal integral of the samples, written out here independently of
  // TimeHistory::integrated().
  std::vector<double>
  trapezoid(const fdem::TimeHistory &f)
  {
    std::vector<double> F(f.n_samples(), 0.0);
    for (unsigned int i = 1; i < f.n_samples(); ++i)
      F[i] = F[i - 1] + 0.5 * (f.sample_value(i - 1) + f.sample_value(i)) *
                          (f.sample_time(i) - f.sample_time(i - 1));
    return F;
  }

  double
  peak_abs(const std::vector<double> &v)
  {
    double p = 0.0;
    for (const double x : v)
      p = std::max(p, std::abs(x));
    return p;
  }

  // Whether `action` throws std::runtime_error whose message contains all of
  // `parts`.
  template <typename Action>
  bool
  throws_naming(Action action, const std::vector<std::string> &parts)
  {
    try
      {
        action();
      }
    catch (const std::runtime_error &e)
      {
        const std::string message = e.what();
        std::printf("  message: %s\n", message.c_str());
        for (const auto &p : parts)
          if (message.find(p) == std::string::npos)
            return false;
        return true;
      }
    return false;
  }

  void
  check_record(fdem_test::Log    &log,
               const std::string &name,
               const std::string &file,
               const unsigned int npts,
               const double       pga_g,
               const double       t_pga,
               const double       raw_pgv_cm_s)
  {
    const fdem::TimeHistory a =
      fdem::TimeHistory::from_at2_file(records_dir + "/" + file);

    log.check_true(name + " NPTS = " + std::to_string(npts),
                   a.n_samples() == npts);
    log.check_relative(name + " DT [s]", a.sample_dt(), 0.01, 1e-12);
    log.check_relative(name + " duration [s]",
                       a.duration(),
                       0.01 * (npts - 1),
                       1e-12);
    log.check_relative(name + " PGA [g]",
                       a.peak_abs() / fdem::standard_gravity,
                       pga_g,
                       0.005);
    log.check_absolute(name + " time of PGA [s]",
                       a.time_of_peak(),
                       t_pga,
                       0.005);

    // Raw integration: the library's trapezoidal rule equals the one here,
    // and its PGV is the published one.
    const std::vector<double> v_raw    = trapezoid(a);
    const double              pgv_raw  = peak_abs(v_raw);
    const fdem::TimeHistory   v_lib    = a.integrated();
    double                    max_diff = 0.0;
    for (unsigned int i = 0; i < v_lib.n_samples(); ++i)
      max_diff = std::max(max_diff, std::abs(v_lib.sample_value(i) - v_raw[i]));
    log.check_below(name + " integrated() vs trapezoid here [m/s]",
                    max_diff,
                    1e-12);
    log.check_relative(name + " raw trapezoidal PGV [cm/s]",
                       100.0 * pgv_raw,
                       raw_pgv_cm_s,
                       0.01);

    // Baseline-corrected velocity: same PGV within 5 %, at rest at both ends
    // and no residual displacement.
    const fdem::TimeHistory v =
      a.baseline_corrected_velocity_from_acceleration();
    const double pgv = v.peak_abs();
    std::printf("%s: raw PGV %.4f cm/s, raw final velocity %.4f cm/s, "
                "corrected PGV %.4f cm/s at %.2f s, corrected final velocity "
                "%.3e cm/s\n",
                name.c_str(),
                100.0 * pgv_raw,
                100.0 * v_raw.back(),
                100.0 * pgv,
                v.time_of_peak(),
                100.0 * v.sample_value(v.n_samples() - 1));
    log.check_relative(name + " corrected PGV vs raw trapezoidal PGV [m/s]",
                       pgv,
                       pgv_raw,
                       0.05);
    log.check_below(name + " |initial velocity| / PGV",
                    std::abs(v.sample_value(0)) / pgv,
                    0.01);
    log.check_below(name + " |final velocity| / PGV",
                    std::abs(v.sample_value(v.n_samples() - 1)) / pgv,
                    0.01);
    const std::vector<double> d     = trapezoid(v);
    const std::vector<double> d_raw = trapezoid(a.integrated());
    std::printf("%s: raw final displacement %.4f cm, raw peak displacement "
                "%.3f cm, corrected final displacement %.3e cm, corrected "
                "peak displacement %.3f cm\n",
                name.c_str(),
                100.0 * d_raw.back(),
                100.0 * peak_abs(d_raw),
                100.0 * d.back(),
                100.0 * peak_abs(d));
    log.check_below(name + " |final displacement| [m]",
                    std::abs(d.back()),
                    1e-6);
  }
} // namespace



int
main()
{
  fdem_test::Log log;

  log.line("# El Centro 1940, PEER NGA-West2, North-South (180)");
  check_record(
    log, "NS", "RSN6_IMPVALL.I_I-ELC180-hor1.AT2", 5372, 0.2808, 2.18, 30.9);

  log.line("# El Centro 1940, PEER NGA-West2, Up-Down");
  check_record(
    log, "UP", "RSN6_IMPVALL.I_I-ELC-UP.AT2", 5378, 0.1781, 3.37, 8.6);

  log.line("# El Centro 1940, older PEER processing, North-South (180)");
  check_record(log, "IELC180", "IELC180.AT2", 4000, 0.3129, 2.15, 29.7);

  log.line("# baseline errors added to the NS record");
  {
    const fdem::TimeHistory a = fdem::TimeHistory::from_at2_file(
      records_dir + "/RSN6_IMPVALL.I_I-ELC180-hor1.AT2");
    const fdem::TimeHistory v =
      a.baseline_corrected_velocity_from_acceleration();
    const double T = a.duration();

    // A quadratic baseline error lies in the space the correction removes,
    // so the corrected velocity must be that of the clean record.
    std::vector<double> quadratic(a.n_samples()), step(a.n_samples());
    for (unsigned int i = 0; i < a.n_samples(); ++i)
      {
        const double t = a.sample_time(i);
        quadratic[i]   = a.sample_value(i) +
                       fdem::standard_gravity *
                         (0.005 + 0.003 * t / T - 0.004 * (t / T) * (t / T));
        // A baseline step of 0.001 g at 20 s, the typical offset of a
        // digital accelerograph (Boore 2001): not in the correction's space.
        step[i] = a.sample_value(i) +
                  (t >= 20.0 ? 0.001 : 0.0) * fdem::standard_gravity;
      }
    const auto vq =
      fdem::TimeHistory::from_samples(0.0, a.sample_dt(), quadratic)
        .baseline_corrected_velocity_from_acceleration();
    double max_diff = 0.0;
    for (unsigned int i = 0; i < v.n_samples(); ++i)
      max_diff =
        std::max(max_diff, std::abs(vq.sample_value(i) - v.sample_value(i)));
    std::printf("quadratic drift: raw PGV %.4f cm/s, corrected PGV %.4f cm/s\n",
                100.0 *
                  peak_abs(trapezoid(
                    fdem::TimeHistory::from_samples(0.0, 0.01, quadratic))),
                100.0 * vq.peak_abs());
    log.check_below("NS + quadratic drift: max |v - v(clean)| / PGV",
                    max_diff / v.peak_abs(),
                    1e-9);

    const fdem::TimeHistory a_step =
      fdem::TimeHistory::from_samples(0.0, a.sample_dt(), step);
    const auto vs = a_step.baseline_corrected_velocity_from_acceleration();
    std::printf("step drift: raw PGV %.4f cm/s, raw final velocity %.4f cm/s, "
                "corrected PGV %.4f cm/s, final %.3e cm/s\n",
                100.0 * peak_abs(trapezoid(a_step)),
                100.0 * trapezoid(a_step).back(),
                100.0 * vs.peak_abs(),
                100.0 * vs.sample_value(vs.n_samples() - 1));
    log.check_relative(
      "NS + 0.001 g step at 20 s: corrected PGV vs clean [m/s]",
      vs.peak_abs(),
      v.peak_abs(),
      0.05);
    log.check_below("NS + 0.001 g step at 20 s: |final velocity| / PGV",
                    std::abs(vs.sample_value(vs.n_samples() - 1)) /
                      vs.peak_abs(),
                    0.01);
  }

  log.line("# expression history");
  {
    const fdem::TimeHistory f =
      fdem::TimeHistory::from_expression("0.159*sin(2*pi*2*t)");
    for (const double t : {0.0, 0.1, 0.125, 0.37, 1.3, 2.71})
      log.check_absolute("0.159*sin(2*pi*2*t) at t = " +
                           fdem_test::Log::round(t),
                         f.value(t),
                         0.159 * std::sin(2.0 * M_PI * 2.0 * t),
                         1e-12);
    const fdem::TimeHistory g = fdem::TimeHistory::from_expression("0.2*g");
    log.check_relative("constant g in expressions [m/s^2]",
                       g.value(0.0) / 0.2,
                       fdem::expression_gravity,
                       1e-14);
    log.check_true(
      "bad expression throws naming it",
      throws_naming([] { fdem::TimeHistory::from_expression("sin(2*pi*x)"); },
                    {"sin(2*pi*x)"}));
  }

  log.line("# sampled history");
  {
    const fdem::TimeHistory f =
      fdem::TimeHistory::from_samples(1.0, 0.5, {0.0, 2.0, -1.0});
    log.check_absolute("value before the record", f.value(0.99), 0.0, 0.0);
    log.check_absolute("value at t = 1.25", f.value(1.25), 1.0, 1e-15);
    log.check_absolute("value at t = 1.9", f.value(1.9), -0.4, 1e-15);
    log.check_absolute("value at the end", f.value(2.0), -1.0, 1e-15);
    log.check_absolute("value after the record", f.value(2.01), 0.0, 0.0);
  }

  log.line("# CSV record");
  {
    {
      std::ofstream csv("velocity.csv");
      csv << "# a hand-written velocity record in cm/s\n"
          << "time, velocity\n"
          << "0.0, 0.0\n"
          << "0.1\t10.0  # comment after a row\n"
          << "\n"
          << "0.3 , -5.0\n";
    }
    const fdem::TimeHistory f =
      fdem::TimeHistory::from_csv_file("velocity.csv",
                                       2.0,
                                       fdem::Units::centimeter_per_second);
    log.check_true("CSV rows read = 3", f.n_samples() == 3);
    log.check_true("CSV unequal spacing kept", !f.is_uniformly_sampled());
    log.check_relative("CSV smallest interval [s]", f.sample_dt(), 0.1, 1e-12);
    log.check_absolute("CSV value at t = 0.05 [m/s]",
                       f.value(0.05),
                       0.1,
                       1e-15);
    log.check_absolute("CSV value at t = 0.2 [m/s]", f.value(0.2), 0.05, 1e-15);
    {
      std::ofstream csv("decreasing.csv");
      csv << "0 1\n0.2 2\n0.1 3\n";
    }
    log.check_true(
      "CSV with decreasing time throws naming file and line",
      throws_naming([] { fdem::TimeHistory::from_csv_file("decreasing.csv"); },
                    {"decreasing.csv", "line 3"}));
  }

  log.line("# velocity spec");
  {
    fdem::TimeHistorySpec spec;
    spec.type     = "AT2";
    spec.file     = "prm/records/RSN6_IMPVALL.I_I-ELC180-hor1.AT2";
    spec.quantity = "acceleration";
    spec.scale    = 0.5;
    const fdem::TimeHistory v =
      fdem::make_velocity_history(spec, FDEM_SOURCE_DIR);
    const fdem::TimeHistory reference =
      fdem::TimeHistory::from_at2_file(records_dir +
                                       "/RSN6_IMPVALL.I_I-ELC180-hor1.AT2")
        .baseline_corrected_velocity_from_acceleration();
    log.check_relative("spec AT2 acceleration x 0.5: PGV [m/s]",
                       v.peak_abs(),
                       0.5 * reference.peak_abs(),
                       1e-12);

    fdem::TimeHistorySpec expression;
    expression.expression = "15.9*sin(2*pi*2*t)";
    expression.units      = "cm/s";
    log.check_absolute("spec expression velocity in cm/s at t = 0.125 [m/s]",
                       fdem::make_velocity_history(expression, "").value(0.125),
                       0.159,
                       1e-12);

    expression.units = "g";
    log.check_true(
      "spec with acceleration units for a velocity throws",
      throws_naming([&] { fdem::make_velocity_history(expression, ""); },
                    {"units 'g'", "velocity"}));
  }

  log.line("# bad AT2 files");
  {
    {
      std::ofstream at2("bad_npts.AT2");
      at2 << "PEER NGA STRONG MOTION DATABASE RECORD\n"
          << "a test record with one value missing\n"
          << "ACCELERATION TIME SERIES IN UNITS OF G\n"
          << "NPTS=   6, DT=   .0100 SEC,\n"
          << "  .1E-02  .2E-02  .3E-02\n"
          << "  .4E-02  .5E-02\n";
    }
    log.check_true(
      "wrong NPTS throws naming the file and the counts",
      throws_naming([] { fdem::TimeHistory::from_at2_file("bad_npts.AT2"); },
                    {"bad_npts.AT2", "NPTS=6", "5 values"}));
    {
      std::ofstream at2("bad_header.AT2");
      at2 << "line 1\nline 2\nline 3\nDT= .01 SEC\n.1 .2\n";
    }
    log.check_true(
      "header without NPTS throws naming the file",
      throws_naming([] { fdem::TimeHistory::from_at2_file("bad_header.AT2"); },
                    {"bad_header.AT2", "NPTS="}));
    {
      // Found by the record fuzzer: a count beyond the range of size_t
      // was cast (undefined behaviour) before it was checked.
      std::ofstream at2("huge_npts.AT2");
      at2 << "line 1\nline 2\nline 3\n"
          << "27777777777777777777777777777777, .01\n.1 .2\n";
    }
    log.check_true(
      "NPTS beyond any record throws naming the file",
      throws_naming([] { fdem::TimeHistory::from_at2_file("huge_npts.AT2"); },
                    {"huge_npts.AT2", "at most 1e8"}));
    log.check_true(
      "missing file throws naming it",
      throws_naming([] { fdem::TimeHistory::from_at2_file("no_such.AT2"); },
                    {"no_such.AT2"}));
  }

  return 0;
}
