// The run control of Simulation::run(): where the run is in time and steps,
// when the next CSV row and VTU snapshot are due, when the health checks
// and checkpoints run, and why the run stops (end time, step limit, the
// run-out settled, a signal). Saved into the checkpoint, so that a
// restarted run continues its output times and step count.
#ifndef fdem_driver_run_control_h
#define fdem_driver_run_control_h

#include <chrono>

namespace fdem
{
  class CheckpointGroup;
  struct Parameters;

  class RunControl
  {
  public:
    // The output times and step count of a new run, or those of the
    // checkpoint (resumed()).
    void
    start(const Parameters &prm, double dt);

    // Whether the loop takes another step at this time.
    bool
    running(double time) const;
    // A CSV row is due at the end of the step that reaches t_next.
    bool
    csv_due(double t_next) const;
    bool
    vtu_due(double time) const;
    // The health checks run every 'Time/Check interval' steps.
    bool
    check_due() const;
    // The run-out stop and the slip stop: after each CSV row, with the
    // kinetic energy of the moving bodies and the largest joint slip.
    // Returns whether the motion has died down.
    bool
    csv_written(double time, double moving_kinetic, double joint_slip);
    void
    vtu_written(double time);
    // Every so many steps or minutes, or on a signal (signal() then says
    // which).
    bool
    checkpoint_due();
    void
    checkpoint_written();
    // The step limit stopped the run before its end time.
    bool
    stopped_by_step_limit(double time) const;
    // The progress line on stderr, at most every 2 s.
    void
    progress(double time, unsigned long step);

    void
    step_done()
    {
      ++n;
    }
    unsigned long
    steps() const
    {
      return n;
    }
    unsigned long
    steps_this_run() const
    {
      return n - n_first;
    }
    bool
    settled() const
    {
      return settled_;
    }
    // A joint slipped more than 'Time/Stop above joint slip'.
    bool
    slipped() const
    {
      return slipped_;
    }
    int
    signal() const
    {
      return stop_signal;
    }
    double
    wall_seconds() const;

    // Loaded from a checkpoint that run() wrote: the next run() continues.
    bool
    resumed() const
    {
      return resumed_;
    }
    // One function for both ways (save: loading = false).
    void
    transfer(const CheckpointGroup &g, bool loading, bool written_by_run);

  private:
    const Parameters *prm = nullptr;
    double            dt = 0, t_end = 0, eps = 0;
    unsigned long     max_steps = 0;
    bool              resumed_  = false;
    double            next_vtu = 0, next_csv = 0;
    unsigned long     n = 0, n_first = 0;
    // The run-out stop: the kinetic energy of the fracturable bodies has
    // fallen below a fraction of its peak (not carried by a checkpoint:
    // a restarted run measures its peak again).
    double peak_kinetic = 0;
    bool   settled_     = false;
    bool   slipped_     = false;
    int    stop_signal  = 0;
    using Clock         = std::chrono::steady_clock;
    Clock::time_point t0, last_print, last_checkpoint;
  };
} // namespace fdem

#endif
