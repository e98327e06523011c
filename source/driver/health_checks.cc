// The blow-up checks of the run loop (doc/robustness.md): an inverted
// element, NaN or Inf in the state, a contact overlap beyond the limit,
// energy growing beyond the work put in. Each throws RunError with what,
// where, when and the likely cause.
#include "simulation_impl.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fdem
{
  namespace
  {
    std::string
    where(const double x, const double y)
    {
      char buf[64];
      std::snprintf(buf, sizeof(buf), "(%.6g, %.6g)", x, y);
      return std::string(buf);
    }
  } // namespace

  std::string
  Simulation::Impl::body_name(const unsigned int b) const
  {
    return b < bodies.size() ?
             "body '" + bodies[b]->parameters.name + "'" :
             std::string("rigid wall ") + std::to_string(b - bodies.size());
  }

  void
  Simulation::check_health()
  {
    auto       &m = *impl;
    const auto &s = m.s;
    char        when[96];
    std::snprintf(when,
                  sizeof(when),
                  "at t = %.9g s (step %lu, time step %.6g s)",
                  s.time,
                  s.step,
                  m.dt);
    // An inverted element comes first: it is the cause of the NaN that
    // its forces give in the same step.
    m.check_inverted_elements(when);
    m.check_finite(when);
    if (m.prm.time.overlap_limit > 0)
      m.check_overlap(when);
    if (m.prm.time.energy_tolerance > 0)
      m.check_energy(when);
  }

  void
  Simulation::Impl::check_inverted_elements(const std::string &when) const
  {
    unsigned int blk = 0, cell = 0;
    const double J = continuum.min_jacobian(s, blk, cell);
    if (continuum.n_cells() > 0 && J <= 0 && std::isfinite(J))
      {
        const auto &block = continuum.blocks()[blk];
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
          std::to_string(bodies[block.body]->cell_element_tag[cell]) + " of " +
          body_name(block.body) + " inverted (det F = " + std::to_string(J) +
          ") at " + where(cx, cy) + " " + when +
          ". Likely cause: a prescribed motion or a load that "
          "crushes the element, or a time step too large for "
          "the stiffness (lower 'Time/Time step' or "
          "'Time/Safety factor').");
      }
  }

  void
  Simulation::Impl::check_finite(const std::string &when) const
  {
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
  }

  void
  Simulation::Impl::check_overlap(const std::string &when)
  {
    const auto &tp = prm.time;
    const auto  o  = contact.largest_overlap();
    contact.reset_largest_overlap();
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

  // The check leaves the scale of the balance as the output sees it. On
  // failure it names the terms that changed most since the last check, and
  // the fastest node.
  void
  Simulation::Impl::check_energy(const std::string &when)
  {
    const auto             &tp    = prm.time;
    const double            scale = energy_scale;
    std::vector<EnergyTerm> terms;
    const double            err   = balance_error(terms);
    const bool              above = energy_scale > energy_floor;
    energy_scale                  = scale;
    terms.insert(terms.begin(),
                 {"kinetic", integrator.kinetic_energy(s), EnergyTerm::stored});
    const bool  failed = above && !(err <= tp.energy_tolerance);
    std::string grew;
    if (failed && last_terms.size() == terms.size())
      {
        std::vector<std::pair<double, std::string>> d;
        for (std::size_t k = 0; k < terms.size(); ++k)
          d.push_back(
            {std::abs(terms[k].value - last_terms[k].value), terms[k].name});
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
          if (std::hypot(s.vx[i], s.vy[i]) > std::hypot(s.vx[fast], s.vy[fast]))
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
               std::to_string(last_check_step) + ": " + grew + buf + ")";
      }
    last_terms      = std::move(terms);
    last_check_step = s.step;
    if (failed)
      throw RunError("energy balance error " + std::to_string(err) +
                     " over the tolerance 'Time/Energy tolerance' = " +
                     std::to_string(tp.energy_tolerance) + " " + when + grew +
                     ": the total energy grows beyond the work put in. "
                     "Likely cause: a time step too large for the "
                     "penalties (contact, cohesive) or the elements "
                     "(lower 'Time/Safety factor'), or a penalty too "
                     "stiff.");
  }
} // namespace fdem
