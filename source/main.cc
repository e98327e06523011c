// fdem: run a scene from its parameter file.
//   fdem scene.prm              run the scene
//   fdem --print-parameters     list every entry with its unit and help
//   fdem --describe-parameters  the same with the allowed values of each
//   fdem --threads N scene.prm  use N threads (default 1, or FDEM_THREADS)
//   fdem --overwrite scene.prm  write into the output folder of an earlier
//                               run (otherwise refused)
//   fdem --restart output/<scene>/checkpoint.h5 [scene.prm]
//                               continue a run from its checkpoint (with
//                               the checkpoint's scene, or scene.prm for a
//                               later end time or other output settings)
// Exit codes: 0 done, 1 bad input (or output folder in use), 2 other
// failure, 3 stopped by a blow-up check, 4 stopped by SIGINT or SIGTERM
// after writing a checkpoint, 5 an output file could not be written, 6
// stopped by SIGINT or SIGTERM during the set-up, before the run started
// (see doc/robustness.md).
//   fdem --method M scene.prm   M = fdem (the default) or a classical method
//                               of the scene's planar slide: lem,
//                               pseudo-static, newmark; or
//                               strength-reduction (factor of safety by
//                               bisection on the joints' strength;
//                               --srm low,high[,tolerance[,slip[,disp]]]
//                               sets the bracket and the failure slip
//                               and displacement; --srm-reduce
//                               joints,contact,interfaces what is reduced)
//   fdem --study study.prm      run a seismic design study (records x
//                               levels x sweeps x realizations), on the
//                               ranks of mpirun if started by it
//                               (doc/studies.md)
//   fdem --synthetic-record records.prm
//                               write spectrum-compatible synthetic
//                               records (EC8 target) as AT2 files
//                               (doc/studies.md)
#include <fdem/analysis/classical_methods.h>
#include <fdem/analysis/planar_block.h>
#include <fdem/base/checkpoint.h>
#include <fdem/driver/simulation.h>
#include <fdem/io/output_folder.h>
#include <fdem/scene/parameters.h>
#include <fdem/study/strength_reduction.h>
#include <fdem/study/study.h>
#include <fdem/study/synthetic_record_file.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

namespace
{
  void
  usage()
  {
    std::cerr << "usage: fdem [--threads N] [--overwrite] "
                 "[--method fdem|lem|pseudo-static|newmark|strength-reduction] "
                 "scene.prm\n"
                 "       fdem [--threads N] --restart checkpoint.h5 "
                 "[scene.prm]\n"
                 "       [mpirun -np N] fdem [--threads N] --study "
                 "study.prm\n"
                 "       fdem --synthetic-record records.prm\n"
                 "       fdem --print-parameters | --describe-parameters\n";
  }

  // The deterministic scalars of a run, for the test suite.
  void
  write_test_output(const std::string      &file,
                    fdem::Simulation       &sim,
                    const fdem::RunSummary &r)
  {
    std::ofstream out(file);
    out << "bodies " << sim.n_bodies() << "\n"
        << "cells " << sim.n_cells() << "\n"
        << "nodes " << r.n_nodes << "\n"
        << "interfaces " << sim.n_interfaces() << "\n";
    double m = 0, mb = 0;
    for (unsigned int b = 0; b < sim.n_bodies(); ++b)
      {
        m += sim.lumped_mass(b);
        mb += sim.body_mass(b);
      }
    out << "lumped mass equals body mass: "
        << (std::abs(m - mb) <= 1e-12 * mb ? "yes" : "no") << "\n"
        << "end time reached: "
        << (r.time >= sim.parameters().time.end_time * (1 - 1e-9) ? "yes" :
                                                                    "no")
        << "\n"
        << "energy balance within 1 %: "
        << (r.energy_error < 0.01 ? "yes" : "no") << "\n";
  }
} // namespace

