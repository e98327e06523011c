#include <fdem/base/warnings.h>
#include <fdem/driver/set_up_checks.h>

#include "simulation_impl.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace fdem
{
  std::vector<std::vector<unsigned int>>
  nodes_at_vertices(const Body &body)
  {
    std::vector<std::vector<unsigned int>> at_vertex(
      body.triangulation.n_vertices());
    for (unsigned int k = 0; k < body.n_nodes; ++k)
      at_vertex[body.node_vertex[k]].push_back(body.first_node + k);
    return at_vertex;
  }

  std::shared_ptr<const TimeHistory>
  Simulation::Impl::history(const TimeHistoryParameters &g,
                            const std::string           &where) const
  {
    if (!g.given)
      return nullptr;
    try
      {
        auto h = std::make_shared<const TimeHistory>(
          make_velocity_history(g.spec, prm.base_dir));
        // A record that starts after the end gives no input at all.
        if (h->n_samples() > 1 && h->start_time() >= prm.time.end_time)
          {
            std::ostringstream msg;
            msg << prm.file << ": subsection '" << where
                << "': the record starts at t = " << h->start_time()
                << " s, at or after the end time " << prm.time.end_time
                << " s: it gives no input in this run";
            warn(msg.str());
          }
        return h;
      }
    catch (const std::exception &e)
      {
        throw InputError(prm.file + ": subsection '" + where +
                         "': " + e.what());
      }
  }

  void
  Simulation::Impl::build_seismic_source()
  {
    const auto &src = prm.seismic_source;
    if (src.points.empty())
      return;
    int body = -1;
    if (!src.body.empty())
      {
        for (const auto &b : bodies)
          if (b->parameters.name == src.body)
            body = b->index;
        if (body < 0)
          throw InputError(prm.file + ": entry 'Seismic source/Body' = '" +
                           src.body + "' is not a body of the scene");
      }
    const auto hx =
      history(src.ground_motion[0], "Seismic source/Ground motion x");
    const auto hy =
      history(src.ground_motion[1], "Seismic source/Ground motion y");
    for (const auto &p : src.points)
      {
        check_point_in_mesh(
          bodies, s, p[0], p[1], body, "the seismic source point", prm.file);
        constraints.prescribe(nearest_node(p[0], p[1], body), hx, hy);
      }
  }

  // The boundaries of the scene, each by its type: absorbing faces, ties
  // between the bodies, kinematic constraints of the nodes on the line.
  void
  Simulation::Impl::build_constraints()
  {
    for (const auto &bc : prm.boundaries)
      {
        const auto *line = mesh.find_line(bc.name);
        if (!line)
          throw InputError(prm.file + ": boundary '" + bc.name +
                           "' (entry 'Boundaries/Names') is not a physical "
                           "line of the mesh " +
                           prm.resolve(prm.scene.mesh_file));
        if (bc.type == BoundaryParameters::Type::free)
          continue;
        const std::string where = "Boundary " + bc.name + "/Ground motion ";
        const auto        hx    = history(bc.ground_motion[0], where + "x");
        const auto        hy    = history(bc.ground_motion[1], where + "y");
        if (bc.type == BoundaryParameters::Type::absorbing)
          build_absorbing(bc, *line, hx, hy);
        else if (bc.type == BoundaryParameters::Type::tied)
          build_ties(bc, *line);
        else
          build_kinematic(bc, *line, hx, hy);
      }
  }

  void
  Simulation::Impl::build_absorbing(const BoundaryParameters          &bc,
                                    const SceneMesh::Region           &region,
                                    std::shared_ptr<const TimeHistory> hx,
                                    std::shared_ptr<const TimeHistory> hy)
  {
    const auto  *line    = &region;
    unsigned int n_faces = 0;
    for (const auto &b : bodies)
      n_faces += absorbing.add_faces(*b, *line, hx, hy, bc.static_reactions);
    if (n_faces == 0)
      throw InputError(prm.file + ": absorbing boundary '" + bc.name +
                       "' has no segment on the boundary of a body");
  }

  void
  Simulation::Impl::build_ties(const BoundaryParameters &bc,
                               const SceneMesh::Region  &region)
  {
    const auto *line = &region;
    // All nodes of all bodies at each point of the line.
    std::map<unsigned int, std::vector<unsigned int>> at_point;
    for (const auto &b : bodies)
      {
        const auto at_vertex = nodes_at_vertices(*b);
        for (const auto &seg : line->cells)
          for (const unsigned int p : seg)
            if (b->point_vertex[p] != dealii::numbers::invalid_unsigned_int)
              for (const unsigned int node : at_vertex[b->point_vertex[p]])
                at_point[p].push_back(node);
      }
    unsigned int n_tied = 0;
    for (auto &[p, nodes] : at_point)
      {
        std::sort(nodes.begin(), nodes.end());
        nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
        n_tied += nodes.size() > 1;
        constraints.tie(nodes);
      }
    if (n_tied == 0)
      throw InputError(prm.file + ": tied boundary '" + bc.name +
                       "' has no point shared by two nodes");
  }

  // Fixed, roller and prescribed-velocity nodes on the line.
  void
  Simulation::Impl::build_kinematic(const BoundaryParameters          &bc,
                                    const SceneMesh::Region           &region,
                                    std::shared_ptr<const TimeHistory> hx,
                                    std::shared_ptr<const TimeHistory> hy)
  {
    const auto *line = &region;
    for (const auto &b : bodies)
      {
        const auto at_vertex = nodes_at_vertices(*b);
        for (const auto &seg : line->cells)
          {
            const unsigned int v0 = b->point_vertex[seg[0]];
            const unsigned int v1 = b->point_vertex[seg[1]];
            if (v0 == dealii::numbers::invalid_unsigned_int ||
                v1 == dealii::numbers::invalid_unsigned_int)
              continue;
            const auto  &p0 = mesh.points[seg[0]], &p1 = mesh.points[seg[1]];
            const double tx = p1[0] - p0[0], ty = p1[1] - p0[1];
            const double l = std::hypot(tx, ty);
            for (const unsigned int v : {v0, v1})
              for (const unsigned int node : at_vertex[v])
                switch (bc.type)
                  {
                    case BoundaryParameters::Type::fixed:
                      constraints.fix(node);
                      break;
                    case BoundaryParameters::Type::roller:
                      constraints.roller(node, -ty / l, tx / l);
                      break;
                    case BoundaryParameters::Type::velocity:
                      // A ground motion replaces the expression of
                      // its component.
                      try
                        {
                          constraints.prescribe(node,
                                                bc.velocity_x,
                                                bc.velocity_y,
                                                bc.constrain_x && !hx,
                                                bc.constrain_y && !hy);
                        }
                      catch (const InputError &e)
                        {
                          throw InputError(prm.file +
                                           ": subsection 'Boundary " + bc.name +
                                           "': " + e.what());
                        }
                      constraints.prescribe(node,
                                            bc.constrain_x ? hx : nullptr,
                                            bc.constrain_y ? hy : nullptr);
                      break;
                    default:
                      break;
                  }
          }
      }
  }

} // namespace fdem
