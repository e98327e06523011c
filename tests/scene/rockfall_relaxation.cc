// The rock fall scene (prm/rockfall.prm, on its own mesh) settles under
// gravity whatever the impact law: the initial state is the static
// equilibrium, which does not depend on the restitution coefficient.
//
// Before the fix of 2026-12-21 the restitution brake acted during the
// dynamic relaxation. The relaxation's kinetic damping zeroes the velocities
// at each peak of the kinetic energy, so the brake held an over-pressed
// boulder's return to e times a tiny approach: at e = 0.3 (the paper's B =
// 21) the scene crept and stopped at its 200,000 steps with 6e-3 of a weight
// unbalanced, and its run-out carried the drift; e = 0.5 settled in 30,840
// steps.
//
// For e = 0.5 and 0.3, without shaking: the relaxation reaches its
// tolerance within 60,000 steps (no warning; it takes about 30,600), and
// the boulders' settled centroids agree between the two within 1 um. (From
// the settled state the boulders that cannot stand on their joints start
// to slide: the relaxation holds the tangential forces, doc/performance.md;
// so a drift after it is not a test of the relaxation.)
#include <fdem/base/warnings.h>
#include <fdem/discrete/fragments.h>
#include <fdem/driver/simulation.h>

#include "../tests.h"

#include <cmath>

namespace
{
  std::string
  scene(const double e)
  {
    const std::string src = FDEM_SOURCE_DIR;
    return "include " + src + "/prm/rockfall.prm\n" +
           "subsection Scene\n set Mesh file = " + src +
           "/prm/rockfall.geo\n set Output directory = results\nend\n"
           "subsection Time\n set End time = 100\n"
           " set Stop below kinetic energy = 0\nend\n"
           "subsection Output\n set Write VTU = false\n"
           " set Progress = false\nend\n"
           "subsection Initial state\n set Maximum relaxation steps = 60000\n"
           "end\n"
           "subsection Contact\n set Restitution coefficient = " +
           std::to_string(e) +
           "\nend\n"
           "subsection Boundary bottom\n"
           " subsection Ground motion x\n  set Type = none\n end\n"
           " subsection Ground motion y\n  set Type = none\n end\nend\n";
  }
} // namespace

int
main(int argc, char **argv)
{
  fdem::Session                                       session(argc, argv);
  fdem_test::Log                                      log;
  std::vector<std::vector<fdem::Fragments::Fragment>> settled;
  for (const double e : {0.5, 0.3})
    {
      char tag[32];
      std::snprintf(tag, sizeof tag, "e = %.1f", e);
      unsigned int     warnings = 0;
      const auto       old = fdem::set_warning_sink([&](const std::string &m) {
        ++warnings;
        std::fprintf(stderr, "warning: %s\n", m.c_str());
      });
      fdem::Simulation sim(fdem::Parameters::from_string(scene(e), "."));
      sim.initialize();
      fdem::set_warning_sink(old);
      log.check_true(std::string(tag) + ": the relaxation settles to its "
                                        "tolerance within 60,000 steps",
                     warnings == 0);
      settled.push_back(fdem_test::body_fragments(sim, "boulders"));
      log.check_absolute(std::string(tag) + ": boulders at the start",
                         settled.back().size(),
                         29,
                         0);
    }
  double d = 0;
  for (std::size_t i = 0; i < settled[0].size() && i < settled[1].size(); ++i)
    d = std::max(d,
                 std::hypot(settled[0][i].x - settled[1][i].x,
                            settled[0][i].y - settled[1][i].y));
  std::fprintf(stderr, "settled centroids, e = 0.5 against 0.3: %.3g m\n", d);
  log.check_below("settled boulder centroids, e = 0.5 against 0.3 [m]",
                  d,
                  1e-6);
}
