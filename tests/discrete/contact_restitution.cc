// Restitution of meshed elastic blocks at the contact defaults: a square
// block of side a (1 to 5 m, two mesh sizes) dropped flat onto a rigid
// floor without gravity at v0 (1 to 20 m/s), penalty factors 0.1 to 10:
// the rebound velocity of its centre of mass over the impact velocity
// against the set restitution coefficient e (0.3 to 0.9). Oblique impacts
// with friction against the rigid-body impulse solution: a block sliding
// throughout the impact loses mu (1 + e) v_n of its tangential velocity.
// The energy balance (kinetic, elastic, contact, impact and friction
// dissipation) closes.
#include <fdem/discrete/potential_contact_force.h>
#include <fdem/driver/simulation.h>

#include "../tests.h"
#include "contact_scenes.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace
{
  struct Drop
  {
    double       side;    // [m]
    unsigned int cells;   // per side
    double       penalty; // factor
    double       vn, vt;  // impact velocity, normal and tangential [m/s]
    double       e;       // restitution coefficient
    double       phi    = 30;
    double       aspect = 1; // width over height
  };

  struct Result
  {
    double restitution;
    double vt_after;
    double energy_error;
  };

  Result
  drop(const Drop &d)
  {
    fdem_test::write_text(
      "block.geo",
      fdem_test::block_geo(
        "block",
        1,
        0,
        0.001 * d.side,
        d.side,
        d.side / d.aspect,
        d.cells,
        std::max(1u, unsigned(std::lround(d.cells / d.aspect)))));
    char vel[64];
    std::snprintf(vel, sizeof(vel), "%.17g, %.17g", d.vt, -d.vn);

    const std::string prm =
      "subsection Scene\n set Mesh file = block.geo\n set Gravity = 0, 0\n"
      "end\n"
      "subsection Bodies\n set Names = block\nend\n" +
      fdem_test::body_prm("block", 1e9, 2700, vel, "") +
      "subsection Initial state\n set Static solve = false\nend\n" +
      "subsection Rigid walls\n set Names = floor\nend\n"
      "subsection Rigid wall floor\n set Points = -100, 0; 100, 0\nend\n"
      "subsection Contact\n set Penalty factor = " +
      std::to_string(d.penalty) +
      "\n set Restitution coefficient = " + std::to_string(d.e) +
      "\n set Friction angle = " + std::to_string(d.phi) + "\nend\n";
    fdem::Simulation sim(fdem::Parameters::from_string(prm, "."));
    sim.initialize();
    const auto  &s   = sim.state();
    const double M   = sim.lumped_mass(0);
    auto         vcm = [&](const unsigned int dim) {
      double p = 0;
      for (std::size_t i = 0; i < s.n_nodes(); ++i)
        p += s.mass[i] * (dim ? s.vy[i] : s.vx[i]);
      return p / M;
    };
    // Through the impact until the block has left the floor, then on for
    // the time of the impact again (the centre of mass moves freely).
    bool          touched = false;
    unsigned long k = 0, first = 0;
    for (; k < 2000000; k += 10)
      {
        sim.advance(10);
        const bool in_contact = sim.contact().n_active_pairs() > 0;
        if (in_contact && !touched)
          first = k;
        touched = touched || in_contact;
        if (touched && !in_contact && vcm(1) > 0)
          break;
      }
    sim.advance(std::max<unsigned long>(10, k - first));
    return {vcm(1) / d.vn, vcm(0), sim.energy_balance_error()};
  }
} // namespace

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  // Normal impacts: block size [m], cells per side, penalty factor,
  // impact speed [m/s], restitution; every level of each appears.
  const Drop normal[] = {
    {1, 4, 0.1, 1, 0, 0.3},
    {1, 8, 10, 20, 0, 0.3},
    {2, 6, 1, 5, 0, 0.5},
    {2, 8, 10, 5, 0, 0.5},
    {2, 8, 1, 5, 0, 0.9},
    {5, 10, 0.1, 10, 0, 0.7},
    {5, 20, 10, 1, 0, 0.5},
    {5, 10, 1, 20, 0, 0.9},
    {1, 8, 1, 20, 0, 0.7},
  };
  for (const auto &d : normal)
    {
      const Result r = drop(d);
      char         what[160];
      std::snprintf(what,
                    sizeof(what),
                    "%g m block, %u x %u cells, penalty %g E, %g m/s, e = %g",
                    d.side,
                    d.cells,
                    d.cells,
                    d.penalty,
                    d.vn,
                    d.e);
      log.check_relative(std::string(what) + ": rebound over impact velocity",
                         r.restitution,
                         d.e,
                         0.05);
      log.check_below(std::string(what) + ": energy balance error",
                      r.energy_error,
                      0.005);
    }
  // Oblique impacts of a slab (width 8 times its height, so that the
  // friction torque does not tip it) sliding throughout: the rigid-body
  // impulse solution loses mu (1 + e) v_n of the tangential velocity.
  const Drop oblique[] = {{4, 32, 1, 2, 10, 0.5, 30, 8},
                          {4, 32, 1, 2, 10, 0.3, 20, 8}};
  for (const auto &d : oblique)
    {
      const Result r   = drop(d);
      const double ref = d.vt - std::tan(d.phi * M_PI / 180) * (1 + d.e) * d.vn;
      char         what[160];
      std::snprintf(what,
                    sizeof(what),
                    "oblique %g m/s on %g m/s, phi %g, e = %g",
                    d.vt,
                    d.vn,
                    d.phi,
                    d.e);
      log.check_relative(std::string(what) + ": tangential velocity after",
                         r.vt_after,
                         ref,
                         0.10);
      log.check_below(std::string(what) + ": energy balance error",
                      r.energy_error,
                      0.005);
    }
}
