// Heterogeneity: with 'Strength scatter' each interface's f_t and c are
// multiplied by one random factor of mean 1. On a 40 x 20 cell block
// (2340 interfaces): for Weibull modulus m = 10 the sample mean of f_t is
// f_t within 1 % and its coefficient of variation the Weibull value
// sqrt(Gamma(1 + 2/m) / Gamma(1 + 1/m)^2 - 1) within 10 %; for a normal
// scatter of 0.2 the same within 1 % and 10 %; c follows f_t; the same seed
// gives the same field, another seed another one.
#include <fdem/discrete/cohesive_interfaces.h>
#include <fdem/driver/simulation.h>

#include "../tests.h"

#include <cmath>
#include <vector>

namespace
{
  std::vector<double>
  strengths(const std::string &scatter, const unsigned int seed, bool &c_ok)
  {
    const std::string prm =
      "subsection Scene\n set Mesh file = block.geo\n set Gravity = 0, 0\n"
      "end\n"
      "subsection Bodies\n set Names = rock\nend\n"
      "subsection Body rock\n set Kind = fracturable\n set Young modulus = "
      "1e10\n"
      " subsection Fracture\n  set Model = munjiza\n"
      "  set Tensile strength = 5e6\n  set Cohesion = 15e6\n"
      "  set Strength scatter = " +
      scatter +
      "\n  set Weibull modulus = 10\n  set Coefficient of variation = 0.2\n"
      "  set Random seed = " +
      std::to_string(seed) + "\n end\nend\n";
    fdem::Simulation    sim(fdem::Parameters::from_string(prm, "."));
    const auto         &ci = sim.cohesive_interfaces();
    std::vector<double> f;
    c_ok = true;
    for (unsigned int i = 0; i < ci.n_interfaces(); ++i)
      {
        f.push_back(ci.tensile_strength(i));
        c_ok = c_ok && std::abs(ci.cohesion_of(i) / f.back() - 3) < 1e-12;
      }
    return f;
  }

  void
  moments(const std::vector<double> &f, double &mean, double &cov)
  {
    mean = 0;
    for (const double v : f)
      mean += v / f.size();
    double var = 0;
    for (const double v : f)
      var += (v - mean) * (v - mean) / (f.size() - 1);
    cov = std::sqrt(var) / mean;
  }
} // namespace

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  fdem_test::write_text("block.geo", fdem_test::rectangle_geo(4, 2, 40, 20));
  const double m = 10;
  const double weibull_cov =
    std::sqrt(std::tgamma(1 + 2 / m) / std::pow(std::tgamma(1 + 1 / m), 2) - 1);
  for (const std::string scatter : {"weibull", "normal"})
    {
      bool         c_ok;
      const auto   f = strengths(scatter, 7, c_ok);
      double       mean, cov;
      const double ref_cov = scatter == "weibull" ? weibull_cov : 0.2;
      moments(f, mean, cov);
      log.check_relative(scatter + ": mean tensile strength [Pa]",
                         mean,
                         5e6,
                         0.01);
      log.check_relative(scatter + ": coefficient of variation",
                         cov,
                         ref_cov,
                         0.1);
      log.check_true(scatter + ": cohesion scaled with the same factor", c_ok);
      log.check_true(scatter + ": the same seed gives the same field",
                     strengths(scatter, 7, c_ok) == f);
      log.check_true(scatter + ": another seed gives another field",
                     strengths(scatter, 8, c_ok) != f);
    }
}
