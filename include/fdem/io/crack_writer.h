#ifndef fdem_io_crack_writer_h
#define fdem_io_crack_writer_h

#include <fdem/base/nodal_state.h>
#include <fdem/discrete/fragments.h>
#include <fdem/io/output_file.h>

#include <array>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace fdem
{
  class CohesiveInterfaces;

  // The cracks for ParaView: per output time a VTU of line cells, one per
  // broken interface (Munjiza 2004, ch. 8: a crack is a broken edge), on the
  // mid-line of its two faces at the current positions, with cell fields
  // mode (0 tensile, 1 shear, 2 mixed), mode_I_fraction, time_of_breaking
  // [s], energy [J/m], length [m], body and interface; and a PVD collection
  // cracks.pvd beside solution.pvd.
  class CrackWriter
  {
  public:
    explicit CrackWriter(const std::string &directory);

    void
    write(const NodalState &s, const CohesiveInterfaces &interfaces);

    // As SnapshotWriter::written() and restore().
    const std::vector<std::pair<double, std::string>> &
    written() const
    {
      return records;
    }
    void
    restore(const std::vector<std::pair<double, std::string>> &records);

  private:
    std::string                                 directory;
    std::vector<std::pair<double, std::string>> records;
  };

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

  // What the rigid walls receive, as CSV (walls.csv): per wall the force
  // fx, fy [N/m], its impulse since the start [N s/m] and the work the
  // bodies did on it [J/m].
  class WallLog
  {
  public:
    WallLog(const std::string              &file,
            const std::vector<std::string> &walls,
            bool                            append = false);

    void
    write(double time, const std::vector<std::array<double, 5>> &loads);

  private:
    CsvFile out;
  };
} // namespace fdem

#endif
