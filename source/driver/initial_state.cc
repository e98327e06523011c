// The initial state of a run: the stable time step, the geostatic state of
// the elastic bodies (static solve), the settling of the blocks (damped
// dynamic relaxation) with the quiet boundaries held, whose reactions then
// become constant loads, and the bodies' initial velocities.
#include <fdem/base/warnings.h>
#include <fdem/driver/geostatic_solver.h>
#include <fdem/driver/set_up_checks.h>

#include "simulation_impl.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <sstream>

namespace fdem
{
  namespace
  {
    // The median over the nodes with m_i > 0 and D_i > 0 of c m_i / D_i
    // (the square of a node's own step for c = 4 and D_i = 2 K_ii + k_i);
    // 0 if there is none.
    double
    median_ratio(const std::vector<double> &m,
                 const std::vector<double> &D,
                 const double               c)
    {
      std::vector<double> r;
      r.reserve(D.size());
      for (std::size_t i = 0; i < D.size(); ++i)
        if (D[i] > 0 && m[i] > 0)
          r.push_back(c * m[i] / D[i]);
      if (r.empty())
        return 0;
      std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
      return r[r.size() / 2];
    }

    // The nodes of the absorbing boundaries with static reactions that no
    // other constraint holds, held along their normal while the initial
    // state settles (a corner node of two boundaries gets both normals: it
    // is fixed).
    std::vector<unsigned int>
    hold_quiet_boundaries(Simulation::Impl &m)
    {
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
      return held;
    }

    // The static solve of each elastic body under its initial loads.
    void
    solve_static(Simulation::Impl &m)
    {
      auto &s      = m.s;
      auto  forces = [&m](NodalState &st) {
        m.integrator.compute_forces(st, 0);
      };
      for (const auto &b : m.bodies)
        if (!b->fracturable)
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
              {
                std::ostringstream msg;
                msg << "the static solve of body '" << b->parameters.name
                    << "' stopped at a relative residual of " << r.residual;
                warn(msg.str());
              }
          }
    }

