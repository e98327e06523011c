#ifndef fdem_io_fragment_logs_h
#define fdem_io_fragment_logs_h

#include <fdem/discrete/fragments.h>
#include <fdem/io/output_file.h>

#include <string>
#include <vector>

namespace fdem
{
  // Fragment statistics over time as CSV (fragments.csv): count, largest,
  // median and smallest fragment mass [kg/m], and counts per size class by
  // the fragment's share of its body's mass (> 50 %, 10-50 %, 1-10 %,
  // < 1 %). Rows are flushed whole.
  class FragmentLog
  {
  public:
    // append: continue a file that has its header (a restart).
    explicit FragmentLog(const std::string &file, bool append = false);

    void
    write(double                                  time,
          unsigned long                           step,
          const std::vector<Fragments::Fragment> &fragments,
          const std::vector<double>              &body_mass);

  private:
    CsvFile out;
  };

  // Per-fragment trajectories as CSV (trajectories.csv): one row per
  // fragment of a fracturable body and output time: time, fragment id,
  // mass [kg/m], centroid cx, cy [m], velocity vx, vy [m/s], angular
  // velocity omega [rad/s], kinetic energy [J/m] and the parent (the fragment
  // at the start, i.e. the block it came from). Fragment ids change when a
  // fragment splits; the parent does not.
  class TrajectoryLog
  {
  public:
    explicit TrajectoryLog(const std::string &file, bool append = false);

    void
    write(double                                  time,
          const std::vector<Fragments::Fragment> &fragments,
          const std::vector<bool>                &body_fracturable);

  private:
    CsvFile out;
  };

} // namespace fdem

#endif
