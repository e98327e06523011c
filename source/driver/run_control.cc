#include <fdem/base/checkpoint.h>
#include <fdem/base/checkpoint_transfer.h>
#include <fdem/scene/parameters.h>

#include "run_control.h"

#include <cstdio>

namespace fdem
{
  void
  RunControl::start(const Parameters &p, const double time_step)
  {
    prm       = &p;
    dt        = time_step;
    t_end     = p.time.end_time;
    max_steps = p.time.max_steps;
    eps       = 1e-9 * dt;
    if (!resumed_)
      {
        next_vtu = p.output.vtu_interval > 0 ? p.output.vtu_interval : t_end;
        next_csv = p.output.csv_interval;
        n        = 0;
      }
    n_first         = n;
    peak_kinetic    = 0;
    settled_        = false;
    stop_signal     = 0;
    t0              = Clock::now();
    last_print      = t0;
    last_checkpoint = t0;
  }

  bool
  RunControl::running(const double time) const
  {
    return time < t_end - eps && n < max_steps && !settled_ && !slipped_;
  }

  bool
  RunControl::csv_due(const double t_next) const
  {
    return prm->output.csv_interval == 0 || t_next >= next_csv - eps ||
           t_next >= t_end - eps;
  }

  bool
  RunControl::vtu_due(const double time) const
  {
    return prm->output.write_vtu &&
           (time >= next_vtu - eps || time >= t_end - eps);
  }

  bool
  RunControl::check_due() const
  {
    return n % prm->time.check_interval == 0;
  }

  bool
  RunControl::csv_written(const double time,
                          const double moving_kinetic,
                          const double joint_slip)
  {
    const auto &tp = prm->time;
    slipped_       = tp.stop_joint_slip > 0 && joint_slip > tp.stop_joint_slip;
    // The run-out is over once the motion has died down.
    peak_kinetic = std::max(peak_kinetic, moving_kinetic);
    settled_     = tp.stop_kinetic_fraction > 0 && time >= tp.earliest_stop &&
               moving_kinetic < tp.stop_kinetic_fraction * peak_kinetic;
    const double interval = prm->output.csv_interval;
    while (next_csv <= time + eps)
      next_csv += interval > 0 ? interval : dt;
    return settled_;
  }

  void
  RunControl::vtu_written(const double time)
  {
    const double interval = prm->output.vtu_interval;
    while (next_vtu <= time + eps)
      next_vtu += interval > 0 ? interval : t_end;
  }

  bool
  RunControl::checkpoint_due()
  {
    const auto &cp = prm->checkpoint;
    stop_signal    = cp.on_signal ? fdem::stop_signal() : 0;
    return stop_signal != 0 ||
           (cp.step_interval > 0 && n % cp.step_interval == 0) ||
           (cp.wall_time_interval > 0 && (n & 15) == 0 &&
            std::chrono::duration<double>(Clock::now() - last_checkpoint)
                .count() >= 60 * cp.wall_time_interval);
  }

  void
  RunControl::checkpoint_written()
  {
    last_checkpoint = Clock::now();
  }

  bool
  RunControl::stopped_by_step_limit(const double time) const
  {
    return n >= max_steps && time < t_end - eps && stop_signal == 0;
  }

  void
  RunControl::progress(const double time, const unsigned long step)
  {
    if (!prm->output.progress || (n & 255) != 0)
      return;
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - last_print).count() <= 2)
      return;
    last_print       = now;
    const double w   = std::chrono::duration<double>(now - t0).count();
    const double sps = (n - n_first) / w;
    const double eta = (t_end - time) / dt / sps;
    std::fprintf(stderr,
                 "\rt = %.4g / %.4g s, step %lu, %.0f steps/s, ETA %.0f s   ",
                 time,
                 t_end,
                 step,
                 sps,
                 eta);
  }

  double
  RunControl::wall_seconds() const
  {
    return std::chrono::duration<double>(Clock::now() - t0).count();
  }

  void
  RunControl::transfer(const CheckpointGroup &g,
                       const bool             loading,
                       const bool             written_by_run)
  {
    unsigned long by_run = written_by_run;
    fdem::transfer(g, loading, "written by run", by_run);
    resumed_ = loading ? by_run != 0 : resumed_;
    fdem::transfer(g, loading, "next vtu", next_vtu);
    fdem::transfer(g, loading, "next csv", next_csv);
    fdem::transfer(g, loading, "steps", n);
  }
} // namespace fdem
