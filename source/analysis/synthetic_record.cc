#include <fdem/analysis/intensity_measures.h>
#include <fdem/analysis/synthetic_record.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>
#include <stdexcept>

namespace fdem::analysis
{
  namespace
  {
    // Standard normal deviates by the Box-Muller transform of the engine's
    // raw 64-bit output, so that a seed gives the same record on every
    // standard library (std::normal_distribution's algorithm is not
    // specified by the standard).
    class GaussianNoise
    {
    public:
      explicit GaussianNoise(const std::uint64_t seed)
          : engine(seed)
      {
      }

      double
      operator()()
      {
        if (have_spare)
          {
            have_spare = false;
            return spare;
          }
        const double u1 = uniform(), u2 = uniform();
        const double r = std::sqrt(-2 * std::log(u1));
        spare          = r * std::sin(2 * M_PI * u2);
        have_spare     = true;
        return r * std::cos(2 * M_PI * u2);
      }

    private:
      // In (0, 1): the top 53 bits, offset by half a unit so never 0.
      double
      uniform()
      {
        return (static_cast<double>(engine() >> 11) + 0.5) * 0x1p-53;
      }

      std::mt19937_64 engine;
      bool            have_spare = false;
      double          spare      = 0.;
    };

    // In-place radix-2 FFT (x.size() a power of two); the inverse without
    // the 1/N.
    void
    fft(std::vector<std::complex<double>> &x, const bool inverse)
    {
      const std::size_t n = x.size();
      for (std::size_t i = 1, j = 0; i < n; ++i)
        {
          std::size_t bit = n >> 1;
          for (; j & bit; bit >>= 1)
            j ^= bit;
          j ^= bit;
          if (i < j)
            std::swap(x[i], x[j]);
        }
      for (std::size_t len = 2; len <= n; len <<= 1)
        {
          const double angle = (inverse ? 2 : -2) * M_PI / len;
          for (std::size_t k = 0; k < len / 2; ++k)
            {
              const std::complex<double> w = std::polar(1.0, angle * k);
              for (std::size_t i = k; i < n; i += len)
                {
                  const auto t   = w * x[i + len / 2];
                  x[i + len / 2] = x[i] - t;
                  x[i]           = x[i] + t;
                }
            }
        }
    }

    // The peak of one oscillator's pseudo-acceleration omega^2 u: signed
    // value and sample (past the record during the free vibration of one
    // period that spectral_ordinate() also follows).
    struct Peak
    {
      double      value = 0.;
      std::size_t index = 0;
    };

    Peak
    peak_acceleration(const std::vector<double> &a,
                      const double               dt,
                      const double               period,
                      const double               zeta)
    {
      const auto   p = peak_response(a, dt, period, zeta);
      const double w = 2 * M_PI / period;
      return {w * w * p.u, p.index};
    }

    // Linear interpolation of y(x) in ln x, constant beyond the ends.
    double
    log_interpolate(const std::vector<double> &x,
                    const std::vector<double> &y,
                    const double               xi)
    {
      if (xi <= x.front())
        return y.front();
      if (xi >= x.back())
        return y.back();
      const auto   k = std::upper_bound(x.begin(), x.end(), xi) - x.begin();
      const double s = std::log(xi / x[k - 1]) / std::log(x[k] / x[k - 1]);
      return (1 - s) * y[k - 1] + s * y[k];
    }
  } // namespace

  double
  jennings_envelope(const double t,
                    const double duration,
                    const double strong_motion_duration)
  {
    const double rest = duration - strong_motion_duration;
    const double t1   = 0.25 * rest;
    const double t2   = t1 + strong_motion_duration;
    if (t <= 0 || t >= duration)
      return t <= 0 ? 0. : 0.05;
    if (t < t1)
      return (t / t1) * (t / t1);
    if (t <= t2)
      return 1.;
    // Down to 5 % at the end: c = ln 20 / (duration - t2).
    return std::exp(-std::log(20.) * (t - t2) / (duration - t2));
  }

