// Objectivity of the finite-strain elements: a body moved rigidly through
// 360 degrees has zero stress to round-off, and a pre-stretched body rotated
// rigidly has its stress rotated with it (sigma' = R sigma R^T), for
// elastic triangles, elastic quadrilaterals and fracturable triangles.
#include <fdem/driver/simulation.h>

#include "../tests.h"

#include <cmath>

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  const double   E = 1e9;
  for (const std::string kind : {"elastic", "elastic quads", "fracturable"})
    {
      const bool quads = kind == "elastic quads";
      fdem_test::write_text("block.geo",
                            fdem_test::rectangle_geo(2, 1, 8, 4, quads));
      const std::string prm = "subsection Scene\n set Mesh file = block.geo\n"
                              " set Gravity = 0, 0\nend\n"
                              "subsection Bodies\n set Names = rock\nend\n"
                              "subsection Body rock\n set Kind = " +
                              std::string(quads ? "elastic" : kind) +
                              "\n set Young modulus = 1e9\nend\n";
      fdem::Simulation sim(fdem::Parameters::from_string(prm, "."));
      auto            &s           = sim.state();
      double           worst_rigid = 0, worst_rotated = 0;
      // Uniform stretch F0 = diag(1.001, 0.999) then rotation R(theta).
      const std::array<double, 4> ref = [&]() {
        for (std::size_t i = 0; i < s.n_nodes(); ++i)
          {
            s.x[i] = 1.001 * s.X[i];
            s.y[i] = 0.999 * s.Y[i];
          }
        return sim.stress_near(1, 0.5, 0);
      }();
      for (int deg = 0; deg <= 360; deg += 15)
        {
          const double th = deg * M_PI / 180, c = std::cos(th),
                       sn = std::sin(th);
          for (std::size_t i = 0; i < s.n_nodes(); ++i)
            {
              s.x[i] = c * s.X[i] - sn * s.Y[i];
              s.y[i] = sn * s.X[i] + c * s.Y[i];
            }
          for (const double X : {0.1, 1.0, 1.9})
            for (const double Y : {0.1, 0.9})
              for (const double v : sim.stress_near(X, Y, 0))
                worst_rigid = std::max(worst_rigid, std::abs(v));
          for (std::size_t i = 0; i < s.n_nodes(); ++i)
            {
              const double px = 1.001 * s.X[i], py = 0.999 * s.Y[i];
              s.x[i] = c * px - sn * py;
              s.y[i] = sn * px + c * py;
            }
          const auto t = sim.stress_near(1, 0.5, 0);
          // R sigma R^T of the unrotated stress.
          const double rxx =
            c * c * ref[0] - 2 * c * sn * ref[2] + sn * sn * ref[1];
          const double ryy =
            sn * sn * ref[0] + 2 * c * sn * ref[2] + c * c * ref[1];
          const double rxy =
            c * sn * (ref[0] - ref[1]) + (c * c - sn * sn) * ref[2];
          worst_rotated = std::max({worst_rotated,
                                    std::abs(t[0] - rxx),
                                    std::abs(t[1] - ryy),
                                    std::abs(t[2] - rxy),
                                    std::abs(t[3] - ref[3])});
        }
      log.check_below(kind + ": largest stress under rigid rotation / E",
                      worst_rigid / E,
                      1e-10);
      log.check_below(kind + ": rotated stress - R sigma R^T, / |sigma|",
                      worst_rotated / std::abs(ref[0]),
                      1e-9);
    }
}
