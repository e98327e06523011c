// One direction down the layers (doc/architecture.md, "Layers"): every
// `#include <fdem/<folder>/...>` in include/fdem/ and source/ names a folder
// at the same level or below the including file's own. The order, bottom
// first, is the table below; a file in a folder not in it, or an include of
// a folder above, is listed in the output and fails the comparison.
#include "../tests.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <vector>

int
main()
{
  const std::vector<std::string>      order = {"base",
                                               "core",
                                               "scene",
                                               "analysis",
                                               "fe",
                                               "boundary",
                                               "discrete",
                                               "io",
                                               "driver",
                                               "study"};
  std::map<std::string, unsigned int> level;
  for (unsigned int k = 0; k < order.size(); ++k)
    level[order[k]] = k;

  namespace fs = std::filesystem;
  const fs::path   root(FDEM_SOURCE_DIR);
  const std::regex include_line(R"(^\s*#\s*include\s*[<"]fdem/([a-z_]+)/)");
  std::ofstream    out("output");
  std::vector<std::string> problems;
  unsigned int             n_files = 0, n_includes = 0;
  for (const std::string top : {"include/fdem", "source"})
    for (const auto &e : fs::recursive_directory_iterator(root / top))
      {
        if (!e.is_regular_file())
          continue;
        const auto ext = e.path().extension();
        if (ext != ".h" && ext != ".cc")
          continue;
        const auto rel = e.path().lexically_relative(root / top);
        // Files directly in source/ (main.cc) stand above every layer.
        if (rel.begin() == rel.end() || std::next(rel.begin()) == rel.end())
          continue;
        const std::string folder = rel.begin()->string();
        ++n_files;
        if (!level.count(folder))
          {
            problems.push_back(top + "/" + rel.string() +
                               ": folder not in the layer order");
            continue;
          }
        std::ifstream in(e.path());
        std::string   line;
        for (unsigned int n = 1; std::getline(in, line); ++n)
          {
            std::smatch m;
            if (!std::regex_search(line, m, include_line))
              continue;
            ++n_includes;
            const std::string to = m[1];
            if (!level.count(to))
              problems.push_back(top + "/" + rel.string() + ":" +
                                 std::to_string(n) + ": includes '" + to +
                                 "', a folder not in the layer order");
            else if (level[to] > level[folder])
              problems.push_back(top + "/" + rel.string() + ":" +
                                 std::to_string(n) + ": " + folder +
                                 " includes " + to + ", a layer above it");
          }
      }
  out << "layers, bottom first:";
  for (const auto &f : order)
    out << " " << f;
  out << "\n";
  out << "files checked: " << (n_files > 50 ? "over 50" : "too few") << "\n";
  out << "includes checked: " << (n_includes > 100 ? "over 100" : "too few")
      << "\n";
  for (const auto &p : problems)
    out << p << "\n";
  out << "upward includes: " << problems.size() << "\n";
}
