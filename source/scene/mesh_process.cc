#include <fdem/base/errors.h>
#include <fdem/scene/mesh_reader.h>

#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <new>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

// A mesh is read (and a .geo file meshed) by Gmsh in a child process, and
// handed back through a pipe: Gmsh 4.8 reads a malformed .msh file into a
// segfault (found by fuzz/mesh_fuzzer.cc: a node count that does not match
// its lines) and may exhaust the memory on a geometry it cannot mesh. In
// the child either ends only the child, under a cap on its address space,
// and the run is refused with a message; the parent's state (MPI, threads)
// is not touched by Gmsh at all.
namespace fdem
{
  namespace
  {
    // The child's address-space cap for Gmsh [bytes]; not under
    // AddressSanitizer, which reserves terabytes of address space.
#if defined(__SANITIZE_ADDRESS__)
    constexpr bool cap_memory = false;
#elif defined(__has_feature)
#  if __has_feature(address_sanitizer)
    constexpr bool cap_memory = false;
#  else
    constexpr bool cap_memory = true;
#  endif
#else
    constexpr bool cap_memory = true;
#endif
    constexpr rlim_t memory_cap = rlim_t(8) << 30;

    template <typename T>
    void
    put(std::string &out, const T &v)
    {
      out.append(reinterpret_cast<const char *>(&v), sizeof(T));
    }

    void
    put_string(std::string &out, const std::string &s)
    {
      put(out, std::uint64_t(s.size()));
      out += s;
    }

    struct Reader
    {
      const std::string &in;
      std::size_t        at = 0;
      template <typename T>
      T
      get()
      {
        if (at + sizeof(T) > in.size())
          throw std::runtime_error("short mesh message");
        T v;
        std::memcpy(&v, in.data() + at, sizeof(T));
        at += sizeof(T);
        return v;
      }
      std::string
      get_string()
      {
        const auto n = get<std::uint64_t>();
        if (at + n > in.size())
          throw std::runtime_error("short mesh message");
        std::string s = in.substr(at, n);
        at += n;
        return s;
      }
    };

    std::string
    serialize(const SceneMesh &m)
    {
      std::string out;
      put(out, std::uint64_t(m.points.size()));
      for (const auto &p : m.points)
        {
          put(out, p[0]);
          put(out, p[1]);
        }
      for (const auto *regions : {&m.surfaces, &m.lines})
        {
          put(out, std::uint64_t(regions->size()));
          for (const auto &r : *regions)
            {
              put_string(out, r.name);
              put(out, std::uint64_t(r.cells.size()));
              for (std::size_t c = 0; c < r.cells.size(); ++c)
                {
                  put(out, std::uint64_t(r.cells[c].size()));
                  for (const unsigned int v : r.cells[c])
                    put(out, v);
                  put(out, std::uint64_t(r.element_tags[c]));
                }
            }
        }
      return out;
    }

    SceneMesh
    deserialize(const std::string &in)
    {
      Reader    r{in};
      SceneMesh m;
      m.points.resize(r.get<std::uint64_t>());
      for (auto &p : m.points)
        {
          p[0] = r.get<double>();
          p[1] = r.get<double>();
        }
      for (auto *regions : {&m.surfaces, &m.lines})
        {
          regions->resize(r.get<std::uint64_t>());
          for (auto &g : *regions)
            {
              g.name = r.get_string();
              g.cells.resize(r.get<std::uint64_t>());
              g.element_tags.resize(g.cells.size());
              for (std::size_t c = 0; c < g.cells.size(); ++c)
                {
                  g.cells[c].resize(r.get<std::uint64_t>());
                  for (auto &v : g.cells[c])
                    v = r.get<unsigned int>();
                  g.element_tags[c] = r.get<std::uint64_t>();
                }
            }
        }
      return m;
    }

    void
    write_all(const int fd, const std::string &s)
    {
      std::size_t done = 0;
      while (done < s.size())
        {
          const ssize_t k = ::write(fd, s.data() + done, s.size() - done);
          if (k < 0 && errno == EINTR)
            continue;
          if (k <= 0)
            return;
          done += k;
        }
    }

    // The child: read, send a status byte and the mesh or the message,
    // and leave without running the parent's exit handlers.
    [[noreturn]] void
    read_in_child(const int           fd,
                  const int           other_end,
                  const std::string  &file,
                  const unsigned long max_elements)
    {
      ::close(other_end);
      std::signal(SIGINT, SIG_IGN);
      std::signal(SIGTERM, SIG_DFL);
      if (cap_memory)
        {
          struct rlimit rl;
          if (::getrlimit(RLIMIT_AS, &rl) == 0 &&
              (rl.rlim_cur == RLIM_INFINITY || rl.rlim_cur > memory_cap))
            {
              rl.rlim_cur = memory_cap;
              ::setrlimit(RLIMIT_AS, &rl);
            }
        }
      std::string out;
      try
        {
          out = "M" +
                serialize(SceneMesh::read_in_this_process(file, max_elements));
        }
      catch (const InputError &e)
        {
          out = std::string("E") + e.what();
        }
      catch (const std::bad_alloc &)
        {
          out = "E" + file +
                ": Gmsh ran out of memory reading or meshing it (the cap "
                "is 8 GB): check the mesh sizes of the file";
        }
      catch (const std::exception &e)
        {
          out = "E" + file + ": Gmsh failed on it: " + e.what();
        }
      catch (...)
        {
          out = "E" + file + ": Gmsh failed on it";
        }
      write_all(fd, out);
      ::close(fd);
      ::_exit(0);
    }

    // Everything the child sends, up to its end of the pipe.
    std::string
    read_all(const int fd)
    {
      std::string in;
      char        buf[65536];
      for (;;)
        {
          const ssize_t k = ::read(fd, buf, sizeof(buf));
          if (k < 0 && errno == EINTR)
            continue;
          if (k <= 0)
            break;
          in.append(buf, k);
        }
      return in;
    }
  } // namespace

  SceneMesh
  SceneMesh::read(const std::string &file, const unsigned long max_elements)
  {
    int fds[2];
    if (::pipe(fds) != 0)
      return read_in_this_process(file, max_elements);
    const pid_t pid = ::fork();
    if (pid < 0)
      {
        ::close(fds[0]);
        ::close(fds[1]);
        return read_in_this_process(file, max_elements);
      }
    if (pid == 0)
      {
        read_in_child(fds[1], fds[0], file, max_elements);
      }
    ::close(fds[1]);
    const std::string in = read_all(fds[0]);
    ::close(fds[0]);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR)
      {
      }
    if (WIFSIGNALED(status) || in.empty())
      throw InputError(
        file + ": Gmsh crashed reading it" +
        (WIFSIGNALED(status) ?
           " (" + std::string(strsignal(WTERMSIG(status))) + ")" :
           std::string()) +
        ": the file is malformed (a count that does not match its lines, "
        "an element with missing nodes, ...) or too large to mesh");
    if (in[0] == 'E')
      throw InputError(in.substr(1));
    try
      {
        return deserialize(in.substr(1));
      }
    catch (const std::exception &)
      {
        throw InputError(file + ": the mesh could not be handed over from "
                                "Gmsh's process");
      }
  }
} // namespace fdem
