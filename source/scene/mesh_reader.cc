#include <fdem/base/errors.h>
#include <fdem/scene/mesh_reader.h>

#include <gmsh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>

namespace fdem
{
  namespace
  {
    // Gmsh element types: 1 = 2-node line, 2 = 3-node triangle,
    // 3 = 4-node quadrangle.
    unsigned int
    n_nodes_of_type(const int type)
    {
      switch (type)
        {
          case 1:
            return 2;
          case 2:
            return 3;
          case 3:
            return 4;
          default:
            return 0;
        }
    }

    struct GmshSession
    {
      GmshSession()
      {
        gmsh::initialize(0, nullptr, false);
        gmsh::option::setNumber("General.Terminal", 0);
        gmsh::option::setNumber("General.Verbosity", 1);
        // Gmsh's messages are kept, so that a refusal can quote them.
        gmsh::logger::start();
      }
      ~GmshSession()
      {
        gmsh::logger::stop();
        gmsh::finalize();
      }
      // Gmsh's error messages so far, "; "-separated ("" if none).
      static std::string
      errors()
      {
        std::vector<std::string> log;
        gmsh::logger::get(log);
        std::string out;
        for (const auto &l : log)
          if (l.rfind("Error", 0) == 0)
            out += (out.empty() ? "" : "; ") + l;
        return out;
      }
    };

    // The summed areas of the bounding boxes of the surfaces.
    double
    boxes_area(const gmsh::vectorpair &surfaces)
    {
      double box_area = 0;
      for (const auto &[dim, tag] : surfaces)
        {
          double x0, y0, z0, x1, y1, z1;
          gmsh::model::getBoundingBox(dim, tag, x0, y0, z0, x1, y1, z1);
          if (std::isfinite(x1 - x0) && std::isfinite(y1 - y0))
            box_area += (x1 - x0) * (y1 - y0);
        }
      return box_area;
    }

    // Adds the 1-D mesh segments of a boundary curve (a negative tag: the
    // curve reversed) to the signed area and the length of its surface;
    // returns their number and sets the shortest segment.
    unsigned long
    add_segments(const int tag, double &area, double &length, double &shortest)
    {
      std::vector<std::size_t> tags;
      std::vector<double>      xyz, par;
      gmsh::model::mesh::getNodes(
        tags, xyz, par, 1, std::abs(tag), true, false);
      std::map<std::size_t, std::array<double, 2>> at;
      for (std::size_t k = 0; k < tags.size(); ++k)
        at[tags[k]] = {{xyz[3 * k], xyz[3 * k + 1]}};
      std::vector<int>                      types;
      std::vector<std::vector<std::size_t>> etags, enodes;
      gmsh::model::mesh::getElements(types, etags, enodes, 1, std::abs(tag));
      shortest               = std::numeric_limits<double>::max();
      unsigned long segments = 0;
      for (std::size_t t = 0; t < types.size(); ++t)
        for (std::size_t k = 0; k + 1 < enodes[t].size(); k += 2)
          {
            const auto ia = at.find(enodes[t][k]);
            const auto ib = at.find(enodes[t][k + 1]);
            if (ia == at.end() || ib == at.end())
              continue;
            const auto  &a = ia->second, &b = ib->second;
            const double sign = tag < 0 ? -1 : 1;
            const double L    = std::hypot(b[0] - a[0], b[1] - a[1]);
            area += sign * 0.5 * (a[0] * b[1] - b[0] * a[1]);
            length += L;
            shortest = std::min(shortest, L);
            ++segments;
          }
      return segments;
    }

