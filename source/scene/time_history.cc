#include <fdem/scene/time_history.h>

#include <deal.II/base/function_parser.h>
#include <deal.II/base/numbers.h>
#include <deal.II/base/point.h>

#include "time_history_text.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace fdem
{
  namespace
  {
    // Solves the dense system A x = b in place by Gaussian elimination with
    // partial pivoting (A is small: the baseline fit's KKT system).
    template <std::size_t n>
    std::array<double, n>
    solve_dense(std::array<std::array<double, n>, n> A, std::array<double, n> b)
    {
      for (std::size_t k = 0; k < n; ++k)
        {
          std::size_t pivot = k;
          for (std::size_t i = k + 1; i < n; ++i)
            if (std::abs(A[i][k]) > std::abs(A[pivot][k]))
              pivot = i;
          if (A[pivot][k] == 0.0)
            throw std::runtime_error(
              "baseline correction: singular least-squares system");
          std::swap(A[k], A[pivot]);
          std::swap(b[k], b[pivot]);
          for (std::size_t i = k + 1; i < n; ++i)
            {
              const double f = A[i][k] / A[k][k];
              for (std::size_t j = k; j < n; ++j)
                A[i][j] -= f * A[k][j];
              b[i] -= f * b[k];
            }
        }
      std::array<double, n> x{};
      for (std::size_t k = n; k-- > 0;)
        {
          double s = b[k];
          for (std::size_t j = k + 1; j < n; ++j)
            s -= A[k][j] * x[j];
          x[k] = s / A[k][k];
        }
      return x;
    }
  } // namespace



  Units
  units_from_string(const std::string &name)
  {
    const std::string n = lower_case(trimmed(name));
    if (n == "g")
      return Units::g;
    if (n == "m/s^2" || n == "m/s2")
      return Units::meter_per_second_squared;
    if (n == "m/s")
      return Units::meter_per_second;
    if (n == "cm/s^2" || n == "cm/s2" || n == "gal")
      return Units::centimeter_per_second_squared;
    if (n == "cm/s")
      return Units::centimeter_per_second;
    throw std::runtime_error("unknown units '" + name +
                             "': expected one of g, m/s^2, cm/s^2, m/s, cm/s");
  }



  std::string
  to_string(const Units units)
  {
    switch (units)
      {
        case Units::g:
          return "g";
        case Units::meter_per_second_squared:
          return "m/s^2";
        case Units::meter_per_second:
          return "m/s";
        case Units::centimeter_per_second_squared:
          return "cm/s^2";
        case Units::centimeter_per_second:
          return "cm/s";
      }
    return "";
  }



  double
  si_factor(const Units units)
  {
    switch (units)
      {
        case Units::g:
          return standard_gravity;
        case Units::meter_per_second_squared:
        case Units::meter_per_second:
          return 1.0;
        case Units::centimeter_per_second_squared:
        case Units::centimeter_per_second:
          return 0.01;
      }
    return 1.0;
  }



  bool
  is_acceleration(const Units units)
  {
    return units == Units::g || units == Units::meter_per_second_squared ||
           units == Units::centimeter_per_second_squared;
  }



  TimeHistory::TimeHistory()
      : t0(0.0)
      , dt(1.0)
  {
  }



  TimeHistory
  TimeHistory::from_expression(const std::string &expression)
  {
    // The time is the parser's single coordinate, named t, rather than
    // FunctionParser's own time variable: evaluation then needs no
    // set_time() on a shared object, so value() stays const and may be
    // called from several threads at once (FunctionParser keeps its muParser
    // state per thread).
    auto parser = std::make_shared<dealii::FunctionParser<1>>(1);
    const std::map<std::string, double> constants = {{"pi",
                                                      dealii::numbers::PI},
                                                     {"g", expression_gravity}};
    try
      {
        parser->initialize("t", expression, constants);
        parser->value(dealii::Point<1>(0.0));
      }
    catch (const dealii::ExceptionBase &e)
      {
        // Only the parser's own words, not deal.II's stack trace.
        std::ostringstream info;
        e.print_info(info);
        throw std::runtime_error(
          "cannot parse the time history expression '" + expression +
          "' (a function of t; constants pi, g): " + trimmed(info.str()));
      }
    TimeHistory history;
    history.expression = [parser](const double t) {
      return parser->value(dealii::Point<1>(t));
    };
    return history;
  }



  namespace
  {
    // A record's samples go into an index and an interpolation: a NaN or
    // Inf among them (a "nan" in a CSV file, an expression divided by
    // zero before it is integrated) is refused where it is read.
    void
    check_finite(const std::vector<double> &v, const std::string &what)
    {
      for (std::size_t i = 0; i < v.size(); ++i)
        if (!std::isfinite(v[i]))
          throw std::runtime_error(
            "time history samples: " + what + " " + std::to_string(i + 1) +
            " of " + std::to_string(v.size()) + " is not a finite number");
    }
  } // namespace

  TimeHistory
  TimeHistory::from_samples(const double        t0,
                            const double        dt,
                            std::vector<double> values)
  {
    if (!(dt > 0.0) || !std::isfinite(dt))
      throw std::runtime_error("time history samples: the interval dt = " +
                               number(dt) + " must be positive");
    if (values.empty())
      throw std::runtime_error("time history samples: no values given");
    check_finite(values, "value");
    if (!std::isfinite(t0) || !std::isfinite(t0 + dt * values.size()))
      throw std::runtime_error("time history samples: the start time " +
                               number(t0) + " s is not finite");
    TimeHistory history;
    history.t0     = t0;
    history.dt     = dt;
    history.values = std::move(values);
    return history;
  }



  TimeHistory
  TimeHistory::from_samples(std::vector<double> times,
                            std::vector<double> values)
  {
    if (times.size() != values.size())
      throw std::runtime_error(
        "time history samples: " + std::to_string(times.size()) +
        " times but " + std::to_string(values.size()) + " values");
    if (times.empty())
      throw std::runtime_error("time history samples: no values given");
    check_finite(times, "time");
    check_finite(values, "value");
    for (std::size_t i = 1; i < times.size(); ++i)
      if (!(times[i] > times[i - 1]))
        throw std::runtime_error(
          "time history samples: times must increase strictly, but t[" +
          std::to_string(i) + "] = " + number(times[i]) + " follows t[" +
          std::to_string(i - 1) + "] = " + number(times[i - 1]));
    if (times.size() == 1)
      return from_samples(times[0], 1.0, std::move(values));

    // Equally spaced samples (to a relative 1e-9 of the mean interval, as
    // written with a few digits in a file) are stored as t0 and dt, which
    // makes value() a direct lookup instead of a search.
    const double mean_dt =
      (times.back() - times.front()) / static_cast<double>(times.size() - 1);
    bool uniform = true;
    for (std::size_t i = 0; i < times.size() && uniform; ++i)
      uniform = std::abs(times[i] - (times.front() + i * mean_dt)) <=
                1e-9 * mean_dt * std::max<double>(1.0, i);
    if (uniform)
      return from_samples(times.front(), mean_dt, std::move(values));

    TimeHistory history;
    history.t0     = times.front();
    history.dt     = mean_dt;
    history.times  = std::move(times);
    history.values = std::move(values);
    return history;
  }

  double
  TimeHistory::value(const double t) const
  {
    if (expression)
      return expression(t);
    const std::size_t n = values.size();
    // (Written so that a NaN time returns 0 too, before it reaches the
    // index cast below.)
    if (n == 0 || !(t >= t0 && t <= end_time()))
      return 0.0;
    if (n == 1)
      return values[0];

    std::size_t i;
    double      w;
    if (times.empty())
      {
        const double s = (t - t0) / dt;
        i              = std::min(static_cast<std::size_t>(s), n - 2);
        w              = s - static_cast<double>(i);
      }
    else
      {
        const auto above = std::upper_bound(times.begin(), times.end(), t);
        i = std::min(static_cast<std::size_t>(above - times.begin()), n - 1);
        i = std::min(i == 0 ? 0 : i - 1, n - 2);
        w = (t - times[i]) / (times[i + 1] - times[i]);
      }
    return (1.0 - w) * values[i] + w * values[i + 1];
  }



  bool
  TimeHistory::is_expression() const
  {
    return static_cast<bool>(expression);
  }



  unsigned int
  TimeHistory::n_samples() const
  {
    return static_cast<unsigned int>(values.size());
  }



  double
  TimeHistory::sample_time(const unsigned int i) const
  {
    assert_record("sample_time()");
    if (i >= values.size())
      throw std::out_of_range("TimeHistory::sample_time(): sample " +
                              std::to_string(i) + " of " +
                              std::to_string(values.size()));
    return times.empty() ? t0 + i * dt : times[i];
  }



  double
  TimeHistory::sample_value(const unsigned int i) const
  {
    assert_record("sample_value()");
    return values.at(i);
  }



  const std::vector<double> &
  TimeHistory::sample_values() const
  {
    assert_record("sample_values()");
    return values;
  }



  double
  TimeHistory::sample_dt() const
  {
    assert_record("sample_dt()");
    if (times.empty())
      return dt;
    double smallest = std::numeric_limits<double>::max();
    for (std::size_t i = 1; i < times.size(); ++i)
      smallest = std::min(smallest, times[i] - times[i - 1]);
    return smallest;
  }



  bool
  TimeHistory::is_uniformly_sampled() const
  {
    assert_record("is_uniformly_sampled()");
    return times.empty();
  }



  double
  TimeHistory::start_time() const
  {
    assert_record("start_time()");
    return t0;
  }



  double
  TimeHistory::end_time() const
  {
    assert_record("end_time()");
    if (values.empty())
      return t0;
    return times.empty() ? t0 + (values.size() - 1) * dt : times.back();
  }



  double
  TimeHistory::duration() const
  {
    return end_time() - start_time();
  }



  double
  TimeHistory::peak_abs() const
  {
    assert_record("peak_abs()");
    double peak = 0.0;
    for (const double v : values)
      peak = std::max(peak, std::abs(v));
    return peak;
  }



  double
  TimeHistory::time_of_peak() const
  {
    assert_record("time_of_peak()");
    if (values.empty())
      return t0;
    std::size_t at = 0;
    for (std::size_t i = 1; i < values.size(); ++i)
      if (std::abs(values[i]) > std::abs(values[at]))
        at = i;
    return sample_time(static_cast<unsigned int>(at));
  }



  TimeHistory
  TimeHistory::sampled(const double       t0,
                       const double       dt,
                       const unsigned int n) const
  {
    if (n == 0)
      throw std::runtime_error("TimeHistory::sampled(): no samples asked for");
    std::vector<double> v(n);
    for (unsigned int i = 0; i < n; ++i)
      v[i] = value(t0 + i * dt);
    return from_samples(t0, dt, std::move(v));
  }



  TimeHistory
  TimeHistory::scaled(const double factor) const
  {
    TimeHistory result = *this;
    if (expression)
      {
        const auto f      = expression;
        result.expression = [f, factor](const double t) {
          return factor * f(t);
        };
      }
    else
      for (double &v : result.values)
        v *= factor;
    return result;
  }



  TimeHistory
  TimeHistory::integrated(const double v0) const
  {
    assert_record("integrated()");
    TimeHistory result = *this;
    if (values.empty())
      return result;
    result.values[0] = v0;
    for (std::size_t i = 1; i < values.size(); ++i)
      result.values[i] =
        result.values[i - 1] + 0.5 * (values[i - 1] + values[i]) *
                                 (sample_time(i) - sample_time(i - 1));
    return result;
  }



  TimeHistory
  TimeHistory::baseline_corrected_velocity_from_acceleration() const
  {
    assert_record("baseline_corrected_velocity_from_acceleration()");
    const std::size_t n = values.size();
    if (n < 3)
      throw std::runtime_error(
        "baseline correction needs at least 3 acceleration samples, but the "
        "history has " +
        std::to_string(n));

    // Everything below is linear in the baseline coefficients c_k, so the
    // velocity and displacement of each basis function tau^k are integrated
    // by the same trapezoidal rule as the acceleration itself:
    //   v_c = v - sum_k c_k V_k,  d_c = d - sum_k c_k D_k.
    const double        T = end_time() - t0;
    std::vector<double> h(n, 0.0), w(n, 0.0);
    for (std::size_t i = 1; i < n; ++i)
      {
        h[i] = sample_time(i) - sample_time(i - 1);
        w[i - 1] += 0.5 * h[i];
        w[i] += 0.5 * h[i];
      }
    const auto integrate = [&](const std::vector<double> &f) {
      std::vector<double> F(n, 0.0);
      for (std::size_t i = 1; i < n; ++i)
        F[i] = F[i - 1] + 0.5 * (f[i - 1] + f[i]) * h[i];
      return F;
    };

    const std::vector<double>          v = integrate(values);
    const std::vector<double>          d = integrate(v);
    std::array<std::vector<double>, 3> V, D;
    for (unsigned int k = 0; k < 3; ++k)
      {
        std::vector<double> basis(n);
        for (std::size_t i = 0; i < n; ++i)
          basis[i] = std::pow((sample_time(i) - t0) / T, k);
        V[k] = integrate(basis);
        D[k] = integrate(V[k]);
      }

    // Minimise sum_i w_i v_c(t_i)^2 (the trapezoidal integral of v_c^2)
    // subject to v_c(t_N) = 0 and d_c(t_N) = 0, with Lagrange multipliers:
    //   [ H  C^T ] [c     ]   [g]        H_kl = sum_i w_i V_k V_l,
    //   [ C  0   ] [lambda] = [r],       g_k  = sum_i w_i V_k v,
    // C = [V_k(t_N); D_k(t_N)], r = [v(t_N); d(t_N)].
    std::array<std::array<double, 5>, 5> A{};
    std::array<double, 5>                b{};
    for (unsigned int k = 0; k < 3; ++k)
      {
        for (unsigned int l = 0; l < 3; ++l)
          for (std::size_t i = 0; i < n; ++i)
            A[k][l] += w[i] * V[k][i] * V[l][i];
        for (std::size_t i = 0; i < n; ++i)
          b[k] += w[i] * V[k][i] * v[i];
        A[k][3] = A[3][k] = V[k][n - 1];
        A[k][4] = A[4][k] = D[k][n - 1];
      }
    b[3]         = v[n - 1];
    b[4]         = d[n - 1];
    const auto x = solve_dense<5>(A, b);

    TimeHistory result = *this;
    for (std::size_t i = 0; i < n; ++i)
      result.values[i] =
        v[i] - x[0] * V[0][i] - x[1] * V[1][i] - x[2] * V[2][i];
    return result;
  }



  void
  TimeHistory::assert_record(const char *operation) const
  {
    if (expression)
      throw std::logic_error(std::string("TimeHistory::") + operation +
                             " needs samples, but this history is an "
                             "expression: sample it first with sampled()");
  }


} // namespace fdem
