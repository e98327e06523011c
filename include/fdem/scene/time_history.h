// Scalar time histories for the seismic input: expressions, recorded
// accelerograms (PEER AT2, two-column CSV), unit conversion to SI and the
// integration of an acceleration into a velocity with baseline correction.
//
// This header is included by every file that takes a seismic input, so it
// deliberately includes no deal.II header: the expression parser lives in
// time_history.cc behind a std::function.
#ifndef fdem_scene_time_history_h
#define fdem_scene_time_history_h

#include <functional>
#include <string>
#include <vector>

namespace fdem
{
  // Standard gravity [m/s^2] (CGPM 1901). PEER records "in units of g" use
  // this value, so it is the one used to convert records to m/s^2.
  constexpr double standard_gravity = 9.80665;

  // The value of the constant `g` [m/s^2] in user expressions, e.g.
  // "0.2*g*sin(2*pi*2*t)". It is the rounded value engineers write by hand
  // and the one used for gravity in the scenes; records use
  // standard_gravity instead.
  constexpr double expression_gravity = 9.81;

  // Physical units a history may be given in. The time is always in seconds.
  enum class Units
  {
    g,                             // acceleration in units of standard_gravity
    meter_per_second_squared,      // "m/s^2"
    meter_per_second,              // "m/s"
    centimeter_per_second_squared, // "cm/s^2" (gal)
    centimeter_per_second          // "cm/s"
  };

  // Parses "g", "m/s^2", "m/s", "cm/s^2" or "cm/s" (also "m/s2", "cm/s2",
  // "gal"); throws std::runtime_error naming the accepted spellings otherwise.
  Units
  units_from_string(const std::string &name);

  // The canonical spelling of a unit ("g", "m/s^2", ...).
  std::string
  to_string(const Units units);

  // The factor that converts a value in these units to SI (m/s^2 or m/s).
  double
  si_factor(const Units units);

  // Whether the units are those of an acceleration (otherwise a velocity).
  bool
  is_acceleration(const Units units);

  // A scalar function of time f(t) that drives a seismic input: either an
  // analytic expression of t, or samples (t_i, f_i) interpolated linearly
  // between samples and zero before the first and after the last one (a
  // record). Records may be integrated in time (trapezoidal rule), and an
  // acceleration record turned into a velocity that ends at rest with the
  // least-squares baseline correction of Berg & Housner (1961), see
  // baseline_corrected_velocity_from_acceleration().
  class TimeHistory
  {
  public:
    // The history f(t) = 0 for all t (a record with no samples).
    TimeHistory();

    // An expression of the time `t` in deal.II's FunctionParser (muParser)
    // syntax, with the constants `pi` and `g` (= expression_gravity).
    // Throws std::runtime_error with the expression and the parser's
    // message if it cannot be parsed.
    static TimeHistory
    from_expression(const std::string &expression);

    // Samples values[i] at t0 + i dt. Throws if dt <= 0 or values is empty.
    static TimeHistory
    from_samples(const double t0, const double dt, std::vector<double> values);

    // Samples values[i] at times[i], strictly increasing. Equally spaced
    // times are recognised and stored as t0, dt.
    static TimeHistory
    from_samples(std::vector<double> times, std::vector<double> values);

    // A PEER AT2 file: 4 header lines, the fourth holds "NPTS= N, DT= dt SEC"
    // (or, in the older format, "N dt NPTS, DT"), then the N values, any
    // number per line. The record starts at t = 0. Values are multiplied by
    // scale and converted from `units` to SI. Throws std::runtime_error
    // naming the file and what was expected if the file is missing, the
    // header cannot be read, a value is not a number, or the number of
    // values differs from NPTS.
    static TimeHistory
    from_at2_file(const std::string &file,
                  const double       scale = 1.0,
                  const Units        units = Units::g);

    // A two-column file of t [s] and value, separated by commas and/or
    // white space, with strictly increasing t. '#' starts a comment; the
    // first non-comment line may be a non-numeric header (column names).
    // Values are multiplied by scale and converted from `units` to SI (the
    // default takes them as SI values). Throws std::runtime_error naming the
    // file and line on malformed input.
    static TimeHistory
    from_csv_file(const std::string &file,
                  const double       scale = 1.0,
                  const Units        units = Units::meter_per_second_squared);

