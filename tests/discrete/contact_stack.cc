// Three elastic blocks stacked on a rigid floor under gravity, settled by
// dynamic relaxation, stay at rest for 10 s: every node stays within
// 1e-5 m of its settled position (drift and jitter) and no node moves faster
// than 1e-3 m/s. For scale, the static overlap of the bottom contact is
// about 1e-6 m (31 kPa on the stiffness 3 p (1/h_block + 1/h_wall) of the
// potential), and a block dropped from that overlap would reach 5e-3 m/s.
#include <fdem/discrete/potential_contact_force.h>
#include <fdem/driver/simulation.h>

#include "../tests.h"
#include "contact_scenes.h"

#include <cmath>

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  fdem_test::write_text(
    "stack.geo",
    fdem_test::block_geo("a", 1, 0, 0, 1.2, 0.5, 4, 2) +
      fdem_test::block_geo("b", 2, 0.1, 0.5, 1.0, 0.5, 4, 2) +
      fdem_test::block_geo("c", 3, 0.2, 1.0, 0.8, 0.4, 4, 2));
  const std::string prm =
    "subsection Scene\n set Mesh file = stack.geo\n set Gravity = 0, -9.81\n"
    "end\n"
    "subsection Bodies\n set Names = a, b, c\nend\n" +
    fdem_test::body_prm("a", 1e9, 2700) + fdem_test::body_prm("b", 1e9, 2700) +
    fdem_test::body_prm("c", 1e9, 2700) +
    "subsection Initial state\n set Static solve = false\n"
    " set Dynamic relaxation = true\n set Relaxation tolerance = 1e-7\n"
    "end\n"
    "subsection Rigid walls\n set Names = floor\nend\n"
    "subsection Rigid wall floor\n set Points = -1, 0; 2.5, 0\nend\n";
  fdem::Simulation sim(fdem::Parameters::from_string(prm, "."));
  sim.initialize();
  const auto         &s  = sim.state();
  const auto          x0 = s.x, y0 = s.y;
  const unsigned long n     = std::ceil(10 / sim.time_step());
  double              drift = 0, vmax = 0;
  for (unsigned long k = 0; k < n; k += 500)
    {
      sim.advance(500);
      for (std::size_t i = 0; i < s.n_nodes(); ++i)
        {
          drift = std::max(drift, std::hypot(s.x[i] - x0[i], s.y[i] - y0[i]));
          vmax  = std::max(vmax, std::hypot(s.vx[i], s.vy[i]));
        }
    }
  log.check_true("the three blocks and the floor are in contact",
                 sim.contact().n_active_pairs() >= 3);
  log.check_below("largest node displacement over 10 s [m]", drift, 1e-5);
  log.check_below("largest node speed over 10 s [m/s]", vmax, 1e-3);
  log.check_below("energy balance error", sim.energy_balance_error(), 0.01);
}
