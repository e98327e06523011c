// Short, coarse version of the rock fall scene prm/rockfall.prm (Lisjak &
// Grasselli 2011, sec. 4.2): 29 fracturable boulders on the planar slide's
// slope, a 4 m rigid wall, El Centro 1940 NS + UP as the incident wave of
// the compliant base.
//
// Part 1: the first 2.5 s of shaking on a coarse mesh, from the scene's
// settled state (dynamic relaxation to its tolerance), and the same 2.5 s
// under gravity alone from the same state (a checkpoint). Checks: 29
// boulders (one fragment each at the start); the boulders start moving: a
// centroid moves more than 2 cm, and more than half of them do, over twice
// as many as under gravity alone (so that a drift of the model or creep on
// the contacts does not pass for the earthquake's effect); the energy
// balance closes within 2 % at every check.
// Part 2: the wall. The same scene without shaking, the wall moved to 3 m
// from the toe and every boulder launched at 4 m/s down the joint, for
// 0.8 s (the first impacts on the wall, from 0.45 s). Checks: the wall
// receives a force, no fragment centroid crosses the wall below its top, and
// the energy balance closes within 2 % after the impacts (during them the
// stiff-impact transient of doc/contact.md reaches 3.3 %; bound 5 %). (Longer,
// the pile against the wall breaks up and the balance error grows past 2 %:
// doc/rockfall.md.)
#include <fdem/discrete/fragments.h>
#include <fdem/discrete/potential_contact_force.h>
#include <fdem/driver/simulation.h>

#include "../tests.h"

#include <cmath>

namespace
{
  std::string
  scene(const std::string &extra)
  {
    const std::string src = FDEM_SOURCE_DIR;
    return "include " + src + "/prm/rockfall.prm\n" +
           "subsection Scene\n set Mesh file = coarse.geo\n"
           " set Output directory = results\nend\n"
           "subsection Time\n set End time = 100\n"
           " set Stop below kinetic energy = 0\nend\n"
           "subsection Output\n set Write VTU = false\n"
           " set Progress = false\nend\n"
           "subsection Boundary bottom\n subsection Ground motion x\n"
           "  set File = " +
           src + "/prm/records/RSN6_IMPVALL.I_I-ELC180-hor1.AT2\n end\n" +
           " subsection Ground motion y\n  set File = " + src +
           "/prm/records/RSN6_IMPVALL.I_I-ELC-UP.AT2\n end\nend\n" + extra;
  }
} // namespace

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  fdem_test::write_text("coarse.geo",
                        "h_block = 1.6; h_face = 2.5; h_near = 5; h_far = 12;\n"
                        "Include \"" +
                          std::string(FDEM_SOURCE_DIR) +
                          "/prm/rockfall.geo\";\n");

  // Part 1: shaking, beside gravity alone from the same settled state.
  const std::string no_shaking =
    "subsection Boundary bottom\n"
    " subsection Ground motion x\n  set Type = none\n end\n"
    " subsection Ground motion y\n  set Type = none\n end\nend\n";
  const double T = 2.5;
  double       moved[2];   // largest centroid displacement: shaking, gravity
  unsigned int n_moved[2]; // boulder fragments moved more than 2 cm
  for (const int shaking : {1, 0})
    {
      fdem::Simulation sim(
        fdem::Parameters::from_string(scene(shaking ? "" : no_shaking), "."));
      if (shaking)
        {
          sim.initialize();
          sim.save_checkpoint("settled.h5");
        }
      else
        sim.load_checkpoint("settled.h5");
      const auto start = fdem_test::body_fragments(sim, "boulders");
      if (shaking)
        log.check_absolute("boulders (fragments) at the start",
                           start.size(),
                           29,
                           0);
      double     worst = 0;
      const auto steps = std::lround(T / sim.time_step());
      for (int k = 0; k < 10; ++k)
        {
          sim.advance(steps / 10);
          worst = std::max(worst, sim.energy_balance_error());
        }
      double       d_max = 0;
      unsigned int n     = 0;
      for (const auto &g : fdem_test::body_fragments(sim, "boulders"))
        if (g.parent < start.size())
          {
            const auto  &a = start[g.parent];
            const double d = std::hypot(g.x - a.x, g.y - a.y);
            d_max          = std::max(d_max, d);
            n += d > 0.02;
          }
      moved[shaking ? 0 : 1]   = d_max;
      n_moved[shaking ? 0 : 1] = n;
      std::printf("%s: largest centroid displacement %.4g m, %u fragments "
                  "moved more than 2 cm\n",
                  shaking ? "El Centro 2.5 s" : "gravity alone 2.5 s",
                  d_max,
                  n);
      log.check_below(std::string(shaking ? "El Centro" : "gravity alone") +
                        " 2.5 s: largest energy balance error",
                      worst,
                      0.02);
    }
  log.check_true("El Centro 2.5 s: boulders move (a centroid > 2 cm)",
                 moved[0] > 0.02);
  log.check_true("El Centro 2.5 s: more than half the boulders moved more "
                 "than 2 cm, more than twice as many as under gravity alone",
                 n_moved[0] > 14 && n_moved[0] > 2 * n_moved[1]);

  // Part 2: boulders launched at the wall.
  {
    fdem::Simulation sim(fdem::Parameters::from_string(
      scene(no_shaking +
            "subsection Initial state\n set Maximum relaxation steps = "
            "5000\nend\n"
            "subsection Rigid wall wall\n"
            " set Points = -3, 0.15; -3, 4; -3.5, 4; -3.5, 0.15\nend\n"
            "subsection Body boulders\n set Initial velocity = -3.63, "
            "-1.69\nend\n"),
      "."));
    sim.initialize();
    const double T       = 0.8;
    const auto   steps   = std::lround(T / sim.time_step());
    auto         before  = fdem_test::body_fragments(sim, "boulders");
    bool         through = false;
    double       worst   = 0;
    for (int k = 0; k < 16; ++k)
      {
        sim.advance(steps / 16);
        worst          = std::max(worst, sim.energy_balance_error());
        const auto now = fdem_test::body_fragments(sim, "boulders");
        for (const auto &g : now)
          for (const auto &a : before)
            if (a.parent == g.parent && g.x < -3.5 && a.x > -3 && g.y < 4 &&
                a.y < 4)
              through = true;
        before = now;
      }
    const auto  &loads = sim.contact().wall_loads();
    const double impulse =
      loads.at(sim.n_bodies()).impulse_x; // the first wall: "wall"
    std::printf("wall impulse %.4g N s/m, energy %.4g J/m\n",
                impulse,
                loads.at(sim.n_bodies()).energy);
    log.check_true("launched boulders: the wall is hit (impulse towards -x)",
                   impulse < 0);
    log.check_true("launched boulders: no centroid passes through the wall",
                   !through);
    log.check_below("launched boulders: energy balance error at 0.8 s",
                    sim.energy_balance_error(),
                    0.02);
    // During an impact the stored contact energy at x(n) differs from the
    // scheme's shadow energy by about (omega dt)^2 / 8 (doc/contact.md,
    // "Energy balance of stiff impacts"): a transient that closes again.
    log.check_below("launched boulders: largest transient error during the "
                    "impacts",
                    worst,
                    0.05);
  }
}
