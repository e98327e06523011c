#include <fdem/base/errors.h>
#include <fdem/io/output_file.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace fdem
{
  namespace
  {
    [[noreturn]] void
    fail(const std::string &path, const std::string &what, const int err)
    {
      throw WriteError(path + ": " + what + " failed: " + std::strerror(err) +
                       (err == ENOSPC ? " (the disk is full)" :
                        err == EFBIG  ? " (the file size limit, ulimit -f, "
                                        "is reached)" :
                                        ""));
    }

    // Writes all of text to fd; the errno of a failure, or 0.
    int
    write_all(const int fd, const std::string &text)
    {
      const char *p    = text.data();
      std::size_t left = text.size();
      while (left > 0)
        {
          const ssize_t k = ::write(fd, p, left);
          if (k < 0 && errno == EINTR)
            continue;
          if (k < 0)
            return errno;
          if (k == 0)
            return EIO;
          p += k;
          left -= static_cast<std::size_t>(k);
        }
      return 0;
    }
  } // namespace

  CsvFile::CsvFile(const std::string &path, const bool append)
      : file(path)
  {
    fd = ::open(path.c_str(),
                O_WRONLY | O_CREAT | O_CLOEXEC | (append ? O_APPEND : O_TRUNC),
                0644);
    if (fd < 0)
      fail(path, "opening the file for writing", errno);
  }

  CsvFile::CsvFile(CsvFile &&o) noexcept
      : fd(o.fd)
      , file(std::move(o.file))
  {
    o.fd = -1;
  }

  CsvFile &
  CsvFile::operator=(CsvFile &&o) noexcept
  {
    if (this != &o)
      {
        if (fd >= 0)
          ::close(fd);
        fd   = o.fd;
        file = std::move(o.file);
        o.fd = -1;
      }
    return *this;
  }

  CsvFile::~CsvFile()
  {
    if (fd >= 0)
      ::close(fd);
  }

  void
  CsvFile::write(const std::string &rows)
  {
    if (fd < 0)
      throw WriteError(file + ": the file is not open");
    const off_t before = ::lseek(fd, 0, SEEK_END);
    if (const int err = write_all(fd, rows); err != 0)
      {
        // Cut back to the last complete row.
        if (before >= 0)
          {
            const int r = ::ftruncate(fd, before);
            (void)r;
          }
        fail(file, "writing a row", err);
      }
  }

  void
  write_whole_file(const std::string &path, const std::string &text)
  {
    const int fd =
      ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0)
      fail(path, "opening the file for writing", errno);
    int err = write_all(fd, text);
    if (::close(fd) != 0 && err == 0)
      err = errno;
    if (err != 0)
      {
        std::remove(path.c_str());
        fail(path, "writing the file", err);
      }
  }

  std::string
  prefix_hash(const std::string &path, const unsigned long size)
  {
    std::FILE *f = std::fopen(path.c_str(), "rb");
    if (!f)
      return "";
    std::uint64_t h    = 1469598103934665603ull;
    unsigned long left = size;
    char          buf[65536];
    while (left > 0)
      {
        const std::size_t want = left < sizeof(buf) ? left : sizeof(buf);
        const std::size_t k    = std::fread(buf, 1, want, f);
        if (k == 0)
          break;
        for (std::size_t i = 0; i < k; ++i)
          {
            h ^= static_cast<unsigned char>(buf[i]);
            h *= 1099511628211ull;
          }
        left -= k;
      }
    std::fclose(f);
    if (left > 0)
      return "";
    char hex[17];
    std::snprintf(hex,
                  sizeof(hex),
                  "%016llx",
                  static_cast<unsigned long long>(h));
    return hex;
  }
} // namespace fdem
