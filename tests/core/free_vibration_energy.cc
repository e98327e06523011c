// An undamped elastic cantilever (fixed at its left end) vibrating freely
// from an initial velocity field for 10,000 steps: the total energy
// (kinetic + elastic, with the leap-frog product form of the kinetic energy)
// drifts by less than 0.1 %. For elastic triangles, quadrilaterals and the
// fracturable (penalty-bonded) body.
#include <fdem/driver/simulation.h>

#include "../tests.h"

#include <cmath>

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  for (const std::string kind : {"elastic", "elastic quads", "fracturable"})
    {
      const bool quads = kind == "elastic quads";
      fdem_test::write_text("beam.geo",
                            fdem_test::rectangle_geo(4, 0.5, 16, 2, quads));
      const std::string prm =
        "subsection Scene\n set Mesh file = beam.geo\n set Gravity = 0, "
        "0\nend\n"
        "subsection Bodies\n set Names = rock\nend\n"
        "subsection Body rock\n set Kind = " +
        std::string(quads ? "elastic" : kind) +
        "\nend\n"
        "subsection Boundaries\n set Names = left\nend\n"
        "subsection Boundary left\n set Type = fixed\nend\n"
        "subsection Initial state\n set Static solve = false\nend\n"
        "subsection Time\n set Safety factor = 0.5\nend\n";
      fdem::Simulation sim(fdem::Parameters::from_string(prm, "."));
      sim.initialize();
      auto &s = sim.state();
      // A bending-like velocity field, zero at the clamped end.
      for (std::size_t i = 0; i < s.n_nodes(); ++i)
        s.vy[i] = 0.1 * (s.X[i] / 4) * (s.X[i] / 4);
      sim.reset_energy_balance();
      double worst = 0, kmin = 1e300, kmax = 0;
      for (unsigned int k = 0; k < 100; ++k)
        {
          sim.advance(100);
          worst = std::max(worst, sim.energy_balance_error());
          kmin  = std::min(kmin, sim.kinetic_energy());
          kmax  = std::max(kmax, sim.kinetic_energy());
        }
      log.check_true(kind + ": the energy moved between kinetic and elastic",
                     kmin < 0.5 * kmax);
      log.check_below(kind +
                        ": largest relative energy drift over 10,000 steps",
                      worst,
                      1e-3);
    }
}
