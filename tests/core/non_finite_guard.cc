// A NaN or Inf stops the run in the step it appears, not at the next
// health check: a velocity boundary that becomes infinite after 1 ms
// (`t < 1e-3 ? 0 : 1/0`), at the default output and check intervals, in a
// scene with contact (whose search casts positions to grid cells: with
// infinite coordinates that was undefined behaviour and a segfault). The
// library stops with a RunError that names NaN or Inf, the node and its
// body, in the first step after 1 ms; the executable exits with code 3.
#include <fdem/driver/simulation.h>

#include "../discrete/contact_scenes.h"
#include "../tests.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  fdem_test::write_text("pair.geo",
                        fdem_test::block_geo("a", 1, 0, 0, 1, 1, 2, 2) +
                          fdem_test::block_geo("b", 2, 1.01, 0, 1, 1, 2, 2));
  const std::string text =
    "subsection Scene\n set Name = infinite\n set Mesh file = pair.geo\n"
    " set Output directory = results\n set Gravity = 0, 0\nend\n"
    "subsection Bodies\n set Names = a, b\nend\n" +
    fdem_test::body_prm("a", 1e9, 2500) + fdem_test::body_prm("b", 1e9, 2500) +
    "subsection Boundaries\n set Names = a_bottom\nend\n"
    "subsection Boundary a_bottom\n set Type = velocity\n"
    " set Velocity x = t < 1e-3 ? 0 : 1/0\n set Constrain y = false\nend\n"
    "subsection Initial state\n set Static solve = false\nend\n"
    "subsection Time\n set End time = 0.01\nend\n"
    "subsection Output\n set Progress = false\n set Overwrite = true\nend\n";

  std::string msg = "NO STOP";
  double      dt = 0, t = 0;
  try
    {
      fdem::Simulation sim(fdem::Parameters::from_string(text, "."));
      sim.initialize();
      dt = sim.time_step();
      try
        {
          sim.run();
        }
      catch (const fdem::RunError &e)
        {
          msg = e.what();
          t   = sim.state().time;
        }
    }
  catch (const std::exception &e)
    {
      msg = std::string("other error: ") + e.what();
    }
  std::printf("%s\n", msg.c_str());
  log.check_true("the run stops with a message naming NaN or Inf, the node "
                 "and its body",
                 msg.find("NaN or Inf") != std::string::npos &&
                   msg.find("node ") != std::string::npos &&
                   msg.find("body 'a'") != std::string::npos);
  log.check_true("in the first step after 1 ms (not at the next check, 100 "
                 "steps on)",
                 t > 1e-3 && t <= 1e-3 + 1.5 * dt);

  fdem_test::write_text("infinite.prm", text);
  const int rc = std::system(FDEM_BINARY " infinite.prm > /dev/null 2> err");
  log.check_true("fdem infinite.prm exits with code 3 (no crash)",
                 WIFEXITED(rc) && WEXITSTATUS(rc) == 3);
  std::ifstream      in("err");
  std::ostringstream e;
  e << in.rdbuf();
  log.check_true("and says why",
                 e.str().find("run stopped: NaN or Inf") != std::string::npos);
}
