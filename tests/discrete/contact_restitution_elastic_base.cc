// Restitution against an elastic supported body: a 2 m block (h 0.33 m)
// dropped flat at 5 m/s, without gravity, onto a base slab of the same rock
// (20 x 5 m, h 0.5 m) fixed at its bottom, at the contact defaults
// and restitution coefficients e = 1, 0.5 and 0.3. Part of the impact goes
// into the slab as waves, so the block comes back slower than e v0 even
// at e = 1; the brake can only take more. The checks: the rebound at
// e < 1 is not faster than at e = 1 (a dissipative brake; until 2026-12-21
// the brake took no reaction from the slab and its ringing pushed the block
// back out faster, 0.42 v0 at e = 0.3 and 0.5 against 0.33 v0 at e = 1), nor
// faster than e v0; the energy balance closes without support work.
#include <fdem/driver/simulation.h>

#include "../tests.h"
#include "contact_scenes.h"

#include <cmath>
#include <cstdio>

namespace
{
  struct Result
  {
    double rebound, balance, support_work;
  };

  Result
  drop(const double e)
  {
    const std::string prm =
      "subsection Scene\n set Mesh file = drop.geo\n set Gravity = 0, 0\n"
      "end\n"
      "subsection Time\n set End time = 1\nend\n"
      "subsection Bodies\n set Names = block, base\nend\n" +
      fdem_test::body_prm("block", 1e9, 2700, "0, -5") +
      fdem_test::body_prm("base", 1e9, 2700) +
      "subsection Boundaries\n set Names = base_bottom\nend\n"
      "subsection Boundary base_bottom\n set Type = fixed\nend\n"
      "subsection Initial state\n set Static solve = false\nend\n"
      "subsection Contact\n set Restitution coefficient = " +
      std::to_string(e) + "\nend\n";
    fdem::Simulation sim(fdem::Parameters::from_string(prm, "."));
    sim.initialize();
    const unsigned int blk = sim.body_index("block");
    // 10 ms of flight to the slab, the impact, and 30 ms after.
    sim.advance(std::lround(0.06 / sim.time_step()));
    return {fdem_test::body_mean(sim, blk, sim.state().vy) / 5,
            sim.energy_balance_error(),
            fdem_test::energy_term(sim, "support work")};
  }
} // namespace

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  // Unstructured triangles (on this mesh the old brake's rebound exceeded
  // the elastic one; on a structured one it did not).
  fdem_test::write_text(
    "drop.geo",
    "Point(1) = {-10, -5, 0, 0.5}; Point(2) = {10, -5, 0, 0.5};\n"
    "Point(3) = {10, 0, 0, 0.5}; Point(4) = {-10, 0, 0, 0.5};\n"
    "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4};\n"
    "Line(4) = {4, 1}; Curve Loop(1) = {1, 2, 3, 4};\n"
    "Plane Surface(1) = {1};\n"
    "Point(5) = {-1, 0.05, 0, 0.333}; Point(6) = {1, 0.05, 0, 0.333};\n"
    "Point(7) = {1, 2.05, 0, 0.333}; Point(8) = {-1, 2.05, 0, 0.333};\n"
    "Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 8};\n"
    "Line(8) = {8, 5}; Curve Loop(2) = {5, 6, 7, 8};\n"
    "Plane Surface(2) = {2};\n"
    "Physical Surface(\"base\") = {1}; Physical Surface(\"block\") = {2};\n"
    "Physical Curve(\"base_bottom\") = {1};\n");
  const Result elastic = drop(1);
  log.check_true("e = 1: the block comes back (rebound over impact "
                 "velocity between 0.1 and 1)",
                 elastic.rebound > 0.1 && elastic.rebound < 1);
  for (const double e : {0.5, 0.3})
    {
      const Result      r = drop(e);
      const std::string what =
        "e = " + fdem_test::Log::round(e) + ": rebound over impact velocity";
      std::printf("%s: %.4f, at e = 1 %.4f\n",
                  what.c_str(),
                  r.rebound,
                  elastic.rebound);
      log.check_below(what + " above that at e = 1",
                      r.rebound - elastic.rebound,
                      0.01);
      log.check_below(what + " above e", r.rebound - e, 0.05);
      log.check_below("e = " + fdem_test::Log::round(e) +
                        ": energy balance error",
                      r.balance,
                      0.005);
      log.check_below("e = " + fdem_test::Log::round(e) +
                        ": |support work| [J/m]",
                      std::abs(r.support_work),
                      1e-9);
    }
}
