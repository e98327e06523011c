// fdem benchmark: nanoseconds per triangle per time step for a few scenes
// at three sizes, with 1 and 2 threads, peak RSS per scene (each in its own
// process), the exponent of the time per step against the size, beside the
// roofline probe (../shared/bench/roofline_probe.cc,
// copied here) built with the same compiler flags and run in the same
// process session. Writes a Markdown table to stdout and bench.md.
//   make bench            (from the build folder)
//   fdem_bench [steps]   (steps at 20,000 triangles, fewer for larger)
#include <deal.II/base/multithread_info.h>

#include <fdem/core/simulation.h>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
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

  // One scene in this process: the time per step with 1 and with 2
  // threads on the same set-up (the thread limit is switched between the
  // two windows), and the peak RSS of the process.
  void
  time_scene(const std::string &kind,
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
    double ns[2];
    for (const unsigned int threads : {1u, 2u})
      {
        dealii::MultithreadInfo::set_thread_limit(threads);
        sim.advance(5); // warm up
        const auto t0 = std::chrono::steady_clock::now();
        sim.advance(steps);
        const double s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
            .count();
        ns[threads - 1] = 1e9 * s / (double(steps) * sim.n_cells());
      }
    std::printf("ROW %u %u %.3f %.3f %.1f\n",
                sim.n_cells(),
                static_cast<unsigned int>(sim.state().n_nodes()),
                ns[0],
                ns[1],
                peak_rss_mb());
  }

  struct Row
  {
    std::string  scene;
    unsigned int cells = 0, nodes = 0;
    double       ns1 = 0, ns2 = 0, rss_mb = 0;
  };

  // Runs one scene in a child process (for its own peak RSS).
  Row
  run_child(const std::string &self,
            const std::string &name,
            const std::string &kind,
            const unsigned int n,
            const unsigned int steps)
  {
    Row               r;
    const std::string cmd = self + " --scene \"" + kind + "\" " +
                            std::to_string(n) + " " + std::to_string(steps);
    r.scene = name;
    if (FILE *p = popen(cmd.c_str(), "r"))
      {
        char line[512];
        while (fgets(line, sizeof(line), p))
          std::sscanf(line,
                      "ROW %u %u %lf %lf %lf",
                      &r.cells,
                      &r.nodes,
                      &r.ns1,
                      &r.ns2,
                      &r.rss_mb);
        pclose(p);
      }
    return r;
  }
} // namespace

int
main(int argc, char **argv)
{
  fdem::Session session(argc, argv);
  if (argc == 5 && std::string(argv[1]) == "--scene")
    {
      time_scene(argv[2], std::atoi(argv[3]), std::atoi(argv[4]));
      return 0;
    }
  const unsigned int steps = argc > 1 ? std::atoi(argv[1]) : 200;

  // The probe, same flags, same session: 2 * 100^2 = 20,000 triangles.
  double probe_ns = 0;
  if (const char *probe = std::getenv("FDEM_PROBE"))
    {
      const std::string cmd =
        std::string(probe) + " 100 " + std::to_string(5 * steps);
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

  // Sizes 2 n^2 triangles: 20,000, 80,000 and 200,000; fewer steps for the
  // larger ones, so that each window stays short.
  const std::string self = "/proc/" + std::to_string(getpid()) + "/exe";
  std::vector<Row>  rows;
  for (const auto &[name, kind] :
       std::vector<std::pair<std::string, std::string>>{
         {"elastic block (CG P1 triangles)", "elastic"},
         {"fracturable block, intact (DG P1 + bonds)", "fracturable"}})
    for (const unsigned int n : {100u, 200u, 316u})
      {
        const unsigned int k = std::max(20u, steps * 100 * 100 / (n * n));
        rows.push_back(run_child(self, name, kind, n, k));
        std::fprintf(stderr,
                     "%s, %u triangles: %.1f / %.1f ns\n",
                     name.c_str(),
                     rows.back().cells,
                     rows.back().ns1,
                     rows.back().ns2);
      }

  std::ostringstream t;
  t << "| scene | triangles | nodes | ns per triangle-step, 1 thread | x "
       "probe | 2 threads | speed-up | peak RSS [MB] | RSS per triangle "
       "[kB] |\n"
    << "|---|---|---|---|---|---|---|---|---|\n";
  char buf[512];
  for (const auto &r : rows)
    {
      std::snprintf(buf,
                    sizeof(buf),
                    "| %s | %u | %u | %.1f | %.2f | %.1f | %.2f | %.0f | "
                    "%.2f |\n",
                    r.scene.c_str(),
                    r.cells,
                    r.nodes,
                    r.ns1,
                    probe_ns > 0 ? r.ns1 / probe_ns : 0.,
                    r.ns2,
                    r.ns2 > 0 ? r.ns1 / r.ns2 : 0.,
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
  for (const std::string scene : {"elastic block (CG P1 triangles)",
                                  "fracturable block, intact (DG P1 + bonds)"})
    for (const unsigned int threads : {1u, 2u})
      {
        double sx = 0, sy = 0, sxx = 0, sxy = 0, m = 0;
        for (const auto &r : rows)
          if (r.scene == scene && r.cells > 0)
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
                          scene.c_str(),
                          threads,
                          (m * sxy - sx * sy) / (m * sxx - sx * sx));
            t << buf;
          }
      }
  std::snprintf(buf,
                sizeof(buf),
                "\n\nroofline probe (same flags): 20000 triangles, %.1f ns "
                "per triangle-step\n",
                probe_ns);
  t << buf;
  std::fputs(t.str().c_str(), stdout);
  std::ofstream("bench.md") << t.str();
}
