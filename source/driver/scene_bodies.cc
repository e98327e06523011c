#include <fdem/driver/set_up_checks.h>

#include "outputs.h"
#include "simulation_impl.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

namespace fdem
{
  namespace
  {
    // A cell for the overlap test of the bodies at the start: its corners
    // (counter-clockwise) and bounding box.
    struct OverlapCell
    {
      unsigned int                       body, index;
      std::vector<std::array<double, 2>> p; // counter-clockwise
      double                             box[4];
    };

    std::vector<OverlapCell>
    overlap_cells(const std::vector<std::unique_ptr<Body>> &bodies,
                  const NodalState                         &s,
                  double                                   &mean_size)
    {
      std::vector<OverlapCell> cells;
      mean_size = 0;
      for (const auto &b : bodies)
        for (unsigned int c = 0; c < b->cell_nodes.size(); ++c)
          {
            OverlapCell cell{b->index, c, {}, {1e300, -1e300, 1e300, -1e300}};
            double      cx = 0, cy = 0;
            for (const unsigned int k : b->cell_nodes[c])
              {
                const unsigned int g = b->first_node + k;
                cell.p.push_back({{s.X[g], s.Y[g]}});
                cx += s.X[g] / b->cell_nodes[c].size();
                cy += s.Y[g] / b->cell_nodes[c].size();
              }
            std::sort(cell.p.begin(), cell.p.end(), [&](auto &a, auto &q) {
              return std::atan2(a[1] - cy, a[0] - cx) <
                     std::atan2(q[1] - cy, q[0] - cx);
            });
            for (const auto &q : cell.p)
              {
                cell.box[0] = std::min(cell.box[0], q[0]);
                cell.box[1] = std::max(cell.box[1], q[0]);
                cell.box[2] = std::min(cell.box[2], q[1]);
                cell.box[3] = std::max(cell.box[3], q[1]);
              }
            mean_size +=
              std::max(cell.box[1] - cell.box[0], cell.box[3] - cell.box[2]);
            cells.push_back(std::move(cell));
          }
      return cells;
    }

    // Separated if the projections on one edge normal of a overlap by no
    // more than tol.
    bool
    separated_on(const OverlapCell &a, const OverlapCell &b, const double tol)
    {
      const auto n = a.p.size();
      for (unsigned int i = 0; i < n; ++i)
        {
          const auto  &p = a.p[i], &q = a.p[(i + 1) % n];
          const double nx = q[1] - p[1], ny = p[0] - q[0];
          const double len = std::hypot(nx, ny);
          if (len == 0)
            continue;
          double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
          for (const auto &v : a.p)
            {
              const double d = (v[0] * nx + v[1] * ny) / len;
              amin           = std::min(amin, d);
              amax           = std::max(amax, d);
            }
          for (const auto &v : b.p)
            {
              const double d = (v[0] * nx + v[1] * ny) / len;
              bmin           = std::min(bmin, d);
              bmax           = std::max(bmax, d);
            }
          if (std::min(amax, bmax) - std::max(amin, bmin) <= tol)
            return true;
        }
      return false;
    }

    [[noreturn]] void
    throw_overlap(const std::vector<std::unique_ptr<Body>> &bodies,
                  const OverlapCell                        &a,
                  const OverlapCell                        &q,
                  const std::string                        &file)
    {
      char where[64];
      std::snprintf(where,
                    sizeof(where),
                    "(%.6g, %.6g)",
                    0.5 * (q.box[0] + q.box[1]),
                    0.5 * (q.box[2] + q.box[3]));
      throw InputError(
        file + ": bodies '" + bodies[a.body]->parameters.name + "' and '" +
        bodies[q.body]->parameters.name + "' overlap at the start: element " +
        std::to_string(bodies[a.body]->cell_element_tag[a.index]) + " of '" +
        bodies[a.body]->parameters.name + "' and element " +
        std::to_string(bodies[q.body]->cell_element_tag[q.index]) + " of '" +
        bodies[q.body]->parameters.name + "' near " + where +
        "; bodies may touch along lines but not overlap "
        "(check the mesh or the placement of the bodies)");
    }

    // Bodies meet only along lines (joints, shared boundaries): cells of two
    // bodies whose interiors intersect at the start are a mesh or scene
    // error (a block placed into another). Cells are binned on a grid of
    // their mean size and the pairs of a bin tested with the separating
    // axis theorem; a separation of up to a millionth of the cell size
    // counts as touching, so that cells sharing an edge pass.
    void
    check_initial_overlap(const std::vector<std::unique_ptr<Body>> &bodies,
                          const NodalState                         &s,
                          const std::string                        &file)
    {
      if (bodies.size() < 2)
        return;
      double     mean_size = 0;
      const auto cells     = overlap_cells(bodies, s, mean_size);
      if (cells.empty())
        return;
      mean_size /= cells.size();
      const double tol = 1e-6 * mean_size;

      std::map<std::pair<long, long>, std::vector<unsigned int>> bins;
      for (unsigned int c = 0; c < cells.size(); ++c)
        {
          const auto &b  = cells[c].box;
          const long  i0 = std::floor(b[0] / mean_size),
                     i1  = std::floor(b[1] / mean_size);
          const long j0  = std::floor(b[2] / mean_size),
                     j1  = std::floor(b[3] / mean_size);
          for (long i = i0; i <= i1; ++i)
            for (long j = j0; j <= j1; ++j)
              {
                auto &bin = bins[{i, j}];
                for (const unsigned int o : bin)
                  {
                    const OverlapCell &a = cells[o], &q = cells[c];
                    if (a.body == q.body || a.box[1] < q.box[0] ||
                        q.box[1] < a.box[0] || a.box[3] < q.box[2] ||
                        q.box[3] < a.box[2] || separated_on(a, q, tol) ||
                        separated_on(q, a, tol))
                      continue;
                    throw_overlap(bodies, a, q, file);
                  }
                bin.push_back(c);
              }
        }
    }
  } // namespace

