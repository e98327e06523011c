// A block dropped flat onto a rigid floor (no gravity, initial speed v0):
// with B = 1 the rebound kinetic energy of the block's centre of mass
// equals the impact energy; with the dissipative impact law the
// restitution coefficient is sqrt(2/(B+1)) (Lisjak & Grasselli 2010, the
// loading branch p a and unloading branch A a^B of eq. 1), for two impact
// speeds. The contact is made soft against the block (penalty 1e-3 E), so
// that the impact is a one-degree-of-freedom event and little energy is left
// in the block's vibration. The restitution of the bodies' rebound is set
// to 1, so that the law on the contact spring acts alone (tests/discrete/
// contact_restitution checks the restitution coefficient at the defaults).
// The energy balance (kinetic, contact, impact dissipation) closes.
#include <fdem/discrete/potential_contact_force.h>
#include <fdem/driver/simulation.h>

#include "../tests.h"
#include "contact_scenes.h"

#include <cmath>

namespace
{
  struct Result
  {
    double restitution;
    double energy_error;
  };

  Result
  drop(const double v0, const double B)
  {
    const std::string prm =
      "subsection Scene\n set Mesh file = block.geo\n set Gravity = 0, 0\n"
      "end\n"
      "subsection Bodies\n set Names = block\nend\n" +
      fdem_test::body_prm("block", 1e10, 2700, "0, " + std::to_string(-v0)) +
      "subsection Initial state\n set Static solve = false\nend\n"
      "subsection Rigid walls\n set Names = floor\nend\n"
      "subsection Rigid wall floor\n set Points = -1, 0; 2, 0\nend\n"
      "subsection Contact\n set Penalty factor = 0.001\n"
      " set Restitution coefficient = 1\n"
      " set Unloading exponent = " +
      std::to_string(B) + "\nend\n";
    fdem::Simulation sim(fdem::Parameters::from_string(prm, "."));
    sim.initialize();
    const auto  &s   = sim.state();
    const double M   = sim.lumped_mass(0);
    auto         vcm = [&]() {
      double p = 0;
      for (std::size_t i = 0; i < s.n_nodes(); ++i)
        p += s.mass[i] * s.vy[i];
      return p / M;
    };
    // Run through the impact until the block has left the floor.
    bool touched = false;
    for (unsigned int k = 0; k < 200000; ++k)
      {
        sim.advance(10);
        const bool in_contact = sim.contact().n_active_pairs() > 0;
        touched               = touched || in_contact;
        if (touched && !in_contact && vcm() > 0)
          break;
      }
    sim.advance(10);
    return {vcm() / v0, sim.energy_balance_error()};
  }
} // namespace

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  fdem_test::write_text("block.geo",
                        fdem_test::block_geo("block", 1, 0, 0.005, 1, 1, 4, 4));
  {
    const Result r = drop(1, 1);
    log.check_relative("B = 1: rebound energy / impact energy",
                       r.restitution * r.restitution,
                       1,
                       0.02);
    log.check_below("B = 1: energy balance error", r.energy_error, 0.01);
  }
  for (const double v0 : {1., 3.})
    for (const double B : {1.5, 2., 3.})
      {
        const Result      r    = drop(v0, B);
        const std::string what = "v0 = " + fdem_test::Log::round(v0) +
                                 " m/s, B = " + fdem_test::Log::round(B);
        log.check_relative(what + ": restitution against sqrt(2/(B+1))",
                           r.restitution,
                           std::sqrt(2 / (B + 1)),
                           0.05);
        log.check_below(what + ": energy balance error", r.energy_error, 0.01);
      }
}
