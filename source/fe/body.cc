#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_fe.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_tools.h>

#include <fdem/fe/body.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <sstream>

namespace fdem
{
  namespace
  {
    double
    signed_area(const SceneMesh &mesh, const std::vector<unsigned int> &c)
    {
      double a = 0;
      for (unsigned int i = 0; i < c.size(); ++i)
        {
          const auto &p = mesh.points[c[i]];
          const auto &q = mesh.points[c[(i + 1) % c.size()]];
          a += p[0] * q[1] - q[0] * p[1];
        }
      return 0.5 * a;
    }

    // The order in which a body numbers its cells: the mesh's own if
    // consecutive cells are neighbours already (a mean step between their
    // centres of at most twice the mean cell size: structured meshes),
    // else the order of their centres along a Hilbert curve on a
    // 2^16 x 2^16 grid over the region's bounding box. Gmsh's order for an
    // unstructured mesh steps 20-25 cell sizes on average (the planar
    // slide's bodies); the curve's, 1.2-1.6.
    std::vector<std::size_t>
    spatial_order(const SceneMesh                              &mesh,
                  const std::vector<std::vector<unsigned int>> &cells)
    {
      const std::size_t                  n = cells.size();
      std::vector<std::array<double, 2>> centre(n, {{0, 0}});
      double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300}, area = 0;
      for (std::size_t k = 0; k < n; ++k)
        {
          for (const unsigned int p : cells[k])
            for (unsigned int d = 0; d < 2; ++d)
              centre[k][d] += mesh.points[p][d] / cells[k].size();
          for (unsigned int d = 0; d < 2; ++d)
            {
              lo[d] = std::min(lo[d], centre[k][d]);
              hi[d] = std::max(hi[d], centre[k][d]);
            }
          area += std::abs(signed_area(mesh, cells[k]));
        }
      std::vector<std::size_t> order(n);
      for (std::size_t k = 0; k < n; ++k)
        order[k] = k;
      double step = 0;
      for (std::size_t k = 1; k < n; ++k)
        step += std::hypot(centre[k][0] - centre[k - 1][0],
                           centre[k][1] - centre[k - 1][1]);
      if (n < 2 || step / (n - 1) <= 2 * std::sqrt(area / n))
        return order;

      const double span = std::max({hi[0] - lo[0], hi[1] - lo[1], 1e-300});
      constexpr std::uint32_t                            side = 1u << 16;
      std::vector<std::pair<std::uint64_t, std::size_t>> key(n);
      for (std::size_t k = 0; k < n; ++k)
        {
          std::uint32_t q[2];
          for (unsigned int d = 0; d < 2; ++d)
            q[d] = static_cast<std::uint32_t>(
              std::min(side - 1.,
                       (centre[k][d] - lo[d]) / span * double(side)));
          // Distance along the Hilbert curve (the classic xy -> d walk
          // from the largest quadrant down, rotating as it goes).
          std::uint32_t x = q[0], y = q[1];
          std::uint64_t h = 0;
          for (std::uint32_t s = side / 2; s > 0; s /= 2)
            {
              const std::uint32_t rx = (x & s) > 0, ry = (y & s) > 0;
              h += std::uint64_t(s) * s * ((3 * rx) ^ ry);
              if (ry == 0)
                {
                  if (rx == 1)
                    {
                      x = side - 1 - x;
                      y = side - 1 - y;
                    }
                  std::swap(x, y);
                }
            }
          key[k] = {h, k};
        }
      std::sort(key.begin(), key.end());
      for (std::size_t k = 0; k < n; ++k)
        order[k] = key[k].second;
      return order;
    }

    // The orientation of a region's cells (1 counter-clockwise, -1
    // clockwise: all are flipped then); a cell that turns against the
    // others (or has no area) is an inverted element.
    double
    orientation(const SceneMesh         &mesh,
                const SceneMesh::Region &region,
                const std::string       &where)
    {
      double total = 0;
      for (const auto &c : region.cells)
        total += signed_area(mesh, c);
      const double sign  = total >= 0 ? 1. : -1.;
      const double small = 1e-12 * std::abs(total) / region.cells.size();
      for (std::size_t k = 0; k < region.cells.size(); ++k)
        if (sign * signed_area(mesh, region.cells[k]) <= small)
          {
            const auto        &p = mesh.points[region.cells[k][0]];
            std::ostringstream s;
            s << where << ": element " << region.element_tags[k]
              << " (first vertex at " << p[0] << ", " << p[1]
              << ") is inverted or has no area; expected all cells of a body "
                 "to have the same orientation and a positive area";
            throw InputError(s.str());
          }
      return sign;
    }

