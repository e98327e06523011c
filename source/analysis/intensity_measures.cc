#include <fdem/analysis/intensity_measures.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fdem::analysis
{
  namespace
  {
    // The record on equally spaced samples: as it is, or resampled at its
    // smallest interval (linear interpolation keeps it the same function).
    TimeHistory
    uniform(const TimeHistory &a)
    {
      if (a.is_expression())
        throw std::logic_error("intensity measures need a record; sample "
                               "the expression first");
      if (a.n_samples() < 3)
        throw std::runtime_error("intensity measures need a record of at "
                                 "least 3 samples");
      if (a.is_uniformly_sampled())
        return a;
      const double dt = a.sample_dt();
      const auto   n =
        static_cast<unsigned int>(std::floor(a.duration() / dt + 1e-9)) + 1;
      return a.sampled(a.start_time(), dt, n);
    }
  } // namespace

  IntensityMeasures
  intensity_measures(const TimeHistory &record)
  {
    const TimeHistory a  = uniform(record);
    const auto       &v  = a.sample_values();
    const double      dt = a.sample_dt();
    IntensityMeasures m;
    m.pga = a.peak_abs();
    m.pgv = a.baseline_corrected_velocity_from_acceleration().peak_abs();

    // Running integral of a^2 by the trapezoidal rule: the Husid curve.
    std::vector<double> husid(v.size(), 0.);
    for (std::size_t i = 1; i < v.size(); ++i)
      husid[i] = husid[i - 1] + 0.5 * dt * (v[i - 1] * v[i - 1] + v[i] * v[i]);
    const double total = husid.back();
    m.arias            = M_PI / (2 * standard_gravity) * total;
    if (total > 0)
      {
        // The time the curve reaches a fraction f, linear between samples.
        const auto crossing = [&](const double f) {
          const double target = f * total;
          const auto it = std::lower_bound(husid.begin(), husid.end(), target);
          const auto i  = static_cast<std::size_t>(it - husid.begin());
          if (i == 0)
            return a.sample_time(0);
          const double h0 = husid[i - 1], h1 = husid[i];
          const double s = h1 > h0 ? (target - h0) / (h1 - h0) : 0.;
          return a.sample_time(i - 1) + s * dt;
        };
        m.t5    = crossing(0.05);
        m.t95   = crossing(0.95);
        m.d5_95 = m.t95 - m.t5;
      }
    return m;
  }

  OscillatorStep::OscillatorStep(const double period,
                                 const double zeta,
                                 const double dt)
  {
    const double w  = 2 * M_PI / period;
    const double k  = w * w;
    const double sq = std::sqrt(1 - zeta * zeta);
    const double wd = w * sq;
    const double e  = std::exp(-zeta * w * dt);
    const double s  = std::sin(wd * dt);
    const double c  = std::cos(wd * dt);
    const double r  = zeta / sq;

    A = e * (r * s + c);
    B = e * s / wd;
    C =
      (2 * zeta / (w * dt) + e * (((1 - 2 * zeta * zeta) / (wd * dt) - r) * s -
                                  (1 + 2 * zeta / (w * dt)) * c)) /
      k;
    D =
      (1 - 2 * zeta / (w * dt) +
       e * ((2 * zeta * zeta - 1) / (wd * dt) * s + 2 * zeta / (w * dt) * c)) /
      k;
    Ap = -e * w / sq * s;
    Bp = e * (c - r * s);
    Cp = (-1 / dt + e * ((w / sq + zeta / (dt * sq)) * s + c / dt)) / k;
    Dp = (1 - e * (r * s + c)) / (k * dt);
  }

  PeakResponse
  peak_response(const std::vector<double> &ag,
                const double               dt,
                const double               period,
                const double               zeta)
  {
    const OscillatorStep step(period, zeta, dt);
    double               u = 0, ud = 0;
    PeakResponse         peak;
    // The record, then zeros for one period of free vibration.
    const std::size_t n_free =
      static_cast<std::size_t>(std::ceil(period / dt)) + 1;
    const std::size_t n = ag.size() + n_free;
    for (std::size_t i = 0; i + 1 < n; ++i)
      {
        const double a0 = i < ag.size() ? ag[i] : 0.;
        const double a1 = i + 1 < ag.size() ? ag[i + 1] : 0.;
        step.advance(u, ud, a0, a1);
        if (std::abs(u) > std::abs(peak.u))
          {
            peak.u     = u;
            peak.index = i + 1;
          }
      }
    return peak;
  }

  SpectralOrdinate
  spectral_ordinate(const TimeHistory &record,
                    const double       period,
                    const double       damping_ratio)
  {
    if (!(period > 0) || !(damping_ratio >= 0 && damping_ratio < 1))
      throw std::runtime_error("response spectrum: expected a period > 0 "
                               "and a damping ratio in [0, 1)");
    const TimeHistory a = uniform(record);
    SpectralOrdinate  o;
    o.period       = period;
    const double w = 2 * M_PI / period;
    o.sd           = std::abs(
      peak_response(a.sample_values(), a.sample_dt(), period, damping_ratio).u);
    o.psv = w * o.sd;
    o.psa = w * w * o.sd;
    return o;
  }

  std::vector<SpectralOrdinate>
  response_spectrum(const TimeHistory         &record,
                    const std::vector<double> &periods,
                    const double               damping_ratio)
  {
    const TimeHistory             a = uniform(record);
    std::vector<SpectralOrdinate> out;
    out.reserve(periods.size());
    for (const double T : periods)
      out.push_back(spectral_ordinate(a, T, damping_ratio));
    return out;
  }

  std::vector<double>
  log_spaced_periods(const double       t_min,
                     const double       t_max,
                     const unsigned int n)
  {
    if (n < 2 || !(t_min > 0) || !(t_max > t_min))
      throw std::runtime_error("log_spaced_periods: expected 0 < t_min < "
                               "t_max and n >= 2");
    std::vector<double> T(n);
    for (unsigned int i = 0; i < n; ++i)
      T[i] = t_min * std::pow(t_max / t_min, double(i) / (n - 1));
    return T;
  }
} // namespace fdem::analysis