    // f(t): the expression's value, or the linear interpolation of the
    // samples on [start_time(), end_time()] and zero outside it.
    double
    value(const double t) const;

    // True for an expression, false for a record (samples).
    bool
    is_expression() const;

    // The number of samples (zero for an expression).
    unsigned int
    n_samples() const;

    // Time of sample i.
    double
    sample_time(const unsigned int i) const;

    // Value of sample i.
    double
    sample_value(const unsigned int i) const;

    // All sample values.
    const std::vector<double> &
    sample_values() const;

    // The sampling interval; for unequally spaced samples the smallest one.
    double
    sample_dt() const;

    // Whether the samples are equally spaced.
    bool
    is_uniformly_sampled() const;

    // Time of the first and of the last sample.
    double
    start_time() const;
    double
    end_time() const;

    // end_time() - start_time().
    double
    duration() const;

    // max_i |f_i| over the samples, and the time of the first sample that
    // attains it.
    double
    peak_abs() const;
    double
    time_of_peak() const;

    // This history sampled at t0 + i dt, i = 0..n-1 (n >= 1, dt > 0). This
    // is how an expression becomes a record that can be integrated.
    TimeHistory
    sampled(const double t0, const double dt, const unsigned int n) const;

    // factor * f(t).
    TimeHistory
    scaled(const double factor) const;

    // F(t_i) = v0 + integral of f from start_time() to t_i by the
    // trapezoidal rule, on the same samples. Expressions must be sampled
    // first (throws std::logic_error otherwise).
    TimeHistory
    integrated(const double v0 = 0.0) const;

    // Reads this history as a ground acceleration a(t) and returns the
    // ground velocity that starts and ends at rest. The acceleration gets a
    // quadratic baseline removed,
    //   a_c(t) = a(t) - (c0 + c1 tau + c2 tau^2),  tau = (t - t_0)/(t_N - t_0),
    // and is integrated by the trapezoidal rule to v_c (v_c(t_0) = 0) and
    // again to d_c (d_c(t_0) = 0). The coefficients minimise the mean square
    // corrected velocity, integral of v_c^2 dt (Berg & Housner 1961; the
    // criterion of least-squares baseline correction reviewed by Boore &
    // Bommer 2005), subject to v_c(t_N) = 0 and d_c(t_N) = 0: the ground ends
    // at rest with no residual displacement. All integrals are the discrete
    // trapezoidal ones, so the end conditions hold to round-off. Needs at
    // least 3 samples; expressions must be sampled first.
    TimeHistory
    baseline_corrected_velocity_from_acceleration() const;

  private:
    // Set for an expression; empty for a record.
    std::function<double(double)> expression;

    // The record: equally spaced samples use t0 and dt with `times` empty;
    // unequally spaced ones use `times`.
    double              t0;
    double              dt;
    std::vector<double> times;
    std::vector<double> values;

    void
    assert_record(const char *operation) const;
  };

  // What a user writes to specify a seismic history (the lead wires it to
  // the parameter file).
  struct TimeHistorySpec
  {
    // "expression", "AT2" or "CSV" (case-insensitive).
    std::string type = "expression";
    // The expression of t, for type "expression".
    std::string expression = "0";
    // The record file, for types "AT2" and "CSV"; a relative name is
    // resolved against the base directory given to make_velocity_history().
    std::string file;
    // "g", "m/s^2", "cm/s^2", "m/s", "cm/s"; empty: "g" for AT2 files, SI
    // (m/s^2 or m/s, after `quantity`) otherwise.
    std::string units;
    // Multiplies the values (before the unit conversion).
    double scale = 1.0;
    // "velocity" or "acceleration": what the values are.
    std::string quantity = "velocity";
    // Only for an acceleration given as an expression: it is sampled with
    // this interval [s] on [0, end_time] [s] before it is integrated.
    double sample_dt = 0.0;
    double end_time  = 0.0;
  };

  // The ground velocity [m/s] a spec describes: the values in SI, and for an
  // acceleration its baseline-corrected integral
  // (TimeHistory::baseline_corrected_velocity_from_acceleration()). Throws
  // std::runtime_error on an unknown type, quantity or unit, on units that
  // do not fit the quantity, and on any error reading the file.
  TimeHistory
  make_velocity_history(const TimeHistorySpec &spec,
                        const std::string     &base_dir);
} // namespace fdem

#endif