  void
  remove_drift(std::vector<double> &a, const double dt)
  {
    const std::size_t n = a.size();
    if (n < 3)
      return;
    // End velocity and displacement of a record by the trapezoidal rule.
    const auto ends = [&](const auto &f) {
      double v = 0, d = 0;
      for (std::size_t i = 1; i < n; ++i)
        {
          const double v1 = v + 0.5 * dt * (f(i - 1) + f(i));
          d += 0.5 * dt * (v + v1);
          v = v1;
        }
      return Eigen::Vector2d(v, d);
    };
    // Shifted Legendre polynomials on [0, 1] keep the Gram matrix well
    // conditioned.
    const auto basis = [&](const std::size_t i, const int k) {
      const double x = 2. * i / (n - 1) - 1.;
      switch (k)
        {
          case 0:
            return 1.;
          case 1:
            return x;
          case 2:
            return 0.5 * (3 * x * x - 1);
          default:
            return 0.5 * (5 * x * x * x - 3 * x);
        }
    };
    Eigen::Matrix<double, 2, 4> A;
    Eigen::Matrix4d             G = Eigen::Matrix4d::Zero();
    for (int k = 0; k < 4; ++k)
      {
        A.col(k) = ends([&](const std::size_t i) { return basis(i, k); });
        for (int l = 0; l < 4; ++l)
          for (std::size_t i = 0; i < n; ++i)
            G(k, l) += basis(i, k) * basis(i, l);
      }
    const Eigen::Vector2d r = ends([&](const std::size_t i) { return a[i]; });
    // min c^T G c subject to A c = r: c = G^-1 A^T (A G^-1 A^T)^-1 r.
    const Eigen::Matrix<double, 4, 2> GiAt = G.ldlt().solve(A.transpose());
    const Eigen::Vector4d c = GiAt * (A * GiAt).fullPivLu().solve(r);
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < 4; ++k)
        a[i] -= c[k] * basis(i, k);
  }

  namespace
  {
    // What the stages share: the matched periods and the target there.
    struct Band
    {
      std::vector<double> periods, target;
      double              dt, zeta;
      unsigned int        per_cell;
    };

    std::vector<Peak>
    peaks_of(const std::vector<double> &a, const Band &band)
    {
      std::vector<Peak> peaks;
      for (const double T : band.periods)
        peaks.push_back(peak_acceleration(a, band.dt, T, band.zeta));
      return peaks;
    }

    double
    max_misfit(const std::vector<Peak> &peaks, const Band &band)
    {
      double m = 0;
      for (std::size_t i = 0; i < peaks.size(); ++i)
        m =
          std::max(m, std::abs(std::abs(peaks[i].value) / band.target[i] - 1));
      return m;
    }

    // Stage 1: stationary Gaussian noise with Fourier amplitudes scaled a
    // few times by the ratio of the target to the spectrum of the
    // enveloped record (Gasparini & Vanmarcke 1976). The start is
    // target(T) / sqrt(f), the shape of the Fourier amplitude of a
    // stationary motion with that spectrum (Vanmarcke 1976); periods
    // beyond 2 period_max are filtered out so that the record has no drift
    // the matching would have to fight.
    std::vector<double>
    frequency_domain_record(const std::function<double(double)> &target,
                            const SyntheticRecordSettings       &s,
                            const Band                          &band)
    {
      const auto n =
        static_cast<std::size_t>(std::llround(s.duration / s.time_step)) + 1;
      std::size_t m = 1;
      while (m < n)
        m <<= 1;
      GaussianNoise                     noise(s.seed);
      std::vector<std::complex<double>> W(m);
      for (auto &w : W)
        w = noise();
      fft(W, false);

      const double        f0 = 0.5 / s.period_max, f1 = 1 / s.period_max;
      std::vector<double> H(m / 2 + 1, 0.);
      for (std::size_t k = 1; k < H.size(); ++k)
        {
          const double f = k / (m * s.time_step);
          const double taper =
            f >= f1 ? 1. :
            f <= f0 ? 0. :
                      0.5 * (1 - std::cos(M_PI * (f - f0) / (f1 - f0)));
          H[k] = taper * target(1 / f) / std::sqrt(f);
        }
      std::vector<double> a(n);
      for (unsigned int iteration = 0;; ++iteration)
        {
          std::vector<std::complex<double>> X(m);
          for (std::size_t k = 0; k < m; ++k)
            X[k] = W[k] * H[std::min(k, m - k)];
          fft(X, true);
          for (std::size_t i = 0; i < n; ++i)
            a[i] = jennings_envelope(i * s.time_step,
                                     s.duration,
                                     s.strong_motion_duration) *
                   X[i].real() / m;
          if (iteration == 4)
            return a;
          const auto          peaks = peaks_of(a, band);
          std::vector<double> ratio(peaks.size());
          for (std::size_t i = 0; i < peaks.size(); ++i)
            ratio[i] = band.target[i] / std::abs(peaks[i].value);
          for (std::size_t k = 1; k < H.size(); ++k)
            H[k] *= log_interpolate(band.periods, ratio, m * s.time_step / k);
        }
    }

    // The wavelet of Al Atik & Abrahamson (2010, eq. 13-15) for the
    // oscillator of period T whose peak is at t_p:
    //   w(t) = cos(w' (t - t_p + dt_p)) exp(-((t - t_p + dt_p) / gamma)^2)
    // with w' = omega sqrt(1 - zeta^2), gamma = 1.178 f^-0.93 and the
    // shift dt_p = atan(sqrt(1 - zeta^2) / zeta) / w' that puts the
    // oscillator's response to it at t_p. Its integral and first moment
    // vanish (up to exp(-(w' gamma / 2)^2) < 1e-5), so it adds next to no
    // velocity or displacement at the end. Sampled where it exceeds 1e-7.
    struct Wavelet
    {
      std::size_t         first = 0; // its first sample
      std::vector<double> values;

      double
      operator()(const std::size_t i) const
      {
        return i >= first && i - first < values.size() ? values[i - first] : 0.;
      }
    };

    Wavelet
    make_wavelet(const double      period,
                 const double      zeta,
                 const double      peak_time,
                 const double      dt,
                 const std::size_t n)
    {
      const double sq     = std::sqrt(1 - zeta * zeta);
      const double w      = 2 * M_PI / period * sq;
      const double gamma  = 1.178 * std::pow(period, 0.93);
      const double center = peak_time - std::atan2(sq, zeta) / w;
      const double lo     = std::max(0., std::ceil((center - 4 * gamma) / dt));
      const double hi =
        std::min(double(n - 1), std::floor((center + 4 * gamma) / dt));
      Wavelet wavelet;
      if (hi < lo)
        return wavelet;
      wavelet.first = static_cast<std::size_t>(lo);
      for (std::size_t i = wavelet.first; i <= static_cast<std::size_t>(hi);
           ++i)
        {
          const double x = (i * dt - center) / gamma;
          wavelet.values.push_back(std::cos(w * (i * dt - center)) *
                                   std::exp(-x * x));
        }
      return wavelet;
    }

    // omega^2 u at sample p of the oscillator (at rest before the wavelet)
    // under the wavelet: the recurrence while the wavelet lasts, then the
    // free vibration in closed form (Chopra 2012, eq. 2.2.4).
    double
    response_at(const Wavelet        &wavelet,
                const OscillatorStep &step,
                const double          period,
                const Band           &band,
                const std::size_t     p)
    {
      if (wavelet.values.empty())
        return 0.;
      // From the sample before the wavelet, where the record is still 0.
      const std::size_t start = wavelet.first > 0 ? wavelet.first - 1 : 0;
      const std::size_t stop =
        std::min(p, wavelet.first + wavelet.values.size());
      if (p <= start)
        return 0.;
      double u = 0, ud = 0;
      for (std::size_t i = start; i < stop; ++i)
        step.advance(u, ud, wavelet(i), wavelet(i + 1));
      const double w = 2 * M_PI / period;
      if (stop < p)
        {
          const double z   = band.zeta;
          const double wd  = w * std::sqrt(1 - z * z);
          const double tau = (p - stop) * band.dt;
          u                = std::exp(-z * w * tau) *
              (u * std::cos(wd * tau) +
               (ud + z * w * u) / wd * std::sin(wd * tau));
        }
      return w * w * u;
    }

    // One linearised correction (Al Atik & Abrahamson 2010, eq. 6-8) at
    // the chosen periods: the wavelet amplitudes b with C b = dR, C_ij the
    // response of oscillator i at its peak time to wavelet j, dR_i the
    // misfit of peak i with its sign; the sum of b_j w_j. Tikhonov damping
    // (3 % of the mean square of C's diagonal) keeps b bounded where near
    // periods have near peak times and C is almost singular.
    std::vector<double>
    correction(const std::vector<Peak>        &peaks,
               const std::vector<std::size_t> &chosen,
               const Band                     &band,
               const std::size_t               n)
    {
      const std::size_t    N = chosen.size();
      std::vector<Wavelet> wavelets;
      for (const std::size_t j : chosen)
        wavelets.push_back(make_wavelet(
          band.periods[j], band.zeta, peaks[j].index * band.dt, band.dt, n));
      Eigen::MatrixXd C(N, N);
      Eigen::VectorXd dR(N);
      for (std::size_t r = 0; r < N; ++r)
        {
          const std::size_t    i = chosen[r];
          const OscillatorStep step(band.periods[i], band.zeta, band.dt);
          for (std::size_t c = 0; c < N; ++c)
            C(r, c) = response_at(
              wavelets[c], step, band.periods[i], band, peaks[i].index);
          dR(r) = (peaks[i].value < 0 ? -1 : 1) *
                  (band.target[i] - std::abs(peaks[i].value));
        }
      Eigen::MatrixXd M = C.transpose() * C;
      M.diagonal().array() += 3e-2 * C.diagonal().squaredNorm() / N;
      const Eigen::VectorXd b = M.ldlt().solve(C.transpose() * dR);
      std::vector<double>   da(n, 0.);
      for (std::size_t c = 0; c < N; ++c)
        for (std::size_t k = 0; k < wavelets[c].values.size(); ++k)
          da[wavelets[c].first + k] += b(c) * wavelets[c].values[k];
      return da;
    }

    // The periods matched in the next correction: in each run of
    // `per_cell` neighbours of the judged grid, the one of largest misfit.
    // Narrow dips and spikes of the spectrum between fixed matched periods
    // are what kept the earlier frequency-domain attempt above 10 %; here
    // the worst point of each cell is matched, so they are taken out.
    std::vector<std::size_t>
    worst_of_cells(const std::vector<Peak> &peaks,
                   const Band              &band,
                   const unsigned int       per_cell)
    {
      std::vector<std::size_t> chosen;
      for (std::size_t first = 0; first < peaks.size(); first += per_cell)
        {
          std::size_t worst = first;
          double      m     = -1;
          for (std::size_t i = first;
               i < std::min(peaks.size(), first + per_cell);
               ++i)
            {
              const double e =
                std::abs(std::abs(peaks[i].value) / band.target[i] - 1);
              if (e > m)
                {
                  m     = e;
                  worst = i;
                }
            }
          chosen.push_back(worst);
        }
      return chosen;
    }

    // Stage 2: corrections until the largest misfit over the judged grid
    // is within the tolerance. Each record is corrected to end at rest
    // before it is judged, so the one returned already is; the best one
    // seen is returned.
    unsigned int
    match_in_time(std::vector<double>           &a,
                  const Band                    &band,
                  const SyntheticRecordSettings &s,
                  std::vector<Peak>             &peaks)
    {
      remove_drift(a, band.dt);
      peaks                           = peaks_of(a, band);
      std::vector<double> best        = a;
      std::vector<Peak>   best_peaks  = peaks;
      double              best_misfit = max_misfit(peaks, band);
      unsigned int        iteration   = 0;
      for (; iteration < s.max_iterations && best_misfit > s.tolerance;
           ++iteration)
        {
          const auto da = correction(peaks,
                                     worst_of_cells(peaks, band, band.per_cell),
                                     band,
                                     a.size());
          for (std::size_t i = 0; i < a.size(); ++i)
            a[i] += da[i];
          remove_drift(a, band.dt);
          peaks               = peaks_of(a, band);
          const double misfit = max_misfit(peaks, band);
          if (misfit < best_misfit)
            {
              best        = a;
              best_peaks  = peaks;
              best_misfit = misfit;
            }
        }
      a     = std::move(best);
      peaks = std::move(best_peaks);
      return iteration;
    }
  } // namespace

  SyntheticRecord
  synthetic_record(const std::function<double(double)> &target,
                   const SyntheticRecordSettings       &s)
  {
    if (!(s.time_step > 0) || !(s.duration > 10 * s.time_step) ||
        !(s.strong_motion_duration > 0) ||
        !(s.strong_motion_duration < s.duration) ||
        !(s.period_min >= 4 * s.time_step) || !(s.period_max > s.period_min) ||
        s.n_periods < 2 || !(s.damping_ratio >= 0 && s.damping_ratio < 1) ||
        !(s.tolerance > 0))
      throw std::runtime_error(
        "synthetic record: expected a time step > 0, a duration of more "
        "than 10 steps, 0 < strong motion duration < duration, 4 time steps "
        "<= smallest period < largest period, at least 2 periods, a damping "
        "ratio in [0, 1) and a tolerance > 0");
    Band band;
    band.dt   = s.time_step;
    band.zeta = s.damping_ratio;
    // Judged on a grid four times as fine as the matched one.
    band.per_cell = 4;
    band.periods  = log_spaced_periods(s.period_min,
                                      s.period_max,
                                      band.per_cell * s.n_periods);
    for (const double T : band.periods)
      band.target.push_back(target(T));

    std::vector<double> a = frequency_domain_record(target, s, band);
    std::vector<Peak>   peaks;
    SyntheticRecord     record;
    record.iterations = match_in_time(a, band, s, peaks);
    record.periods    = band.periods;
    record.target     = band.target;
    for (const auto &p : peaks)
      record.achieved.push_back(std::abs(p.value));
    record.max_misfit   = max_misfit(peaks, band);
    record.converged    = record.max_misfit <= s.tolerance;
    record.acceleration = TimeHistory::from_samples(0., s.time_step, a);
    return record;
  }
} // namespace fdem::analysis
