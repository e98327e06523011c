// The lognormal fragility fit on data drawn from a known lognormal
// (median 0.4 g, dispersion 0.35) from a fixed seed. 200 capacities (an
// IDA): the fit is within the acceptance, median within 5 %, dispersion
// within 10 %. The same 200 as failure outcomes on 10 intensity stripes of
// 20 runs (Baker 2015) carry less information (their median's standard
// error here is 4 %, the capacities' 2.5 %): that fit is checked to lie
// within 3 of its own standard errors of the truth, and with 4000
// outcomes (20 stripes of 200) within the acceptance.

#include <fdem/analysis/fragility.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "tests.h"

int
main()
{
  fdem_test::Log log;
  const double   median = 0.4, beta = 0.35;
  // std::mt19937_64 is the same on every platform; the normal deviates
  // come from it by Box-Muller (std::normal_distribution is not).
  std::mt19937_64 rng(20261218);
  const auto      uniform = [&]() {
    return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53;
  };
  // Box-Muller: both deviates of each pair of uniforms, in turn.
  double     spare     = 0;
  bool       has_spare = false;
  const auto draw      = [&]() {
    if (has_spare)
      {
        has_spare = false;
        return median * std::exp(beta * spare);
      }
    const double u1 = uniform(), u2 = uniform();
    const double r = std::sqrt(-2 * std::log(u1));
    spare          = r * std::sin(2 * M_PI * u2);
    has_spare      = true;
    return median * std::exp(beta * r * std::cos(2 * M_PI * u2));
  };
  std::vector<double> capacity;
  while (capacity.size() < 200)
    capacity.push_back(draw());

  const auto ida = fdem::analysis::fit_lognormal(capacity);
  log.check_relative("IDA fit: median", ida.median, median, 0.05);
  log.check_relative("IDA fit: dispersion", ida.dispersion, beta, 0.10);

  log.check_below("IDA fit: |ln(median / truth)| in standard errors",
                  std::abs(std::log(ida.median / median)) /
                    ida.log_median_standard_error,
                  3);

  // Stripes from median e^(-2 beta) to median e^(2 beta); run j of stripe
  // k fails if its capacity is at most the stripe's intensity.
  const auto stripes = [&](const unsigned int n_stripes,
                           const unsigned int per_stripe) {
    while (capacity.size() < n_stripes * per_stripe)
      capacity.push_back(draw());
    std::vector<double> im;
    std::vector<bool>   failed;
    for (unsigned int k = 0; k < n_stripes; ++k)
      {
        const double x =
          median * std::exp(beta * (-2 + 4. * k / (n_stripes - 1)));
        for (unsigned int j = 0; j < per_stripe; ++j)
          {
            im.push_back(x);
            failed.push_back(capacity[per_stripe * k + j] <= x);
          }
      }
    return fdem::analysis::fit_fragility(im, failed);
  };
  const auto mle = stripes(10, 20);
  log.check_true("200 outcomes: converged", mle.converged);
  log.check_below("200 outcomes: |ln(median / truth)| in standard errors",
                  std::abs(std::log(mle.median / median)) /
                    mle.log_median_standard_error,
                  3);
  log.check_below("200 outcomes: |dispersion - truth| in standard errors",
                  std::abs(mle.dispersion - beta) /
                    mle.dispersion_standard_error,
                  3);
  log.check_relative("200 outcomes: P(failure at the median)",
                     mle.probability(mle.median),
                     0.5,
                     1e-12);
  const auto big = stripes(20, 200);
  log.check_true("4000 outcomes: converged", big.converged);
  log.check_relative("4000 outcomes: median", big.median, median, 0.05);
  log.check_relative("4000 outcomes: dispersion", big.dispersion, beta, 0.10);

  // Separated outcomes have no finite maximum: reported, not a number.
  const auto separated =
    fdem::analysis::fit_fragility({0.1, 0.2, 0.3, 0.4},
                                  {false, false, true, true});
  log.check_true("separated outcomes: no fit", !separated.converged);
  const auto tied = fdem::analysis::fit_fragility({0.1, 0.1, 0.2, 0.4},
                                                  {false, true, true, true});
  log.check_true("outcomes that meet at one intensity only: no fit",
                 !tied.converged);
  return 0;
}
