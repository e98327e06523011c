#include <fdem/base/checkpoint.h>
#include <fdem/base/checkpoint_transfer.h>
#include <fdem/base/errors.h>

#include <hdf5.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fdem
{
  static_assert(sizeof(hid_t) == sizeof(std::int64_t),
                "hid_t must fit the id of CheckpointGroup");

  namespace
  {
    template <typename T>
    hid_t
    h5_type();
    template <>
    hid_t
    h5_type<double>()
    {
      return H5T_NATIVE_DOUBLE;
    }
    template <>
    hid_t
    h5_type<int>()
    {
      return H5T_NATIVE_INT;
    }
    template <>
    hid_t
    h5_type<unsigned int>()
    {
      return H5T_NATIVE_UINT;
    }
    template <>
    hid_t
    h5_type<unsigned char>()
    {
      return H5T_NATIVE_UCHAR;
    }
    template <>
    hid_t
    h5_type<unsigned long>()
    {
      return H5T_NATIVE_ULONG;
    }

    // HDF5 prints its own error stack by default; we report ours.
    void
    quiet()
    {
      static const bool done =
        (H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr), true);
      (void)done;
    }

    [[noreturn]] void
    fail_write(const std::string &path, const std::string &what)
    {
      throw WriteError(path + ": writing the checkpoint failed (" + what +
                       "; disk full?)");
    }

    // A checkpoint starts with a user block that HDF5 leaves alone, where
    // the file is sealed after it is closed: a magic line, the FNV-1a hash
    // of every byte after the block and their number. FNV-1a changes with
    // any single changed byte (each step is a bijection of the running
    // hash), so a flipped byte, a cut or a padded file is refused before
    // HDF5 reads it (HDF5's own checks would let a changed number through
    // and may crash on a changed header).
    constexpr hsize_t seal_size    = 512;
    constexpr char    seal_magic[] = "fdem checkpoint, sealed\n";

    std::uint64_t
    fnv1a(const char *data, const std::size_t n, std::uint64_t h)
    {
      for (std::size_t i = 0; i < n; ++i)
        {
          h ^= static_cast<unsigned char>(data[i]);
          h *= 1099511628211ull;
        }
      return h;
    }

    // The hash and size of the bytes after the seal.
    std::pair<std::uint64_t, unsigned long long>
    body_hash(std::FILE *f)
    {
      std::uint64_t      h = 1469598103934665603ull;
      unsigned long long n = 0;
      std::fseek(f, seal_size, SEEK_SET);
      char buf[65536];
      for (std::size_t k; (k = std::fread(buf, 1, sizeof(buf), f)) > 0;)
        {
          h = fnv1a(buf, k, h);
          n += k;
        }
      return {h, n};
    }

    void
    seal(const std::string &tmp, const std::string &path)
    {
      std::FILE *f = std::fopen(tmp.c_str(), "r+b");
      if (!f)
        fail_write(path, "reopening it to seal it");
      const auto [h, n]     = body_hash(f);
      char block[seal_size] = {};
      std::snprintf(block,
                    sizeof(block),
                    "%sfnv1a64 %016llx\nbytes %llu\n",
                    seal_magic,
                    static_cast<unsigned long long>(h),
                    n);
      std::fseek(f, 0, SEEK_SET);
      const bool ok =
        std::fwrite(block, 1, seal_size, f) == seal_size && std::fflush(f) == 0;
      if (std::fclose(f) != 0 || !ok)
        fail_write(path, "writing its seal");
    }

    void
    verify_seal(const std::string &path)
    {
      std::FILE *f = std::fopen(path.c_str(), "rb");
      if (!f)
        throw InputError(path + ": cannot read the checkpoint file");
      char       block[seal_size] = {};
      const auto got              = std::fread(block, 1, seal_size, f);
      const auto [h, n]           = body_hash(f);
      std::fclose(f);
      block[seal_size - 1] = 0;
      const std::string  head(block);
      unsigned long long stored_h = 0, stored_n = 0;
      if (got != seal_size || head.rfind(seal_magic, 0) != 0 ||
          std::sscanf(block + sizeof(seal_magic) - 1,
                      "fnv1a64 %llx\nbytes %llu",
                      &stored_h,
                      &stored_n) != 2)
        throw InputError(path +
                         ": not an fdem checkpoint (no seal at its start: "
                         "damaged, or written by another program or an "
                         "earlier version)");
      if (stored_n != n || stored_h != h)
        throw InputError(
          path + ": the checkpoint is damaged (" +
          (stored_n != n ?
             "it has " + std::to_string(n) +
               " bytes after its seal, which says " + std::to_string(stored_n) :
             std::string("its checksum does not match")) +
          "); restart from an intact copy or run the scene again");
    }
  } // namespace

  CheckpointGroup::CheckpointGroup(const std::int64_t id,
                                   std::string        path,
                                   std::string        where)
      : id(id)
      , path(std::move(path))
      , where(std::move(where))
  {
  }

  CheckpointGroup::CheckpointGroup(CheckpointGroup &&o) noexcept
      : id(o.id)
      , path(std::move(o.path))
      , where(std::move(o.where))
  {
    o.id = -1;
  }

  CheckpointGroup::~CheckpointGroup()
  {
    close();
  }

  void
  CheckpointGroup::close()
  {
    if (id >= 0)
      H5Gclose(id);
    id = -1;
  }

  CheckpointGroup
  CheckpointGroup::group(const std::string &name) const
  {
    const std::string w = where + name + "/";
    if (exists(name))
      {
        const hid_t g = H5Gopen2(id, name.c_str(), H5P_DEFAULT);
        if (g < 0)
          throw InputError(path + ": cannot open the group '" + w + "'");
        return CheckpointGroup(g, path, w);
      }
    const hid_t g =
      H5Gcreate2(id, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (g < 0)
      throw InputError(path + ": the checkpoint has no group '" + w +
                       "' (written by another version of fdem?)");
    return CheckpointGroup(g, path, w);
  }

  bool
  CheckpointGroup::exists(const std::string &name) const
  {
    return H5Lexists(id, name.c_str(), H5P_DEFAULT) > 0;
  }

  template <typename T>
  void
  CheckpointGroup::write(const std::string &name, const std::vector<T> &v) const
  {
    const hsize_t n     = v.size();
    const hid_t   space = H5Screate_simple(1, &n, nullptr);
    const hid_t   set   = H5Dcreate2(id,
                                 name.c_str(),
                                 h5_type<T>(),
                                 space,
                                 H5P_DEFAULT,
                                 H5P_DEFAULT,
                                 H5P_DEFAULT);
    herr_t        err   = set < 0 ? -1 : 0;
    if (err >= 0 && n > 0)
      err =
        H5Dwrite(set, h5_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    if (set >= 0)
      H5Dclose(set);
    H5Sclose(space);
    if (err < 0)
      fail_write(path, "dataset " + where + name);
  }

  template <typename T>
  void
  CheckpointGroup::read(const std::string &name, std::vector<T> &v) const
  {
    if (!exists(name))
      throw InputError(path + ": the checkpoint has no dataset '" + where +
                       name + "' (written by another version of fdem?)");
    const hid_t set   = H5Dopen2(id, name.c_str(), H5P_DEFAULT);
    const hid_t space = set < 0 ? -1 : H5Dget_space(set);
    hsize_t     n     = 0;
    herr_t      err   = space < 0 ? -1 : 0;
    if (err >= 0 && H5Sget_simple_extent_ndims(space) == 1)
      H5Sget_simple_extent_dims(space, &n, nullptr);
    v.resize(n);
    if (err >= 0 && n > 0)
      err = H5Dread(set, h5_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    if (space >= 0)
      H5Sclose(space);
    if (set >= 0)
      H5Dclose(set);
    if (err < 0)
      throw InputError(path + ": cannot read the dataset '" + where + name +
                       "' of the checkpoint");
  }

  template void
  CheckpointGroup::write(const std::string &,
                         const std::vector<double> &) const;
  template void
  CheckpointGroup::write(const std::string &, const std::vector<int> &) const;
  template void
  CheckpointGroup::write(const std::string &,
                         const std::vector<unsigned int> &) const;
  template void
  CheckpointGroup::write(const std::string &,
                         const std::vector<unsigned char> &) const;
  template void
  CheckpointGroup::write(const std::string &,
                         const std::vector<unsigned long> &) const;
  template void
  CheckpointGroup::read(const std::string &, std::vector<double> &) const;
  template void
  CheckpointGroup::read(const std::string &, std::vector<int> &) const;
  template void
  CheckpointGroup::read(const std::string &, std::vector<unsigned int> &) const;
  template void
  CheckpointGroup::read(const std::string &,
                        std::vector<unsigned char> &) const;
  template void
  CheckpointGroup::read(const std::string &,
                        std::vector<unsigned long> &) const;

  void
  CheckpointGroup::write(const std::string &name, const double value) const
  {
    write(name, std::vector<double>{value});
  }

  void
  CheckpointGroup::write(const std::string  &name,
                         const unsigned long value) const
  {
    write(name, std::vector<unsigned long>{value});
  }

  void
  CheckpointGroup::write(const std::string &name,
                         const std::string &value) const
  {
    // Text as bytes: any length (0 too) and any content.
    write(name, std::vector<unsigned char>(value.begin(), value.end()));
  }

  namespace
  {
    template <typename T>
    T
    read_one(const CheckpointGroup &g, const std::string &name)
    {
      std::vector<T> v;
      g.read(name, v);
      if (v.size() != 1)
        throw InputError(g.file() + ": the dataset '" + name +
                         "' of the checkpoint is not a scalar");
      return v[0];
    }
  } // namespace

  void
  CheckpointGroup::read(const std::string &name, double &value) const
  {
    value = read_one<double>(*this, name);
  }

  void
  CheckpointGroup::read(const std::string &name, unsigned long &value) const
  {
    value = read_one<unsigned long>(*this, name);
  }

  void
  CheckpointGroup::read(const std::string &name, unsigned int &value) const
  {
    value = read_one<unsigned long>(*this, name);
  }

  void
  CheckpointGroup::read(const std::string &name, bool &value) const
  {
    value = read_one<unsigned long>(*this, name) != 0;
  }

  void
  CheckpointGroup::read(const std::string &name, std::string &value) const
  {
    std::vector<unsigned char> v;
    read(name, v);
    value.assign(v.begin(), v.end());
  }

  CheckpointFile::CheckpointFile(const std::int64_t id,
                                 const std::string &path,
                                 const bool         writing)
      : id(id)
      , path(path)
      , writing(writing)
      , root_(H5Gopen2(id, "/", H5P_DEFAULT), path, "/")
  {
  }

  CheckpointFile::CheckpointFile(CheckpointFile &&o) noexcept
      : id(o.id)
      , path(std::move(o.path))
      , writing(o.writing)
      , root_(std::move(o.root_))
  {
    o.id = -1;
  }

  CheckpointFile::~CheckpointFile()
  {
    if (id < 0)
      return;
    root_.close();
    H5Fclose(id);
    if (writing)
      std::remove((path + ".tmp").c_str());
  }

  CheckpointFile
  CheckpointFile::create(const std::string &path)
  {
    quiet();
    const std::string tmp = path + ".tmp";
    // Closing the file closes what is still open in it, so that the file is
    // complete on disk before commit() renames it.
    const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG);
    const hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
    H5Pset_userblock(fcpl, seal_size);
    const hid_t f = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, fcpl, fapl);
    H5Pclose(fcpl);
    H5Pclose(fapl);
    if (f < 0)
      throw WriteError(tmp + ": cannot create the checkpoint file");
    return CheckpointFile(f, path, true);
  }

  CheckpointFile
  CheckpointFile::open(const std::string &path)
  {
    quiet();
    if (!std::filesystem::exists(path))
      throw InputError(path + ": no such checkpoint file");
    verify_seal(path);
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0)
      throw InputError(path + ": not an HDF5 file (or unreadable)");
    return CheckpointFile(f, path, false);
  }

  void
  CheckpointFile::commit()
  {
    // Close everything before the rename: the file is complete on disk.
    root_.close();
    const herr_t err      = H5Fclose(id);
    id                    = -1;
    const std::string tmp = path + ".tmp";
    if (err < 0)
      {
        std::remove(tmp.c_str());
        fail_write(path, "closing the file");
      }
    try
      {
        seal(tmp, path);
      }
    catch (...)
      {
        std::remove(tmp.c_str());
        throw;
      }
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
      throw WriteError(path + ": cannot rename the temporary checkpoint");
  }

  void
  transfer_records(const CheckpointGroup                       &g,
                   const bool                                   loading,
                   std::vector<std::pair<double, std::string>> &records)
  {
    std::vector<double> times;
    std::string         names;
    if (!loading)
      for (const auto &[t, name] : records)
        {
          times.push_back(t);
          names += name + "\n";
        }
    transfer(g, loading, "times", times);
    transfer(g, loading, "names", names);
    if (!loading)
      return;
    records.clear();
    std::istringstream in(names);
    std::string        name;
    for (const double t : times)
      {
        std::getline(in, name);
        records.emplace_back(t, name);
      }
  }

  std::string
  file_hash(const std::string &path)
  {
    std::ifstream in(path, std::ios::binary);
    if (!in)
      throw InputError(path + ": cannot read the file");
    std::uint64_t h = 1469598103934665603ull;
    char          buf[65536];
    while (in.read(buf, sizeof(buf)) || in.gcount() > 0)
      {
        for (std::streamsize i = 0; i < in.gcount(); ++i)
          {
            h ^= static_cast<unsigned char>(buf[i]);
            h *= 1099511628211ull;
          }
        if (!in)
          break;
      }
    char hex[17];
    std::snprintf(hex,
                  sizeof(hex),
                  "%016llx",
                  static_cast<unsigned long long>(h));
    return hex;
  }

  namespace
  {
    volatile std::sig_atomic_t received_signal = 0;

    // The first SIGINT or SIGTERM sets the flag and puts both signals back
    // to their default action, so that a second one of either kind stops
    // the process at once (sigaction is async-signal-safe).
    extern "C" void
    on_stop_signal(const int signal)
    {
      received_signal     = signal;
      struct sigaction sa = {};
      sa.sa_handler       = SIG_DFL;
      sigemptyset(&sa.sa_mask);
      sigaction(SIGINT, &sa, nullptr);
      sigaction(SIGTERM, &sa, nullptr);
    }
  } // namespace

  void
  install_stop_handlers()
  {
    struct sigaction sa = {};
    sa.sa_handler       = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaddset(&sa.sa_mask, SIGINT);
    sigaddset(&sa.sa_mask, SIGTERM);
    sa.sa_flags = 0;
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
  }

  int
  stop_signal()
  {
    return received_signal;
  }

  void
  request_stop(const int signal)
  {
    received_signal = signal;
  }
} // namespace fdem
