// Lognormal fragility curves, P(failure | IM = x) = Phi(ln(x / theta) /
// beta), fitted by maximum likelihood (Baker 2015, Earthquake Spectra 31:
// "Efficient analytical fragility function fitting using dynamic
// structural analysis").
#ifndef fdem_analysis_fragility_h
#define fdem_analysis_fragility_h

#include <vector>

namespace fdem::analysis
{
  // Median theta (in the units of the intensity measure) and dispersion
  // beta (standard deviation of ln IM) of a lognormal fragility curve.
  struct Fragility
  {
    double       median         = 0.;
    double       dispersion     = 0.;
    double       log_likelihood = 0.;
    unsigned int iterations     = 0;
    // Standard errors of ln(median) and of the dispersion from the inverse
    // of the observed information (the Hessian of the log-likelihood at
    // the maximum): the asymptotic spread of the estimates.
    double log_median_standard_error = 0.;
    double dispersion_standard_error = 0.;
    // False if the fit has no finite maximum: all outcomes equal, or no
    // survival at a larger intensity than some failure (separated data,
    // the likelihood grows towards a step; Baker 2015). median and
    // dispersion are then 0.
    bool converged = false;

    // Phi(ln(x / median) / dispersion).
    double
    probability(const double x) const;
  };

  // From the intensities at which each record first caused failure (an
  // incremental dynamic analysis): the maximum-likelihood lognormal,
  // ln theta = mean of ln x_i, beta^2 = mean of (ln x_i - ln theta)^2,
  // with standard errors beta / sqrt(n) and beta / sqrt(2 n).
  // Needs at least 2 positive values.
  Fragility
  fit_lognormal(const std::vector<double> &capacities);

  // From outcomes (failed or not) of runs at the given intensities (a
  // multiple-stripe analysis, or the members of an IDA): maximises
  //   sum_i y_i ln Phi(z_i) + (1 - y_i) ln(1 - Phi(z_i)),
  //   z_i = (ln x_i - ln theta) / beta,
  // as the probit regression z = a + b ln x (a = -ln theta / beta,
  // b = 1 / beta), whose log-likelihood is concave, by Newton's method with
  // step halving (the 2x2 solves by Eigen). Intensities must be positive.
  Fragility
  fit_fragility(const std::vector<double> &intensities,
                const std::vector<bool>   &failed);
} // namespace fdem::analysis

#endif