    // The vertices of the body only, numbered as the cells in their order
    // first reach them (point_vertex and vertex_point of the body).
    std::vector<dealii::Point<2>>
    number_vertices(const SceneMesh                &mesh,
                    const SceneMesh::Region        &region,
                    const std::vector<std::size_t> &order,
                    Body                           &body)
    {
      auto &point_vertex = body.point_vertex;
      auto &vertex_point = body.vertex_point;
      point_vertex.assign(mesh.points.size(),
                          dealii::numbers::invalid_unsigned_int);
      std::vector<dealii::Point<2>> vertices;
      for (const std::size_t k : order)
        for (const unsigned int p : region.cells[k])
          if (point_vertex[p] == dealii::numbers::invalid_unsigned_int)
            {
              point_vertex[p] = vertices.size();
              vertex_point.push_back(p);
              vertices.emplace_back(mesh.points[p][0], mesh.points[p][1]);
            }
      return vertices;
    }

    // The cells in their order for deal.II, turned counter-clockwise.
    std::vector<dealii::CellData<2>>
    cell_data(const SceneMesh::Region         &region,
              const std::vector<std::size_t>  &order,
              const double                     sign,
              const bool                       simplex,
              const std::vector<unsigned int> &point_vertex)
    {
      const unsigned int               nv = region.cells[0].size();
      std::vector<dealii::CellData<2>> cells(region.cells.size());
      for (std::size_t k = 0; k < region.cells.size(); ++k)
        {
          std::vector<unsigned int> c = region.cells[order[k]];
          if (sign < 0)
            std::reverse(c.begin(), c.end());
          cells[k].vertices.resize(nv);
          if (simplex)
            for (unsigned int v = 0; v < 3; ++v)
              cells[k].vertices[v] = point_vertex[c[v]];
          else
            {
              // Gmsh numbers quadrilateral vertices around the cell, deal.II
              // lexicographically.
              const unsigned int order[4] = {0, 1, 3, 2};
              for (unsigned int v = 0; v < 4; ++v)
                cells[k].vertices[v] = point_vertex[c[order[v]]];
            }
          // Remember the element tag through the user index.
          cells[k].manifold_id = dealii::numbers::flat_manifold_id;
        }
      return cells;
    }

    std::vector<dealii::Point<2>>
    cell_centres(const std::vector<dealii::CellData<2>> &cells,
                 const std::vector<dealii::Point<2>>    &vertices)
    {
      const unsigned int nv = cells.empty() ? 0 : cells[0].vertices.size();
      std::vector<dealii::Point<2>> centres(cells.size());
      for (std::size_t k = 0; k < cells.size(); ++k)
        {
          for (const unsigned int v : cells[k].vertices)
            centres[k] += vertices[v];
          centres[k] /= nv;
        }
      return centres;
    }

    // Continuous or discontinuous linear elements on triangles, bilinear
    // ones on quadrilaterals, with their mapping and quadrature.
    void
    set_up_fe(Body &body)
    {
      auto &fe         = body.fe;
      auto &mapping    = body.mapping;
      auto &quadrature = body.quadrature;
      if (body.simplex)
        {
          const dealii::FE_SimplexP<2> p1(1);
          if (body.fracturable)
            fe =
              std::make_unique<dealii::FESystem<2>>(dealii::FE_SimplexDGP<2>(1),
                                                    2);
          else
            fe = std::make_unique<dealii::FESystem<2>>(p1, 2);
          mapping    = std::make_unique<dealii::MappingFE<2>>(p1);
          quadrature = std::make_unique<dealii::QGaussSimplex<2>>(1);
        }
      else
        {
          fe = std::make_unique<dealii::FESystem<2>>(dealii::FE_Q<2>(1), 2);
          mapping    = std::make_unique<dealii::MappingQ<2>>(1);
          quadrature = std::make_unique<dealii::QGauss<2>>(2);
        }
    }

