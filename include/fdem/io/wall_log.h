#ifndef fdem_io_wall_log_h
#define fdem_io_wall_log_h

#include <fdem/io/output_file.h>

#include <array>
#include <string>
#include <vector>

namespace fdem
{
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
