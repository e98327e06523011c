#ifndef fdem_io_snapshot_writer_h
#define fdem_io_snapshot_writer_h

#include <fdem/base/nodal_state.h>

#include <string>
#include <utility>
#include <vector>

namespace fdem
{
  class Body;
  class ContinuumForces;
  class Fragments;

  // Snapshots for ParaView: one VTU per body and output time (deal.II
  // DataOut: displacement, velocity, dynamic displacement as nodal fields;
  // Cauchy stress, von Mises stress, body, fragment as cell fields; the
  // fragment is 0 without fragments), a PVTU that joins
  // the bodies of one time, and a PVD collection of all times. Every file is
  // written under a temporary name and renamed, so a killed run never leaves
  // a truncated file.
  class SnapshotWriter
  {
  public:
    explicit SnapshotWriter(const std::string &directory);

    void
    write(const NodalState                &s,
          const std::vector<const Body *> &bodies,
          const ContinuumForces           &continuum,
          const std::vector<double>       &x_start,
          const std::vector<double>       &y_start,
          const Fragments                 *fragments = nullptr);

    unsigned int
    n_written() const
    {
      return records.size();
    }

    // The PVD records (time, PVTU file) so far; restore() takes those of a
    // checkpoint (the numbering continues from them) and rewrites the PVD.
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

  // Writes text to path through a temporary file and a rename.
  void
  write_file_atomically(const std::string &path, const std::string &text);

  // Writes the PVD collection of (time, file) records to path, atomically.
  void
  write_pvd_atomically(
    const std::string                                 &path,
    const std::vector<std::pair<double, std::string>> &records);
} // namespace fdem

#endif
