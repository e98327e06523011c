// A block resting on an elastic base at the scene defaults: prm/
// block_on_plane.prm, a 20 x 5 m block on a 25 deg incline (gravity tilted
// over a flat base fixed at its bottom) on a joint of 26 deg friction, on
// the 0.375 m mesh. Limit equilibrium: it stays (factor of safety 1.046).
// Until 2026-12-21 the contact's restitution brake pushed the block alone,
// against the base's local velocity, without a reaction on the base: the
// base's vibration then did work on the block through it (booked as
// "support work"), the bounce grew fourfold every 0.15 s and the block
// slid 1.2 mm by 1.5 s and 24 mm by 3 s. Now the reaction acts on the
// base's nodes: after the first 0.5 s the block must not slip (below
// 0.05 mm in 1.5 s), its kinetic energy must not grow, and the damping
// must take no energy from the supports.
#include <fdem/driver/simulation.h>

#include "../tests.h"

#include <cmath>

int
main(int argc, char **argv)
{
  fdem::Session     session(argc, argv);
  fdem_test::Log    log;
  const std::string src = FDEM_SOURCE_DIR;
  fdem_test::write_text("block_on_plane.geo",
                        "h = 0.375;\nInclude \"" + src +
                          "/prm/block_on_plane.geo\";\n");
  fdem::Simulation sim(fdem::Parameters::from_string(
    "include " + src + "/prm/block_on_plane.prm\n" +
      "subsection Scene\n set Mesh file = block_on_plane.geo\n"
      " set Output directory = results\nend\n"
      "subsection Time\n set End time = 2\nend\n"
      "subsection Output\n set Write VTU = false\nend\n",
    "."));
  sim.initialize();
  const double dt = sim.time_step();
  sim.advance(std::lround(0.5 / dt));
  const double u0 = fdem_test::joint_value(sim, "joint mean slip");
  double       k0 = 0, k1 = 0;
  // The largest kinetic energy in 0.5-1 s and in 1.5-2 s.
  for (unsigned int part = 0; part < 3; ++part)
    for (unsigned int i = 0; i < 50; ++i)
      {
        sim.advance(std::lround(0.01 / dt));
        if (part == 0)
          k0 = std::max(k0, sim.kinetic_energy());
        if (part == 2)
          k1 = std::max(k1, sim.kinetic_energy());
      }
  const double u1 = fdem_test::joint_value(sim, "joint mean slip");
  log.check_below("joint mean slip from 0.5 to 2 s [m]", u1 - u0, 5e-5);
  log.check_true("largest kinetic energy in 1.5-2 s below that in 0.5-1 s",
                 k1 < k0);
  log.check_below("energy balance error", sim.energy_balance_error(), 0.005);
  log.check_below("|support work| of the contact damping [J/m]",
                  std::abs(fdem_test::energy_term(sim, "support work")),
                  1e-9);
}
