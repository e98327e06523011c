// Penalty convergence of the intact cohesive bonds: in a fracturable bar
// (4 m x 0.25 m, 32 x 2 cells of 0.125 m, every triangle with its own
// nodes) under uniaxial strain (rollers on top and bottom), a velocity
// step (ramped over 0.5 ms, a front about 8
// cells long) at the left end travels at the speed of the
// continuum c_p = sqrt((lambda + 2 mu)/rho) only in the limit of stiff
// bonds: each interface adds a compliance of about 1/(p_n h) to the
// element's 1/M. The speed is measured from the arrival of half the
// imposed velocity at X = 1 m and X = 3 m, for bond penalty factors 10,
// 100 and 1000; the error must shrink as the penalty grows and be below
// 1 % at the stiffest.
#include <fdem/driver/simulation.h>

#include "../tests.h"

#include <cmath>
#include <vector>

namespace
{
  // Time at which the x velocity of node i first reaches v.
  double
  crossing(const std::vector<double> &t,
           const std::vector<double> &u,
           const double               v)
  {
    for (std::size_t k = 1; k < t.size(); ++k)
      if (u[k] >= v && u[k - 1] < v)
        return t[k - 1] +
               (t[k] - t[k - 1]) * (v - u[k - 1]) / (u[k] - u[k - 1]);
    return 0;
  }
} // namespace

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  const double   v0 = 0.01;
  fdem_test::write_text("bar.geo", fdem_test::rectangle_geo(4, 0.25, 32, 2));
  std::vector<double> errors;
  double              c_p = 0;
  // Factor 0: the same mesh as an elastic body (shared nodes), the
  // discretisation's own error.
  for (const double factor : {10., 100., 1000., 0.})
    {
      const std::string prm =
        "subsection Scene\n set Mesh file = bar.geo\n set Gravity = 0, 0\n"
        "end\n"
        "subsection Bodies\n set Names = rock\nend\n"
        "subsection Body rock\n set Kind = " +
        std::string(factor > 0 ? "fracturable" : "elastic") +
        "\n"
        " set Young modulus = 1e10\n set Poisson ratio = 0.25\n"
        " set Bond penalty factor = " +
        std::to_string(std::max(factor, 1.)) +
        "\nend\n"
        "subsection Boundaries\n set Names = left, top, bottom\nend\n"
        "subsection Boundary left\n set Type = velocity\n"
        " set Velocity x = 0.01 * min(t / 5e-4, 1)\n set Velocity y = 0\nend\n"
        "subsection Boundary top\n set Type = roller\nend\n"
        "subsection Boundary bottom\n set Type = roller\nend\n"
        "subsection Initial state\n set Static solve = false\nend\n";
      fdem::Simulation sim(fdem::Parameters::from_string(prm, "."));
      sim.initialize();
      c_p = sim.parameters().bodies[0].material.p_wave_speed();
      const auto         &s  = sim.state();
      const unsigned int  n1 = sim.nearest_node(1, 0.125, 0);
      const unsigned int  n3 = sim.nearest_node(3, 0.125, 0);
      std::vector<double> t, u1, u3;
      const double        t_end = 2.5e-4 + 3.5 / c_p;
      while (s.time < t_end)
        {
          sim.advance(1);
          t.push_back(s.time - 0.5 * sim.time_step());
          u1.push_back(s.vx[n1]);
          u3.push_back(s.vx[n3]);
        }
      const double c =
        2 / (crossing(t, u3, 0.5 * v0) - crossing(t, u1, 0.5 * v0));
      errors.push_back(std::abs(c - c_p) / c_p);
      std::printf("factor %g: c = %.6g m/s, c_p = %.6g m/s, error %.4g, "
                  "dt = %.3g s\n",
                  factor,
                  c,
                  c_p,
                  errors.back(),
                  sim.time_step());
    }
  log.check_true("error shrinks from penalty factor 10 to 100",
                 errors[1] < errors[0]);
  log.check_true("error shrinks from penalty factor 100 to 1000",
                 errors[2] < errors[1]);
  log.check_below("relative error of the P-wave speed at factor 1000",
                  errors[2],
                  0.01);
  log.check_below("relative error of the elastic body on the same mesh",
                  errors[3],
                  0.01);
}