  // The scene's stages, in order: bodies (meshes, nodes, elements,
  // interfaces, gravity), the force contributors with the boundaries and
  // the contact, the probes, the output writers.
  Simulation::Impl::Impl(const Parameters &p)
      : prm(p)
  {
    build_bodies();
    build_contributors();
    // The mesh as read (a vector per cell) is for the set-up only.
    mesh = SceneMesh();
    build_probes();
    outputs = std::make_unique<RunOutputs>(*this);
  }

  Simulation::Impl::~Impl() = default;

  // The bodies from the mesh's physical surfaces, their nodes in the nodal
  // arrays, and what lives on their cells: elements, cohesive interfaces,
  // fragments, lumped masses, gravity.
  void
  Simulation::Impl::build_bodies()
  {
    const std::string mesh_file = prm.resolve(prm.scene.mesh_file);
    mesh      = SceneMesh::read(mesh_file, prm.scene.max_elements);
    mesh_hash = file_hash(mesh_file);

    // Every physical surface must be a body with a material, and every
    // body must be a physical surface.
    for (const auto &r : mesh.surfaces)
      if (!prm.find_body(r.name))
        throw InputError(prm.file + ": the mesh " + mesh_file +
                         " has a physical surface '" + r.name +
                         "' that is not a body: add it to 'Bodies/Names' "
                         "with a subsection 'Body " +
                         r.name + "' giving its material");
    unsigned int first = 0;
    for (const auto &bp : prm.bodies)
      {
        const auto *region = mesh.find_surface(bp.name);
        if (!region)
          throw InputError(prm.file + ": body '" + bp.name +
                           "' (entry 'Bodies/Names') is not a physical "
                           "surface of the mesh " +
                           mesh_file);
        bodies.push_back(std::make_unique<Body>(
          bp, mesh, *region, bodies.size(), first, mesh_file));
        first += bodies.back()->n_nodes;
      }

    s.resize(first);
    for (const auto &b : bodies)
      for (unsigned int k = 0; k < b->n_nodes; ++k)
        {
          const auto &v = b->triangulation.get_vertices()[b->node_vertex[k]];
          const unsigned int g = b->first_node + k;
          s.X[g] = s.x[g] = v[0];
          s.Y[g] = s.y[g] = v[1];
          s.body[g]       = b->index;
        }
    check_initial_overlap(bodies, s, prm.file);
    for (const auto &b : bodies)
      for (const auto &cell : b->triangulation.active_cell_iterators())
        energy_floor +=
          1e-12 * b->parameters.material.youngs_modulus * cell->measure();
    for (const auto &b : bodies)
      {
        continuum.add_body(*b, s.mass);
        if (b->fracturable)
          try
            {
              interfaces.add_body(*b);
            }
          catch (const InputError &e)
            {
              throw InputError(prm.file + ": " + e.what());
            }
        fragments.add_body(*b);
      }
    fragments.update(interfaces);
    for (std::size_t i = 0; i < s.n_nodes(); ++i)
      s.inv_mass[i] = 1. / s.mass[i];
    for (const auto &b : bodies)
      gravity.set_body(s,
                       b->first_node,
                       b->n_nodes,
                       prm.scene.gravity[0] * b->parameters.gravity_factor,
                       prm.scene.gravity[1] * b->parameters.gravity_factor);
  }

  // The force contributors in the integrator's order (the order in which
  // they add their forces, which the results depend on to the last bit).
  void
  Simulation::Impl::build_contributors()
  {
    integrator.contributors.push_back(&continuum);
    if (interfaces.n_interfaces() > 0)
      integrator.contributors.push_back(&interfaces);
    integrator.contributors.push_back(&gravity);
    if (prm.contact.enabled)
      {
        build_contact();
        integrator.contributors.push_back(&contact);
        integrator.contributors.push_back(&vibration);
      }
    build_constraints();
    build_seismic_source();
    if (!absorbing.empty())
      integrator.contributors.push_back(&absorbing);
    integrator.constraints = &constraints;
    integrator.set_up_damping();
    hand_fragments_to_contact();
  }

  void
  Simulation::Impl::build_probes()
  {
    for (std::size_t k = 0; k < prm.probes.points.size(); ++k)
      {
        const auto &p = prm.probes.points[k];
        check_point_in_mesh(bodies,
                            s,
                            p[0],
                            p[1],
                            -1,
                            "probe '" + prm.probes.names[k] + "' at",
                            prm.file);
        probe_nodes.push_back(nearest_node(p[0], p[1], -1));
      }
  }

  unsigned int
  Simulation::Impl::nearest_node(const double X,
                                 const double Y,
                                 const int    body) const
  {
    unsigned int best = dealii::numbers::invalid_unsigned_int;
    double       d2   = std::numeric_limits<double>::max();
    for (std::size_t i = 0; i < s.n_nodes(); ++i)
      {
        if (body >= 0 && s.body[i] != static_cast<unsigned int>(body))
          continue;
        const double d =
          (s.X[i] - X) * (s.X[i] - X) + (s.Y[i] - Y) * (s.Y[i] - Y);
        if (d < d2)
          {
            d2   = d;
            best = i;
          }
      }
    return best;
  }

} // namespace fdem
