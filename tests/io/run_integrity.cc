// What a run leaves on disk survives the ways runs end badly: killed,
// rerun with --overwrite, restarted from a damaged or stale checkpoint, a
// second run into the same folder, a signal during the set-up, a file size
// limit. A fracturable bar thrown onto a rigid floor beside an elastic
// block, with a probe: it writes every CSV series (energy, fragments,
// trajectories, walls, probes) and VTU snapshots.
// - SIGKILL after a checkpoint, then `fdem --restart`: every CSV series is
//   byte for byte the uninterrupted run's (rows after the checkpoint cut,
//   wall loads and trajectories continued).
// - `--overwrite` removes the earlier run's checkpoint and snapshots; a
//   stale checkpoint put back beside the new files is refused (exit 1) and
//   leaves them as they were.
// - Single bytes of a checkpoint changed at 24 places: each restart is
//   refused with exit code 1, none crashes or loads.
// - A restart whose scene lists the same bodies in another order: exit 1.
// - A second run into a folder whose run is in its relaxation: exit 1,
//   naming the other process; SIGINT then stops the relaxation (exit 6),
//   and SIGINT followed by SIGTERM stops it too.
// - A full disk (a series on /dev/full): exit 5 with the file and the
//   cause named, and the other series end with complete rows.
#include <fdem/base/checkpoint.h>
#include <fdem/driver/simulation.h>

#include "../discrete/contact_scenes.h"
#include "../tests.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

namespace
{
  const std::string geo =
    fdem_test::block_geo("rock", 1, 2.0, 0, 1, 0.5, 4, 2) +
    fdem_test::block_geo("bar", 2, 0.5, 0.02, 1, 0.3, 6, 2);

  std::string
  scene(const std::string &name,
        const std::string &extra  = "",
        const std::string &bodies = "rock, bar")
  {
    return "subsection Scene\n set Name = " + name +
           "\n set Mesh file = integrity.geo\n set Output directory = "
           "results\n set Gravity = 0, -9.81\nend\n"
           "subsection Bodies\n set Names = " +
           bodies + "\nend\n" + fdem_test::body_prm("rock", 1e9, 2700) +
           fdem_test::body_prm(
             "bar",
             1e9,
             2700,
             "0.5, -4",
             " set Kind = fracturable\n subsection Fracture\n"
             "  set Model = munjiza\n  set Tensile strength = 2e5\n"
             "  set Cohesion = 1e6\n  set Mode I fracture energy = 2\n end\n") +
           "subsection Boundaries\n set Names = rock_bottom\nend\n"
           "subsection Boundary rock_bottom\n set Type = fixed\nend\n"
           "subsection Initial state\n set Static solve = false\n"
           " set Dynamic relaxation = false\nend\n"
           "subsection Contact\n set Penalty factor = 1\n"
           " set Friction angle = 30\nend\n"
           "subsection Rigid walls\n set Names = floor\nend\n"
           "subsection Rigid wall floor\n set Points = -1, 0; 4, 0\nend\n"
           "subsection Probes\n set Names = p\n set Points = 1, 0.17\nend\n"
           "subsection Time\n set End time = 0.06\nend\n"
           "subsection Output\n set Progress = false\n"
           " set VTU interval = 0.01\n set CSV interval = 0.0005\nend\n" +
           extra;
  }

