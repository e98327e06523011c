#ifndef fdem_base_checkpoint_h
#define fdem_base_checkpoint_h

#include <fdem/base/errors.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace fdem
{
  // A group of an HDF5 checkpoint file: named one-dimensional datasets of
  // numbers, scalars (one-element datasets) and strings, and subgroups.
  // A thin layer over the HDF5 C API, so that this header (included by
  // every force contributor) needs neither hdf5.h nor deal.II. Reading a
  // dataset that is not there, or of another length than expected, throws
  // InputError naming the file and the dataset.
  class CheckpointGroup
  {
  public:
    CheckpointGroup(const CheckpointGroup &) = delete;
    CheckpointGroup &
    operator=(const CheckpointGroup &) = delete;
    CheckpointGroup(CheckpointGroup &&other) noexcept;
    ~CheckpointGroup();

    // The subgroup of this name: created in a file being written, opened
    // in a file being read.
    CheckpointGroup
    group(const std::string &name) const;

    bool
    exists(const std::string &name) const;

    // T: double, int, unsigned int, unsigned char, unsigned long.
    template <typename T>
    void
    write(const std::string &name, const std::vector<T> &values) const;
    template <typename T>
    void
    read(const std::string &name, std::vector<T> &values) const;

    void
    write(const std::string &name, double value) const;
    void
    write(const std::string &name, unsigned long value) const;
    void
    write(const std::string &name, const std::string &value) const;
    void
    read(const std::string &name, double &value) const;
    void
    read(const std::string &name, unsigned long &value) const;
    void
    read(const std::string &name, unsigned int &value) const;
    void
    read(const std::string &name, bool &value) const;
    void
    read(const std::string &name, std::string &value) const;

    // The file's path, for messages.
    const std::string &
    file() const
    {
      return path;
    }

  private:
    friend class CheckpointFile;
    CheckpointGroup(std::int64_t id, std::string path, std::string where);
    void
                 close();
    std::int64_t id; // hid_t
    std::string  path, where;
  };

  // An HDF5 checkpoint file. Written under path + ".tmp" and renamed onto
  // path by commit(), so a killed run never leaves a truncated checkpoint
  // (a file that is not committed is removed).
  class CheckpointFile
  {
  public:
    static CheckpointFile
    create(const std::string &path);
    static CheckpointFile
    open(const std::string &path);
    CheckpointFile(CheckpointFile &&other) noexcept;
    ~CheckpointFile();

    const CheckpointGroup &
    root() const
    {
      return root_;
    }
    void
    commit();

  private:
    CheckpointFile(std::int64_t id, const std::string &path, bool writing);
    std::int64_t    id;
    std::string     path;
    bool            writing;
    CheckpointGroup root_;
  };

  // FNV-1a hash of a file's bytes (hexadecimal), for the mesh check of a
  // restart; throws InputError if the file cannot be read.
  std::string
  file_hash(const std::string &path);

  // SIGINT and SIGTERM: the handlers only set a flag, which the run loop
  // polls; it then writes a checkpoint and stops (fdem exits with 4). The
  // first signal puts both SIGINT and SIGTERM back to their default
  // action, so a second one of either stops the process at once. The
  // set-up (static solve, relaxation) polls the flag too and stops with
  // Interrupted (fdem exits with 6).
  void
  install_stop_handlers();
  // The signal received (0: none).
  int
  stop_signal();
  // What the handler does; also for tests.
  void
  request_stop(int signal);
} // namespace fdem

#endif