    // The holds' reactions become constant loads: minus the normal part of
    // the unbalanced force (all of it at a corner held along two normals).
    void
    release_holds(Simulation::Impl &m, const std::vector<unsigned int> &held)
    {
      auto &s = m.s;
      m.integrator.compute_forces(s, 0);
      std::vector<double> rx(held.size()), ry(held.size());
      for (const auto &e : m.constraints.entries())
        {
          const auto it = std::lower_bound(held.begin(), held.end(), e.node);
          if (it == held.end() || *it != e.node)
            continue;
          const std::size_t k  = it - held.begin();
          const double      fx = s.fx[e.node], fy = s.fy[e.node];
          if (e.kind == KinematicConstraints::Entry::normal)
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
    // The largest unbalanced nodal force of the relaxation (the
    // constrained parts projected out) and its node.
    double
    unbalanced_force(Simulation::Impl    &m,
                     std::vector<double> &rx,
                     std::vector<double> &ry,
                     unsigned int        &worst)
    {
      rx = m.s.fx;
      ry = m.s.fy;
      m.constraints.project(rx, ry);
      double rmax = 0;
      for (std::size_t i = 0; i < m.s.n_nodes(); ++i)
        if (const double r = std::hypot(rx[i], ry[i]); r > rmax)
          {
            rmax  = r;
            worst = i;
          }
      return rmax;
    }

    // A relaxation that did not settle. On absorbing boundaries with static
    // reactions the loads then miss what has not reached the boundary yet,
    // and the whole model drifts through the dashpots at (missing load) /
    // (rho c A) (the rock fall scene sank at 1-3 cm/s after 20,000 steps).
    void
    warn_unsettled(const Simulation::Impl &m,
                   const double            unbalanced,
                   const unsigned int      worst)
    {
      std::ostringstream msg;
      msg << "dynamic relaxation stopped after "
          << m.prm.initial_state.max_relaxation_steps
          << " steps ('Initial state/Maximum relaxation steps') with an "
             "unbalanced force of "
          << unbalanced
          << " times the largest nodal weight, above 'Relaxation "
             "tolerance' = "
          << m.prm.initial_state.relaxation_tolerance << ", at node " << worst
          << " (" << m.s.x[worst] << ", " << m.s.y[worst]
          << "): the initial state is not at rest. Absorbing "
             "boundaries with static reactions then miss the "
             "unbalanced load, and the model drifts through their "
             "dashpots; allow more steps or a larger tolerance";
      warn(msg.str());
    }
  } // namespace

  std::vector<double>
  Simulation::Impl::stiffness_bounds() const
  {
    std::vector<double> k(s.n_nodes(), 0.);
    for (const auto *c : integrator.contributors)
      c->add_stiffness_bound(s, k);
    return k;
  }

  // Contacts that form later are not in the power iteration; the
  // contributors' nodal bounds give the largest k_i / m_i that adds to it
  // (Weyl).
  double
  Simulation::Impl::stable_step(double *power)
  {
    double lambda = integrator.max_eigenvalue(s);
    if (power)
      *power = lambda;
    const auto k     = stiffness_bounds();
    double     bound = 0;
    for (std::size_t i = 0; i < std::min(k.size(), s.n_nodes()); ++i)
      if (k[i] > 0)
        bound = std::max(bound, k[i] * s.inv_mass[i]);
    lambda += bound;
    return integrator.critical_time_step(lambda);
  }

  // Stable step from the linearised scene at the reference state, and the
  // step of the run: the user's, refused above the limit, or the safety
  // factor times the limit.
  void
  Simulation::Impl::find_time_step()
  {
    double lambda = 0;
    dt_stable     = stable_step(&lambda);
    // A power iteration that gives no positive, finite frequency has
    // failed (a sliver element that the finite-difference probe inverts
    // gives NaN forces); the step would be meaningless (it was 5e29 s).
    if (continuum.n_cells() > 0 && !(lambda > 0 && std::isfinite(lambda)))
      {
        std::ostringstream msg;
        msg << prm.file
            << ": the stable time step cannot be estimated (the power "
               "iteration on the mesh's stiffness gave a largest eigenvalue of "
            << lambda << " 1/s^2). The element with the shortest wave "
            << "transit time is " << thinnest_element(bodies, s)
            << ": a sliver element of nearly no area makes the estimate fail; "
               "remesh it";
        throw InputError(msg.str());
      }
    scaling.target          = prm.time.mass_scaling_step;
    scaling.physical_stable = dt_stable;
    if (scaling.target > 0 && dt_stable < scaling.target)
      scale_masses_to_step(scaling.target);
    if (prm.time.time_step > 0)
      {
        if (prm.time.time_step > dt_stable)
          {
            std::ostringstream msg;
            // The limit is shown rounded down to 6 digits, so that the
            // value shown is one that passes.
            const double unit =
              std::pow(10., std::floor(std::log10(dt_stable)) - 5);
            const double limit = std::floor(dt_stable / unit) * unit;
            char         text[32];
            std::snprintf(text, sizeof(text), "%.6g", limit);
            msg << prm.file
                << ": entry 'Time/Time step' = " << prm.time.time_step
                << " s is above the stable limit of this scene, " << text
                << " s (largest frequency of the mesh and penalties); "
                   "use at most that, or 0 for the automatic step";
            throw InputError(msg.str());
          }
        dt = prm.time.time_step;
      }
    else
      dt = prm.time.safety_factor * dt_stable;
  }

  // Node i's stiffness for its own step, 2 K_ii + k_i: K_ii from
  // diagonal_stiffness (2 K_ii about its row sum), k_i the contributors'
  // bounds for contacts that may form. Its own step is 2 sqrt(m_i / that).
  std::vector<double>
  Simulation::Impl::nodal_stiffness()
  {
    auto       D = integrator.diagonal_stiffness(s, 16);
    const auto k = stiffness_bounds();
    for (std::size_t i = 0; i < D.size(); ++i)
      D[i] = 2 * D[i] + k[i];
    return D;
  }

  // Selective mass scaling of the run ('Time/Mass scaling step' T). Node
  // i's own frequency is about omega_i^2 = (2 K_ii + k_i) / m_i: K_ii from
  // diagonal_stiffness (2 K_ii about its row sum), k_i the contributors'
  // bounds for contacts that may form (add_stiffness_bound, which the
  // stable step adds too). A node whose own step 2 / omega_i is below T
  // gets the mass (2 K_ii + k_i) T^2 / 4 that brings it to T. The weights
  // were set from the physical masses before (Gravity::set_body), so the
  // added mass is inertia only. The nodal steps only estimate the stable
  // step of the system (the couplings), so the stable step is found again
  // by the power iteration on the scaled masses, and the nodal target
  // raised by the shortfall until it is reached (at most 12 rounds).
  void
  Simulation::Impl::scale_masses_to_step(const double target)
  {
    const auto   D        = nodal_stiffness();
    const auto   physical = s.mass;
    double       nodal    = target;
    double       reached  = dt_stable;
    unsigned int rounds   = 0;
    for (; rounds < 12 && reached < target * (1 - 1e-3); ++rounds)
      {
        for (std::size_t i = 0; i < D.size(); ++i)
          {
            s.mass[i] = physical[i];
            if (D[i] > 0 && physical[i] > 0)
              s.mass[i] = std::max(physical[i], 0.25 * D[i] * nodal * nodal);
            s.inv_mass[i] = 1 / s.mass[i];
          }
        reached = stable_step();
        if (!(reached > 0) || !std::isfinite(reached))
          break;
        nodal *= std::min(2., target / reached);
      }
    scaling.nodes = 0;
    scaling.added.assign(bodies.size(), 0.);
    scaling.mass.assign(bodies.size(), 0.);
    for (const auto &b : bodies)
      for (unsigned int k = 0; k < b->n_nodes; ++k)
        {
          const unsigned int i = b->first_node + k;
          scaling.mass[b->index] += physical[i];
          scaling.added[b->index] += s.mass[i] - physical[i];
          scaling.nodes += s.mass[i] > physical[i];
        }
    std::ostringstream msg;
    msg << prm.file << ": 'Time/Mass scaling step' = " << target << " s";
    bool over = !(reached > 0) || !std::isfinite(reached) ||
                reached < target * (1 - 1e-3);
    if (over)
      msg << " is not reached by mass scaling (the stable step is " << reached
          << " s after " << rounds
          << " rounds: what limits it does not depend on the masses, e.g. "
             "the contact penalty's bound)";
    for (const auto &b : bodies)
      {
        const unsigned int j = b->index;
        if (scaling.mass[j] > 0 &&
            scaling.added[j] > prm.time.mass_scaling_limit * scaling.mass[j])
          {
            msg << (over ? "; " : " ") << "would add " << scaling.added[j]
                << " kg/m to body '" << b->parameters.name << "', "
                << 100 * scaling.added[j] / scaling.mass[j]
                << " % of its mass, above 'Time/Mass scaling limit' = "
                << prm.time.mass_scaling_limit;
            over = true;
          }
      }
    if (over)
      {
        s.mass = physical;
        for (std::size_t i = 0; i < s.n_nodes(); ++i)
          s.inv_mass[i] = 1 / s.mass[i];
        throw InputError(msg.str() +
                         ": use a smaller step, or remesh the small elements");
      }
    dt_stable = reached;
  }

  std::string
  Simulation::mass_scaling_summary() const
  {
    const auto &ms = impl->scaling;
    if (ms.target == 0)
      return "";
    std::ostringstream out;
    if (ms.added.empty())
      {
        out << "mass scaling: not needed, the stable step "
            << ms.physical_stable << " s is at or above the target "
            << ms.target << " s";
        return out.str();
      }
    out << "mass scaling: stable step " << ms.physical_stable << " s -> "
        << impl->dt_stable << " s; " << ms.nodes
        << " nodes heavier, added inertia";
    const char *sep = " ";
    for (const auto &b : impl->bodies)
      if (ms.added[b->index] > 0)
        {
          out << sep << 100 * ms.added[b->index] / ms.mass[b->index]
              << " % of '" << b->parameters.name << "'";
          sep = ", ";
        }
    if (ms.nodes == 0)
      out << " none";
    return out.str();
  }

  void
  Simulation::initialize()
  {
    auto &m = *impl;
    auto &s = m.s;
    m.find_time_step();
    const auto held = hold_quiet_boundaries(m);
    if (m.prm.initial_state.static_solve)
      solve_static(m);
    if (m.prm.initial_state.dynamic_relaxation)
      m.relax();
    if (!held.empty())
      release_holds(m, held);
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

  // Mass scaling of the relaxation. Dynamic relaxation converges in a
  // number of steps that grows with omega_max / omega_min of M^-1 K; with
  // the physical masses the smallest elements (a refined toe, a crack tip)
  // set omega_max and so the step of the whole model, and the settling of
  // the large, slow far field takes as many of those steps. Each node whose
  // own step 2 sqrt(m / (2 K_ii)) (K_ii from diagonal_stiffness) is below
  // the median node's gets the mass that brings it to the median, at most
  // 8 times its own: without the cap the nodes of a body stiffened by its
  // cohesive bonds grow so heavy that the body's own settling on its
  // support becomes the slowest mode (the coarse planar slide of
  // tests/scene/planar_slide_static did not settle in 100,000 steps, 47,180
  // with the physical masses; 42,820 with the cap of 8, 36,740 with 4; the
  // scene's mesh 148,020 and 203,760 steps against 340,000). The step is
  // then the safety factor times the stable step of the scaled system
  // (power iteration and the contributors' bounds), never below the run's.
  double
  Simulation::Impl::scale_masses_for_relaxation()
  {
    const auto D = integrator.diagonal_stiffness(s, 16);
    // (Uncapped, the 10 % and 25 % quantiles settled the planar slide in
    // 150,000 and 140,000 steps, the median in 137,000; the 90 % one had not
    // in 250,000: heavier far-field nodes slow its lowest modes.)
    const double target = median_ratio(s.mass, D, 2);
    if (target == 0)
      return dt;
    for (std::size_t i = 0; i < D.size(); ++i)
      if (D[i] > 0 && 2 * s.mass[i] / D[i] < target)
        {
          s.mass[i]     = std::min(0.5 * D[i] * target, 8 * s.mass[i]);
          s.inv_mass[i] = 1 / s.mass[i];
        }
    const double scaled = prm.time.safety_factor * stable_step();
    return std::isfinite(scaled) ? std::max(dt, scaled) : dt;
  }

  // The relaxation's second stage: once the unbalanced force is below
  // 1e-2 of the largest weight, every node gets the mass that gives it the
  // median node's own step 2 sqrt(m / D) (D = 2 K_ii + k_i, as for the
  // run's mass scaling; from the masses the relaxation started from), at
  // most 8 times that mass: the far field's large nodes become lighter
  // too, and its slow settling modes faster. Not from the start: a slope
  // made lighter than the block on it settled before the block did, the
  // block landed on it and stuck 8.5 mm up-dip of where it started, with
  // a joint shear stress of 51 kPa against 43 (doc/performance.md, issue
  // 18, eighth round). By 1e-2 the surfaces have closed and the held
  // contacts keep them; the state is then that of the first stage's
  // masses throughout (planar slide: block and slope displacements and
  // stresses within 0.1 % of their largest at the 99th percentile;
  // switched at 1e-1 the block's stresses differed by up to 19 %).
  // Returns the step of the new masses (the safety factor times their
  // stable step, contacts as they are now).
  double
  Simulation::Impl::lighten_masses_for_relaxation(
    const std::vector<double> &start_mass,
    const std::vector<double> &start_inv_mass)
  {
    s.mass              = start_mass;
    s.inv_mass          = start_inv_mass;
    const auto   D      = nodal_stiffness();
    const double target = median_ratio(s.mass, D, 4);
    if (target == 0)
      return 0;
    for (std::size_t i = 0; i < D.size(); ++i)
      if (D[i] > 0 && s.mass[i] > 0)
        {
          s.mass[i]     = std::min(0.25 * D[i] * target, 8 * s.mass[i]);
          s.inv_mass[i] = 1 / s.mass[i];
        }
    return prm.time.safety_factor * stable_step();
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
    contact.settling(true);
    constraints.set_at_rest(true);
    // The static state does not depend on the masses: the relaxation runs
    // on fictitious ones (the physical ones are restored after it), and
    // its step with them.
    const auto mass = s.mass, inv_mass = s.inv_mass;
    double     dt_relax = ip.mass_scaling ? scale_masses_for_relaxation() : dt;
    // The second stage's level (lighten_masses_for_relaxation()), whether
    // it was tried, whether its masses are on and from which step.
    const double        far_field_stage = 1e-2;
    bool                tried = false, lighter = false;
    unsigned long       lighter_from = 0;
    std::vector<double> rx, ry;
    double              rmax       = 0;
    unsigned int        worst      = 0;
    unsigned long       k          = 0;
    const auto          t0         = std::chrono::steady_clock::now();
    auto                last_print = t0;
    bool                printed    = false;
    relaxation_history.clear();
    for (; k < ip.max_relaxation_steps; ++k)
      {
        if (const int sig = stop_signal())
          throw Interrupted(std::string(sig == SIGINT ? "SIGINT" : "SIGTERM") +
                            " during the dynamic relaxation of the initial "
                            "state, at its step " +
                            std::to_string(k));
        s.time = 0;
        step(dt_relax, false);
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
            rmax               = unbalanced_force(*this, rx, ry, worst);
            const bool settled = rmax < ip.relaxation_tolerance * wmax;
            if (k % 100 == 0 || settled)
              relaxation_history.push_back({{double(k),
                                             rmax / wmax,
                                             integrator.kinetic_energy(s),
                                             lighter ? 2. : 1.}});
            if (settled)
              break;
            if (ip.mass_scaling && !tried && rmax < far_field_stage * wmax)
              {
                tried                  = true;
                const auto   stage_one = s.mass, stage_one_inv = s.inv_mass;
                const double step_two =
                  lighten_masses_for_relaxation(mass, inv_mass);
                std::fill(s.vx.begin(), s.vx.end(), 0.);
                std::fill(s.vy.begin(), s.vy.end(), 0.);
                if (std::isfinite(step_two) && step_two > 0)
                  {
                    dt_relax     = step_two;
                    lighter      = true;
                    lighter_from = k;
                  }
                else
                  {
                    s.mass     = stage_one;
                    s.inv_mass = stage_one_inv;
                  }
              }
          }
      }
    if (printed)
      {
        if (lighter)
          std::fprintf(stderr,
                       "\nrelaxation: %lu steps on fictitious masses, the "
                       "far field lighter from step %lu on (steps of %.3g "
                       "s)\n",
                       k,
                       lighter_from,
                       dt_relax);
        else
          std::fprintf(stderr,
                       "\nrelaxation: %lu steps of %.3g s (%s masses)\n",
                       k,
                       dt_relax,
                       ip.mass_scaling ? "fictitious" : "physical");
      }
    if (k == ip.max_relaxation_steps)
      warn_unsettled(*this, rmax / wmax, worst);
    s.mass                     = mass;
    s.inv_mass                 = inv_mass;
    integrator.local_damping   = 0;
    integrator.kinetic_damping = false;
    integrator.nodal_damping   = true;
    contact.settling(false);
    constraints.set_at_rest(false);
    std::fill(s.vx.begin(), s.vx.end(), 0.);
    std::fill(s.vy.begin(), s.vy.end(), 0.);
    s.time = 0;
    s.step = 0;
  }

} // namespace fdem
