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

} // namespace fdem

#endif