    // The number of triangles a .geo file would give, estimated before the
    // 2-D meshing from its meshed boundary: per surface its area over that
    // of an equilateral triangle with the boundary's mean segment length.
    // The boundary is meshed with 'Mesh.MeshSizeMin' raised to a floor at
    // which the surfaces' boxes would hold the limit, so that even a mesh
    // size far too small costs little; where a curve's segments come out
    // at that floor (the floor, not the file, set their size), the floor
    // is lowered eightfold and the boundary meshed again, until the
    // estimate exceeds the limit or no curve is held by the floor. Then the
    // 1-D mesh is cleared and the option restored. `held` tells whether
    // the last estimate was still held by the floor (a lower bound).
    double
    estimated_triangles(const std::string  &file,
                        const unsigned long limit,
                        bool               &held)
    {
      double user_min = 0;
      gmsh::option::getNumber("Mesh.MeshSizeMin", user_min);
      gmsh::vectorpair surfaces;
      gmsh::model::getEntities(surfaces, 2);
      const double box_area = boxes_area(surfaces);
      held                  = false;
      if (!(box_area > 0))
        return 0;
      double floor = std::sqrt(box_area / (0.25 * std::sqrt(3.) * limit));
      double total = 0;
      for (unsigned int pass = 0; pass < 12; ++pass)
        {
          gmsh::option::setNumber("Mesh.MeshSizeMin",
                                  std::max(user_min, floor));
          try
            {
              gmsh::model::mesh::generate(1);
            }
          catch (...)
            {
              gmsh::option::setNumber("Mesh.MeshSizeMin", user_min);
              const std::string e = GmshSession::errors();
              throw InputError(file + ": Gmsh failed to mesh the boundary" +
                               (e.empty() ? std::string() : " (" + e + ")"));
            }
          total = 0;
          held  = false;
          for (const auto &sf : surfaces)
            {
              gmsh::vectorpair curves;
              gmsh::model::getBoundary({sf}, curves, false, true, false);
              double        area = 0, length = 0;
              unsigned long n = 0;
              for (const auto &[dim, tag] : curves)
                {
                  double              shortest = 0;
                  const unsigned long segments =
                    add_segments(tag, area, length, shortest);
                  n += segments;
                  if (segments >= 2 && floor > user_min &&
                      shortest <= 1.05 * floor)
                    held = true;
                }
              if (n > 0 && length > 0)
                {
                  const double h = length / n;
                  total += std::abs(area) / (0.25 * std::sqrt(3.) * h * h);
                }
            }
          gmsh::model::mesh::clear();
          if (total > limit || !held)
            break;
          floor /= 8;
        }
      gmsh::option::setNumber("Mesh.MeshSizeMin", user_min);
      return total;
    }
  } // namespace

  namespace
  {
    // Opens the file in Gmsh (in the session of the caller).
    void
    open_in_gmsh(const std::string &file)
    {
      try
        {
          gmsh::open(file);
        }
      catch (...)
        {
          const std::string e = GmshSession::errors();
          throw InputError(file +
                           ": Gmsh cannot read this file as a mesh or "
                           "geometry" +
                           (e.empty() ? std::string() : " (Gmsh: " + e + ")"));
        }
      // Gmsh reports some syntax errors of a .geo file and goes on.
      if (const std::string e = GmshSession::errors(); !e.empty())
        throw InputError(file + ": Gmsh: " + e);
    }

    // fdem is plane strain: a mesh with volumes, or off the x-y plane, is
    // not one of its scenes.
    void
    check_plane(const std::string &file)
    {
      gmsh::vectorpair volumes;
      gmsh::model::getEntities(volumes, 3);
      if (!volumes.empty())
        throw InputError(file + ": the mesh is 3-D (it has " +
                         std::to_string(volumes.size()) +
                         " volumes); fdem is 2-D (plane strain) and needs "
                         "surfaces in the x-y plane");
      double xmin = 0, ymin = 0, zmin = 0, xmax = 0, ymax = 0, zmax = 0;
      try
        {
          gmsh::model::getBoundingBox(
            -1, -1, xmin, ymin, zmin, xmax, ymax, zmax);
        }
      catch (...)
        {
          // An empty model has no box; the checks below refuse it.
          zmin = zmax = 0;
        }
      if (std::isfinite(zmin) && std::isfinite(zmax) &&
          std::max(std::abs(zmin), std::abs(zmax)) >
            1e-9 * std::max({xmax - xmin, ymax - ymin, 1e-300}) &&
          zmax - zmin < 1e300)
        throw InputError(file + ": the geometry leaves the x-y plane (z from " +
                         std::to_string(zmin) + " to " + std::to_string(zmax) +
                         "); fdem is 2-D (plane strain)");
    }

    // A .geo file (or a .msh without 2D elements) is meshed here, if the
    // estimate of its size is within the limit.
    void
    mesh_if_needed(const std::string &file, const unsigned long max_elements)
    {
      std::vector<int>                      types;
      std::vector<std::vector<std::size_t>> tags, nodes;
      gmsh::model::mesh::getElements(types, tags, nodes, 2, -1);
      if (types.empty())
        {
          bool         held = false;
          const double n =
            file.size() > 4 && file.compare(file.size() - 4, 4, ".geo") == 0 ?
              estimated_triangles(file, max_elements, held) :
              0.;
          if (n > max_elements)
            {
              char buf[64];
              std::snprintf(buf, sizeof(buf), "%.3g", n);
              throw InputError(
                file + ": the mesh would have " +
                (held ? "more than " : "about ") + std::string(buf) +
                " triangles (estimated from its boundary), more than 'Scene/"
                "Maximum number of elements' = " +
                std::to_string(max_elements) +
                ": check the mesh sizes of the .geo file, or raise the "
                "entry");
            }
          try
            {
              gmsh::model::mesh::generate(2);
            }
          catch (...)
            {
              const std::string e = GmshSession::errors();
              throw InputError(file + ": Gmsh failed to mesh the geometry" +
                               (e.empty() ? std::string() : " (" + e + ")"));
            }
        }
    }

