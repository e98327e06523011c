#include <deal.II/base/data_out_base.h>

#include <fdem/base/errors.h>
#include <fdem/discrete/cohesive_interfaces.h>
#include <fdem/io/snapshot_writer.h>
#include <fdem/io/wall_log.h>

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace fdem
{
  WallLog::WallLog(const std::string              &file,
                   const std::vector<std::string> &walls,
                   const bool                      append)
      : out(file, append)
  {
    if (append)
      return;
    std::string header = "time";
    for (const auto &w : walls)
      for (const char *c :
           {"_fx", "_fy", "_impulse_x", "_impulse_y", "_energy"})
        header += "," + w + c;
    out.write(header + "\n");
  }

  void
  WallLog::write(const double                              time,
                 const std::vector<std::array<double, 5>> &loads)
  {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.9g", time);
    std::string row = buf;
    for (const auto &l : loads)
      for (const double v : l)
        {
          std::snprintf(buf, sizeof(buf), ",%.9g", v);
          row += buf;
        }
    out.write(row + "\n");
  }
} // namespace fdem
