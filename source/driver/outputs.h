// The outputs of Simulation::run(), each a writer that owns its files: it
// opens them (appending on a restart), writes when the run control says a
// CSV row or a snapshot is due, names the CSV series it appends to (so that
// a checkpoint records their sizes and a restart continues exactly them)
// and saves and restores its own state (the PVD records) in the
// checkpoint. A new output is a class here and a line in RunOutputs'
// constructor (doc/architecture.md, "Adding an output").
#ifndef fdem_driver_outputs_h
#define fdem_driver_outputs_h

#include <fdem/base/checkpoint.h>
#include <fdem/driver/simulation.h>

#include <memory>
#include <string>
#include <vector>

namespace fdem
{
  class OutputWriter
  {
  public:
    // When a writer writes: with every CSV row (the time series), or with
    // every snapshot (VTU files).
    enum class When
    {
      series,
      snapshot
    };

    virtual ~OutputWriter() = default;
    virtual When
    when() const = 0;
    // Opens the files in the output folder; appends if the run continues a
    // checkpoint's files.
    virtual void
    open(const Simulation::Impl &m, const std::string &dir, bool resumed) = 0;
    // Writes the current state. at_start: the row or snapshot of t = 0 of
    // a new run.
    virtual void
    write(Simulation::Impl &m, bool at_start) = 0;
    // The CSV files (names in the output folder) this writer appends to and
    // has open.
    virtual std::vector<std::string>
    series_files() const
    {
      return {};
    }
    // The writer's own state in the checkpoint's /output group (one
    // function for both ways; save: loading = false).
    virtual void
    transfer(const CheckpointGroup &, bool)
    {
    }
    // Closes the files at the end of a run; the writer keeps what a
    // checkpoint written after the run needs.
    virtual void
    close()
    {
    }

  protected:
    bool opened = false;
  };

  // The writers of a run, in the order they write, and what a restart needs
  // of them: the sizes and hashes of the CSV series at the checkpoint.
  class RunOutputs
  {
  public:
    explicit RunOutputs(const Simulation::Impl &m);

    // Cuts the CSV series recorded in the checkpoint to their sizes then
    // (refusing files that are shorter or differ: a stale checkpoint), and
    // opens every writer.
    void
    open(const Simulation::Impl &m, const std::string &dir, bool resumed);
    void
    close();
    void
    write(Simulation::Impl &m, OutputWriter::When when, bool at_start = false);
    // The kinetic energy of the moving bodies at the last CSV row, for the
    // run-out stop.
    double
    moving_kinetic() const;

    // The /output group of the checkpoint: the writers' records and, while
    // a run writes them, the CSV series' sizes and hashes.
    void
    transfer(const CheckpointGroup &g,
             bool                   loading,
             const std::string     &dir,
             bool                   in_run,
             const std::string     &file);

  private:
    std::vector<std::unique_ptr<OutputWriter>> writers;
    class FragmentOutput                      *fragment_output = nullptr;
    // The CSV series (names, sizes [B], FNV-1a hash of each up to its
    // size) at the checkpoint.
    std::vector<std::string>   files;
    std::vector<unsigned long> sizes;
    std::string                hashes;
  };
} // namespace fdem

#endif
