// fdem benchmark: nanoseconds per triangle per time step for a few scenes
// at three sizes, with 1 and 2 threads, peak RSS per scene (each in its own
// process), the exponent of the time per step against the size, beside the
// roofline probe (../shared/bench/roofline_probe.cc,
// copied here) built with the same compiler flags and run in the same
// process session. Writes a Markdown table to stdout and bench.md.
//   make bench                  (from the build folder)
//   fdem_bench [STEPS [SCENE...]]  STEPS per window at 20,000 triangles
//                                  (the same triangle-steps for larger
//                                  ones); SCENE: elastic, fracturable,
//                                  cracked, rubble, stack, planar_slide,
//                                  rockfall
//   fdem_bench --scene SCENE N TRIANGLE_STEPS   one row, in this process
//   fdem_bench --fork-join      the cost of one parallel loop (1, 2 threads)
//   FDEM_BENCH_THREADS=N: every window with N threads, each printed
#include <deal.II/base/multithread_info.h>

#include <fdem/base/parallel.h>
#include <fdem/discrete/cohesive_interfaces.h>
#include <fdem/discrete/fragments.h>
#include <fdem/discrete/potential_contact_force.h>
#include <fdem/driver/simulation.h>

#include "../tests/discrete/contact_scenes.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace
{
  std::string
  rectangle(const double       L,
            const double       H,
            const unsigned int nx,
            const unsigned int ny)
  {
    std::ostringstream g;
    g << "Point(1) = {0, 0, 0}; Point(2) = {" << L << ", 0, 0};\n"
      << "Point(3) = {" << L << ", " << H << ", 0}; Point(4) = {0, " << H
      << ", 0};\n"
      << "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, "
         "1};\n"
      << "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
      << "Transfinite Curve{1, 3} = " << nx + 1 << ";\n"
      << "Transfinite Curve{2, 4} = " << ny + 1 << ";\n"
      << "Transfinite Surface{1};\n"
      << "Physical Surface(\"rock\") = {1}; Physical Curve(\"bottom\") = "
         "{1};\n";
    return g.str();
  }

  double
  peak_rss_mb()
  {
    rusage u;
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss / 1024.;
  }

  // The scene of a benchmark row, set up in this process. `kind` is one of
  //   elastic, fracturable   a square block of 2 n^2 triangles fixed at its
  //                          base, set free under gravity (it vibrates: a
  //                          body at rest to the last bit runs faster, its
  //                          branches all predicted);
  //   cracked                the fracturable block (Munjiza fracture, Weibull
  //                          strength scatter, m = 10) after a uniform
  //                          expansion broke half its interfaces,
  //                          then brought to rest: cohesive softening, broken
  //                          interfaces and the crack faces in contact;
  //   rubble                 n x n square blocks of 32 triangles piled under
  //                          gravity in a rigid box (after 0.3 s of fall);
  //   stack                  an intact fracturable block of 2 n^2 triangles
  //                          (20 x 10 m at n = 90) on a rigid floor, just
  //                          after it hit the floor at 1 m/s;
  //   planar_slide, rockfall the paper's scenes from prm/, mesh sizes scaled
  //                          by n / 100, without their initial relaxation
  //                          (the time step does not depend on it).
  std::unique_ptr<fdem::Simulation>
  make_scene(const std::string &kind, const unsigned int n)
  {
    // Generated meshes are written here; the scene's folder is prm/.
    const std::string here = std::filesystem::current_path().string() + "/";
    std::string       prm;
    if (kind == "elastic" || kind == "fracturable" || kind == "cracked" ||
        kind == "cracked_cohesive")
      {
        std::ofstream("bench_block.geo") << rectangle(n * 0.1, n * 0.1, n, n);
        prm = "subsection Scene\n set Mesh file = " + here +
              "bench_block.geo\nend\n"
              "subsection Bodies\n set Names = rock\nend\n"
              "subsection Body rock\n set Kind = " +
              std::string(kind == "elastic" ? "elastic" : "fracturable") +
              "\n set Young modulus = 1e10\n";
        // Munjiza's model: the intact block is strong enough to stand its
        // weight (it runs the strength test every step); the cracked one is
        // weak and its strength scattered.
        if (kind == "fracturable")
          prm += " subsection Fracture\n  set Model = munjiza\n"
                 "  set Tensile strength = 5e6\n  set Cohesion = 10e6\n"
                 "  set Mode I fracture energy = 100\n end\n";
        else if (kind != "elastic")
          prm += " subsection Fracture\n  set Model = munjiza\n"
                 "  set Tensile strength = 1e6\n  set Cohesion = 3e6\n"
                 "  set Mode I fracture energy = 5\n"
                 "  set Strength scatter = weibull\n end\n";
        prm += "end\n"
               "subsection Boundaries\n set Names = bottom\nend\n"
               "subsection Boundary bottom\n set Type = fixed\nend\n";
        if (kind == "cracked_cohesive")
          prm += "subsection Contact\n set Enabled = false\nend\n";
      }
    else if (kind == "stack")
      {
        // Issue 18's stand-in for Y2D's own benchmark: an intact
        // fracturable body of 2 n x n cells (n = 90: 20 x 10 m, 32,400
        // triangles, every interior edge a cohesive interface) that has
        // just hit a rigid floor at 1 m/s.
        const double L = 20. * n / 90, H = 10. * n / 90;
        std::ofstream("bench_stack.geo") << rectangle(L, H, 2 * n, n);
        char floor[128];
        std::snprintf(
          floor, sizeof(floor), "%g, -0.001; %g, -0.001", -0.05 * L, 1.05 * L);
        prm = "subsection Scene\n set Mesh file = " + here +
              "bench_stack.geo\n set Gravity = 0, -9.81\nend\n"
              "subsection Bodies\n set Names = rock\nend\n"
              "subsection Body rock\n set Kind = fracturable\n"
              " set Young modulus = 1e10\n set Initial velocity = 0, -1\n"
              " subsection Fracture\n  set Model = munjiza\n"
              "  set Tensile strength = 5e6\n  set Cohesion = 10e6\n"
              "  set Mode I fracture energy = 100\n end\nend\n"
              "subsection Rigid walls\n set Names = floor\nend\n"
              "subsection Rigid wall floor\n set Points = " +
              std::string(floor) + "\nend\n";
      }
    else if (kind == "rubble")
      prm = fdem_test::rubble_scene(n, here + "bench_rubble.geo");
    else if (kind == "planar_slide" || kind == "rockfall")
      {
        const double  f = n / 100.;
        std::ofstream geo("bench_" + kind + ".geo");
        if (kind == "planar_slide")
          geo << "h_block = " << 1.5 * f << "; h_near = " << 2.5 * f
              << "; h_far = " << 6.0 * f << ";\n";
        else
          geo << "h_block = " << 1.1 * f << "; h_face = " << 2.5 * f
              << "; h_near = " << 5.0 * f << "; h_far = " << 12.0 * f << ";\n";
        geo << "Include \"" FDEM_SOURCE_DIR "/prm/" << kind << ".geo\";\n";
        geo.close();
        // The cost of a step on the physical masses: the scene's mass
        // scaling target is for its own mesh, not for the scaled ones.
        prm = "include " FDEM_SOURCE_DIR "/prm/" + kind +
              ".prm\n"
              "subsection Scene\n set Mesh file = " +
              here + "bench_" + kind + ".geo" +
              "\nend\n"
              "subsection Time\n set Mass scaling step = 0\nend\n";
      }
    else
      throw std::runtime_error("fdem_bench: unknown scene " + kind);
    prm += "subsection Initial state\n set Static solve = false\n"
           " set Dynamic relaxation = false\nend\n";
    auto sim = std::make_unique<fdem::Simulation>(
      fdem::Parameters::from_string(prm, FDEM_SOURCE_DIR "/prm"));
    sim->initialize();
    if (kind == "cracked" || kind == "cracked_cohesive")
      {
        // A uniform expansion at 2 1/s about the centre, step by step until
        // half the interfaces are broken; then every node at rest.
        auto        &s  = sim->state();
        const double c  = 0.05 * n;
        const auto  &ci = sim->cohesive_interfaces();
        for (std::size_t i = 0; i < s.n_nodes(); ++i)
          {
            s.vx[i] = 2 * (s.x[i] - c);
            s.vy[i] = 2 * (s.y[i] - c);
          }
        while (ci.n_broken() < 0.5 * ci.n_interfaces())
          sim->advance(1);
        std::fill(s.vx.begin(), s.vx.end(), 0.);
        std::fill(s.vy.begin(), s.vy.end(), 0.);
        std::fprintf(stderr,
                     "cracked: %u of %u interfaces broken, %zu fragments\n",
                     ci.n_broken(),
                     ci.n_interfaces(),
                     static_cast<std::size_t>(sim->fragments().n_fragments()));
      }
    if (kind == "rubble")
      sim->advance(std::lround(0.3 / sim->time_step()));
    if (kind == "stack")
      sim->advance(std::lround(2e-3 / sim->time_step()));
    return sim;
  }

  // One scene in this process: the time per step with 1 and with 2
  // threads on the same set-up, each the best of four windows taken in the
  // order 1, 2, 2, 1, 1, 2, 2, 1 threads after a warm-up of a quarter
  // window; a window has `budget` triangle-steps (at least 20 steps). The
  // speed-up is the sum of the one-thread windows over that of the
  // two-thread ones: both sets have the same mean place in the run, so a
  // step whose cost drifts as the scene evolves (the planar slide's grows
  // by a third over the windows as the block settles on its joint) does
  // not bias it, as it biased the ratio of the best windows of 1, 2, 1, 2,
  // 1, 2 (the two-thread ones always later). Also the contact
  // contributor's share of the best one-thread window per active pair,
  // and the peak RSS of the process.
  void
  time_scene(const std::string &kind, const unsigned int n, const double budget)
  {
    const auto         sim = make_scene(kind, n);
    const unsigned int steps =
      std::max(20., std::round(budget / sim->n_cells()));
    const auto &c = sim->contact();
    dealii::MultithreadInfo::set_thread_limit(1);
    sim->advance(std::max(5u, steps / 4));
    double ns[2] = {1e300, 1e300}, sum[2] = {0, 0}, pair_ns = 0, pairs = 0;
    const unsigned int order[8] = {1, 2, 2, 1, 1, 2, 2, 1};
    for (unsigned int w = 0; w < 8; ++w)
      {
        // FDEM_BENCH_THREADS=N: every window with N threads (profiling).
        const char        *only_n  = std::getenv("FDEM_BENCH_THREADS");
        const unsigned int threads = only_n ? std::atoi(only_n) : order[w];
        dealii::MultithreadInfo::set_thread_limit(threads);
        const double c0 = c.seconds();
        double       p  = 0;
        const auto   t0 = std::chrono::steady_clock::now();
        for (unsigned int s = 0; s < steps; s += 10)
          {
            sim->advance(std::min(10u, steps - s));
            p += c.n_active_pairs() * std::min(10u, steps - s);
          }
        const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
            .count();
        const double v = 1e9 * wall / (double(steps) * sim->n_cells());
        if (only_n)
          std::fprintf(
            stderr, "window %u, %u threads: %.1f ns\n", w, threads, v);
        // (FDEM_BENCH_THREADS beyond 2 is timed and printed, not kept.)
        if (threads < 1 || threads > 2)
          continue;
        sum[threads - 1] += v;
        if (v < ns[threads - 1])
          {
            ns[threads - 1] = v;
            if (threads == 1)
              {
                pairs   = p / steps;
                pair_ns = pairs > 0 ? 1e9 * (c.seconds() - c0) / p : 0.;
              }
          }
      }
    std::fprintf(stderr,
                 "%s: %zu contact triangles, %zu candidates, %u rebuilds\n",
                 kind.c_str(),
                 c.search().triangles().size(),
                 c.search().candidates().size(),
                 static_cast<unsigned int>(c.search().n_rebuilds()));
    if (sim->n_interfaces() > 0)
      std::fprintf(stderr,
                   "%s: %u of %u interfaces broken after the windows\n",
                   kind.c_str(),
                   sim->cohesive_interfaces().n_broken(),
                   sim->cohesive_interfaces().n_interfaces());
    // (A thread count that ran no window, with FDEM_BENCH_THREADS: nan.)
    for (double &v : ns)
      if (v == 1e300)
        v = std::nan("");
    std::printf("ROW %u %u %.3f %.3f %.1f %.1f %.1f %.3f\n",
                sim->n_cells(),
                static_cast<unsigned int>(sim->state().n_nodes()),
                ns[0],
                ns[1],
                peak_rss_mb(),
                pairs,
                pair_ns,
                sum[0] > 0 && sum[1] > 0 ? sum[0] / sum[1] : std::nan(""));
  }

  struct Row
  {
    std::string  scene;
    unsigned int cells = 0, nodes = 0;
    double       ns1 = 0, ns2 = 0, rss_mb = 0, pairs = 0, pair_ns = 0;
    double       speedup = 0; // drift-free: time_scene()
  };

  // Runs one scene in a child process (for its own peak RSS).
  Row
  run_child(const std::string &self,
            const std::string &name,
            const std::string &kind,
            const unsigned int n,
            const double       budget)
  {
    Row               r;
    const std::string cmd = self + " --scene " + kind + " " +
                            std::to_string(n) + " " + std::to_string(budget);
    r.scene = name;
    if (FILE *p = popen(cmd.c_str(), "r"))
      {
        char line[512];
        while (fgets(line, sizeof(line), p))
          std::sscanf(line,
                      "ROW %u %u %lf %lf %lf %lf %lf %lf",
                      &r.cells,
                      &r.nodes,
                      &r.ns1,
                      &r.ns2,
                      &r.rss_mb,
                      &r.pairs,
                      &r.pair_ns,
                      &r.speedup);
        pclose(p);
      }
    return r;
  }

  // The probe's best of three runs of `steps` steps at 2 * 100^2 = 20,000
  // triangles (the same best-of rule as the scenes' windows).
  double
  probe_ns(const unsigned int steps)
  {
    double best = 0;
    if (const char *probe = std::getenv("FDEM_PROBE"))
      for (unsigned int r = 0; r < 3; ++r)
        {
          const std::string cmd =
            std::string(probe) + " 100 " + std::to_string(steps);
          if (FILE *p = popen(cmd.c_str(), "r"))
            {
              char line[512];
              while (fgets(line, sizeof(line), p))
                {
                  std::fputs(line, stdout);
                  double v;
                  if (std::sscanf(line, "%*d triangles, %*d steps: %lf", &v) ==
                        1 &&
                      (best == 0 || v < best))
                    best = v;
                }
              pclose(p);
            }
        }
    return best;
  }

  // What handing a loop to the task scheduler costs: a node-update-like
  // loop over n items through fdem::parallel::for_range, best of 3 runs of
  // 2000 loops, with 1 and 2 threads.
  void
  fork_join()
  {
    for (const std::size_t n : {4096u, 30000u, 200000u})
      {
        std::vector<double> a(n, 1.), b(n, 2.);
        double              us[2] = {1e300, 1e300};
        for (unsigned int r = 0; r < 6; ++r)
          {
            const unsigned int threads = 1 + r % 2;
            dealii::MultithreadInfo::set_thread_limit(threads);
            const auto t0 = std::chrono::steady_clock::now();
            for (unsigned int k = 0; k < 2000; ++k)
              fdem::parallel::for_range(n,
                                        [&](const std::size_t i0,
                                            const std::size_t i1) {
                                          for (std::size_t i = i0; i < i1; ++i)
                                            a[i] = 0.999 * a[i] + 1e-3 * b[i];
                                        });
            const double t = std::chrono::duration<double>(
                               std::chrono::steady_clock::now() - t0)
                               .count() /
                             2000 * 1e6;
            us[threads - 1] = std::min(us[threads - 1], t);
          }
        std::printf("parallel loop over %zu items: %.2f us on 1 thread, "
                    "%.2f us on 2 (checksum %.3g)\n",
                    n,
                    us[0],
                    us[1],
                    a[n / 2]);
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  fdem::Session session(argc, argv);
  if (argc == 2 && std::string(argv[1]) == "--fork-join")
    {
      fork_join();
      return 0;
    }
  if (argc == 5 && std::string(argv[1]) == "--scene")
    {
      time_scene(argv[2], std::atoi(argv[3]), std::atof(argv[4]));
      return 0;
    }
  // Steps of a window at 20,000 triangles; larger scenes get the same
  // number of triangle-steps.
  const unsigned int steps  = argc > 1 ? std::atoi(argv[1]) : 200;
  const double       budget = 20000. * steps;
  // A subset of the scenes: fdem_bench STEPS SCENE...
  std::vector<std::string> only(argv + std::min(argc, 2), argv + argc);

  const double probe = probe_ns(5 * steps);

  const std::string self = "/proc/" + std::to_string(getpid()) + "/exe";
  struct Scene
  {
    std::string               name, kind;
    std::vector<unsigned int> sizes;
  };
  // Sizes: blocks 2 n^2 triangles (20,000, 80,000, 200,000); rubble n^2
  // blocks of 32 triangles (20,000 and 80,000); the stack 32,400
  // triangles (20 x 10 m); the paper scenes at their
  // own mesh and at a half and a quarter of its element sizes.
  const std::vector<Scene> scenes = {
    {"elastic block (CG P1 triangles)", "elastic", {100, 200, 316}},
    {"fracturable block, intact (DG P1 + bonds)",
     "fracturable",
     {100, 200, 316}},
    {"fracturable block, cracking (half the interfaces broken, crack faces in "
     "contact)",
     "cracked",
     {100, 200}},
    {"fracturable block, cracking, contact off (cohesive forces alone)",
     "cracked_cohesive",
     {100, 200}},
    {"rubble pile (blocks of 32 triangles, contact, friction)",
     "rubble",
     {25, 50}},
    {"stack: intact fracturable block on a rigid floor (Y2D's kind of scene)",
     "stack",
     {90}},
    {"planar slide (prm/planar_slide.prm)", "planar_slide", {100, 50, 25}},
    {"rock fall (prm/rockfall.prm)", "rockfall", {100, 50, 25}}};
  std::vector<Row> rows;
  for (const auto &sc : scenes)
    if (only.empty() ||
        std::find(only.begin(), only.end(), sc.kind) != only.end())
      for (const unsigned int n : sc.sizes)
        {
          rows.push_back(run_child(self, sc.name, sc.kind, n, budget));
          std::fprintf(stderr,
                       "%s, %u triangles: %.1f / %.1f ns\n",
                       sc.name.c_str(),
                       rows.back().cells,
                       rows.back().ns1,
                       rows.back().ns2);
        }

  std::ostringstream t;
  t << "| scene | triangles | nodes | ns per triangle-step, 1 thread | x "
       "probe | 2 threads | speed-up | active contact pairs | contact ns per "
       "pair-step | peak RSS [MB] | RSS per triangle [kB] |\n"
    << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  char buf[768];
  for (const auto &r : rows)
    {
      std::snprintf(buf,
                    sizeof(buf),
                    "| %s | %u | %u | %.1f | %.2f | %.1f | %.2f | %.0f | %s | "
                    "%.0f | %.2f |\n",
                    r.scene.c_str(),
                    r.cells,
                    r.nodes,
                    r.ns1,
                    probe > 0 ? r.ns1 / probe : 0.,
                    r.ns2,
                    r.speedup,
                    r.pairs,
                    r.pairs > 0 ?
                      std::to_string(std::lround(r.pair_ns)).c_str() :
                      "",
                    r.rss_mb,
                    r.cells > 0 ? 1024. * r.rss_mb / r.cells : 0.);
      t << buf;
    }
  // Marginal memory per triangle between the sizes of a scene, which
  // leaves out what the process holds whatever the scene (libraries).
  for (std::size_t i = 1; i < rows.size(); ++i)
    if (rows[i].scene == rows[i - 1].scene && rows[i].cells > rows[i - 1].cells)
      {
        std::snprintf(buf,
                      sizeof(buf),
                      "\n%s, %u -> %u triangles: %.2f kB per added triangle",
                      rows[i].scene.c_str(),
                      rows[i - 1].cells,
                      rows[i].cells,
                      1024. * (rows[i].rss_mb - rows[i - 1].rss_mb) /
                        (rows[i].cells - rows[i - 1].cells));
        t << buf;
      }
  // Exponent of the time per step against the number of triangles, by
  // least squares on the logarithms, per scene and thread count.
  t << "\n";
  for (const auto &sc : scenes)
    for (const unsigned int threads : {1u, 2u})
      {
        double sx = 0, sy = 0, sxx = 0, sxy = 0, m = 0;
        for (const auto &r : rows)
          if (r.scene == sc.name && r.cells > 0)
            {
              const double x = std::log(double(r.cells));
              const double y =
                std::log((threads == 1 ? r.ns1 : r.ns2) * r.cells);
              sx += x;
              sy += y;
              sxx += x * x;
              sxy += x * y;
              m += 1;
            }
        if (m >= 2)
          {
            std::snprintf(buf,
                          sizeof(buf),
                          "\n%s, %u thread(s): time per step ~ "
                          "triangles^%.3f",
                          sc.name.c_str(),
                          threads,
                          (m * sxy - sx * sy) / (m * sxx - sx * sx));
            t << buf;
          }
      }
  std::snprintf(buf,
                sizeof(buf),
                "\n\nroofline probe (same flags, best of 3): 20000 triangles, "
                "%.1f ns per triangle-step\n",
                probe);
  t << buf;
  std::fputs(t.str().c_str(), stdout);
  std::ofstream("bench.md") << t.str();
}
