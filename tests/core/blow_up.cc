// The blow-up checks of the run loop: each provoked on a small scene, the
// run stops with a RunError whose message names what went wrong, where
// (element or node, body, position), when (time, step) and the likely
// cause. The executable exits with code 3 and keeps the output written
// before the check: complete CSV rows and a PVD that lists only snapshots
// of states that passed it.
#include <fdem/driver/simulation.h>

#include "../discrete/contact_scenes.h"
#include "../tests.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>

namespace
{
  // One rock rectangle 2 m x 1 m, 4 by 2 cells, on a fixed base; `rest`
  // adds subsections (boundaries, time).
  std::string
  rock_scene(const std::string &name, const std::string &rest)
  {
    return "subsection Scene\n set Name = " + name +
           "\n set Mesh file = rect.geo\n set Output directory = results\n"
           " set Gravity = 0, 0\nend\n"
           "subsection Bodies\n set Names = rock\nend\n"
           "subsection Body rock\n set Young modulus = 1e9\nend\n"
           "subsection Initial state\n set Static solve = false\nend\n"
           "subsection Output\n set Progress = false\n set CSV interval = "
           "1e-4\n set VTU interval = 1e-3\nend\n" +
           rest;
  }

  // Runs the scene; returns the message of the RunError.
  std::string
  stop_of(const std::string &text)
  {
    try
      {
        fdem::Simulation sim(fdem::Parameters::from_string(text, "."));
        sim.run();
      }
    catch (const fdem::RunError &e)
      {
        return e.what();
      }
    return "NO STOP";
  }

