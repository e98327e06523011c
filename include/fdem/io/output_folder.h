#ifndef fdem_io_output_folder_h
#define fdem_io_output_folder_h

#include <string>

namespace fdem
{
  // The output folder of a run, <Output directory>/<Name>/, held for the
  // whole run by an exclusive lock (flock on <folder>/.lock, which holds
  // the process id): taken before any work, so that a second run into the
  // same folder is refused at once, whatever the first is doing (reading
  // the mesh, the static solve, the relaxation). The operating system
  // drops the lock when the process ends, however it ends. If this object
  // created the folder and the run wrote nothing into it, the destructor
  // removes it again.
  class OutputFolder
  {
  public:
    // Creates the folder and takes the lock; InputError if another process
    // holds it (naming its pid) or the folder cannot be made.
    explicit OutputFolder(const std::string &folder);
    ~OutputFolder();
    OutputFolder(const OutputFolder &) = delete;
    OutputFolder &
    operator=(const OutputFolder &) = delete;

    // Whether the folder holds anything but the lock.
    bool
    holds_output() const;
    // Removes the files that a run writes there (VTU, PVTU, PVD, CSV, the
    // checkpoint and temporaries), so that a run with --overwrite leaves
    // nothing of the run it replaces; other files are kept.
    void
    remove_earlier_output() const;

  private:
    std::string folder;
    int         fd      = -1;
    bool        created = false;
  };
} // namespace fdem

#endif
