// The run loop: a list of named stages (doc/architecture.md, "A run").
#include "outputs.h"
#include "simulation_impl.h"

#include <cstdio>
#include <filesystem>

namespace fdem
{
  namespace
  {
    // While run() writes: the checkpoints it writes record the output
    // files; at its end (or on an exception) the writers close their files.
    struct InRun
    {
      Simulation::Impl &m;
      explicit InRun(Simulation::Impl &m)
          : m(m)
      {
        m.in_run = true;
      }
      ~InRun()
      {
        m.in_run = false;
        m.outputs->close();
      }
    };
    // What the run reports at its end (but the energy error).
    void
    summarize(const Simulation::Impl &m, const double wall, RunSummary &r)
    {
      const auto &rc     = m.control;
      const auto &s      = m.s;
      r.stop_signal      = rc.signal();
      r.steps            = s.step;
      r.time             = s.time;
      r.time_step        = m.dt;
      r.stable_time_step = m.dt_stable;
      r.wall_seconds     = wall;
      r.n_cells          = m.continuum.n_cells();
      r.n_nodes          = s.n_nodes();
      r.ns_per_cell_step =
        rc.steps_this_run() > 0 ?
          1e9 * wall / (double(rc.steps_this_run()) * r.n_cells) :
          0;
    }
  } // namespace

  RunSummary
  Simulation::run()
  {
    if (!impl->initialized)
      initialize();
    auto      &m   = *impl;
    auto      &s   = m.s;
    auto      &rc  = m.control;
    const auto dir = m.output_directory();
    std::filesystem::create_directories(dir);
    using When = OutputWriter::When;

    // A restart continues the files of the checkpoint; a new run writes
    // the state at t = 0.
    m.outputs->open(m, dir, rc.resumed());
    InRun in_run(m);
    if (!rc.resumed())
      {
        if (m.prm.output.write_vtu)
          m.outputs->write(m, When::snapshot, true);
        m.outputs->write(m, When::series, true);
      }

    rc.start(m.prm, m.dt);
    RunSummary r;
    auto       write_checkpoint = [&]() {
      r.checkpoint = checkpoint_file();
      save_checkpoint(r.checkpoint);
      rc.checkpoint_written();
    };
    while (rc.running(s.time))
      {
        const bool csv_due = rc.csv_due(s.time + m.dt);
        m.step(m.dt, csv_due);
        rc.step_done();
        const bool vtu_due = rc.vtu_due(s.time);
        // The checks run before any output, so that the files hold only
        // states that passed them.
        const bool checked = csv_due || vtu_due || rc.check_due();
        if (checked)
          check_health();
        if (csv_due)
          {
            m.outputs->write(m, When::series);
            rc.csv_written(s.time,
                           m.outputs->moving_kinetic(),
                           m.prm.time.stop_joint_slip > 0 ?
                             largest_joint_slip() :
                             0.);
          }
        if (vtu_due || (rc.settled() && m.prm.output.write_vtu))
          {
            m.outputs->write(m, When::snapshot);
            rc.vtu_written(s.time);
          }
        // Checkpoints: every so many steps or minutes, on a signal, and
        // when the step limit stops the run before its end time.
        if (rc.checkpoint_due())
          {
            if (!checked)
              check_health();
            write_checkpoint();
            if (rc.signal() != 0)
              break;
          }
        rc.progress(s.time, s.step);
      }
    r.stopped_by_step_limit = rc.stopped_by_step_limit(s.time);
    r.settled               = rc.settled();
    r.slipped               = rc.slipped();
    if (r.stopped_by_step_limit)
      write_checkpoint();
    const double wall = rc.wall_seconds();
    if (m.prm.output.progress)
      std::fprintf(stderr, "\n");

    summarize(m, wall, r);
    r.energy_error = energy_balance_error();
    return r;
  }
} // namespace fdem
