// Contact benchmark: a rubble scene of square elastic blocks (4 x 4 cells,
// 32 triangles each) piled in staggered rows in a rigid box under gravity,
// at two sizes. After the blocks have fallen onto each other, times a
// window of steps and reports the cost of the contact contributor (broad
// phase with its Verlet buffer, narrow phase, forces) per surface triangle
// and step and per active contact pair and step, beside the whole step.
// Single thread. Not part of the test suite:
//   cmake --build build --target contact_bench && build/contact_bench [rows]
#include <fdem/discrete/potential_contact_force.h>
#include <fdem/driver/simulation.h>

#include "../tests/discrete/contact_scenes.h"

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
  struct Figures
  {
    unsigned int blocks, triangles, contact_triangles;
    double       pairs, candidates, rebuilds_per_step;
    double       ns_step_triangle, ns_contact_triangle, ns_contact_pair;
    double       ns_search_triangle;
    double       ns_rebuild_triangle;
  };

  Figures
  run(const unsigned int n, const unsigned long steps)
  {
    const std::string prm =
      fdem_test::rubble_scene(n, "rubble.geo") +
      "subsection Initial state\n set Static solve = false\nend\n";
    fdem::Simulation sim(fdem::Parameters::from_string(prm, "."));
    sim.initialize();
    // Let the rows fall onto each other and pile up (the bottom row lands
    // after 0.064 s, the rows above one after the other).
    sim.advance(std::lround(0.3 / sim.time_step()));
    std::fprintf(stderr,
                 "settled: t = %g s, dt = %g s, kinetic %g J, min det F %g\n",
                 sim.state().time,
                 sim.time_step(),
                 sim.kinetic_energy(),
                 sim.min_jacobian());
    const auto  &c   = sim.contact();
    const double tc0 = c.seconds(), ts0 = c.search_seconds();
    const auto   r0    = c.search().n_rebuilds();
    double       pairs = 0;
    const auto   t0    = std::chrono::steady_clock::now();
    for (unsigned long s = 0; s < steps; s += 10)
      {
        sim.advance(10);
        pairs += c.n_active_pairs();
      }
    const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
        .count();
    pairs /= steps / 10;
    Figures f;
    f.blocks            = n * n;
    f.triangles         = sim.n_cells();
    f.contact_triangles = c.search().triangles().size();
    f.pairs             = pairs;
    f.candidates        = c.search().candidates().size();
    f.rebuilds_per_step = double(c.search().n_rebuilds() - r0) / steps;
    f.ns_step_triangle  = 1e9 * wall / steps / f.triangles;
    f.ns_contact_triangle =
      1e9 * (c.seconds() - tc0) / steps / f.contact_triangles;
    f.ns_contact_pair = 1e9 * (c.seconds() - tc0) / steps / pairs;
    f.ns_search_triangle =
      1e9 * (c.search_seconds() - ts0) / steps / f.contact_triangles;
    // The broad phase alone: forced rebuilds of a copy of the search.
    fdem::ContactSearch search = c.search();
    const auto          t1     = std::chrono::steady_clock::now();
    for (unsigned int r = 0; r < 20; ++r)
      {
        search.set_buffer(search.get_buffer());
        search.update(sim.state());
      }
    f.ns_rebuild_triangle =
      1e9 *
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t1)
        .count() /
      20 / f.contact_triangles;
    return f;
  }
} // namespace

int
main(int argc, char **argv)
{
  fdem::Session             session(argc, argv, 1);
  std::vector<unsigned int> sizes = {12, 25};
  if (argc > 1)
    sizes = {static_cast<unsigned int>(std::atoi(argv[1]))};
  std::printf("blocks triangles contact_tris active_pairs candidates "
              "rebuilds/step ns/(tri*step) contact_ns/(contact_tri*step) "
              "contact_ns/(pair*step) search_ns/(contact_tri*step) "
              "rebuild_ns/contact_tri\n");
  for (const unsigned int n : sizes)
    {
      const Figures f = run(n, 2000);
      std::printf("%6u %9u %12u %12.0f %10.0f %13.4f %13.1f %29.1f %22.1f "
                  "%28.1f %22.1f\n",
                  f.blocks,
                  f.triangles,
                  f.contact_triangles,
                  f.pairs,
                  f.candidates,
                  f.rebuilds_per_step,
                  f.ns_step_triangle,
                  f.ns_contact_triangle,
                  f.ns_contact_pair,
                  f.ns_search_triangle,
                  f.ns_rebuild_triangle);
      std::fflush(stdout);
    }
}
