// The same scenes run with 1 and with 2 threads give the same state, bit
// for bit: every threaded kernel cuts its work into chunks of a fixed size
// and scatters to nodes through per-item buffers gathered per node in a
// fixed order (include/fdem/core/parallel.h). Scenes: the Brazilian disc
// (fracturable body: DG triangles, cohesive interfaces that break,
// prescribed velocities), an elastic block of CG triangles and one of
// quadrilaterals under gravity (shared nodes: the buffered scatter), and a
// rubble of 144 small bodies falling into a box (each body one serial call,
// the bodies on the threads; contact with friction and its damping).
#include <deal.II/base/multithread_info.h>

#include <fdem/discrete/cohesive_interfaces.h>
#include <fdem/driver/simulation.h>

#include "../discrete/contact_scenes.h"
#include "../tests.h"

#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>

namespace
{
  struct Result
  {
    std::vector<double> values;
    unsigned int        broken = 0;
  };

  Result
  run(const fdem::Parameters                        &prm,
      const unsigned int                             threads,
      const unsigned long                            steps,
      const std::function<void(fdem::NodalState &)> &set_up = {})
  {
    // The whole run with the given count, as `fdem --threads N` runs it.
    // deal.II's set-up (triangulations, FEValues) gives lumped masses that
    // differ in the last digits with the thread count (27 kg per node as
    // 27.000000000068 with one thread, 27.000000000004 with two, for
    // quadrilaterals); the Simulation therefore sets up on one thread
    // whatever the limit (simulation.cc), which this checks too.
    dealii::MultithreadInfo::set_thread_limit(threads);
    fdem::Simulation sim(prm);
    sim.initialize();
    if (set_up)
      set_up(sim.state());
    sim.advance(steps);
    const auto &s = sim.state();
    Result      r;
    for (const auto *v : {&s.x, &s.y, &s.vx, &s.vy, &s.fx, &s.fy})
      r.values.insert(r.values.end(), v->begin(), v->end());
    r.broken = sim.cohesive_interfaces().n_broken();
    return r;
  }

  bool
  bit_identical(const Result &a, const Result &b)
  {
    return a.values.size() == b.values.size() &&
           std::memcmp(a.values.data(),
                       b.values.data(),
                       a.values.size() * sizeof(double)) == 0 &&
           a.broken == b.broken;
  }
} // namespace

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  log.check_true("the machine runs 2 threads",
                 (dealii::MultithreadInfo::set_thread_limit(2),
                  dealii::MultithreadInfo::n_threads() == 2));

  {
    // The example's platens close 40 times faster here, so that the disc
    // cracks within the 3000 steps.
    std::ifstream      in(FDEM_SOURCE_DIR "/prm/brazilian_disc.prm");
    std::ostringstream text;
    text << in.rdbuf();
    std::string       t    = text.str();
    const std::string slow = "0.05 * min(t / 2e-4, 1)";
    for (std::size_t p = t.find(slow); p != std::string::npos; p = t.find(slow))
      t.replace(p, slow.size(), "2 * min(t / 2e-5, 1)");
    const auto   prm = fdem::Parameters::from_string(t, FDEM_SOURCE_DIR "/prm");
    const Result one = run(prm, 1, 3000);
    const Result two = run(prm, 2, 3000);
    log.check_true("Brazilian disc: interfaces broke", one.broken > 0);
    log.check_true("Brazilian disc: 1 and 2 threads bit-identical",
                   bit_identical(one, two));
  }

  // Viscous blocks go through the buffer and the gather on two threads;
  // elastic ones of at least two chunks per thread in one run of cells per
  // thread, straight to the nodes but for the deferred slots.
  for (const bool viscous : {true, false})
    for (const bool quads : {false, true})
      {
        fdem_test::write_text("block.geo",
                              viscous ?
                                fdem_test::rectangle_geo(6, 4, 60, 40, quads) :
                                fdem_test::rectangle_geo(6, 4, 120, 80, quads));
        const std::string prm_text =
          "subsection Scene\n set Mesh file = block.geo\nend\n"
          "subsection Bodies\n set Names = rock\nend\n"
          "subsection Body rock\n set Kind = elastic\n"
          " set Viscosity = " +
          std::string(viscous ? "1e5" : "0") +
          "\nend\n"
          "subsection Boundaries\n set Names = bottom\nend\n"
          "subsection Boundary bottom\n set Type = fixed\nend\n"
          "subsection Initial state\n set Static solve = false\nend\n";
        const auto prm  = fdem::Parameters::from_string(prm_text, ".");
        const auto kick = [](fdem::NodalState &s) {
          for (std::size_t i = 0; i < s.n_nodes(); ++i)
            s.vx[i] = 0.01 * s.Y[i] / 4;
        };
        const Result      one = run(prm, 1, 500, kick);
        const Result      two = run(prm, 2, 500, kick);
        const std::string name =
          std::string(viscous ? "viscous " : "elastic ") +
          (quads ? "quads" : "triangles");
        log.check_true(name + ": 1 and 2 threads bit-identical",
                       bit_identical(one, two));
      }

  {
    const auto prm = fdem::Parameters::from_string(
      fdem_test::rubble_scene(12, "rubble.geo") +
        "subsection Initial state\n set Static solve = false\n"
        " set Dynamic relaxation = false\nend\n",
      ".");
    const Result one = run(prm, 1, 1500);
    const Result two = run(prm, 2, 1500);
    double       v   = 0;
    for (std::size_t i = 0; i < one.values.size() / 6; ++i)
      v = std::max(v, std::abs(one.values[2 * one.values.size() / 6 + i]));
    log.check_true("rubble of 144 bodies: moving", v > 0);
    log.check_true("rubble of 144 bodies: 1 and 2 threads bit-identical",
                   bit_identical(one, two));
  }
}
