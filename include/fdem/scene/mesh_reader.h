#ifndef fdem_scene_mesh_reader_h
#define fdem_scene_mesh_reader_h

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace fdem
{
  // A scene mesh as Gmsh gives it: points, and the cells of each named
  // physical surface (bodies) and the segments of each named physical line
  // (boundaries, joints). Points may be shared between regions here; the
  // bodies built from it duplicate them.
  struct SceneMesh
  {
    struct Region
    {
      std::string                            name;
      std::vector<std::vector<unsigned int>> cells; // point indices
      std::vector<std::size_t>               element_tags;
    };

    std::vector<std::array<double, 2>> points;
    std::vector<Region>                surfaces;
    std::vector<Region>                lines;

    // Reads a .msh file, or a .geo file meshed in 2D, through the Gmsh API.
    // Throws InputError naming the file when it cannot be read or has no
    // named physical groups.
    // Gmsh runs in a child process (source/scene/mesh_process.cc): a
    // file that crashes it, or exhausts the memory, is refused.
    static SceneMesh
    read(const std::string &file, unsigned long max_elements = 2000000);
    // The same in this process (what the child runs).
    static SceneMesh
    read_in_this_process(const std::string &file,
                         unsigned long      max_elements = 2000000);

    const Region *
    find_surface(const std::string &name) const;
    const Region *
    find_line(const std::string &name) const;
  };
} // namespace fdem

#endif
