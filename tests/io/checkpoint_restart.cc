// Checkpoint and restart give the run that did not stop. A scene with
// fracture, contact and a joint: a fracturable bar thrown onto a slab that
// slides on a joint over a base with an absorbing bottom
// (Lysmer-Kuhlemeyer dashpots; the bar cracks on impact, its
// fragments and the slab touch, the joint slips). Library: 2n steps in one
// go against n steps, a checkpoint, a fresh Simulation built from the
// checkpoint's stored parameters, and n more steps; every nodal position,
// velocity and force, every energy term, the broken flags and the joint
// slips must agree, and the largest difference is printed (expected
// exactly 0: the same operations on the same numbers). Executable: a run
// stopped by its step limit, and one stopped by SIGTERM, each restarted
// with `fdem --restart`, write the same CSV files as the uninterrupted run
// (which itself writes a checkpoint every few milliseconds of wall time, to
// show that writing them changes nothing), byte for byte; a changed mesh is
// refused with exit code 1.
#include <fdem/base/checkpoint.h>
#include <fdem/discrete/cohesive_interfaces.h>
#include <fdem/discrete/potential_contact_force.h>
#include <fdem/driver/simulation.h>

#include "../discrete/contact_scenes.h"
#include "../tests.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace
{
  const std::string geo =
    fdem_test::block_geo("base", 1, 0, 0, 3, 0.5, 12, 2) +
    fdem_test::block_geo("slab", 2, 0.5, 0.5, 2, 0.2, 8, 1) +
    fdem_test::block_geo("bar", 3, 1.0, 0.72, 1, 0.3, 6, 2);

  std::string
  scene(const std::string &name, const std::string &extra = "")
  {
    return "subsection Scene\n set Name = " + name +
           "\n set Mesh file = restart.geo\n set Output directory = results\n"
           " set Gravity = 0, -9.81\nend\n"
           "subsection Bodies\n set Names = base, slab, bar\nend\n" +
           fdem_test::body_prm(
             "base", 1e9, 2700, "0, 0", " set Viscosity = 1e4\n") +
           fdem_test::body_prm("slab", 1e9, 2700, "0.5, 0") +
           fdem_test::body_prm(
             "bar",
             1e9,
             2700,
             "0.5, -4",
             " set Kind = fracturable\n subsection Fracture\n"
             "  set Model = munjiza\n  set Tensile strength = 2e5\n"
             "  set Cohesion = 1e6\n  set Mode I fracture energy = 2\n"
             "  set Strength scatter = weibull\n  set Random seed = 7\n "
             "end\n") +
           "subsection Boundaries\n set Names = base_bottom\nend\n"
           "subsection Boundary base_bottom\n set Type = absorbing\nend\n"
           "subsection Initial state\n set Static solve = false\nend\n"
           "subsection Contact\n set Penalty factor = 1\n"
           " set Friction angle = 30\n set Unloading exponent = 1.5\nend\n"
           "subsection Joints\n set Names = J\nend\n"
           "subsection Joint J\n set Bodies = base, slab\n"
           " set Peak friction angle = 35\n set Residual friction angle = 25\n"
           " set Peak displacement = 0.001\n set Tangential penalty = 1e10\n"
           "end\n"
           "subsection Output\n set Progress = false\n set Overwrite = true\n"
           " set VTU interval = 0.005\n set CSV interval = 0.0005\nend\n" +
           extra;
  }

  struct Result
  {
    std::vector<double>        nodal, energies, slips;
    std::vector<unsigned char> broken;
  };

  Result
  result(fdem::Simulation &sim)
  {
    Result      r;
    const auto &s = sim.state();
    for (const auto *v : {&s.x, &s.y, &s.vx, &s.vy, &s.fx, &s.fy})
      r.nodal.insert(r.nodal.end(), v->begin(), v->end());
    r.nodal.push_back(s.time);
    r.energies.push_back(sim.kinetic_energy());
    for (const auto &t : sim.energy_terms())
      r.energies.push_back(t.value);
    r.energies.push_back(sim.energy_balance_error());
    for (const auto &jp : sim.contact().joint_points())
      r.slips.push_back(jp.slip);
    const auto &ci = sim.cohesive_interfaces();
    for (unsigned int i = 0; i < ci.n_interfaces(); ++i)
      r.broken.push_back(ci.broken(i));
    return r;
  }

  // Largest difference relative to the largest magnitude of the kind.
  double
  difference(const std::vector<double> &a, const std::vector<double> &b)
  {
    if (a.size() != b.size())
      return 1e300;
    double d = 0, scale = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
      {
        d     = std::max(d, std::abs(a[i] - b[i]));
        scale = std::max(scale, std::abs(a[i]));
      }
    return scale > 0 ? d / scale : d;
  }

  std::string
  read(const std::string &file)
  {
    std::ifstream      in(file);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  int
  run_fdem(const std::string &arguments)
  {
    const int rc = std::system(
      (std::string(FDEM_BINARY) + " " + arguments + " > /dev/null 2>> fdem.err")
        .c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  }

  bool
  same_csv_files(const std::string &a, const std::string &b)
  {
    bool same = true;
    for (const char *f : {"energy.csv", "fragments.csv", "joints.csv"})
      {
        const std::string ta = read("results/" + a + "/" + f);
        const std::string tb = read("results/" + b + "/" + f);
        same                 = same && !ta.empty() && ta == tb;
        if (ta != tb)
          std::printf("%s differs between %s and %s\n",
                      f,
                      a.c_str(),
                      b.c_str());
      }
    // The bar's trajectories are continued too (they were emptied by
    // every restart before).
    for (const char *f : {"trajectories.csv"})
      {
        const std::string ta = read("results/" + a + "/" + f);
        const std::string tb = read("results/" + b + "/" + f);
        same                 = same && !ta.empty() && ta == tb;
        if (ta != tb)
          std::printf("%s differs between %s and %s\n",
                      f,
                      a.c_str(),
                      b.c_str());
      }
    return same;
  }
} // namespace

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  fdem_test::write_text("restart.geo", geo);
  const unsigned long n = 2500;

  // ---- The library: 2n steps against n + checkpoint + n. ----
  const auto prm = fdem::Parameters::from_string(scene("lib"), ".");
  Result     whole, resumed;
  {
    fdem::Simulation sim(prm);
    sim.initialize();
    sim.advance(2 * n);
    whole = result(sim);
  }
  unsigned int broken_at_checkpoint = 0;
  {
    fdem::Simulation sim(prm);
    sim.initialize();
    sim.advance(n);
    broken_at_checkpoint = sim.cohesive_interfaces().n_broken();
    sim.save_checkpoint("lib.h5");
  }
  {
    fdem::Simulation sim(fdem::checkpoint_parameters("lib.h5"));
    sim.load_checkpoint("lib.h5");
    sim.advance(n);
    resumed = result(sim);
  }
  const unsigned int n_broken =
    std::count(whole.broken.begin(), whole.broken.end(), 1);
  std::printf("broken interfaces: %u at the checkpoint, %u at the end; "
              "%zu joint points\n",
              broken_at_checkpoint,
              n_broken,
              whole.slips.size());
  log.check_true("interfaces broke before the checkpoint",
                 broken_at_checkpoint > 0);
  log.check_true("more broke after it", n_broken > broken_at_checkpoint);
  log.check_true("the joint slipped",
                 !whole.slips.empty() &&
                   *std::max_element(whole.slips.begin(), whole.slips.end()) >
                     0);
  const double d_nodal  = difference(whole.nodal, resumed.nodal);
  const double d_energy = difference(whole.energies, resumed.energies);
  const double d_slip   = difference(whole.slips, resumed.slips);
  std::printf("largest relative difference, restarted against "
              "uninterrupted: nodal %.3g, energies %.3g, joint slips %.3g\n",
              d_nodal,
              d_energy,
              d_slip);
  log.check_below("nodal positions, velocities, forces (relative)",
                  d_nodal,
                  1e-12);
  log.check_below("energy terms (relative)", d_energy, 1e-12);
  log.check_below("joint slips (relative)", d_slip, 1e-12);
  log.check_true("the same interfaces broken", whole.broken == resumed.broken);
  log.check_true("bit for bit", d_nodal == 0 && d_energy == 0 && d_slip == 0);

  // ---- The executable. ----
  for (const char *d : {"results/whole", "results/part", "results/signal"})
    std::filesystem::remove_all(d);
  std::remove("fdem.err");
  const double      t_end = 0.012;
  const std::string time =
    "subsection Time\n set End time = " + std::to_string(t_end) + "\nend\n";
  // The uninterrupted run writes a checkpoint every 16 steps (a wall time
  // interval of 6 ms): writing them must not change it.
  fdem_test::write_text(
    "whole.prm",
    scene("whole",
          time +
            "subsection Checkpoint\n set Wall time interval = 1e-4\nend\n"));
  fdem_test::write_text(
    "part.prm",
    scene("part",
          "subsection Time\n set End time = " + std::to_string(t_end) +
            "\n set Maximum number of steps = " + std::to_string(n) +
            "\nend\n"));
  fdem_test::write_text("signal.prm", scene("signal", time));
  log.check_true("fdem whole.prm: exit code 0", run_fdem("whole.prm") == 0);
  log.check_true("the wall time interval left a checkpoint",
                 std::ifstream("results/whole/checkpoint.h5").good());
  log.check_true("fdem part.prm (step limit): exit code 0",
                 run_fdem("part.prm") == 0);
  log.check_true("the step limit left a checkpoint",
                 std::ifstream("results/part/checkpoint.h5").good());
  log.check_true("fdem --restart results/part/checkpoint.h5 whole.prm: exit "
                 "code 0",
                 run_fdem("--restart results/part/checkpoint.h5 whole.prm") ==
                   0);
  log.check_true("restarted after the step limit: the CSV files of the "
                 "uninterrupted run, byte for byte",
                 same_csv_files("whole", "part"));

  // SIGTERM once the run is in its loop (a few CSV rows written): the
  // stop step depends on timing, the result must not.
  const int rc = std::system(
    ("sh -c '" + std::string(FDEM_BINARY) +
     " signal.prm > /dev/null 2> signal.err & pid=$!; "
     "while kill -0 $pid 2> /dev/null && "
     "[ $(cat results/signal/energy.csv 2> /dev/null | wc -l) -lt 10 ]; "
     "do sleep 0.02; done; kill -TERM $pid; wait $pid; exit $?'")
      .c_str());
  log.check_true("SIGTERM: exit code 4", WIFEXITED(rc) && WEXITSTATUS(rc) == 4);
  std::printf("%s", read("signal.err").c_str());
  log.check_true("SIGTERM: the message names the checkpoint",
                 read("signal.err").find("fdem --restart") !=
                   std::string::npos);
  log.check_true("fdem --restart results/signal/checkpoint.h5: exit code 0",
                 run_fdem("--restart results/signal/checkpoint.h5") == 0);
  log.check_true("restarted after SIGTERM: the CSV files of the "
                 "uninterrupted run, byte for byte",
                 same_csv_files("whole", "signal"));
  const bool pvd_same = [&]() {
    auto strip = [](std::string t) {
      // deal.II stamps the PVD with the time of writing.
      const auto p = t.find("#This file was generated");
      if (p != std::string::npos)
        t.erase(p, t.find('\n', p) - p);
      return t;
    };
    return strip(read("results/whole/solution.pvd")) ==
           strip(read("results/signal/solution.pvd"));
  }();
  log.check_true("restarted after SIGTERM: the same solution.pvd", pvd_same);

  // A changed mesh is refused.
  fdem_test::write_text("restart.geo", geo + "// changed\n");
  log.check_true("a changed mesh: exit code 1",
                 run_fdem("--restart results/part/checkpoint.h5") == 1);
  log.check_true("... with a message about the mesh",
                 read("fdem.err").find("has changed since the checkpoint") !=
                   std::string::npos);
}
