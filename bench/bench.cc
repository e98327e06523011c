// fdem benchmark: nanoseconds per triangle per time step for a few scenes,
// single thread, beside the roofline probe (../shared/bench/roofline_probe.cc,
// copied here) built with the same compiler flags and run in the same
// process session. Writes a Markdown table to stdout and bench.md.
//   make bench            (from the build folder)
//   fdem_bench [steps]
#include <fdem/core/simulation.h>

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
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

  struct Row
  {
    std::string  scene;
    unsigned int cells;
    unsigned int nodes;
    double       ns;
    double       rss_mb;
  };

  Row
  time_scene(const std::string &name,
             const std::string &kind,
             const unsigned int n,
             const unsigned int steps)
  {
    std::ofstream("bench_block.geo") << rectangle(n * 0.1, n * 0.1, n, n);
    const std::string prm =
      "subsection Scene\n set Mesh file = bench_block.geo\nend\n"
      "subsection Bodies\n set Names = rock\nend\n"
      "subsection Body rock\n set Kind = " +
      kind +
      "\nend\n"
      "subsection Boundaries\n set Names = bottom\nend\n"
      "subsection Boundary bottom\n set Type = fixed\nend\n"
      "subsection Initial state\n set Static solve = false\nend\n";
    fdem::Simulation sim(fdem::Parameters::from_string(prm, "."));
    sim.initialize();
    sim.advance(20); // warm up
    const auto t0 = std::chrono::steady_clock::now();
    sim.advance(steps);
    const double s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
        .count();
    return {name,
            sim.n_cells(),
            static_cast<unsigned int>(sim.state().n_nodes()),
            1e9 * s / (double(steps) * sim.n_cells()),
            peak_rss_mb()};
  }
} // namespace

int
main(int argc, char **argv)
{
  fdem::Session      session(argc, argv);
  const unsigned int steps = argc > 1 ? std::atoi(argv[1]) : 500;

  // The probe, same flags, same session: 2 * 100^2 = 20,000 triangles.
  double probe_ns = 0;
  if (const char *probe = std::getenv("FDEM_PROBE"))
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
              if (std::sscanf(line, "%*d triangles, %*d steps: %lf", &v) == 1)
                probe_ns = v;
            }
          pclose(p);
        }
    }

  std::vector<Row> rows;
  rows.push_back(
    time_scene("elastic block (CG P1 triangles)", "elastic", 100, steps));
  rows.push_back(time_scene(
    "fracturable block, intact (DG P1 + bonds)", "fracturable", 100, steps));

  std::ostringstream t;
  t << "| scene | triangles | nodes | ns per triangle-step (1 thread) | x "
       "probe | peak RSS [MB] |\n"
    << "|---|---|---|---|---|---|\n";
  char buf[512];
  for (const auto &r : rows)
    {
      std::snprintf(buf,
                    sizeof(buf),
                    "| %s | %u | %u | %.1f | %.2f | %.0f |\n",
                    r.scene.c_str(),
                    r.cells,
                    r.nodes,
                    r.ns,
                    probe_ns > 0 ? r.ns / probe_ns : 0.,
                    r.rss_mb);
      t << buf;
    }
  std::snprintf(
    buf,
    sizeof(buf),
    "| roofline probe (same flags) | 20000 | 60000 | %.1f | 1.00 | |\n",
    probe_ns);
  t << buf;
  std::fputs(t.str().c_str(), stdout);
  std::ofstream("bench.md") << t.str();
}
