#include <fdem/base/errors.h>
#include <fdem/scene/scene_includes.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace fdem
{
  namespace
  {
    constexpr unsigned int max_depth = 16;

    // The file an include line names, or "" if the line is not one (the
    // syntax of deal.II's ParameterHandler: a line that starts with
    // "include " or "INCLUDE " after blanks, a comment after '#').
    std::string
    included_name(std::string line)
    {
      if (const auto hash = line.find('#'); hash != std::string::npos)
        line.erase(hash);
      const auto b = line.find_first_not_of(" \t\r");
      if (b == std::string::npos)
        return "";
      line.erase(0, b);
      if (line.compare(0, 8, "include ") != 0 &&
          line.compare(0, 8, "INCLUDE ") != 0 &&
          line.compare(0, 8, "include\t") != 0)
        return "";
      line.erase(0, 8);
      const auto e = line.find_last_not_of(" \t\r");
      const auto s = line.find_first_not_of(" \t\r");
      return s == std::string::npos ? "" : line.substr(s, e - s + 1);
    }

    // A line of an included file that sets a file name ('Mesh file', a
    // record's 'File') to a relative path gets the path made absolute
    // against the folder of that included file: a relative name means the
    // same wherever the file is included from (the top file's own names
    // are resolved against its folder later, Parameters::resolve).
    std::string
    with_path_resolved(const std::string           &line,
                       const std::filesystem::path &folder)
    {
      const auto b = line.find_first_not_of(" \t");
      if (b == std::string::npos || line.compare(b, 4, "set ") != 0)
        return line;
      const auto eq = line.find('=', b);
      if (eq == std::string::npos)
        return line;
      std::string key = line.substr(b + 4, eq - b - 4);
      key.erase(key.find_last_not_of(" \t") + 1);
      key.erase(0, key.find_first_not_of(" \t"));
      if (key != "Mesh file" && key != "File")
        return line;
      const auto  hash  = line.find('#', eq);
      std::string value = line.substr(
        eq + 1, hash == std::string::npos ? std::string::npos : hash - eq - 1);
      const auto vb = value.find_first_not_of(" \t\r");
      if (vb == std::string::npos)
        return line;
      value.erase(value.find_last_not_of(" \t\r") + 1);
      value.erase(0, vb);
      if (std::filesystem::path(value).is_absolute())
        return line;
      const std::string absolute =
        std::filesystem::absolute(folder / value).lexically_normal().string();
      return line.substr(0, eq + 1) + " " + absolute +
             (hash == std::string::npos ? "" : "  " + line.substr(hash));
    }

    // The included file: an absolute name as it is, a relative one
    // against the folder of the including file, then the working
    // directory.
    std::filesystem::path
    find_included(const std::string           &inc,
                  const std::filesystem::path &folder,
                  const std::string           &where)
    {
      std::filesystem::path              p(inc);
      std::vector<std::filesystem::path> tried;
      if (p.is_absolute())
        tried.push_back(p);
      else
        {
          tried.push_back(folder / p);
          tried.push_back(std::filesystem::current_path() / p);
        }
      std::error_code ec;
      for (const auto &t : tried)
        if (std::filesystem::is_regular_file(t, ec))
          return t;
      std::string list;
      for (const auto &t : tried)
        list += (list.empty() ? "" : " or ") + t.lexically_normal().string();
      throw InputError(where + ": no such file (looked for " + list +
                       "; a relative name is taken against the "
                       "folder of the including file, then the "
                       "working directory)");
    }

    // Refuses a file that includes itself through the chain of includes.
    void
    check_not_in_chain(const std::string              &canonical,
                       const std::vector<std::string> &chain,
                       const std::string              &where)
    {
      for (const auto &c : chain)
        if (c == canonical)
          {
            // Named relative to the working directory where they are
            // below it.
            auto shown = [](const std::string &f) {
              std::error_code e;
              const auto      r =
                std::filesystem::relative(f,
                                          std::filesystem::current_path(),
                                          e);
              return e || r.empty() || r.string().rfind("..", 0) == 0 ?
                       f :
                       r.string();
            };
            std::string cycle;
            for (const auto &d : chain)
              cycle += shown(d) + " -> ";
            throw InputError(where + ": the file includes itself (" + cycle +
                             shown(canonical) + ")");
          }
    }

    std::string
    expand(const std::string           &text,
           const std::filesystem::path &folder,
           const std::string           &name,
           std::vector<std::string>    &chain,
           const bool                   included)
    {
      std::istringstream in(text);
      std::ostringstream out;
      unsigned int       line_no = 0;
      for (std::string line; std::getline(in, line);)
        {
          ++line_no;
          const std::string inc = included_name(line);
          if (inc.empty())
            {
              out << (included ? with_path_resolved(line, folder) : line)
                  << "\n";
              continue;
            }
          const std::string where = (name.empty() ? "" : name + ", ") +
                                    "line " + std::to_string(line_no) +
                                    ": include " + inc;
          const std::filesystem::path found = find_included(inc, folder, where);
          std::error_code             ec;
          const std::string           canonical =
            std::filesystem::weakly_canonical(found, ec).string();
          check_not_in_chain(canonical, chain, where);
          if (chain.size() >= max_depth)
            throw InputError(where + ": more than " +
                             std::to_string(max_depth) +
                             " levels of include files");
          if (std::filesystem::file_size(found, ec) > (16u << 20))
            throw InputError(where + ": " + found.string() +
                             " is larger than 16 MB: not a scene file");
          std::ifstream     f(found);
          std::stringstream buffer;
          buffer << f.rdbuf();
          if (!f)
            throw InputError(where + ": cannot read " + found.string());
          chain.push_back(canonical);
          out << expand(buffer.str(),
                        found.parent_path(),
                        found.lexically_normal().string(),
                        chain,
                        true);
          chain.pop_back();
        }
      return out.str();
    }
  } // namespace

  std::string
  expand_includes(const std::string &text,
                  const std::string &folder,
                  const std::string &name)
  {
    std::vector<std::string> chain;
    std::error_code          ec;
    // The top file itself, if it is one, starts the chain.
    const std::filesystem::path top(name);
    if (std::filesystem::is_regular_file(top, ec))
      chain.push_back(std::filesystem::weakly_canonical(top, ec).string());
    (void)name;
    return expand(text, folder.empty() ? "." : folder, "", chain, false);
  }
} // namespace fdem