namespace
{
  // Runs the scene and reports; the exit code.
  int
  finish(fdem::Simulation &sim, const fdem::Parameters &prm)
  {
    const auto r = sim.run();
    if (r.stop_signal != 0)
      {
        std::cerr << "fdem: stopped by "
                  << (r.stop_signal == SIGINT ? "SIGINT" : "SIGTERM")
                  << " at t = " << r.time << " s (step " << r.steps
                  << "); the state is in " << r.checkpoint
                  << "; continue with: fdem --restart " << r.checkpoint << "\n";
        return 4;
      }
    std::cout << "fdem: done: " << r.steps << " steps to t = " << r.time
              << " s in " << r.wall_seconds << " s wall (" << r.ns_per_cell_step
              << " ns per cell-step); energy balance "
              << "error " << 100 * r.energy_error << " %\n"
              << "fdem: output in " << prm.scene.output_directory << "/"
              << prm.scene.name
              << "/ (solution.pvd, energy.csv; with fracturable bodies "
                 "also cracks.pvd, fragments.csv)\n";
    // A checkpoint may also be there from the wall-time interval: the
    // reason comes from the run, not from the files it left.
    if (r.stopped_by_step_limit)
      std::cout << "fdem: stopped at 'Time/Maximum number of steps' before "
                   "the end time; continue with: fdem --restart "
                << r.checkpoint << "\n";
    else if (r.settled)
      std::cout << "fdem: the motion died down at t = " << r.time
                << " s: the kinetic energy of the moving bodies fell below "
                << "'Time/Stop below kinetic energy' = "
                << prm.time.stop_kinetic_fraction << " of its peak (not before "
                << "'Time/Earliest stop' = " << prm.time.earliest_stop
                << " s); the run ends there\n";
    if (!prm.output.test_output.empty())
      write_test_output(prm.output.test_output, sim, r);
    return 0;
  }
} // namespace

namespace
{
  // What the command line asks for.
  struct CommandLine
  {
    unsigned int threads = 1;
    std::string  scene, method = "fdem", restart, study, synthetic;
    fdem::study::StrengthReductionSettings srm;
    bool print = false, describe = false, overwrite = false;
  };