  bool
  contains(const std::string &s, const std::string &what)
  {
    return s.find(what) != std::string::npos;
  }
} // namespace

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  fdem_test::write_text("rect.geo", fdem_test::rectangle_geo(2, 1, 4, 2));

  // A top pushed down at 2000 m/s: an element of the top row inverts
  // within a fraction of a millisecond.
  const std::string crush = rock_scene(
    "crush",
    "subsection Boundaries\n set Names = bottom, top\nend\n"
    "subsection Boundary bottom\n set Type = fixed\nend\n"
    "subsection Boundary top\n set Type = velocity\n set Velocity y = "
    "-2000\nend\nsubsection Time\n set End time = 0.01\nend\n");
  const std::string m_crush = stop_of(crush);
  log.line("crushed element:\n  " + m_crush);
  log.check_true("names the inverted element, its body and the step",
                 contains(m_crush, "inverted") &&
                   contains(m_crush, "body 'rock'") &&
                   contains(m_crush, "step "));

  // A velocity boundary whose expression divides by zero after 1 ms.
  const std::string m_nan = stop_of(rock_scene(
    "nan",
    "subsection Boundaries\n set Names = bottom, left\nend\n"
    "subsection Boundary bottom\n set Type = fixed\nend\n"
    "subsection Boundary left\n set Type = velocity\n set Velocity x = "
    "t < 1e-3 ? 0 : 1/0\n set Constrain y = false\nend\n"
    "subsection Time\n set End time = 0.01\nend\n"));
  log.line("division by zero in a velocity boundary:\n  " + m_nan);
  log.check_true("names NaN or Inf, the node and its body",
                 contains(m_nan, "NaN or Inf") && contains(m_nan, "node ") &&
                   contains(m_nan, "body 'rock'"));

  // Two blocks driven into each other at 50 m/s with a penalty 1e-6 E:
  // the contact overlaps far beyond the limit.
  fdem_test::write_text("pair.geo",
                        fdem_test::block_geo("a", 1, 0, 0, 1, 1, 2, 2) +
                          fdem_test::block_geo("b", 2, 1.01, 0, 1, 1, 2, 2));
  const std::string m_overlap = stop_of(
    "subsection Scene\n set Name = overlap\n set Mesh file = pair.geo\n"
    " set Output directory = results\n set Gravity = 0, 0\nend\n"
    "subsection Bodies\n set Names = a, b\nend\n" +
    fdem_test::body_prm("a", 1e9, 2500, "50, 0") +
    fdem_test::body_prm("b", 1e9, 2500, "-50, 0") +
    "subsection Initial state\n set Static solve = false\nend\n"
    "subsection Contact\n set Penalty factor = 1e-6\n"
    " set Friction angle = 0\nend\n"
    "subsection Time\n set End time = 0.05\n set Energy tolerance = 0\n"
    "end\nsubsection Output\n set Progress = false\n set Write VTU = false\n"
    "end\n");
  log.line("soft contact penalty:\n  " + m_overlap);
  log.check_true("names the overlap and both bodies",
                 contains(m_overlap, "contact overlap") &&
                   contains(m_overlap, "body 'a'") &&
                   contains(m_overlap, "body 'b'"));

  // Energy from nowhere: velocities set by hand after the balance was
  // taken, as an instability would give them.
  {
    fdem::Simulation sim(fdem::Parameters::from_string(
      rock_scene("energy",
                 "subsection Boundaries\n set Names = bottom\nend\n"
                 "subsection Boundary bottom\n set Type = fixed\nend\n"),
      "."));
    sim.initialize();
    sim.advance(10);
    std::string m_energy = "NO STOP";
    try
      {
        sim.check_health();
        log.check_true("a state at rest passes the checks", true);
        for (auto &v : sim.state().vx)
          v += 1;
        sim.advance(1);
        sim.check_health();
      }
    catch (const fdem::RunError &e)
      {
        m_energy = e.what();
      }
    log.line("energy from nowhere:\n  " + m_energy);
    log.check_true("names the energy balance",
                   contains(m_energy, "energy balance error"));
  }

  // A healthy run passes every check to its end.
  {
    fdem::Simulation sim(fdem::Parameters::from_string(
      rock_scene("healthy",
                 "subsection Boundaries\n set Names = bottom\nend\n"
                 "subsection Boundary bottom\n set Type = fixed\nend\n"
                 "subsection Body rock\n set Initial velocity = 0.1, 0\nend\n"
                 "subsection Time\n set End time = 0.005\nend\n"),
      "."));
    bool             ok = true;
    try
      {
        sim.run();
      }
    catch (const fdem::RunError &)
      {
        ok = false;
      }
    log.check_true("a healthy run is not stopped", ok);
  }

  // The executable: exit code 3, the output before the stop kept.
  fdem_test::write_text("crush.prm", crush);
  std::filesystem::remove_all("results/crush");
  const int status =
    std::system(FDEM_BINARY " crush.prm > crush.out 2> crush.err");
  log.check_true("fdem crush.prm exits with code 3",
                 WIFEXITED(status) && WEXITSTATUS(status) == 3);
  std::ifstream     err("crush.err");
  const std::string err_text((std::istreambuf_iterator<char>(err)),
                             std::istreambuf_iterator<char>());
  log.check_true("and says that the run stopped and why",
                 contains(err_text, "run stopped: element"));
  std::ifstream csv("results/crush/energy.csv");
  std::string   line, last;
  unsigned int  rows = 0;
  while (std::getline(csv, line))
    {
      ++rows;
      last = line;
    }
  log.check_true("energy.csv has its header and at least one row", rows >= 2);
  log.check_true("its last row is complete (ends with the balance error)",
                 !csv.bad() && (contains(last, "e-") || contains(last, "e+")));
  log.check_true("solution.pvd is kept",
                 std::filesystem::exists("results/crush/solution.pvd"));

  // A second run into the same folder is refused, with --overwrite it runs.
  const int again =
    std::system(FDEM_BINARY " crush.prm > /dev/null 2> again.err");
  std::ifstream     again_err("again.err");
  const std::string again_text((std::istreambuf_iterator<char>(again_err)),
                               std::istreambuf_iterator<char>());
  log.check_true("a second run into the same folder exits with code 1",
                 WIFEXITED(again) && WEXITSTATUS(again) == 1);
  log.check_true("and names the folder and --overwrite",
                 contains(again_text, "results/crush/ holds the output") &&
                   contains(again_text, "--overwrite"));
  const int forced =
    std::system(FDEM_BINARY " --overwrite crush.prm > /dev/null 2>&1");
  log.check_true("with --overwrite it runs (and stops again with code 3)",
                 WIFEXITED(forced) && WEXITSTATUS(forced) == 3);
}
