// A slope on a base region (Lisjak & Grasselli 2011, sec. 3.2), with
// absorbing (Lysmer-Kuhlemeyer) sides and bottom and no kinematic support,
// under gravity only. The slope is a body of its own, tied to the base
// along their common line. Dashpots carry a load only while they move, so
// a weight W on them sinks at the velocity v = W / C, C the sum of the
// vertical dashpot coefficients, rho c_p per unit length on the bottom and
// rho c_s on the sides (the transient lasts M/C, a few hundredths of a
// second here). In a base region gravity is zero and rho and E are scaled
// by the factor f, so only the slope's weight loads the base and C grows
// by f: the drift over 5 s, W 5 s / C, is far below 1 mm. Checked: the
// largest vertical displacement of a base node over 5 s below 1 mm, and the
// mean drift against W 5 s / C (5 %); without the base region (f = 1, the
// base with its weight) the whole model sinks, against the same formula.
#include <fdem/driver/simulation.h>

#include "../tests.h"

#include <cmath>

namespace
{
  // Base [0, 100] x [0, 30]; slope on its top from the toe (30, 30) up a
  // 37 degree face to the crest (70, 60), level to x = 100.
  const char *geo = R"(h = 5;
Point(1) = {0, 0, 0, h}; Point(2) = {100, 0, 0, h};
Point(3) = {100, 30, 0, h}; Point(4) = {30, 30, 0, h};
Point(5) = {0, 30, 0, h}; Point(6) = {100, 60, 0, h};
Point(7) = {70, 60, 0, h};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 5};
Line(5) = {5, 1}; Line(6) = {3, 6}; Line(7) = {6, 7}; Line(8) = {7, 4};
Curve Loop(1) = {1, 2, 3, 4, 5}; Plane Surface(1) = {1};
Curve Loop(2) = {-3, 6, 7, 8}; Plane Surface(2) = {2};
Physical Surface("base") = {1}; Physical Surface("slope") = {2};
Physical Curve("bottom") = {1}; Physical Curve("sides") = {2, 5, 6};
Physical Curve("interface") = {3};
)";

  std::string
  scene(const double factor)
  {
    return "subsection Scene\n set Mesh file = slope.geo\n"
           " set Gravity = 0, -9.81\nend\n"
           "subsection Time\n set End time = 5\nend\n"
           "subsection Bodies\n set Names = base, slope\nend\n"
           "subsection Body base\n set Density = 2700\n"
           " set Young modulus = 1e9\n set Poisson ratio = 0.25\n"
           " set Base region factor = " +
           std::to_string(factor) +
           "\nend\n"
           "subsection Body slope\n set Density = 2700\n"
           " set Young modulus = 1e9\n set Poisson ratio = 0.25\nend\n"
           "subsection Boundaries\n set Names = bottom, sides, interface\n"
           "end\n"
           "subsection Boundary bottom\n set Type = absorbing\nend\n"
           "subsection Boundary sides\n set Type = absorbing\nend\n"
           "subsection Boundary interface\n set Type = tied\nend\n"
           "subsection Initial state\n set Static solve = false\nend\n";
  }
} // namespace

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  fdem_test::write_text("slope.geo", geo);
  const double rho = 2700, g = 9.81, t_end = 5;
  const double A_base = 100 * 30, A_slope = 0.5 * (70 + 30) * 30;
  const double B = 100, H_base = 30, H_slope = 30;
  for (const double f : {1e4, 1.})
    {
      fdem::Simulation sim(fdem::Parameters::from_string(scene(f), "."));
      sim.initialize();
      const unsigned int  base = sim.body_index("base");
      const auto         &mat  = sim.parameters().bodies[base].material;
      const auto         &s    = sim.state();
      const auto          y0   = s.y;
      const unsigned long n    = std::ceil(t_end / sim.time_step());
      sim.advance(n);

      double       worst = 0, mean = 0;
      unsigned int count = 0;
      for (std::size_t i = 0; i < s.n_nodes(); ++i)
        if (s.body[i] == base)
          {
            worst = std::max(worst, std::abs(s.y[i] - y0[i]));
            mean += s.y[i] - y0[i];
            ++count;
          }
      mean /= count;
      // The vertical dashpots: the base's bottom (rho c_p) and sides
      // (rho c_s) with the base's scaled impedance, the slope's side with
      // its own; the load is the slope's weight, plus the base's own
      // without a base region.
      const double cp = mat.p_wave_speed(), cs = mat.s_wave_speed();
      const double C =
        mat.density * (cp * B + 2 * cs * H_base) + rho * cs * H_slope;
      const double W     = rho * g * (A_slope + (f > 1 ? 0 : A_base));
      const double drift = W / C * t_end;
      std::printf("f = %g: %u base nodes, largest |dy| %.4g m, mean dy %.4g m, "
                  "W t / C = %.4g m\n",
                  f,
                  count,
                  worst,
                  mean,
                  drift);
      if (f > 1)
        {
          log.check_true("base region: density and E scaled by the factor",
                         std::abs(mat.density - f * rho) < 1e-9 * f * rho &&
                           std::abs(mat.youngs_modulus - f * 1e9) <
                             1e-6 * f * 1e9);
          log.check_below("base region factor 1e4: largest vertical "
                          "displacement of a base node over 5 s [m]",
                          worst,
                          1e-3);
          log.check_relative("base region factor 1e4: mean drift of the base "
                             "against W t / C [m]",
                             -mean,
                             drift,
                             0.05);
        }
      else
        log.check_relative("no base region: mean drift of the base against "
                           "W t / C [m]",
                           -mean,
                           drift,
                           0.05);
    }
}