    // The nodes as points, each Gmsh node tag once; returns the index of
    // each tag.
    std::map<std::size_t, unsigned int>
    read_points(const std::string &file, SceneMesh &mesh)
    {
      std::vector<std::size_t> node_tags;
      std::vector<double>      coord, param;
      gmsh::model::mesh::getNodes(node_tags, coord, param, -1, -1, true, false);
      std::map<std::size_t, unsigned int> index_of_tag;
      for (std::size_t i = 0; i < node_tags.size(); ++i)
        if (index_of_tag.emplace(node_tags[i], mesh.points.size()).second)
          {
            // Coordinates go into bins and casts at set-up: they must be
            // finite and of a plausible size.
            const double x = coord[3 * i], y = coord[3 * i + 1];
            if (!(std::abs(x) <= 1e9 && std::abs(y) <= 1e9))
              throw InputError(file + ": node " + std::to_string(node_tags[i]) +
                               " has the coordinates (" + std::to_string(x) +
                               ", " + std::to_string(y) +
                               "): expected finite numbers within 1e9 m");
            mesh.points.push_back({{x, y}});
          }
      return index_of_tag;
    }

    // The cells of a physical group of lines (dim 1) or surfaces (dim 2).
    SceneMesh::Region
    read_region(const std::string                         &file,
                const int                                  dim,
                const int                                  tag,
                const std::map<std::size_t, unsigned int> &index_of_tag)
    {
      std::string name;
      gmsh::model::getPhysicalName(dim, tag, name);
      if (name.empty())
        name = std::to_string(tag);
      SceneMesh::Region region;
      region.name = name;
      std::vector<int> entities;
      gmsh::model::getEntitiesForPhysicalGroup(dim, tag, entities);
      for (const int e : entities)
        {
          std::vector<int>                      types;
          std::vector<std::vector<std::size_t>> etags, enodes;
          gmsh::model::mesh::getElements(types, etags, enodes, dim, e);
          for (std::size_t t = 0; t < types.size(); ++t)
            {
              const unsigned int nn = n_nodes_of_type(types[t]);
              if (nn == 0 || (dim == 2) != (nn >= 3))
                throw InputError(
                  file + ": physical group '" + name +
                  "' holds elements of Gmsh type " + std::to_string(types[t]) +
                  "; expected 2-node lines, 3-node triangles or 4-node "
                  "quadrangles (first order)");
              for (std::size_t k = 0; k < etags[t].size(); ++k)
                {
                  std::vector<unsigned int> cell(nn);
                  for (unsigned int v = 0; v < nn; ++v)
                    {
                      const auto it = index_of_tag.find(enodes[t][nn * k + v]);
                      if (it == index_of_tag.end())
                        throw InputError(file + ": element " +
                                         std::to_string(etags[t][k]) + " of '" +
                                         name + "' names node " +
                                         std::to_string(enodes[t][nn * k + v]) +
                                         ", which the file does not have");
                      cell[v] = it->second;
                    }
                  region.cells.push_back(cell);
                  region.element_tags.push_back(etags[t][k]);
                }
            }
        }
      return region;
    }
  } // namespace

  SceneMesh
  SceneMesh::read_in_this_process(const std::string  &file,
                                  const unsigned long max_elements)
  {
    if (!std::ifstream(file))
      throw InputError(file + ": cannot open the mesh file (entry "
                              "'Scene/Mesh file')");
    GmshSession session;
    open_in_gmsh(file);
    check_plane(file);
    mesh_if_needed(file, max_elements);

    SceneMesh  mesh;
    const auto index_of_tag = read_points(file, mesh);

    gmsh::vectorpair groups;
    gmsh::model::getPhysicalGroups(groups, -1);
    for (const auto &[dim, tag] : groups)
      {
        if (dim != 1 && dim != 2)
          continue;
        (dim == 2 ? mesh.surfaces : mesh.lines)
          .push_back(read_region(file, dim, tag, index_of_tag));
      }
    if (mesh.surfaces.empty())
      throw InputError(file +
                       ": the mesh has no physical surface; name each body "
                       "with a Gmsh 'Physical Surface(\"name\")'");
    return mesh;
  }

  const SceneMesh::Region *
  SceneMesh::find_surface(const std::string &name) const
  {
    for (const auto &r : surfaces)
      if (r.name == name)
        return &r;
    return nullptr;
  }

  const SceneMesh::Region *
  SceneMesh::find_line(const std::string &name) const
  {
    for (const auto &r : lines)
      if (r.name == name)
        return &r;
    return nullptr;
  }
} // namespace fdem
