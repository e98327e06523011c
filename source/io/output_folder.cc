#include <fdem/base/errors.h>
#include <fdem/io/output_folder.h>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sys/file.h>
#include <unistd.h>

namespace fdem
{
  namespace
  {
    const char *const lock_name = ".lock";

    bool
    is_output_file(const std::filesystem::path &p)
    {
      const std::string name = p.filename().string();
      const std::string ext  = p.extension().string();
      return ext == ".vtu" || ext == ".pvtu" || ext == ".pvd" ||
             ext == ".csv" || ext == ".tmp" || name == "checkpoint.h5";
    }
  } // namespace

  OutputFolder::OutputFolder(const std::string &f)
      : folder(f)
  {
    std::error_code ec;
    created = !std::filesystem::exists(folder, ec);
    std::filesystem::create_directories(folder, ec);
    if (ec || !std::filesystem::is_directory(folder))
      throw InputError(folder + "/: cannot create the output folder (" +
                       ec.message() + ")");
    const std::string lock = folder + "/" + lock_name;
    fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
      throw InputError(lock + ": cannot open the lock of the output folder (" +
                       std::strerror(errno) + ")");
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0)
      {
        char      buf[32] = {};
        const int n       = ::pread(fd, buf, sizeof(buf) - 1, 0);
        ::close(fd);
        fd = -1;
        throw InputError(
          folder + "/ is in use by another fdem run" +
          (n > 0 ? " (process " + std::string(buf, n) + ")" : std::string()) +
          ": wait for it to end, stop it, or give this run "
          "another 'Scene/Name' or 'Scene/Output directory'");
      }
    const std::string pid = std::to_string(::getpid());
    // The pid only serves the message of a refused second run.
    const bool wrote =
      ::ftruncate(fd, 0) == 0 &&
      ::pwrite(fd, pid.data(), pid.size(), 0) == ssize_t(pid.size());
    (void)wrote;
  }

  OutputFolder::~OutputFolder()
  {
    if (fd < 0)
      return;
    // A folder made for a run that wrote nothing (refused input) goes.
    if (created && !holds_output())
      {
        std::error_code ec;
        std::filesystem::remove(folder + "/" + lock_name, ec);
        std::filesystem::remove(folder, ec);
      }
    ::close(fd);
  }

  bool
  OutputFolder::holds_output() const
  {
    std::error_code ec;
    for (const auto &e : std::filesystem::directory_iterator(folder, ec))
      if (e.path().filename() != lock_name)
        return true;
    return false;
  }

  void
  OutputFolder::remove_earlier_output() const
  {
    std::error_code ec;
    for (const auto &e : std::filesystem::directory_iterator(folder, ec))
      if (e.is_regular_file() && is_output_file(e.path()))
        {
          std::error_code rc;
          std::filesystem::remove(e.path(), rc);
          if (rc)
            throw InputError(e.path().string() +
                             ": cannot remove the output of the earlier run "
                             "(" +
                             rc.message() + ")");
        }
  }
} // namespace fdem
