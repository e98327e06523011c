#ifndef fdem_io_output_file_h
#define fdem_io_output_file_h

#include <string>

namespace fdem
{
  // An output series (CSV) written in whole rows, every write checked. A
  // row goes to the operating system in one write() (no buffer to flush
  // later); if the write fails or is short (disk full, file size limit,
  // folder gone) the file is cut back to its last complete row and a
  // WriteError names the file and the system's reason. So a series on
  // disk always ends with a complete row, and no failed write passes
  // unseen.
  class CsvFile
  {
  public:
    CsvFile() = default;
    // Opens (truncates, or appends to) the file; WriteError if it cannot.
    CsvFile(const std::string &path, bool append);
    CsvFile(const CsvFile &) = delete;
    CsvFile &
    operator=(const CsvFile &) = delete;
    CsvFile(CsvFile &&other) noexcept;
    CsvFile &
    operator=(CsvFile &&other) noexcept;
    ~CsvFile();

    bool
    is_open() const
    {
      return fd >= 0;
    }
    // Writes rows (text ending with a newline).
    void
    write(const std::string &rows);

    const std::string &
    path() const
    {
      return file;
    }

  private:
    int         fd = -1;
    std::string file;
  };

  // Writes a whole file (text) and checks every step of it, including the
  // close; WriteError on failure, with the partial file removed.
  void
  write_whole_file(const std::string &path, const std::string &text);

  // The FNV-1a hash (16 hex digits) of the first `size` bytes of a file, or
  // "" if the file is shorter.
  std::string
  prefix_hash(const std::string &path, unsigned long size);
} // namespace fdem

#endif
