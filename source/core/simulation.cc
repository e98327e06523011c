#include <deal.II/base/mpi.h>
#include <deal.II/base/multithread_info.h>

#include <fdem/boundary/absorbing_boundary.h>
#include <fdem/boundary/kinematic_constraints.h>
#include <fdem/core/central_difference.h>
#include <fdem/core/simulation.h>
#include <fdem/discrete/cohesive_interfaces.h>
#include <fdem/discrete/fragments.h>
#include <fdem/fe/body.h>
#include <fdem/fe/continuum_forces.h>
#include <fdem/fe/geostatic_solver.h>
#include <fdem/fe/gravity.h>
#include <fdem/io/crack_writer.h>
#include <fdem/io/energy_log.h>
#include <fdem/io/snapshot_writer.h>
#include <fdem/scene/mesh_reader.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>

namespace fdem
{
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
    KinematicConstraints               constraints;
    AbsorbingBoundary                  absorbing;
    CentralDifference                  integrator;
    std::vector<unsigned int>          probe_nodes;

    double              dt           = 0;
    double              dt_stable    = 0;
    double              energy0      = 0;
    double              energy_scale = 0;
    std::vector<double> x_start, y_start;
    bool                initialized = false;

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
    relax();
    double
    total_energy(std::vector<EnergyTerm> &terms);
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
    mesh                        = SceneMesh::read(mesh_file);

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
    build_constraints();
    build_seismic_source();
    if (!absorbing.empty())
      integrator.contributors.push_back(&absorbing);
    integrator.constraints = &constraints;
    integrator.set_up_damping();
    for (const auto &p : prm.probes.points)
      probe_nodes.push_back(nearest_node(p[0], p[1], -1));
  }

  std::shared_ptr<const TimeHistory>
  Simulation::Impl::history(const TimeHistoryParameters &g,
                            const std::string           &where) const
  {
    if (!g.given)
      return nullptr;
    try
      {
        return std::make_shared<const TimeHistory>(
          make_velocity_history(g.spec, prm.base_dir));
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
      constraints.prescribe(nearest_node(p[0], p[1], body), hx, hy);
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
              n_faces += absorbing.add_faces(*b, *line, hx, hy);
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
    integrator.local_damping = ip.relaxation_damping;
    constraints.set_at_rest(true);
    std::vector<double> rx, ry;
    for (unsigned long k = 0; k < ip.max_relaxation_steps; ++k)
      {
        s.time = 0;
        integrator.step(s, dt);
        if (k % 10 == 0)
          {
            rx = s.fx;
            ry = s.fy;
            constraints.project(rx, ry);
            double rmax = 0;
            for (std::size_t i = 0; i < s.n_nodes(); ++i)
              rmax = std::max(rmax, std::hypot(rx[i], ry[i]));
            if (rmax < ip.relaxation_tolerance * wmax)
              break;
          }
      }
    integrator.local_damping = 0;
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
  }

  Simulation::~Simulation() = default;

  void
  Simulation::initialize()
  {
    auto &m = *impl;
    auto &s = m.s;

    // Stable step from the linearised scene at the reference state.
    const double lambda = m.integrator.max_eigenvalue(s);
    m.dt_stable         = m.integrator.critical_time_step(lambda);
    if (m.prm.time.time_step > 0)
      {
        if (m.prm.time.time_step > m.dt_stable)
          {
            std::ostringstream msg;
            msg << m.prm.file
                << ": entry 'Time/Time step' = " << m.prm.time.time_step
                << " s is above the stable limit of this scene, " << m.dt_stable
                << " s (largest frequency of the mesh and penalties); "
                   "use at most that, or 0 for the automatic step";
            throw InputError(msg.str());
          }
        m.dt = m.prm.time.time_step;
      }
    else
      m.dt = m.prm.time.safety_factor * m.dt_stable;

    auto forces = [&m](NodalState &st) { m.integrator.compute_forces(st, 0); };
    if (m.prm.initial_state.static_solve)
      for (const auto &b : m.bodies)
        if (!b->discontinuous)
          {
            const auto r =
              solve_geostatic(*b,
                              s,
                              m.constraints,
                              forces,
                              m.prm.initial_state.solver_tolerance);
            if (r.newton_iterations > 0 && !r.solved)
              std::cerr << "fdem: warning: the static solve of body '"
                        << b->parameters.name
                        << "' stopped at a relative residual of " << r.residual
                        << "\n";
          }
    if (m.prm.initial_state.dynamic_relaxation)
      m.relax();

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
      impl->integrator.step(impl->s, impl->dt, k + 1 == n_steps);
  }

  double
  Simulation::energy_balance_error()
  {
    auto                   &m = *impl;
    std::vector<EnergyTerm> terms;
    const double            E      = m.total_energy(terms);
    double                  scale  = m.integrator.kinetic_energy(m.s);
    double                  stored = 0;
    for (const auto &t : terms)
      if (t.kind == EnergyTerm::stored)
        stored += std::abs(t.value);
      else
        scale = std::max(scale, std::abs(t.value));
    scale          = std::max(scale, stored);
    m.energy_scale = std::max(m.energy_scale, scale);
    return m.energy_scale > 0 ? std::abs(E - m.energy0) / m.energy_scale : 0.;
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
    SnapshotWriter      snapshots(dir);
    CrackWriter         crack_writer(dir);
    EnergyLog           energy_log(dir + "/energy.csv");
    FragmentLog         fragment_log(dir + "/fragments.csv");
    std::vector<double> body_masses;
    for (unsigned int b = 0; b < m.bodies.size(); ++b)
      body_masses.push_back(lumped_mass(b));

    const double t_end        = m.prm.time.end_time;
    const auto   max_steps    = m.prm.time.max_steps;
    auto         write_energy = [&]() {
      std::vector<EnergyTerm> terms;
      m.total_energy(terms);
      const double                                err = energy_balance_error();
      std::vector<std::pair<std::string, double>> series;
      for (const auto *c : m.integrator.contributors)
        c->series(series);
      energy_log.write(
        s.time, s.step, m.integrator.kinetic_energy(s), terms, err, series);
      m.fragments.update(m.interfaces);
      fragment_log.write(s.time, s.step, m.fragments.compute(s), body_masses);
    };
    auto write_snapshot = [&]() {
      m.fragments.update(m.interfaces);
      snapshots.write(
        s, bodies, m.continuum, m.x_start, m.y_start, &m.fragments);
      if (m.interfaces.n_interfaces() > 0)
        crack_writer.write(s, m.interfaces);
    };
    if (op.write_vtu)
      write_snapshot();
    write_energy();

    // Probes: velocity and acceleration of the nearest nodes at the integer
    // time level t_n between the two half steps kept by the last step,
    // v(t_n) = (v(n-1/2) + v(n+1/2))/2, a(t_n) = (v(n+1/2) - v(n-1/2))/dt.
    std::ofstream probes;
    if (!m.probe_nodes.empty())
      {
        probes.open(dir + "/probes.csv");
        if (!probes)
          throw InputError(dir + "/probes.csv: cannot write the probes CSV");
        probes << "time";
        for (const auto &name : m.prm.probes.names)
          probes << "," << name << "_vx," << name << "_vy," << name << "_ax,"
                 << name << "_ay";
        probes << "\n";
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
      probes << row << "\n" << std::flush;
    };

    double        next_vtu   = op.vtu_interval > 0 ? op.vtu_interval : t_end;
    double        next_csv   = op.csv_interval;
    const auto    t0         = std::chrono::steady_clock::now();
    auto          last_print = t0;
    const double  eps        = 1e-9 * m.dt;
    unsigned long n          = 0;
    while (s.time < t_end - eps && n < max_steps)
      {
        const double t_next = s.time + m.dt;
        const bool csv_due = op.csv_interval == 0 || t_next >= next_csv - eps ||
                             t_next >= t_end - eps;
        m.integrator.step(s, m.dt, csv_due);
        ++n;
        if (csv_due)
          {
            write_energy();
            write_probes();
            while (next_csv <= s.time + eps)
              next_csv += op.csv_interval > 0 ? op.csv_interval : m.dt;
          }
        if (op.write_vtu && (s.time >= next_vtu - eps || s.time >= t_end - eps))
          {
            write_snapshot();
            while (next_vtu <= s.time + eps)
              next_vtu += op.vtu_interval > 0 ? op.vtu_interval : t_end;
          }
        if (op.progress && (n & 255) == 0)
          {
            const auto now = std::chrono::steady_clock::now();
            if (std::chrono::duration<double>(now - last_print).count() > 2)
              {
                last_print = now;
                const double w =
                  std::chrono::duration<double>(now - t0).count();
                const double sps = n / w;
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
    const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
        .count();
    if (op.progress)
      std::fprintf(stderr, "\n");

    RunSummary r;
    r.steps            = s.step;
    r.time             = s.time;
    r.time_step        = m.dt;
    r.stable_time_step = m.dt_stable;
    r.wall_seconds     = wall;
    r.n_cells          = m.continuum.n_cells();
    r.n_nodes          = s.n_nodes();
    r.ns_per_cell_step = n > 0 ? 1e9 * wall / (double(n) * r.n_cells) : 0;
    r.energy_error     = energy_balance_error();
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
    const auto  &body   = *impl->bodies.at(b);
    const auto   stress = impl->continuum.cell_stress(impl->s, b);
    unsigned int best   = 0;
    double       d2     = std::numeric_limits<double>::max();
    for (const auto &cell : body.triangulation.active_cell_iterators())
      {
        const double d = cell->center().distance_square(dealii::Point<2>(X, Y));
        if (d < d2)
          {
            d2   = d;
            best = cell->active_cell_index();
          }
      }
    return stress[best];
  }

  std::vector<unsigned int>
  Simulation::cell_nodes_near(const double       X,
                              const double       Y,
                              const unsigned int b) const
  {
    const auto  &body = *impl->bodies.at(b);
    unsigned int best = 0;
    double       d2   = std::numeric_limits<double>::max();
    for (const auto &cell : body.triangulation.active_cell_iterators())
      {
        const double d = cell->center().distance_square(dealii::Point<2>(X, Y));
        if (d < d2)
          {
            d2   = d;
            best = cell->active_cell_index();
          }
      }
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

  struct Session::Impl
  {
    Impl(int &argc, char **&argv)
        : mpi(argc, argv, 1)
    {
    }
    dealii::Utilities::MPI::MPI_InitFinalize mpi;
  };

  Session::Session(int &argc, char **&argv, const unsigned int threads)
      : impl(std::make_unique<Impl>(argc, argv))
  {
    dealii::MultithreadInfo::set_thread_limit(threads);
  }

  Session::~Session() = default;
} // namespace fdem
