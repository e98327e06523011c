#ifndef fdem_io_energy_log_h
#define fdem_io_energy_log_h

#include <fdem/base/force_contributor.h>
#include <fdem/io/output_file.h>

#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace fdem
{
  // The energy balance over time as CSV: time, step, kinetic, one column
  // per energy term (stored, dissipated, work), the relative balance
  // error, then the contributors' other series (crack length, ...). Rows are
  // written whole and flushed, so a killed run leaves a readable file.
  class EnergyLog
  {
  public:
    // append: continue a file that has its header (a restart).
    explicit EnergyLog(const std::string &file, bool append = false);
    void
    write(double                                             time,
          unsigned long                                      step,
          double                                             kinetic,
          const std::vector<EnergyTerm>                     &terms,
          double                                             balance_error,
          const std::vector<std::pair<std::string, double>> &series = {});

  private:
    CsvFile out;
    bool    header_written = false;
  };
} // namespace fdem

#endif