  // --srm low,high[,tolerance[,slip limit[,displacement limit]]].
  void
  parse_srm(const char *arg, fdem::study::StrengthReductionSettings &srm)
  {
    double v[5] = {
      srm.low, srm.high, srm.tolerance, srm.slip_limit, srm.displacement_limit};
    std::sscanf(arg, "%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3], &v[4]);
    srm.low                = v[0];
    srm.high               = v[1];
    srm.tolerance          = v[2];
    srm.slip_limit         = v[3];
    srm.displacement_limit = v[4];
  }

  // Reads the options into cl; -1 to go on, else the exit code (--help, an
  // unknown option).
  int
  parse(const int argc, char **argv, CommandLine &cl)
  {
    if (const char *env = std::getenv("FDEM_THREADS"))
      cl.threads = std::max(1, std::atoi(env));
    for (int i = 1; i < argc; ++i)
      {
        const std::string a    = argv[i];
        const bool        more = i + 1 < argc;
        if (a == "--print-parameters")
          cl.print = true;
        else if (a == "--describe-parameters")
          cl.print = cl.describe = true;
        else if (a == "--overwrite")
          cl.overwrite = true;
        else if (a == "--threads" && more)
          cl.threads = std::max(1, std::atoi(argv[++i]));
        else if (a == "--method" && more)
          cl.method = argv[++i];
        else if (a == "--restart" && more)
          cl.restart = argv[++i];
        else if (a == "--study" && more)
          cl.study = argv[++i];
        else if (a == "--synthetic-record" && more)
          cl.synthetic = argv[++i];
        else if (a == "--srm" && more)
          parse_srm(argv[++i], cl.srm);
        else if (a == "--srm-reduce" && more)
          {
            // The joints are always reduced; contact and interfaces on
            // demand.
            const std::string what = argv[++i];
            cl.srm.contact         = what.find("contact") != std::string::npos;
            cl.srm.interfaces = what.find("interfaces") != std::string::npos;
          }
        else if (a == "--help" || a == "-h")
          {
            usage();
            return 0;
          }
        else if (!a.empty() && a[0] == '-')
          {
            std::cerr << "fdem: unknown option '" << a << "'\n";
            usage();
            return 1;
          }
        else
          cl.scene = a;
      }
    return -1;
  }

  // --restart: the scene of the checkpoint (or the one given), continued
  // in the checkpoint's folder, whose lock is held for the run.
  int
  run_restart(const CommandLine &cl)
  {
    auto prm = cl.scene.empty() ? fdem::checkpoint_parameters(cl.restart) :
                                  fdem::Parameters::from_file(cl.scene);
    const auto dir =
      std::filesystem::absolute(cl.restart).lexically_normal().parent_path();
    prm.scene.output_directory = dir.parent_path().string();
    prm.scene.name             = dir.filename().string();
    const fdem::OutputFolder folder(dir.string());
    if (prm.checkpoint.on_signal)
      fdem::install_stop_handlers();
    fdem::Simulation sim(prm);
    sim.load_checkpoint(cl.restart);
    std::cout << "fdem: scene '" << prm.scene.name << "' restarted from "
              << cl.restart << " at t = " << sim.state().time << " s (step "
              << sim.state().step << "), end time " << prm.time.end_time
              << " s\n";
    return finish(sim, prm);
  }

  // --method lem|pseudo-static|newmark on the scene's planar slide.
  int
  run_classical(const fdem::Parameters &prm, const CommandLine &cl)
  {
    const fdem::ClassicalMethods classical(prm);
    // The block of the mesh must be the block the methods assume.
    if (const auto *b = prm.find_body(prm.classical.block))
      {
        fdem::Simulation   mesh(prm);
        const unsigned int i    = mesh.body_index(b->name);
        const double       area = mesh.body_mass(i) / b->material.density;
        const double       expected =
          fdem::analysis::planar_block(classical.geometry()).area;
        std::cout << "fdem: block '" << b->name << "' of the mesh: " << area
                  << " m^2, limit-equilibrium block " << expected << " m^2\n";
        if (std::abs(area - expected) > 0.01 * expected)
          throw fdem::InputError(
            cl.scene + ": the mesh's block area differs from the "
                       "'Classical methods' geometry by more than 1 %");
      }
    classical.run(cl.method, std::cout);
    return 0;
  }

  // The scene from its initial state. The folder is locked before any
  // work; the files of an earlier run are kept unless asked otherwise, and
  // then removed, so that nothing of that run (a checkpoint, later
  // snapshots) mixes with this one.
  int
  run_scene(fdem::Parameters prm, const CommandLine &cl)
  {
    prm.output.overwrite   = prm.output.overwrite || cl.overwrite;
    const std::string  dir = prm.scene.output_directory + "/" + prm.scene.name;
    fdem::OutputFolder folder(dir);
    if (folder.holds_output())
      {
        if (!prm.output.overwrite)
          throw fdem::InputError(dir +
                                 "/ holds the output of an earlier run: "
                                 "move it away, or run with --overwrite (or "
                                 "set 'Output/Overwrite = true' in " +
                                 cl.scene + ")");
        folder.remove_earlier_output();
      }
    if (prm.checkpoint.on_signal)
      fdem::install_stop_handlers();
    fdem::Simulation sim(prm);
    sim.initialize();
    std::cout << "fdem: scene '" << prm.scene.name << "': " << sim.n_bodies()
              << " bodies, " << sim.n_cells() << " cells, "
              << sim.state().n_nodes() << " nodes, " << sim.n_interfaces()
              << " cohesive interfaces\n"
              << "fdem: time step " << sim.time_step() << " s (stable limit "
              << sim.stable_time_step() << " s), end time " << prm.time.end_time
              << " s\n";
    if (const auto ms = sim.mass_scaling_summary(); !ms.empty())
      std::cout << "fdem: " << ms << "\n";
    return finish(sim, prm);
  }

  // A scene, its restart or a method of it, with the failures turned into
  // the exit codes of doc/robustness.md.
  int
  run_guarded(const CommandLine &cl)
  {
    try
      {
        if (!cl.restart.empty())
          return run_restart(cl);
        const auto prm = fdem::Parameters::from_file(cl.scene);
        if (cl.method == "strength-reduction")
          {
            fdem::study::strength_reduction(prm, cl.srm, std::cout);
            return 0;
          }
        if (cl.method != "fdem")
          return run_classical(prm, cl);
        return run_scene(prm, cl);
      }
    catch (const fdem::RunError &e)
      {
        std::cerr << "fdem: run stopped: " << e.what() << "\n"
                  << "fdem: the output written before this point is kept\n";
        return 3;
      }
    catch (const fdem::InputError &e)
      {
        std::cerr << "fdem: error: " << e.what() << "\n";
        return 1;
      }
    catch (const fdem::WriteError &e)
      {
        std::cerr << "fdem: run stopped: " << e.what() << "\n"
                  << "fdem: the files written before this point are kept "
                     "(CSV series up to their last complete row)\n";
        return 5;
      }
    catch (const fdem::Interrupted &e)
      {
        std::cerr << "fdem: stopped by " << e.what()
                  << ", before the run started: there is no checkpoint to "
                     "continue from; run the scene again\n";
        return 6;
      }
    catch (const std::exception &e)
      {
        std::cerr << "fdem: failed: " << e.what() << "\n";
        return 2;
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  CommandLine cl;
  if (const int code = parse(argc, argv, cl); code >= 0)
    return code;
  // A file size limit (ulimit -f) makes a write fail with EFBIG, which
  // the writers report, instead of killing the process mid-row.
  std::signal(SIGXFSZ, SIG_IGN);
  fdem::Session session(argc, argv, cl.threads);
  if (cl.print)
    {
      fdem::Parameters::print_all(std::cout, cl.describe);
      return 0;
    }
  if (!cl.study.empty())
    return fdem::study::run_study(cl.study, std::cout);
  if (!cl.synthetic.empty())
    return fdem::study::run_synthetic_record(cl.synthetic, std::cout);
  if (cl.scene.empty() && cl.restart.empty())
    {
      usage();
      return 1;
    }
  return run_guarded(cl);
}
