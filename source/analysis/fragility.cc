#include <fdem/analysis/fragility.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fdem::analysis
{
  namespace
  {
    double
    normal_cdf(const double z)
    {
      return 0.5 * std::erfc(-z / std::sqrt(2.));
    }

    double
    normal_pdf(const double z)
    {
      return std::exp(-0.5 * z * z) / std::sqrt(2 * M_PI);
    }

    // ln Phi(z) and ln(1 - Phi(z)) = ln Phi(-z) without underflow in the
    // far tail (the asymptotic series of the Mills ratio below z = -30).
    double
    log_normal_cdf(const double z)
    {
      if (z > -30)
        return std::log(normal_cdf(z));
      return -0.5 * z * z - std::log(-z) - 0.5 * std::log(2 * M_PI);
    }

    // phi(z) / Phi(z), the inverse Mills ratio, stable for z << 0.
    double
    mills(const double z)
    {
      if (z > -30)
        return normal_pdf(z) / normal_cdf(z);
      return -z;
    }

    // The logarithms of the intensities, which must be positive.
    std::vector<double>
    log_intensities(const std::vector<double> &intensities)
    {
      std::vector<double> lx(intensities.size());
      for (std::size_t i = 0; i < lx.size(); ++i)
        {
          if (!(intensities[i] > 0))
            throw std::runtime_error("fit_fragility: intensities must be "
                                     "positive");
          lx[i] = std::log(intensities[i]);
        }
      return lx;
    }

    // Separation: a finite maximum needs some survival at a larger
    // intensity than some failure. Without one, the likelihood grows
    // towards a step (beta -> 0): every failure above every survival, or
    // they meet only at one intensity (quasi-complete separation).
    bool
    separated(const std::vector<double> &lx, const std::vector<bool> &failed)
    {
      double max_survived = -HUGE_VAL, min_failed = HUGE_VAL;
      for (std::size_t i = 0; i < lx.size(); ++i)
        if (failed[i])
          min_failed = std::min(min_failed, lx[i]);
        else
          max_survived = std::max(max_survived, lx[i]);
      return !(max_survived > min_failed);
    }

    // ln L(a, b) of the outcomes, P(failure) = Phi(a + b ln x).
    double
    fragility_log_likelihood(const Eigen::Vector2d     &p,
                             const std::vector<double> &lx,
                             const std::vector<bool>   &failed)
    {
      double L = 0;
      for (std::size_t i = 0; i < lx.size(); ++i)
        {
          const double z = p[0] + p[1] * lx[i];
          L += failed[i] ? log_normal_cdf(z) : log_normal_cdf(-z);
        }
      return L;
    }

    // Adds the gradient and Hessian of ln L at p.
    void
    add_derivatives(const Eigen::Vector2d     &p,
                    const std::vector<double> &lx,
                    const std::vector<bool>   &failed,
                    Eigen::Vector2d           &g,
                    Eigen::Matrix2d           &H)
    {
      for (std::size_t i = 0; i < lx.size(); ++i)
        {
          const double    z = p[0] + p[1] * lx[i];
          Eigen::Vector2d dz(1., lx[i]);
          // d/dz and d2/dz2 of ln Phi(z) (failed) or ln Phi(-z).
          double d1, d2;
          if (failed[i])
            {
              const double m = mills(z);
              d1             = m;
              d2             = -m * (z + m);
            }
          else
            {
              const double m = mills(-z);
              d1             = -m;
              d2             = -m * (m - z);
            }
          g += d1 * dz;
          H += d2 * dz * dz.transpose();
        }
    }

    // Covariance of (a, b) = inverse of minus the Hessian at the maximum,
    // carried to (ln theta, beta) = (-a / b, 1 / b) by the Jacobian.
    void
    set_standard_errors(const Eigen::Vector2d     &p,
                        const std::vector<double> &lx,
                        const std::vector<bool>   &failed,
                        Fragility                 &f)
    {
      Eigen::Matrix2d H = Eigen::Matrix2d::Zero();
      for (std::size_t i = 0; i < lx.size(); ++i)
        {
          const double    z  = p[0] + p[1] * lx[i];
          const double    m  = failed[i] ? mills(z) : mills(-z);
          const double    d2 = failed[i] ? -m * (z + m) : -m * (m - z);
          Eigen::Vector2d dz(1., lx[i]);
          H += d2 * dz * dz.transpose();
        }
      const Eigen::Matrix2d cov = (-H).inverse();
      Eigen::Matrix2d       J;
      J << -1 / p[1], p[0] / (p[1] * p[1]), 0, -1 / (p[1] * p[1]);
      const Eigen::Matrix2d c     = J * cov * J.transpose();
      f.log_median_standard_error = std::sqrt(std::max(c(0, 0), 0.));
      f.dispersion_standard_error = std::sqrt(std::max(c(1, 1), 0.));
    }
  } // namespace

  double
  Fragility::probability(const double x) const
  {
    if (!(x > 0) || !(median > 0) || !(dispersion > 0))
      return 0.;
    return normal_cdf(std::log(x / median) / dispersion);
  }

  Fragility
  fit_lognormal(const std::vector<double> &capacities)
  {
    if (capacities.size() < 2)
      throw std::runtime_error("fit_lognormal: needs at least 2 values");
    double mean = 0;
    for (const double x : capacities)
      {
        if (!(x > 0))
          throw std::runtime_error("fit_lognormal: the values must be "
                                   "positive");
        mean += std::log(x);
      }
    mean /= capacities.size();
    double var = 0;
    for (const double x : capacities)
      var += (std::log(x) - mean) * (std::log(x) - mean);
    var /= capacities.size();
    Fragility f;
    f.median                    = std::exp(mean);
    f.dispersion                = std::sqrt(var);
    f.converged                 = f.dispersion > 0;
    f.log_median_standard_error = f.dispersion / std::sqrt(capacities.size());
    f.dispersion_standard_error =
      f.dispersion / std::sqrt(2. * capacities.size());
    for (const double x : capacities)
      {
        const double z = (std::log(x) - mean) / f.dispersion;
        f.log_likelihood +=
          -0.5 * z * z - std::log(f.dispersion * x * std::sqrt(2 * M_PI));
      }
    return f;
  }

  Fragility
  fit_fragility(const std::vector<double> &intensities,
                const std::vector<bool>   &failed)
  {
    if (intensities.size() != failed.size() || intensities.size() < 2)
      throw std::runtime_error("fit_fragility: needs at least 2 runs, one "
                               "outcome per intensity");
    const std::vector<double> lx = log_intensities(intensities);
    Fragility                 f;
    if (separated(lx, failed))
      return f;

    const auto log_likelihood = [&](const Eigen::Vector2d &p) {
      return fragility_log_likelihood(p, lx, failed);
    };

    // Start: the median at the mean log intensity, beta from its spread.
    double mean = 0, var = 0;
    for (const double v : lx)
      mean += v;
    mean /= lx.size();
    for (const double v : lx)
      var += (v - mean) * (v - mean);
    const double    spread = std::max(std::sqrt(var / lx.size()), 0.1);
    Eigen::Vector2d p(-mean / spread, 1 / spread);
    double          L = log_likelihood(p);
    for (unsigned int it = 0; it < 100; ++it)
      {
        Eigen::Vector2d g = Eigen::Vector2d::Zero();
        Eigen::Matrix2d H = Eigen::Matrix2d::Zero();
        add_derivatives(p, lx, failed, g, H);
        const Eigen::Vector2d step = H.ldlt().solve(-g);
        double                t    = 1;
        Eigen::Vector2d       q    = p + step;
        double                Lq   = log_likelihood(q);
        while (!(Lq >= L) && t > 1e-10)
          {
            t *= 0.5;
            q  = p + t * step;
            Lq = log_likelihood(q);
          }
        const bool small = (q - p).norm() < 1e-12 * (1 + p.norm());
        p                = q;
        L                = Lq;
        f.iterations     = it + 1;
        if (small || g.norm() < 1e-12 * lx.size())
          {
            f.converged = true;
            break;
          }
      }
    if (!(p[1] > 0))
      {
        f.converged = false;
        return f;
      }
    f.dispersion     = 1 / p[1];
    f.median         = std::exp(-p[0] / p[1]);
    f.log_likelihood = L;

    set_standard_errors(p, lx, failed, f);
    return f;
  }
} // namespace fdem::analysis