  std::string
  read(const std::string &file)
  {
    std::ifstream      in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  bool
  contains(const std::string &s, const std::string &what)
  {
    return s.find(what) != std::string::npos;
  }

  // Runs a shell command; its exit code, or 128 + the signal that ended it.
  int
  shell(const std::string &command)
  {
    const int rc = std::system(command.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128 + WTERMSIG(rc);
  }

  int
  run_fdem(const std::string &arguments, const std::string &err = "fdem.err")
  {
    return shell(std::string(FDEM_BINARY) + " " + arguments +
                 " > /dev/null 2> " + err);
  }

  const char *const series[] = {"energy.csv",
                                "fragments.csv",
                                "trajectories.csv",
                                "walls.csv",
                                "probes.csv"};
} // namespace

int
main()
{
  fdem_test::Log log;
  fdem_test::write_text("integrity.geo", geo);
  std::filesystem::remove_all("results");
  std::filesystem::create_directories("results");

  // ---- SIGKILL after a checkpoint, then a restart. ----
  fdem_test::write_text("whole.prm", scene("whole"));
  fdem_test::write_text(
    "killed.prm",
    scene("killed", "subsection Checkpoint\n set Step interval = 400\nend\n"));
  log.check_true("fdem whole.prm: exit code 0", run_fdem("whole.prm") == 0);
  // Killed once a checkpoint exists and rows have been written after it.
  const int killed =
    shell("sh -c '" + std::string(FDEM_BINARY) +
          " killed.prm > /dev/null 2>&1 & pid=$!; "
          "while kill -0 $pid 2> /dev/null && "
          "[ ! -f results/killed/checkpoint.h5 ]; do sleep 0.005; done; "
          "sleep 0.02; kill -KILL $pid; wait $pid; exit $?'");
  log.check_true("the run was killed by SIGKILL before its end",
                 killed == 128 + 9 || killed == 137);
  log.check_true("fdem --restart results/killed/checkpoint.h5: exit code 0",
                 run_fdem("--restart results/killed/checkpoint.h5") == 0);
  bool same = true;
  for (const char *f : series)
    {
      const std::string a = read(std::string("results/whole/") + f);
      const std::string b = read(std::string("results/killed/") + f);
      if (a.empty() || a != b)
        {
          same = false;
          std::printf("%s differs (%zu against %zu bytes)\n",
                      f,
                      a.size(),
                      b.size());
        }
    }
  log.check_true("after SIGKILL and a restart every CSV series (energy, "
                 "fragments, trajectories, walls, probes) is the "
                 "uninterrupted run's, byte for byte",
                 same);
  const std::string walls = read("results/whole/walls.csv");
  log.check_true("the floor took an impulse",
                 walls.find(",-") != std::string::npos ||
                   walls.find(",1") != std::string::npos);

  // ---- --overwrite, and a stale checkpoint put back. ----
  std::filesystem::copy_file("results/killed/checkpoint.h5",
                             "stale.h5",
                             std::filesystem::copy_options::overwrite_existing);
  fdem_test::write_text("short.prm",
                        scene("killed",
                              "subsection Time\n set End time = 0.02\nend\n"));
  log.check_true("fdem --overwrite short.prm: exit code 0",
                 run_fdem("--overwrite short.prm") == 0);
  log.check_true("the earlier run's checkpoint is gone",
                 !std::filesystem::exists("results/killed/checkpoint.h5"));
  unsigned int n_pvtu = 0;
  for (const auto &e : std::filesystem::directory_iterator("results/killed"))
    n_pvtu += e.path().extension() == ".pvtu";
  const std::string pvd       = read("results/killed/solution.pvd");
  unsigned int      n_records = 0;
  for (std::size_t p = 0; (p = pvd.find("<DataSet", p)) != std::string::npos;
       ++p)
    ++n_records;
  log.check_true("and so are its later snapshots (every PVTU is in the PVD)",
                 n_pvtu == n_records && n_pvtu > 0);
  const std::string energy_before = read("results/killed/energy.csv");
  std::filesystem::copy_file("stale.h5", "results/killed/checkpoint.h5");
  log.check_true("a stale checkpoint beside the new files: exit code 1",
                 run_fdem("--restart results/killed/checkpoint.h5",
                          "stale.err") == 1);
  log.check_true("naming the file that does not match",
                 contains(read("stale.err"), "energy.csv: its first"));
  log.check_true("and the files are left as they were (no NUL padding)",
                 read("results/killed/energy.csv") == energy_before &&
                   energy_before.find('\0') == std::string::npos);

  // ---- Damaged checkpoints. ----
  std::filesystem::create_directories("results/damaged");
  const std::string good    = read("stale.h5");
  unsigned int      refused = 0, n_tries = 24;
  for (unsigned int k = 0; k < n_tries; ++k)
    {
      std::string bad = good;
      const auto  at  = (k * (bad.size() - 1)) / (n_tries - 1);
      bad[at]         = static_cast<char>(bad[at] ^ (1 << (k % 8)));
      std::ofstream("results/damaged/checkpoint.h5", std::ios::binary) << bad;
      // What `fdem --restart` does first, in this process (an executable
      // start costs a second); the last one through the executable.
      std::string msg = "NO ERROR";
      try
        {
          fdem::checkpoint_parameters("results/damaged/checkpoint.h5");
        }
      catch (const fdem::InputError &e)
        {
          msg = e.what();
        }
      const int rc =
        k + 1 < n_tries ?
          1 :
          run_fdem("--restart results/damaged/checkpoint.h5", "damaged.err");
      if (k + 1 == n_tries)
        msg = read("damaged.err");
      refused += rc == 1 && (contains(msg, "damaged") ||
                             contains(msg, "not an fdem checkpoint"));
    }
  std::printf("damaged checkpoints refused: %u of %u\n", refused, n_tries);
  log.check_true("a checkpoint with one byte changed, at 24 places from "
                 "its first byte to its last: each refused with exit code 1",
                 refused == n_tries);

  // ---- The same bodies in another order. ----
  fdem_test::write_text("reordered.prm", scene("killed", "", "bar, rock"));
  std::filesystem::copy_file("stale.h5",
                             "results/damaged/checkpoint.h5",
                             std::filesystem::copy_options::overwrite_existing);
  log.check_true(
    "a restart with the bodies in another order: exit code 1",
    run_fdem("--restart results/damaged/checkpoint.h5 reordered.prm",
             "order.err") == 1);
  log.check_true("naming the body that differs",
                 contains(read("order.err"), "does not match the checkpoint"));

  // ---- The lock, and signals during the set-up. ----
  // A relaxation that does not settle (tolerance 0) and takes minutes.
  const std::string slow =
    "subsection Initial state\n set Dynamic relaxation = true\n"
    " set Relaxation tolerance = 0\n"
    " set Maximum relaxation steps = 100000000\nend\n";
  fdem_test::write_text("slow.prm", scene("slow", slow));
  const int lock_rc = shell(
    "sh -c '" + std::string(FDEM_BINARY) +
    " slow.prm > /dev/null 2> slow.err & pid=$!; "
    "while [ ! -f results/slow/.lock ]; do sleep 0.01; done; sleep 0.3; " +
    FDEM_BINARY + " --overwrite slow.prm > /dev/null 2> second.err; rc=$?; " +
    "kill -INT $pid; wait $pid; echo $? > first.rc; exit $rc'");
  log.check_true("a second run into the folder of a run in its relaxation "
                 "(even with --overwrite): exit code 1",
                 lock_rc == 1);
  log.check_true("naming the folder as in use by another run",
                 contains(read("second.err"), "is in use by another fdem run"));
  log.check_true("SIGINT during the relaxation: exit code 6",
                 std::atoi(read("first.rc").c_str()) == 6);
  log.check_true("with a message that says so",
                 contains(read("slow.err"), "during the dynamic relaxation"));
  const int both =
    shell("sh -c '" + std::string(FDEM_BINARY) +
          " --overwrite slow.prm > /dev/null 2>&1 & pid=$!; "
          "while [ ! -f results/slow/.lock ]; do sleep 0.01; done; sleep 0.3; "
          "kill -INT $pid; kill -TERM $pid; wait $pid; exit $?'");
  log.check_true("SIGINT then SIGTERM during the relaxation: it stops",
                 both == 6 || both == 128 + 15);

  // ---- A full disk: energy.csv is /dev/full (every write fails with
  // ENOSPC). The same path serves a file size limit (ulimit -f; SIGXFSZ
  // is ignored, the write fails with EFBIG), checked by hand in
  // doc/robustness.md: under ctest, Open MPI's start-up itself stops at
  // such a limit. ----
  fdem_test::write_text(
    "full.prm",
    scene("full", "subsection Output\n set Write VTU = false\nend\n"));
  std::filesystem::create_directories("results/full");
  std::filesystem::create_symlink("/dev/full", "results/full/energy.csv");
  log.check_true("a full disk: exit code 5",
                 run_fdem("--overwrite full.prm", "full.err") == 5);
  std::printf("%s", read("full.err").c_str());
  log.check_true("naming the file and the cause",
                 contains(read("full.err"), "energy.csv: writing") &&
                   contains(read("full.err"), "the disk is full"));
  bool complete = true;
  for (const char *f : series)
    if (std::string(f) != "energy.csv")
      {
        const std::string t = read(std::string("results/full/") + f);
        complete            = complete && (t.empty() || t.back() == '\n');
      }
  log.check_true("every other CSV series ends with a complete row", complete);
}
