#include <fdem/base/errors.h>
#include <fdem/io/energy_log.h>

#include <cstdio>

namespace fdem
{
  EnergyLog::EnergyLog(const std::string &file, const bool append)
      : out(file, append)
      , header_written(append)
  {
  }

  void
  EnergyLog::write(const double                   time,
                   const unsigned long            step,
                   const double                   kinetic,
                   const std::vector<EnergyTerm> &terms,
                   const double                   balance_error,
                   const std::vector<std::pair<std::string, double>> &series)
  {
    if (!header_written)
      {
        std::string header = "time,step,kinetic";
        for (const auto &t : terms)
          header += "," + t.name;
        header += ",balance_error";
        for (const auto &v : series)
          header += "," + v.first;
        out.write(header + "\n");
        header_written = true;
      }
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.9g,%lu,%.9g", time, step, kinetic);
    std::string row = buf;
    for (const auto &t : terms)
      {
        std::snprintf(buf, sizeof(buf), ",%.9g", t.value);
        row += buf;
      }
    std::snprintf(buf, sizeof(buf), ",%.3e", balance_error);
    row += buf;
    for (const auto &v : series)
      {
        std::snprintf(buf, sizeof(buf), ",%.9g", v.second);
        row += buf;
      }
    row += "\n";
    out.write(row);
  }
} // namespace fdem