    // Numbers the nodes as the cells reach them: a node is identified by
    // its x DoF.
    void
    number_nodes(Body &body, const unsigned int nv)
    {
      const auto               &fe = body.fe;
      std::vector<unsigned int> node_of_dof(
        body.dof_handler.n_dofs(), dealii::numbers::invalid_unsigned_int);
      std::vector<dealii::types::global_dof_index> dofs(fe->n_dofs_per_cell());
      body.cell_nodes.resize(body.triangulation.n_active_cells());
      for (const auto &cell : body.dof_handler.active_cell_iterators())
        {
          cell->get_dof_indices(dofs);
          auto &cn = body.cell_nodes[cell->active_cell_index()];
          for (unsigned int v = 0; v < nv; ++v)
            {
              const auto dx = dofs[fe->component_to_system_index(0, v)];
              const auto dy = dofs[fe->component_to_system_index(1, v)];
              if (node_of_dof[dx] == dealii::numbers::invalid_unsigned_int)
                {
                  node_of_dof[dx] = body.node_dof_x.size();
                  body.node_dof_x.push_back(dx);
                  body.node_dof_y.push_back(dy);
                  body.node_vertex.push_back(cell->vertex_index(v));
                }
              cn.push_back(node_of_dof[dx]);
            }
        }
    }
  } // namespace

  Body::Body(const BodyParameters    &parameters,
             const SceneMesh         &mesh,
             const SceneMesh::Region &region,
             const unsigned int       index,
             const unsigned int       first_node,
             const std::string       &mesh_file)
      : parameters(parameters)
      , index(index)
      , first_node(first_node)
  {
    const std::string where = mesh_file + ": body '" + parameters.name + "'";
    if (region.cells.empty())
      throw InputError(where + " has no cells");
    const unsigned int nv = region.cells[0].size();
    for (const auto &c : region.cells)
      if (c.size() != nv)
        throw InputError(where +
                         " mixes triangles and quadrilaterals; a body has "
                         "one kind of cell");
    simplex     = (nv == 3);
    fracturable = (parameters.kind == BodyParameters::Kind::fracturable);
    if (fracturable && !simplex)
      throw InputError(where +
                       " is fracturable but meshed with quadrilaterals; "
                       "fracturable bodies need triangles");

    // Orientation: the cells of a region must all turn the same way; flip
    // them all if they turn clockwise.
    const double sign = orientation(mesh, region, where);

    // Cells in an order where neighbours in space are near in memory (the
    // mesh's own if it is, else along a Hilbert curve), and vertices and
    // nodes numbered as the cells first reach them. In a mesher's order
    // that jumps about, every loop of the step jumps through the nodal
    // arrays, and with two threads each core mostly reads nodes the other
    // one wrote (the planar slide ran slower on two threads than on one).
    const std::vector<std::size_t> order = spatial_order(mesh, region.cells);

    // Vertices of this body only.
    const std::vector<dealii::Point<2>> vertices =
      number_vertices(mesh, region, order, *this);
    std::vector<dealii::CellData<2>> cells =
      cell_data(region, order, sign, simplex, point_vertex);
    // Keep the Gmsh tag of each cell: deal.II keeps the order of cells of a
    // coarse mesh, which is checked below through the cell centres.
    const std::vector<dealii::Point<2>> centres = cell_centres(cells, vertices);
    if (!simplex)
      dealii::GridTools::consistently_order_cells(cells);
    triangulation.create_triangulation(vertices, cells, dealii::SubCellData());

    cell_element_tag.resize(triangulation.n_active_cells());
    for (const auto &cell : triangulation.active_cell_iterators())
      {
        const auto k = cell->active_cell_index();
        if (cell->center().distance(centres[k]) >
            1e-9 * (1 + centres[k].norm()))
          throw InputError(where + ": internal error, cell order changed");
        cell_element_tag[k] = region.element_tags[order[k]];
      }

    set_up_fe(*this);
    dof_handler.reinit(triangulation);
    dof_handler.distribute_dofs(*fe);

    number_nodes(*this, nv);
    n_nodes = node_dof_x.size();
  }
} // namespace fdem
