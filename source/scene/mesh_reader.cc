#include <fdem/scene/mesh_reader.h>
#include <fdem/scene/parameters.h>

#include <gmsh.h>

#include <fstream>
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
      }
      ~GmshSession()
      {
        gmsh::finalize();
      }
    };
  } // namespace

  SceneMesh
  SceneMesh::read(const std::string &file)
  {
    if (!std::ifstream(file))
      throw InputError(file + ": cannot open the mesh file (entry "
                              "'Scene/Mesh file')");
    GmshSession session;
    try
      {
        gmsh::open(file);
      }
    catch (...)
      {
        throw InputError(file + ": Gmsh cannot read this file as a mesh or "
                                "geometry");
      }

    // A .geo file (or a .msh without 2D elements) is meshed here.
    {
      std::vector<int>                      types;
      std::vector<std::vector<std::size_t>> tags, nodes;
      gmsh::model::mesh::getElements(types, tags, nodes, 2, -1);
      if (types.empty())
        {
          try
            {
              gmsh::model::mesh::generate(2);
            }
          catch (...)
            {
              throw InputError(file + ": Gmsh failed to mesh the geometry");
            }
        }
    }

    SceneMesh                mesh;
    std::vector<std::size_t> node_tags;
    std::vector<double>      coord, param;
    gmsh::model::mesh::getNodes(node_tags, coord, param, -1, -1, true, false);
    std::map<std::size_t, unsigned int> index_of_tag;
    for (std::size_t i = 0; i < node_tags.size(); ++i)
      if (index_of_tag.emplace(node_tags[i], mesh.points.size()).second)
        mesh.points.push_back({{coord[3 * i], coord[3 * i + 1]}});

    gmsh::vectorpair groups;
    gmsh::model::getPhysicalGroups(groups, -1);
    for (const auto &[dim, tag] : groups)
      {
        if (dim != 1 && dim != 2)
          continue;
        std::string name;
        gmsh::model::getPhysicalName(dim, tag, name);
        if (name.empty())
          name = std::to_string(tag);
        Region region;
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
                    "' holds elements of Gmsh type " +
                    std::to_string(types[t]) +
                    "; expected 2-node lines, 3-node triangles or 4-node "
                    "quadrangles (first order)");
                for (std::size_t k = 0; k < etags[t].size(); ++k)
                  {
                    std::vector<unsigned int> cell(nn);
                    for (unsigned int v = 0; v < nn; ++v)
                      cell[v] = index_of_tag.at(enodes[t][nn * k + v]);
                    region.cells.push_back(cell);
                    region.element_tags.push_back(etags[t][k]);
                  }
              }
          }
        (dim == 2 ? mesh.surfaces : mesh.lines).push_back(std::move(region));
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
