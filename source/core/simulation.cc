#include <deal.II/base/data_out_base.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/multithread_info.h>
#include <deal.II/base/utilities.h>

#include <fdem/boundary/absorbing_boundary.h>
#include <fdem/boundary/kinematic_constraints.h>
#include <fdem/core/central_difference.h>
#include <fdem/core/set_up_checks.h>
#include <fdem/core/simulation.h>
#include <fdem/discrete/cohesive_interfaces.h>
#include <fdem/discrete/fragment_vibration_damping.h>
#include <fdem/discrete/fragments.h>
#include <fdem/discrete/free_fragments.h>
#include <fdem/discrete/potential_contact_force.h>
#include <fdem/fe/body.h>
#include <fdem/fe/continuum_forces.h>
#include <fdem/fe/geostatic_solver.h>
#include <fdem/fe/gravity.h>
#include <fdem/io/checkpoint.h>
#include <fdem/io/crack_writer.h>
#include <fdem/io/energy_log.h>
#include <fdem/io/output_file.h>
#include <fdem/io/snapshot_writer.h>
#include <fdem/scene/mesh_reader.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace fdem
{
  namespace
  {
    // The cell of a body whose reference centre is nearest to (X, Y).
    unsigned int
    nearest_cell(const Body &body, const double X, const double Y)
    {
      unsigned int best = 0;
      double       d2   = std::numeric_limits<double>::max();
      for (const auto &cell : body.triangulation.active_cell_iterators())
        {
          const double d =
            cell->center().distance_square(dealii::Point<2>(X, Y));
          if (d < d2)
            {
              d2   = d;
              best = cell->active_cell_index();
            }
        }
      return best;
    }
  } // namespace

  namespace
  {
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
      struct Cell
      {
        unsigned int                       body, index;
        std::vector<std::array<double, 2>> p; // counter-clockwise
        double                             box[4];
      };
      std::vector<Cell> cells;
      double            mean_size = 0;
      for (const auto &b : bodies)
        for (unsigned int c = 0; c < b->cell_nodes.size(); ++c)
          {
            Cell   cell{b->index, c, {}, {1e300, -1e300, 1e300, -1e300}};
            double cx = 0, cy = 0;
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
      if (cells.empty())
        return;
      mean_size /= cells.size();
      const double tol = 1e-6 * mean_size;

      // Separated if the projections on one edge normal of either cell
      // overlap by no more than tol.
      auto separated_on = [tol](const Cell &a, const Cell &b) {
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
      };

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
                    const Cell &a = cells[o], &q = cells[c];
                    if (a.body == q.body || a.box[1] < q.box[0] ||
                        q.box[1] < a.box[0] || a.box[3] < q.box[2] ||
                        q.box[3] < a.box[2] || separated_on(a, q) ||
                        separated_on(q, a))
                      continue;
                    char where[64];
                    std::snprintf(where,
                                  sizeof(where),
                                  "(%.6g, %.6g)",
                                  0.5 * (q.box[0] + q.box[1]),
                                  0.5 * (q.box[2] + q.box[3]));
                    throw InputError(
                      file + ": bodies '" + bodies[a.body]->parameters.name +
                      "' and '" + bodies[q.body]->parameters.name +
                      "' overlap at the start: element " +
                      std::to_string(
                        bodies[a.body]->cell_element_tag[a.index]) +
                      " of '" + bodies[a.body]->parameters.name +
                      "' and element " +
                      std::to_string(
                        bodies[q.body]->cell_element_tag[q.index]) +
                      " of '" + bodies[q.body]->parameters.name + "' near " +
                      where +
                      "; bodies may touch along lines but not overlap "
                      "(check the mesh or the placement of the bodies)");
                  }
                bin.push_back(c);
              }
        }
    }
    // Contact group of each cell of a body: its fragment named by the
    // fragment's first cell. Fragment ids shift when a fragment splits;
    // this name stays with the part that keeps the first cell, so the
    // contact histories (friction springs, impact law) of that part survive.
    std::vector<unsigned int>
    contact_groups(const std::vector<unsigned int> &cell_fragment)
    {
      const unsigned int        none = std::numeric_limits<unsigned int>::max();
      std::vector<unsigned int> first;
      std::vector<unsigned int> group(cell_fragment.size());
      for (unsigned int c = 0; c < cell_fragment.size(); ++c)
        {
          const unsigned int f = cell_fragment[c];
          if (f >= first.size())
            first.resize(f + 1, none);
          if (first[f] == none)
            first[f] = c;
          group[c] = first[f];
        }
      return group;
    }
    // ": line '<a>' in the checkpoint, '<b>' in the scene" for the first
    // line in which two identities differ.
    std::string
    first_difference(const std::string &a, const std::string &b)
    {
      std::istringstream ia(a), ib(b);
      std::string        la, lb;
      for (;;)
        {
          const bool ga = static_cast<bool>(std::getline(ia, la));
          const bool gb = static_cast<bool>(std::getline(ib, lb));
          if (!ga && !gb)
            return "";
          if (!ga)
            la = "(nothing)";
          if (!gb)
            lb = "(nothing)";
          if (la != lb || !ga || !gb)
            return ": '" + la + "' in the checkpoint, '" + lb +
                   "' in the scene";
        }
    }
    // The CSV series that run() appends to and a restart continues.
    constexpr const char *csv_series[] = {"energy.csv",
                                          "fragments.csv",
                                          "joints.csv",
                                          "probes.csv",
                                          "trajectories.csv",
                                          "walls.csv"};
  } // namespace

  struct Simulation::Impl
  {
    Parameters                         prm;
    SceneMesh                          mesh;
    std::vector<std::unique_ptr<Body>> bodies;
    NodalState                         s;
    ContinuumForces                    continuum;
    CohesiveInterfaces                 interfaces;
    Fragments                          fragments;
    Gravity                            gravity;
    PotentialContactForce              contact;
    FreeFragments                      free_fragments;
    FragmentVibrationDamping           vibration;
    KinematicConstraints               constraints;
    AbsorbingBoundary                  absorbing;
    CentralDifference                  integrator;
    std::vector<unsigned int>          probe_nodes;

    double dt           = 0;
    double dt_stable    = 0;
    double energy0      = 0;
    double energy_scale = 0;
    // Below this energy the balance error is round-off: the strain energy
    // of the scene at a uniform strain of about 1e-6, 1e-12 sum E A [J/m].
    double energy_floor = 0;
    // Energy terms (and kinetic energy, first) at the last health check,
    // to name what grew when the balance fails.
    std::vector<EnergyTerm> last_terms;
    unsigned long           last_check_step = 0;
    std::vector<double>     x_start, y_start;
    bool                    initialized = false;
    // The Simulation that owns this, whose check_health() the per-step
    // finiteness guard calls.
    Simulation *owner = nullptr;

    // What run() has written, kept so that a checkpoint holds it and a
    // restarted run continues the files (see save_checkpoint()).
    struct RunOutput
    {
      bool          resumed  = false; // loaded from a checkpoint of run()
      double        next_vtu = 0, next_csv = 0;
      unsigned long steps = 0;
      std::vector<std::pair<double, std::string>> snapshots, cracks, joints;
      std::vector<std::string>   files; // CSV series and their sizes [B]
      std::vector<unsigned long> sizes;
      // The FNV-1a hash of each series up to its size, one per line.
      std::string hashes;
    } run_output;
    bool in_run = false;
    // Of the mesh file as read at set-up, for the restart check.
    std::string mesh_hash;

    explicit Impl(const Parameters &p);
    void
    build_constraints();
    void
    build_seismic_source();
    std::shared_ptr<const TimeHistory>
    history(const TimeHistoryParameters &g, const std::string &where) const;
    unsigned int
    nearest_node(double X, double Y, int body) const;
    void
    build_contact();
    void
    relax();
    // One step of the integrator, then the free surfaces that broken
    // interfaces opened are handed to the contact search.
    void
    step(double dt, bool keep_level);
    void
    update_crack_surfaces();
    // The fragments (a stable label per node, and which nodes carry a
    // boundary condition) for the contact's dissipation in the fragments'
    // rigid motion.
    void
                 hand_fragments_to_contact();
    unsigned int crack_topology = 0;
    // Broken interfaces whose faces the contact search has.
    std::size_t cracks_handed = 0;
    double
    total_energy(std::vector<EnergyTerm> &terms);
    // The energy balance error (and the terms behind it, as total_energy()
    // gives them); raises the running scale of the balance.
    double
    balance_error(std::vector<EnergyTerm> &terms);
    // Bodies (name, kind, nodes, cells, in order) and force contributors,
    // one per line, as a checkpoint stores and a restart compares them.
    std::string
    scene_identity() const
    {
      std::string id;
      for (const auto &b : bodies)
        id += "body " + b->parameters.name + " kind " +
              std::to_string(static_cast<int>(b->parameters.kind)) + " nodes " +
              std::to_string(b->n_nodes) + " cells " +
              std::to_string(b->triangulation.n_active_cells()) + "\n";
      for (const auto &w : prm.contact.walls)
        id += "rigid wall " + w.name + "\n";
      for (const auto *c : integrator.contributors)
        id += "contributor " + c->name() + "\n";
      return id;
    }
    std::string
    output_directory() const
    {
      return prm.scene.output_directory + "/" + prm.scene.name;
    }
  };

  Simulation::Impl::Impl(const Parameters &p)
      : prm(p)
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
        if (b->discontinuous)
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
          std::cerr << "fdem: warning: " << prm.file << ": subsection '"
                    << where
                    << "': the record starts at t = " << h->start_time()
                    << " s, at or after the end time " << prm.time.end_time
                    << " s: it gives no input in this run\n";
        return h;
      }
    catch (const std::exception &e)
      {
        throw InputError(prm.file + ": subsection '" + where +
                         "': " + e.what());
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
          {
            unsigned int n_faces = 0;
            for (const auto &b : bodies)
              n_faces +=
                absorbing.add_faces(*b, *line, hx, hy, bc.static_reactions);
            if (n_faces == 0)
              throw InputError(prm.file + ": absorbing boundary '" + bc.name +
                               "' has no segment on the boundary of a body");
            continue;
          }
        if (bc.type == BoundaryParameters::Type::tied)
          {
            // All nodes of all bodies at each point of the line.
            std::map<unsigned int, std::vector<unsigned int>> at_point;
            for (const auto &b : bodies)
              {
                std::vector<std::vector<unsigned int>> at_vertex(
                  b->triangulation.n_vertices());
                for (unsigned int k = 0; k < b->n_nodes; ++k)
                  at_vertex[b->node_vertex[k]].push_back(b->first_node + k);
                for (const auto &seg : line->cells)
                  for (const unsigned int p : seg)
                    if (b->point_vertex[p] !=
                        dealii::numbers::invalid_unsigned_int)
                      for (const unsigned int node :
                           at_vertex[b->point_vertex[p]])
                        at_point[p].push_back(node);
              }
            unsigned int n_tied = 0;
            for (auto &[p, nodes] : at_point)
              {
                std::sort(nodes.begin(), nodes.end());
                nodes.erase(std::unique(nodes.begin(), nodes.end()),
                            nodes.end());
                n_tied += nodes.size() > 1;
                constraints.tie(nodes);
              }
            if (n_tied == 0)
              throw InputError(prm.file + ": tied boundary '" + bc.name +
                               "' has no point shared by two nodes");
            continue;
          }
        for (const auto &b : bodies)
          {
            // Nodes of this body at each vertex.
            std::vector<std::vector<unsigned int>> at_vertex(
              b->triangulation.n_vertices());
            for (unsigned int k = 0; k < b->n_nodes; ++k)
              at_vertex[b->node_vertex[k]].push_back(b->first_node + k);
            for (const auto &seg : line->cells)
              {
                const unsigned int v0 = b->point_vertex[seg[0]];
                const unsigned int v1 = b->point_vertex[seg[1]];
                if (v0 == dealii::numbers::invalid_unsigned_int ||
                    v1 == dealii::numbers::invalid_unsigned_int)
                  continue;
                const auto &p0 = mesh.points[seg[0]], &p1 = mesh.points[seg[1]];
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
                                               ": subsection 'Boundary " +
                                               bc.name + "': " + e.what());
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
  }

  // Contact triangles of the bodies, rigid walls as triangles without
  // degrees of freedom behind their polylines, the law of every pair of
  // owners (bodies, then walls) and the joints.
  void
  Simulation::Impl::build_contact()
  {
    const auto &cp = prm.contact;
    auto       &cs = contact.search();
    cs.set_n_nodes(s.n_nodes());
    // A fracturable body drawn as separate blocks starts as one fragment
    // per block, and the blocks touch each other through contact.
    for (const auto &b : bodies)
      cs.add_body(*b,
                  b->discontinuous ?
                    contact_groups(fragments.cell_fragments(b->index)) :
                    std::vector<unsigned int>(),
                  b->discontinuous);

    // Mean and largest free edge of the bodies' surfaces.
    double       sum = 0, longest = 0;
    unsigned int n = 0;
    for (const auto &t : cs.triangles())
      for (unsigned int e = 0; e < 3; ++e)
        if (t.free_edges & (1u << e))
          {
            const unsigned int a = t.point[e], b = t.point[(e + 1) % 3];
            const double       L = std::hypot(s.X[b] - s.X[a], s.Y[b] - s.Y[a]);
            sum += L;
            longest = std::max(longest, L);
            ++n;
          }
    cs.set_buffer(cp.buffer > 0 ? cp.buffer : n > 0 ? 0.25 * sum / n : 0.);

    const unsigned int       nb = bodies.size();
    std::vector<std::string> names;
    std::vector<double>      E;
    for (const auto &b : bodies)
      {
        names.push_back(b->parameters.name);
        E.push_back(b->parameters.material.youngs_modulus);
      }
    for (unsigned int w = 0; w < cp.walls.size(); ++w)
      {
        const auto &wp = cp.walls[w];
        names.push_back(wp.name);
        E.push_back(wp.youngs_modulus);
        std::vector<std::array<std::array<double, 2>, 2>> segments;
        if (!wp.points.empty())
          for (std::size_t k = 0; k + 1 < wp.points.size(); ++k)
            segments.push_back({{wp.points[k], wp.points[k + 1]}});
        else
          {
            const auto *line = mesh.find_line(wp.name);
            if (!line)
              throw InputError(prm.file + ": rigid wall '" + wp.name +
                               "' has no 'Points' and is not a physical "
                               "line of the mesh " +
                               prm.resolve(prm.scene.mesh_file));
            for (const auto &seg : line->cells)
              segments.push_back({{mesh.points[seg[0]], mesh.points[seg[1]]}});
          }
        check_wall_against_bodies(bodies, s, wp.name, segments, prm.file);
        // Pieces no longer than the largest surface edge keep the grid
        // of the search fine; each piece is the free edge of a triangle
        // reaching into the solid.
        const double                         piece = longest > 0 ? longest : 1.;
        std::vector<ContactSearch::Triangle> tris;
        for (const auto &seg : segments)
          {
            const double dx = seg[1][0] - seg[0][0], dy = seg[1][1] - seg[0][1];
            const double L = std::hypot(dx, dy);
            if (L == 0)
              continue;
            const unsigned int m    = std::ceil(L / piece);
            const double       side = wp.solid_on_right ? 1. : -1.;
            const double       nx = side * dy / L, ny = -side * dx / L;
            const double       depth = 0.5 * std::sqrt(3.) * L / m;
            for (unsigned int k = 0; k < m; ++k)
              {
                const double x0 = seg[0][0] + dx * k / m;
                const double y0 = seg[0][1] + dy * k / m;
                const double x1 = seg[0][0] + dx * (k + 1) / m;
                const double y1 = seg[0][1] + dy * (k + 1) / m;
                const double x2 = 0.5 * (x0 + x1) + depth * nx;
                const double y2 = 0.5 * (y0 + y1) + depth * ny;
                const bool   ccw =
                  (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0) > 0;
                ContactSearch::Triangle t;
                t.owner               = nb + w;
                t.cell                = tris.size();
                t.group               = ContactSearch::group_of(nb + w, 0);
                t.rigid               = true;
                t.free_edges          = 1;
                const unsigned int p0 = cs.add_rigid_point(x0, y0);
                const unsigned int p1 = cs.add_rigid_point(x1, y1);
                t.point               = {
                                {ccw ? p0 : p1, ccw ? p1 : p0, cs.add_rigid_point(x2, y2)}};
                tris.push_back(t);
              }
          }
        cs.add_triangles(tris);
      }

    const unsigned int n_owners = names.size();
    contact.set_n_owners(n_owners);
    for (unsigned int a = 0; a < n_owners; ++a)
      for (unsigned int b = a; b < n_owners; ++b)
        {
          const auto                &lp = cp.law(names[a], names[b]);
          PotentialContactForce::Law law;
          law.penalty            = lp.penalty_factor * std::max(E[a], E[b]);
          law.tan_friction       = std::tan(lp.friction_angle * M_PI / 180);
          law.exponent           = lp.unloading_exponent;
          law.tangential_ratio   = lp.tangential_ratio;
          law.restitution        = lp.restitution;
          law.tangential_damping = lp.tangential_damping_ratio;
          contact.set_law(a, b, law);
        }
    for (const auto &p : cp.pairs)
      for (const auto &nm : {p.first, p.second})
        if (std::find(names.begin(), names.end(), nm) == names.end())
          throw InputError(prm.file + ": contact pair '" + p.first + ":" +
                           p.second + "' names '" + nm +
                           "', which is neither a body nor a rigid wall");

    for (const auto &jp : cp.joints)
      {
        std::set<std::pair<unsigned int, unsigned int>> edges;
        std::vector<unsigned int>                       owners;
        for (const auto &bn : jp.bodies)
          {
            const auto it = std::find(names.begin(), names.begin() + nb, bn);
            if (it == names.begin() + nb)
              throw InputError(prm.file + ": joint '" + jp.name +
                               "' names the body '" + bn +
                               "', which is not in 'Bodies/Names'");
            owners.push_back(it - names.begin());
          }
        if (!jp.line.empty())
          {
            const auto *line = mesh.find_line(jp.line);
            if (!line)
              throw InputError(prm.file + ": joint '" + jp.name +
                               "': 'Line' = " + jp.line +
                               " is not a physical line of the mesh " +
                               prm.resolve(prm.scene.mesh_file));
            std::vector<unsigned int> on_line;
            for (const auto &b : bodies)
              {
                std::vector<std::vector<unsigned int>> at_vertex(
                  b->triangulation.n_vertices());
                for (unsigned int k = 0; k < b->n_nodes; ++k)
                  at_vertex[b->node_vertex[k]].push_back(b->first_node + k);
                bool found = false;
                for (const auto &seg : line->cells)
                  {
                    const unsigned int v0 = b->point_vertex[seg[0]];
                    const unsigned int v1 = b->point_vertex[seg[1]];
                    if (v0 == dealii::numbers::invalid_unsigned_int ||
                        v1 == dealii::numbers::invalid_unsigned_int)
                      continue;
                    found = true;
                    for (const unsigned int a : at_vertex[v0])
                      for (const unsigned int c : at_vertex[v1])
                        edges.insert({a, c});
                  }
                if (found)
                  on_line.push_back(b->index);
              }
            if (owners.empty())
              owners = on_line;
          }
        if (owners.size() != 2 || owners[0] == owners[1])
          throw InputError(
            prm.file + ": joint '" + jp.name +
            "' must lie between two bodies; its line touches " +
            std::to_string(owners.size()) +
            " (a joint inside one body: split the body into two physical "
            "surfaces along the joint line)");
        JointShearLaw law;
        law.tan_peak     = std::tan(jp.peak_friction_angle * M_PI / 180);
        law.tan_residual = std::tan(jp.residual_friction_angle * M_PI / 180);
        law.peak_displacement  = jp.peak_displacement;
        law.tangential_penalty = jp.tangential_penalty;
        law.cohesion           = jp.cohesion;
        law.tensile_strength   = jp.tensile_strength;
        contact.add_joint(jp.name, law, owners[0], owners[1], edges);
      }
  }

  void
  Simulation::Impl::step(const double dt, const bool keep_level)
  {
    integrator.step(s, dt, keep_level);
    // A NaN or Inf stops the run in the step it appears, with the full
    // checks' message (what, which node, where), before the next step's
    // contact search casts the positions to grid cells.
    if (!integrator.state_finite())
      {
        owner->check_health();
        throw RunError(
          "NaN or Inf in the positions at t = " + std::to_string(s.time) +
          " s (step " + std::to_string(s.step) + ")");
      }
    if (interfaces.topology_version() != crack_topology)
      update_crack_surfaces();
  }

  void
  Simulation::Impl::update_crack_surfaces()
  {
    crack_topology = interfaces.topology_version();
    if (!prm.contact.enabled)
      return;
    fragments.update(interfaces);
    // The faces of the interfaces broken since the last call, on both
    // sides: they become contact surfaces, and the cells on either side
    // contact each other once they belong to different fragments.
    const auto &broken = interfaces.broken_interfaces();
    std::vector<std::vector<std::pair<unsigned int, unsigned int>>> faces(
      bodies.size());
    for (; cracks_handed < broken.size(); ++cracks_handed)
      {
        const auto &loc = interfaces.location(broken[cracks_handed]);
        faces[loc.body].emplace_back(loc.cell_a, loc.face_a);
        faces[loc.body].emplace_back(loc.cell_b, loc.face_b);
      }
    for (const auto &b : bodies)
      if (b->discontinuous && !faces[b->index].empty())
        contact.search().open_faces(b->index,
                                    faces[b->index],
                                    contact_groups(
                                      fragments.cell_fragments(b->index)));
    hand_fragments_to_contact();
  }

  void
  Simulation::Impl::hand_fragments_to_contact()
  {
    if (!prm.contact.enabled)
      return;
    fragments.update(interfaces);
    // A fragment's label is its first cell over the scene: it stays with
    // the part that keeps that cell when pieces break off.
    std::vector<std::uint32_t> label(fragments.n_fragments(),
                                     std::numeric_limits<std::uint32_t>::max());
    std::uint32_t              offset = 0;
    for (const auto &b : bodies)
      {
        const auto &cf = fragments.cell_fragments(b->index);
        for (std::uint32_t c = 0; c < cf.size(); ++c)
          label[cf[c]] = std::min(label[cf[c]], offset + c);
        offset += cf.size();
      }
    std::vector<std::uint32_t> node_label(s.n_nodes());
    for (std::size_t i = 0; i < s.n_nodes(); ++i)
      node_label[i] = label[fragments.node_fragment(i)];
    std::vector<bool> supported(s.n_nodes(), false);
    for (const auto &e : constraints.entries())
      supported[e.node] = true;
    std::vector<NodalDamping> dashpots;
    absorbing.nodal_damping(dashpots);
    for (const auto &d : dashpots)
      supported[d.node] = true;
    std::vector<double> cs(s.n_nodes(), 0.), xi(s.n_nodes(), 0.);
    for (const auto &b : bodies)
      for (unsigned int i = b->first_node; i < b->first_node + b->n_nodes; ++i)
        {
          const auto &mat = b->parameters.material;
          cs[i]           = std::sqrt(mat.lame_mu() / mat.density);
          xi[i]           = b->parameters.vibration_damping_ratio;
        }
    free_fragments.set(node_label, supported, s.X, s.Y, cs);
    contact.set_fragments(free_fragments);
    vibration.set_fragments(free_fragments, xi);
    vibration.set_exempt(&contact.impacting_fragments());
  }

  void
  Simulation::Impl::relax()
  {
    const auto &ip   = prm.initial_state;
    double      wmax = 0;
    for (std::size_t i = 0; i < s.n_nodes(); ++i)
      wmax = std::max(wmax,
                      std::hypot(gravity.weight_x()[i], gravity.weight_y()[i]));
    if (wmax == 0)
      return;
    // The model settles under its initial loads: prescribed velocities
    // held at zero and time-dependent loads (an incident wave) at t = 0.
    integrator.local_damping   = ip.relaxation_damping;
    integrator.kinetic_damping = ip.relaxation_method == "kinetic";
    integrator.nodal_damping   = false;
    contact.hold_tangential(true);
    constraints.set_at_rest(true);
    std::vector<double> rx, ry;
    double              rmax       = 0;
    unsigned int        worst      = 0;
    unsigned long       k          = 0;
    const auto          t0         = std::chrono::steady_clock::now();
    auto                last_print = t0;
    bool                printed    = false;
    for (; k < ip.max_relaxation_steps; ++k)
      {
        if (const int sig = stop_signal())
          throw Interrupted(std::string(sig == SIGINT ? "SIGINT" : "SIGTERM") +
                            " during the dynamic relaxation of the initial "
                            "state, at its step " +
                            std::to_string(k));
        s.time = 0;
        step(dt, false);
        if (prm.output.progress && k > 0 && k % 1000 == 0)
          {
            const auto now = std::chrono::steady_clock::now();
            if (std::chrono::duration<double>(now - last_print).count() > 2)
              {
                last_print = now;
                printed    = true;
                std::fprintf(stderr,
                             "\rrelaxation: step %lu of at most %lu, "
                             "unbalanced force %.3g of the largest nodal "
                             "weight (tolerance %.3g)   ",
                             k,
                             static_cast<unsigned long>(
                               ip.max_relaxation_steps),
                             rmax / wmax,
                             ip.relaxation_tolerance);
              }
          }
        if (k % 10 == 0)
          {
            rx = s.fx;
            ry = s.fy;
            constraints.project(rx, ry);
            rmax = 0;
            for (std::size_t i = 0; i < s.n_nodes(); ++i)
              if (const double r = std::hypot(rx[i], ry[i]); r > rmax)
                {
                  rmax  = r;
                  worst = i;
                }
            if (rmax < ip.relaxation_tolerance * wmax)
              break;
          }
      }
    if (printed)
      std::fprintf(stderr, "\n");
    // Not settled: say so. On absorbing boundaries with static reactions
    // the loads then miss what has not reached the boundary yet, and the
    // whole model drifts through the dashpots at (missing load) / (rho c A)
    // (the rock fall scene sank at 1-3 cm/s after 20,000 steps).
    if (k == ip.max_relaxation_steps)
      std::cerr << "fdem: warning: dynamic relaxation stopped after "
                << ip.max_relaxation_steps
                << " steps ('Initial state/Maximum relaxation steps') with an "
                   "unbalanced force of "
                << rmax / wmax
                << " times the largest nodal weight, above 'Relaxation "
                   "tolerance' = "
                << ip.relaxation_tolerance << ", at node " << worst << " ("
                << s.x[worst] << ", " << s.y[worst]
                << "): the initial state is not at rest. Absorbing "
                   "boundaries with static reactions then miss the "
                   "unbalanced load, and the model drifts through their "
                   "dashpots; allow more steps or a larger tolerance\n";
    integrator.local_damping   = 0;
    integrator.kinetic_damping = false;
    integrator.nodal_damping   = true;
    contact.hold_tangential(false);
    constraints.set_at_rest(false);
    std::fill(s.vx.begin(), s.vx.end(), 0.);
    std::fill(s.vy.begin(), s.vy.end(), 0.);
    s.time = 0;
    s.step = 0;
  }

  double
  Simulation::Impl::total_energy(std::vector<EnergyTerm> &terms)
  {
    // Stored energies at the integer level x(n) that pairs with the
    // product-form kinetic energy.
    terms.clear();
    const bool level = integrator.kept_level();
    if (level)
      integrator.swap_level(s);
    for (const auto *c : integrator.contributors)
      c->energy(s, terms);
    if (level)
      integrator.swap_level(s);
    terms.push_back({"boundary work", constraints.work(), EnergyTerm::work});
    double E = integrator.kinetic_energy(s);
    for (const auto &t : terms)
      E += t.kind == EnergyTerm::work ? -t.value : t.value;
    return E;
  }

  Simulation::Simulation(const Parameters &parameters)
      : impl(std::make_unique<Impl>(parameters))
  {
    impl->owner = this;
  }

  Simulation::~Simulation() = default;

  void
  Simulation::initialize()
  {
    auto &m = *impl;
    auto &s = m.s;

    // Stable step from the linearised scene at the reference state.
    // Contacts that form later are not in the power iteration; their
    // contributors give an upper bound that adds to it (Weyl).
    double lambda = m.integrator.max_eigenvalue(s);
    // A power iteration that gives no positive, finite frequency has
    // failed (a sliver element that the finite-difference probe inverts
    // gives NaN forces); the step would be meaningless (it was 5e29 s).
    if (m.continuum.n_cells() > 0 && !(lambda > 0 && std::isfinite(lambda)))
      {
        std::ostringstream msg;
        msg << m.prm.file
            << ": the stable time step cannot be estimated (the power "
               "iteration on the mesh's stiffness gave a largest eigenvalue of "
            << lambda << " 1/s^2). The element with the shortest wave "
            << "transit time is " << thinnest_element(m.bodies, s)
            << ": a sliver element of nearly no area makes the estimate fail; "
               "remesh it";
        throw InputError(msg.str());
      }
    for (const auto *c : m.integrator.contributors)
      lambda += c->eigenvalue_bound(s);
    m.dt_stable = m.integrator.critical_time_step(lambda);
    if (m.prm.time.time_step > 0)
      {
        if (m.prm.time.time_step > m.dt_stable)
          {
            std::ostringstream msg;
            // The limit is shown rounded down to 6 digits, so that the
            // value shown is one that passes.
            const double unit =
              std::pow(10., std::floor(std::log10(m.dt_stable)) - 5);
            const double limit = std::floor(m.dt_stable / unit) * unit;
            char         text[32];
            std::snprintf(text, sizeof(text), "%.6g", limit);
            msg << m.prm.file
                << ": entry 'Time/Time step' = " << m.prm.time.time_step
                << " s is above the stable limit of this scene, " << text
                << " s (largest frequency of the mesh and penalties); "
                   "use at most that, or 0 for the automatic step";
            throw InputError(msg.str());
          }
        m.dt = m.prm.time.time_step;
      }
    else
      m.dt = m.prm.time.safety_factor * m.dt_stable;

    auto forces = [&m](NodalState &st) { m.integrator.compute_forces(st, 0); };

    // Absorbing boundaries with static reactions are held along their
    // normal while the initial state settles (nodes constrained otherwise
    // keep their own constraint).
    const auto                held_nodes = m.absorbing.held_nodes();
    std::vector<unsigned int> held;
    for (const auto &h : held_nodes)
      if (!m.constraints.is_constrained(h.node))
        held.push_back(h.node);
    std::sort(held.begin(), held.end());
    held.erase(std::unique(held.begin(), held.end()), held.end());
    // A corner node of two boundaries gets both normals (it is fixed).
    for (const auto &h : held_nodes)
      if (std::binary_search(held.begin(), held.end(), h.node))
        m.constraints.roller(h.node, h.nx, h.ny);

    if (m.prm.initial_state.static_solve)
      for (const auto &b : m.bodies)
        if (!b->discontinuous)
          {
            // A signal stops the solve at its next Newton iteration.
            const auto checked_forces = [&](NodalState &st) {
              if (const int sig = stop_signal())
                throw Interrupted(
                  std::string(sig == SIGINT ? "SIGINT" : "SIGTERM") +
                  " during the static solve of body '" + b->parameters.name +
                  "'");
              forces(st);
            };
            const auto r =
              solve_geostatic(*b,
                              s,
                              m.constraints,
                              checked_forces,
                              m.prm.initial_state.solver_tolerance);
            if (r.newton_iterations > 0 && !r.solved)
              std::cerr << "fdem: warning: the static solve of body '"
                        << b->parameters.name
                        << "' stopped at a relative residual of " << r.residual
                        << "\n";
          }
    if (m.prm.initial_state.dynamic_relaxation)
      m.relax();

    if (!held.empty())
      {
        // The holds' reactions become constant loads: minus the normal
        // part of the unbalanced force (all of it at a corner held along
        // two normals).
        forces(s);
        std::vector<double> rx(held.size()), ry(held.size());
        for (const auto &e : m.constraints.entries())
          {
            const auto it = std::lower_bound(held.begin(), held.end(), e.node);
            if (it == held.end() || *it != e.node)
              continue;
            const std::size_t k  = it - held.begin();
            const double      fx = s.fx[e.node], fy = s.fy[e.node];
            if (e.kind == 1)
              {
                const double fn = fx * e.nx + fy * e.ny;
                rx[k]           = -fn * e.nx;
                ry[k]           = -fn * e.ny;
              }
            else
              {
                rx[k] = -fx;
                ry[k] = -fy;
              }
          }
        m.constraints.release(held);
        m.absorbing.set_static_loads(held, rx, ry, s);
      }

    for (const auto &b : m.bodies)
      for (unsigned int k = 0; k < b->n_nodes; ++k)
        {
          s.vx[b->first_node + k] = b->parameters.initial_velocity[0];
          s.vy[b->first_node + k] = b->parameters.initial_velocity[1];
        }
    m.x_start = s.x;
    m.y_start = s.y;
    reset_energy_balance();
    m.initialized = true;
  }

  void
  Simulation::reset_energy_balance()
  {
    // A state set by hand has no previous half step to pair with.
    impl->integrator.forget_level();
    std::vector<EnergyTerm> terms;
    impl->energy0      = impl->total_energy(terms);
    impl->energy_scale = 0;
  }

  void
  Simulation::advance(const unsigned long n_steps)
  {
    if (!impl->initialized)
      initialize();
    for (unsigned long k = 0; k < n_steps; ++k)
      impl->step(impl->dt, k + 1 == n_steps);
  }

  double
  Simulation::energy_balance_error()
  {
    std::vector<EnergyTerm> terms;
    return impl->balance_error(terms);
  }

  double
  Simulation::Impl::balance_error(std::vector<EnergyTerm> &terms)
  {
    auto        &m      = *this;
    const double E      = m.total_energy(terms);
    double       scale  = m.integrator.kinetic_energy(m.s);
    double       stored = 0;
    for (const auto &t : terms)
      if (t.kind == EnergyTerm::stored)
        stored += std::abs(t.value);
      else
        scale = std::max(scale, std::abs(t.value));
    scale          = std::max(scale, stored);
    m.energy_scale = std::max(m.energy_scale, scale);
    return m.energy_scale > 0 ? std::abs(E - m.energy0) / m.energy_scale : 0.;
  }

  void
  Simulation::check_health()
  {
    auto       &m  = *impl;
    const auto &s  = m.s;
    const auto &tp = m.prm.time;
    char        when[96];
    std::snprintf(when,
                  sizeof(when),
                  "at t = %.9g s (step %lu, time step %.6g s)",
                  s.time,
                  s.step,
                  m.dt);
    auto where = [&](const double x, const double y) {
      char buf[64];
      std::snprintf(buf, sizeof(buf), "(%.6g, %.6g)", x, y);
      return std::string(buf);
    };
    auto body_name = [&](const unsigned int b) {
      return b < m.bodies.size() ?
               "body '" + m.bodies[b]->parameters.name + "'" :
               std::string("rigid wall ") + std::to_string(b - m.bodies.size());
    };

    // An inverted element comes first: it is the cause of the NaN that
    // its forces give in the same step.
    unsigned int blk = 0, cell = 0;
    const double J = m.continuum.min_jacobian(s, blk, cell);
    if (m.continuum.n_cells() > 0 && J <= 0 && std::isfinite(J))
      {
        const auto &block = m.continuum.blocks()[blk];
        double      cx = 0, cy = 0;
        const auto  npc = block.nodes_per_cell;
        for (unsigned int i = 0; i < npc; ++i)
          {
            cx += s.x[block.nodes[cell * npc + i]] / npc;
            cy += s.y[block.nodes[cell * npc + i]] / npc;
          }
        // Named by its Gmsh element tag (the body orders its cells along
        // a space-filling curve).
        throw RunError(
          "element " +
          std::to_string(m.bodies[block.body]->cell_element_tag[cell]) +
          " of " + body_name(block.body) + " inverted (det F = " +
          std::to_string(J) + ") at " + where(cx, cy) + " " + when +
          ". Likely cause: a prescribed motion or a load that "
          "crushes the element, or a time step too large for "
          "the stiffness (lower 'Time/Time step' or "
          "'Time/Safety factor').");
      }

    for (unsigned int i = 0; i < s.n_nodes(); ++i)
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) ||
          !std::isfinite(s.vx[i]) || !std::isfinite(s.vy[i]) ||
          !std::isfinite(s.fx[i]) || !std::isfinite(s.fy[i]))
        {
          const char *what =
            !std::isfinite(s.fx[i]) || !std::isfinite(s.fy[i]) ? "force" :
            !std::isfinite(s.vx[i]) || !std::isfinite(s.vy[i]) ? "velocity" :
                                                                 "position";
          throw RunError(std::string("NaN or Inf in the ") + what +
                         " of node " + std::to_string(i) + " of " +
                         body_name(s.body[i]) + " (reference position " +
                         where(s.X[i], s.Y[i]) + ") " + when +
                         ". Likely cause: a boundary or seismic expression "
                         "that is not finite (e.g. a division by zero), or "
                         "an instability (time step too large, penalty too "
                         "stiff).");
        }

    if (tp.overlap_limit > 0)
      {
        const auto o = m.contact.largest_overlap();
        m.contact.reset_largest_overlap();
        if (o.a > tp.overlap_limit)
          throw RunError("contact overlap " + std::to_string(o.a) +
                         " (over the limit 'Time/Overlap limit' = " +
                         std::to_string(tp.overlap_limit) + ") between " +
                         body_name(o.owner) + " and " + body_name(o.other) +
                         " at " + where(o.x, o.y) + " " + when +
                         ". Likely cause: a contact penalty too soft for the "
                         "load, or bodies driven into each other by a "
                         "prescribed motion (raise 'Contact/Penalty factor').");
      }

    if (tp.energy_tolerance > 0)
      {
        // The check leaves the scale of the balance as the output sees it.
        const double            scale = m.energy_scale;
        std::vector<EnergyTerm> terms;
        const double            err   = m.balance_error(terms);
        const bool              above = m.energy_scale > m.energy_floor;
        m.energy_scale                = scale;
        terms.insert(terms.begin(),
                     {"kinetic",
                      m.integrator.kinetic_energy(s),
                      EnergyTerm::stored});
        const bool failed = above && !(err <= tp.energy_tolerance);
        // On failure: the terms that changed most since the last check, and
        // the fastest node.
        std::string grew;
        if (failed && m.last_terms.size() == terms.size())
          {
            std::vector<std::pair<double, std::string>> d;
            for (std::size_t k = 0; k < terms.size(); ++k)
              d.push_back({std::abs(terms[k].value - m.last_terms[k].value),
                           terms[k].name});
            std::sort(d.rbegin(), d.rend());
            for (std::size_t k = 0; k < std::min<std::size_t>(3, d.size()); ++k)
              {
                char buf[96];
                std::snprintf(buf,
                              sizeof(buf),
                              "%s%s %.4g J/m",
                              k ? ", " : "",
                              d[k].second.c_str(),
                              d[k].first);
                grew += buf;
              }
            std::size_t fast = 0;
            for (std::size_t i = 0; i < s.n_nodes(); ++i)
              if (std::hypot(s.vx[i], s.vy[i]) >
                  std::hypot(s.vx[fast], s.vy[fast]))
                fast = i;
            char buf[160];
            std::snprintf(buf,
                          sizeof(buf),
                          "; the fastest node, %zu of %s, moves at %.4g m/s "
                          "at (%.6g, %.6g)",
                          fast,
                          body_name(s.body[fast]).c_str(),
                          std::hypot(s.vx[fast], s.vy[fast]),
                          s.x[fast],
                          s.y[fast]);
            grew = " (largest changes since the last check, step " +
                   std::to_string(m.last_check_step) + ": " + grew + buf + ")";
          }
        m.last_terms      = std::move(terms);
        m.last_check_step = s.step;
        if (failed)
          throw RunError("energy balance error " + std::to_string(err) +
                         " over the tolerance 'Time/Energy tolerance' = " +
                         std::to_string(tp.energy_tolerance) + " " + when +
                         grew +
                         ": the total energy grows beyond the work put in. "
                         "Likely cause: a time step too large for the "
                         "penalties (contact, cohesive) or the elements "
                         "(lower 'Time/Safety factor'), or a penalty too "
                         "stiff.");
      }
  }

  RunSummary
  Simulation::run()
  {
    if (!impl->initialized)
      initialize();
    auto       &m   = *impl;
    auto       &s   = m.s;
    const auto &op  = m.prm.output;
    const auto  dir = m.output_directory();
    std::filesystem::create_directories(dir);

    std::vector<const Body *> bodies;
    for (const auto &b : m.bodies)
      bodies.push_back(b.get());
    // A restart continues the files of the checkpoint: rows written after
    // it are cut off, the PVD collections end at its last snapshot.
    auto      &ro      = m.run_output;
    const bool resumed = ro.resumed;
    // A series that is shorter than at the checkpoint, or whose rows up
    // to it differ, belongs to another run (a stale checkpoint beside the
    // files of a later one): refused rather than padded or mixed.
    if (resumed)
      {
        std::istringstream hashes(ro.hashes);
        for (std::size_t k = 0; k < ro.files.size(); ++k)
          {
            const std::string f = dir + "/" + ro.files[k];
            std::string       hash;
            std::getline(hashes, hash);
            if (!std::filesystem::exists(f))
              throw InputError(f + ": missing; a restart continues the "
                                   "files of the run in the checkpoint's "
                                   "folder");
            if (prefix_hash(f, ro.sizes[k]) != hash)
              throw InputError(
                f + ": its first " + std::to_string(ro.sizes[k]) +
                " bytes are not those the checkpoint was written after (the "
                "file is shorter or was changed, e.g. by a later run into "
                "this folder): the checkpoint does not belong to these "
                "files; run the scene again");
          }
        for (std::size_t k = 0; k < ro.files.size(); ++k)
          std::filesystem::resize_file(dir + "/" + ro.files[k], ro.sizes[k]);
      }
    m.in_run = true;
    struct InRun
    {
      bool &flag;
      ~InRun()
      {
        flag = false;
      }
    } in_run{m.in_run};
    SnapshotWriter      snapshots(dir);
    CrackWriter         crack_writer(dir);
    EnergyLog           energy_log(dir + "/energy.csv", resumed);
    FragmentLog         fragment_log(dir + "/fragments.csv", resumed);
    std::vector<double> body_masses;
    std::vector<bool>   fracturable;
    for (unsigned int b = 0; b < m.bodies.size(); ++b)
      {
        body_masses.push_back(lumped_mass(b));
        fracturable.push_back(m.bodies[b]->discontinuous);
      }
    TrajectoryLog            trajectory_log(dir + "/trajectories.csv", resumed);
    double                   moving_kinetic = 0;
    std::vector<std::string> wall_names;
    for (const auto &w : m.prm.contact.walls)
      wall_names.push_back(w.name);
    std::unique_ptr<WallLog> wall_log;
    if (m.prm.contact.enabled && !wall_names.empty())
      wall_log =
        std::make_unique<WallLog>(dir + "/walls.csv", wall_names, resumed);

    const double t_end        = m.prm.time.end_time;
    const auto   max_steps    = m.prm.time.max_steps;
    auto         write_energy = [&]() {
      std::vector<EnergyTerm>                     terms;
      const double                                err = m.balance_error(terms);
      std::vector<std::pair<std::string, double>> series;
      for (const auto *c : m.integrator.contributors)
        c->series(series);
      energy_log.write(
        s.time, s.step, m.integrator.kinetic_energy(s), terms, err, series);
      m.fragments.update(m.interfaces);
      const auto fragments = m.fragments.compute(s);
      // The moving mass of a run-out: the fracturable bodies, if any.
      moving_kinetic = 0;
      bool any       = false;
      for (const auto &f : fragments)
        if (fracturable[f.body])
          {
            moving_kinetic += f.kinetic;
            any = true;
          }
      if (!any)
        moving_kinetic = m.integrator.kinetic_energy(s);
      fragment_log.write(s.time, s.step, fragments, body_masses);
      trajectory_log.write(s.time, fragments, fracturable);
      if (wall_log)
        {
          std::vector<std::array<double, 5>> loads;
          for (unsigned int w = 0; w < wall_names.size(); ++w)
            {
              const auto &l = m.contact.wall_loads()[m.bodies.size() + w];
              loads.push_back(
                {{l.fx, l.fy, l.impulse_x, l.impulse_y, l.energy}});
            }
          wall_log->write(s.time, loads);
        }
    };
    // Series of the contributors that have them (joint slip and stresses)
    // in joints.csv.
    CsvFile series_log;
    auto    write_series = [&]() {
      const auto values = probes();
      if (values.empty())
        return;
      if (!series_log.is_open() && resumed)
        series_log = CsvFile(dir + "/joints.csv", true);
      if (!series_log.is_open())
        {
          series_log         = CsvFile(dir + "/joints.csv", false);
          std::string header = "time";
          for (const auto &v : values)
            header += "," + v.first;
          series_log.write(header + "\n");
        }
      char buf[32];
      std::snprintf(buf, sizeof(buf), "%.9g", s.time);
      std::string row = buf;
      for (const auto &v : values)
        {
          std::snprintf(buf, sizeof(buf), ",%.9g", v.second);
          row += buf;
        }
      series_log.write(row + "\n");
    };
    // Joint points (slip, stresses) beside the snapshots, with their own
    // PVD collection.
    std::vector<std::pair<double, std::string>> joint_records;
    auto                                        write_joints = [&]() {
      if (m.contact.joint_points().empty())
        return;
      const std::string name =
        "joints_" + dealii::Utilities::int_to_string(joint_records.size(), 4) +
        ".vtu";
      write_file_atomically(dir + "/" + name, m.contact.joint_points_vtu(s));
      joint_records.emplace_back(s.time, name);
      write_pvd_atomically(dir + "/joints.pvd", joint_records);
    };
    auto write_snapshot = [&]() {
      m.fragments.update(m.interfaces);
      snapshots.write(
        s, bodies, m.continuum, m.x_start, m.y_start, &m.fragments);
      if (m.interfaces.n_interfaces() > 0)
        crack_writer.write(s, m.interfaces);
      write_joints();
    };
    if (resumed)
      {
        snapshots.restore(ro.snapshots);
        crack_writer.restore(ro.cracks);
        joint_records = ro.joints;
        if (!joint_records.empty())
          write_pvd_atomically(dir + "/joints.pvd", joint_records);
      }
    else
      {
        if (op.write_vtu)
          write_snapshot();
        write_energy();
        write_series();
      }

    // Probes: velocity and acceleration of the nearest nodes at the integer
    // time level t_n between the two half steps kept by the last step,
    // v(t_n) = (v(n-1/2) + v(n+1/2))/2, a(t_n) = (v(n+1/2) - v(n-1/2))/dt.
    CsvFile probes;
    if (!m.probe_nodes.empty() && resumed)
      probes = CsvFile(dir + "/probes.csv", true);
    else if (!m.probe_nodes.empty())
      {
        probes             = CsvFile(dir + "/probes.csv", false);
        std::string header = "time";
        for (const auto &name : m.prm.probes.names)
          header +=
            "," + name + "_vx," + name + "_vy," + name + "_ax," + name + "_ay";
        probes.write(header + "\n");
      }
    auto write_probes = [&]() {
      if (m.probe_nodes.empty() || !m.integrator.has_old_velocities())
        return;
      const auto &ox = m.integrator.old_vx(), &oy = m.integrator.old_vy();
      char        buf[128];
      std::snprintf(buf, sizeof(buf), "%.9g", s.time - m.dt);
      std::string row = buf;
      for (const unsigned int i : m.probe_nodes)
        {
          std::snprintf(buf,
                        sizeof(buf),
                        ",%.9g,%.9g,%.9g,%.9g",
                        0.5 * (ox[i] + s.vx[i]),
                        0.5 * (oy[i] + s.vy[i]),
                        (s.vx[i] - ox[i]) / m.dt,
                        (s.vy[i] - oy[i]) / m.dt);
          row += buf;
        }
      probes.write(row + "\n");
    };

    double        next_vtu   = op.vtu_interval > 0 ? op.vtu_interval : t_end;
    double        next_csv   = op.csv_interval;
    const auto    t0         = std::chrono::steady_clock::now();
    auto          last_print = t0;
    const double  eps        = 1e-9 * m.dt;
    unsigned long n          = 0;
    // The run-out stop: the kinetic energy of the fracturable bodies has
    // fallen below a fraction of its peak (not carried by a checkpoint:
    // a restarted run measures its peak again).
    double peak_kinetic = 0;
    bool   settled      = false;
    if (resumed)
      {
        next_vtu = ro.next_vtu;
        next_csv = ro.next_csv;
        n        = ro.steps;
      }
    const unsigned long n_first = n;
    // Checkpoints: every so many steps or minutes, on a signal, and when
    // the step limit stops the run before its end time.
    const auto &cp              = m.prm.checkpoint;
    auto        last_checkpoint = t0;
    RunSummary  r;
    auto        write_checkpoint = [&]() {
      ro.next_vtu  = next_vtu;
      ro.next_csv  = next_csv;
      ro.steps     = n;
      ro.snapshots = snapshots.written();
      ro.cracks    = crack_writer.written();
      ro.joints    = joint_records;
      r.checkpoint = checkpoint_file();
      save_checkpoint(r.checkpoint);
      last_checkpoint = std::chrono::steady_clock::now();
    };
    while (s.time < t_end - eps && n < max_steps && !settled)
      {
        const double t_next = s.time + m.dt;
        const bool csv_due = op.csv_interval == 0 || t_next >= next_csv - eps ||
                             t_next >= t_end - eps;
        m.step(m.dt, csv_due);
        ++n;
        const bool vtu_due =
          op.write_vtu && (s.time >= next_vtu - eps || s.time >= t_end - eps);
        // The checks run before any output, so that the files hold only
        // states that passed them.
        const bool checked =
          csv_due || vtu_due || n % m.prm.time.check_interval == 0;
        if (checked)
          check_health();
        if (csv_due)
          {
            write_energy();
            write_probes();
            write_series();
            // The run-out is over once the motion has died down.
            peak_kinetic = std::max(peak_kinetic, moving_kinetic);
            settled =
              m.prm.time.stop_kinetic_fraction > 0 &&
              s.time >= m.prm.time.earliest_stop &&
              moving_kinetic < m.prm.time.stop_kinetic_fraction * peak_kinetic;
            while (next_csv <= s.time + eps)
              next_csv += op.csv_interval > 0 ? op.csv_interval : m.dt;
          }
        if (vtu_due || (settled && op.write_vtu))
          {
            write_snapshot();
            while (next_vtu <= s.time + eps)
              next_vtu += op.vtu_interval > 0 ? op.vtu_interval : t_end;
          }
        r.stop_signal = cp.on_signal ? stop_signal() : 0;
        if (r.stop_signal != 0 ||
            (cp.step_interval > 0 && n % cp.step_interval == 0) ||
            (cp.wall_time_interval > 0 && (n & 15) == 0 &&
             std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                           last_checkpoint)
                 .count() >= 60 * cp.wall_time_interval))
          {
            if (!checked)
              check_health();
            write_checkpoint();
            if (r.stop_signal != 0)
              break;
          }
        if (op.progress && (n & 255) == 0)
          {
            const auto now = std::chrono::steady_clock::now();
            if (std::chrono::duration<double>(now - last_print).count() > 2)
              {
                last_print = now;
                const double w =
                  std::chrono::duration<double>(now - t0).count();
                const double sps = (n - n_first) / w;
                const double eta = (t_end - s.time) / m.dt / sps;
                std::fprintf(stderr,
                             "\rt = %.4g / %.4g s, step %lu, %.0f steps/s, "
                             "ETA %.0f s   ",
                             s.time,
                             t_end,
                             s.step,
                             sps,
                             eta);
              }
          }
      }
    if (n >= max_steps && s.time < t_end - eps && r.stop_signal == 0)
      write_checkpoint();
    const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
        .count();
    if (op.progress)
      std::fprintf(stderr, "\n");

    r.steps            = s.step;
    r.time             = s.time;
    r.time_step        = m.dt;
    r.stable_time_step = m.dt_stable;
    r.wall_seconds     = wall;
    r.n_cells          = m.continuum.n_cells();
    r.n_nodes          = s.n_nodes();
    r.ns_per_cell_step =
      n > n_first ? 1e9 * wall / (double(n - n_first) * r.n_cells) : 0;
    r.energy_error = energy_balance_error();
    return r;
  }

  const Parameters &
  Simulation::parameters() const
  {
    return impl->prm;
  }

  NodalState &
  Simulation::state()
  {
    return impl->s;
  }

  double
  Simulation::time_step() const
  {
    return impl->dt;
  }

  double
  Simulation::stable_time_step() const
  {
    return impl->dt_stable;
  }

  std::vector<EnergyTerm>
  Simulation::energy_terms() const
  {
    std::vector<EnergyTerm> terms;
    impl->total_energy(terms);
    return terms;
  }

  std::vector<std::pair<std::string, double>>
  Simulation::probes() const
  {
    std::vector<std::pair<std::string, double>> out;
    for (const auto *c : impl->integrator.contributors)
      c->probes(impl->s, out);
    return out;
  }

  const PotentialContactForce &
  Simulation::contact() const
  {
    return impl->contact;
  }

  double
  Simulation::kinetic_energy() const
  {
    return impl->integrator.kinetic_energy(impl->s);
  }

  unsigned int
  Simulation::n_cells() const
  {
    return impl->continuum.n_cells();
  }

  unsigned int
  Simulation::n_bodies() const
  {
    return impl->bodies.size();
  }

  unsigned int
  Simulation::n_interfaces() const
  {
    return impl->interfaces.n_interfaces();
  }

  double
  Simulation::lumped_mass(const unsigned int b) const
  {
    double      m    = 0;
    const auto &body = *impl->bodies.at(b);
    for (unsigned int k = 0; k < body.n_nodes; ++k)
      m += impl->s.mass[body.first_node + k];
    return m;
  }

  double
  Simulation::body_mass(const unsigned int b) const
  {
    const auto &body = *impl->bodies.at(b);
    double      area = 0;
    for (const auto &cell : body.triangulation.active_cell_iterators())
      area += cell->measure();
    return area * body.parameters.material.density;
  }

  unsigned int
  Simulation::body_index(const std::string &name) const
  {
    for (const auto &b : impl->bodies)
      if (b->parameters.name == name)
        return b->index;
    throw InputError("no body named '" + name + "'");
  }

  unsigned int
  Simulation::nearest_node(const double X, const double Y, const int body) const
  {
    return impl->nearest_node(X, Y, body);
  }

  std::array<double, 4>
  Simulation::stress_near(const double       X,
                          const double       Y,
                          const unsigned int b) const
  {
    return impl->continuum.cell_stress(
      impl->s, b)[nearest_cell(*impl->bodies.at(b), X, Y)];
  }

  std::vector<unsigned int>
  Simulation::cell_nodes_near(const double       X,
                              const double       Y,
                              const unsigned int b) const
  {
    const auto               &body = *impl->bodies.at(b);
    const unsigned int        best = nearest_cell(body, X, Y);
    std::vector<unsigned int> nodes;
    for (const unsigned int k : body.cell_nodes[best])
      nodes.push_back(body.first_node + k);
    return nodes;
  }

  double
  Simulation::min_jacobian() const
  {
    unsigned int b, c;
    return impl->continuum.min_jacobian(impl->s, b, c);
  }

  const CohesiveInterfaces &
  Simulation::cohesive_interfaces() const
  {
    return impl->interfaces;
  }

  const Fragments &
  Simulation::fragments()
  {
    impl->fragments.update(impl->interfaces);
    return impl->fragments;
  }

  std::string
  Simulation::checkpoint_file() const
  {
    return impl->output_directory() + "/checkpoint.h5";
  }

  // The layout of a checkpoint: /scene (the parameters, the folder of the
  // scene file, the mesh hash, sizes), /state (the nodal arrays, time,
  // step), /simulation (time step, energy balance reference, start
  // positions), /output (what run() has written), /constraints and
  // /contributors/<name> (each contributor's save()).
  void
  Simulation::save_checkpoint(const std::string &file)
  {
    auto       &m = *impl;
    const auto &s = m.s;
    auto        f = CheckpointFile::create(file);
    {
      const auto g = f.root().group("scene");
      g.write("format", 1ul);
      g.write("parameters", m.prm.text);
      g.write("scene file", m.prm.file);
      g.write(
        "base directory",
        std::filesystem::absolute(m.prm.base_dir).lexically_normal().string());
      g.write("mesh hash", m.mesh_hash);
      g.write("n_nodes", static_cast<unsigned long>(s.n_nodes()));
      g.write("identity", m.scene_identity());
      std::vector<unsigned int> seeds;
      for (const auto &b : m.prm.bodies)
        seeds.push_back(b.fracture.seed);
      g.write("random seeds", seeds);
    }
    {
      const auto g = f.root().group("state");
      g.write("time", s.time);
      g.write("step", s.step);
      g.write("x", s.x);
      g.write("y", s.y);
      g.write("vx", s.vx);
      g.write("vy", s.vy);
      g.write("fx", s.fx);
      g.write("fy", s.fy);
    }
    {
      const auto g = f.root().group("simulation");
      g.write("time step", m.dt);
      g.write("stable time step", m.dt_stable);
      g.write("energy0", m.energy0);
      g.write("energy scale", m.energy_scale);
      g.write("x_start", m.x_start);
      g.write("y_start", m.y_start);
    }
    {
      // The CSV series are appended row by row and flushed: their sizes
      // now are where a restart continues them.
      auto &ro = m.run_output;
      ro.files.clear();
      ro.sizes.clear();
      ro.hashes.clear();
      if (m.in_run)
        for (const char *name : csv_series)
          {
            const std::string path = m.output_directory() + "/" + name;
            std::error_code   ec;
            const auto        size = std::filesystem::file_size(path, ec);
            if (!ec)
              {
                ro.files.push_back(name);
                ro.sizes.push_back(size);
                ro.hashes += prefix_hash(path, size) + "\n";
              }
          }
      const auto g = f.root().group("output");
      g.write("written by run", static_cast<unsigned long>(m.in_run));
      g.write("next vtu", ro.next_vtu);
      g.write("next csv", ro.next_csv);
      g.write("steps", ro.steps);
      std::string files;
      for (const auto &name : ro.files)
        files += name + "\n";
      g.write("csv files", files);
      g.write("csv sizes", ro.sizes);
      g.write("csv hashes", ro.hashes);
      write_records(g.group("snapshots"), ro.snapshots);
      write_records(g.group("cracks"), ro.cracks);
      write_records(g.group("joints"), ro.joints);
    }
    m.constraints.save(f.root().group("constraints"));
    {
      const auto g = f.root().group("contributors");
      for (const auto *c : m.integrator.contributors)
        c->save(g.group(c->name()));
    }
    f.commit();
  }

  void
  Simulation::load_checkpoint(const std::string &file)
  {
    auto      &m = *impl;
    auto      &s = m.s;
    const auto f = CheckpointFile::open(file);
    {
      const auto    g = f.root().group("scene");
      std::string   hash;
      unsigned long n = 0;
      g.read("mesh hash", hash);
      g.read("n_nodes", n);
      const std::string  mesh = m.prm.resolve(m.prm.scene.mesh_file);
      const std::string &now  = m.mesh_hash;
      if (hash != now)
        throw InputError(
          file + ": the mesh file " + mesh +
          " has changed since the checkpoint was written (hash " + hash +
          ", now " + now + "); a restart needs the mesh of the run");
      if (n != s.n_nodes())
        throw InputError(file + ": the checkpoint has " + std::to_string(n) +
                         " nodes, the scene " + std::to_string(s.n_nodes()));
      // Bodies by name, order, kind and size, and the force contributors:
      // a scene that differs in any of them would read the arrays of
      // another layout.
      std::string identity;
      g.read("identity", identity);
      const std::string here = m.scene_identity();
      if (identity != here)
        throw InputError(file + ": the scene does not match the checkpoint" +
                         first_difference(identity, here) +
                         "; a restart needs the bodies (names, order, kinds) "
                         "and force contributors of the run");
    }
    {
      const auto g = f.root().group("state");
      g.read("time", s.time);
      g.read("step", s.step);
      g.read("x", s.x);
      g.read("y", s.y);
      g.read("vx", s.vx);
      g.read("vy", s.vy);
      g.read("fx", s.fx);
      g.read("fy", s.fy);
    }
    {
      const auto g = f.root().group("simulation");
      g.read("time step", m.dt);
      g.read("stable time step", m.dt_stable);
      g.read("energy0", m.energy0);
      g.read("energy scale", m.energy_scale);
      g.read("x_start", m.x_start);
      g.read("y_start", m.y_start);
    }
    {
      auto      &ro = m.run_output;
      const auto g  = f.root().group("output");
      g.read("written by run", ro.resumed);
      g.read("next vtu", ro.next_vtu);
      g.read("next csv", ro.next_csv);
      g.read("steps", ro.steps);
      std::string files;
      g.read("csv files", files);
      g.read("csv sizes", ro.sizes);
      g.read("csv hashes", ro.hashes);
      ro.files.clear();
      std::istringstream in(files);
      for (std::string name; std::getline(in, name);)
        ro.files.push_back(name);
      if (ro.files.size() != ro.sizes.size())
        throw InputError(file + ": bad list of output files");
      ro.snapshots = read_records(g.group("snapshots"));
      ro.cracks    = read_records(g.group("cracks"));
      ro.joints    = read_records(g.group("joints"));
    }
    m.constraints.load(f.root().group("constraints"));
    const auto g = f.root().group("contributors");
    for (auto *c : m.integrator.contributors)
      {
        if (!g.exists(c->name()))
          throw InputError(file + ": the checkpoint has no state of the " +
                           c->name() + " of this scene (set up differently?)");
        c->load(g.group(c->name()));
      }
    for (const auto *v :
         {&s.x, &s.y, &s.vx, &s.vy, &s.fx, &s.fy, &m.x_start, &m.y_start})
      if (v->size() != s.n_nodes())
        throw InputError(file + ": the nodal arrays of the checkpoint do "
                                "not match the scene");
    // The free surfaces of the cracks come with the contact search's
    // state; fragments follow from the broken interfaces when asked.
    m.crack_topology = m.interfaces.topology_version();
    m.cracks_handed  = m.interfaces.n_broken();
    m.hand_fragments_to_contact();
    m.integrator.forget_level();
    m.initialized = true;
  }
} // namespace fdem
