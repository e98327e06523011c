#include <fdem/base/checkpoint_transfer.h>
#include <fdem/base/parallel.h>
#include <fdem/discrete/fragment_vibration_damping.h>

#include <algorithm>

namespace fdem
{
  void
  FragmentVibrationDamping::set_fragments(const FreeFragments       &f,
                                          const std::vector<double> &xi)
  {
    fragments = &f;
    ratio.assign(f.n_free(), 0.);
    for (unsigned int g = 0; g < f.n_free(); ++g)
      for (unsigned int k = f.begin(g); k < f.end(g); ++k)
        ratio[g] = std::max(ratio[g], xi[f.nodes()[k]]);
    force.assign(2 * f.nodes().size(), 0.);
  }

  void
  FragmentVibrationDamping::add_forces(NodalState &s, const double dt)
  {
    power_old = 0;
    last_dt   = dt;
    std::fill(force.begin(), force.end(), 0.);
    if (!fragments || fragments->n_free() == 0 || !(dt > 0))
      return;
    fragments->rigid_states(s, {}, rigid);
    const auto        &nodes = fragments->nodes();
    const unsigned int nf    = fragments->n_free();
    damped.assign(nf, 0);
    // Fragments share no nodes: on the threads, fragment by fragment.
    parallel::for_range(
      nf,
      [&](const std::size_t f0, const std::size_t f1) {
        for (std::size_t f = f0; f < f1; ++f)
          {
            const double alpha =
              std::min(2 * ratio[f] * fragments->lowest_frequency(f), 1 / dt);
            if (!(alpha > 0) || (exempt && f < exempt->size() && (*exempt)[f]))
              continue;
            damped[f]     = 1;
            const auto &r = rigid[f];
            for (unsigned int k = fragments->begin(f); k < fragments->end(f);
                 ++k)
              {
                const unsigned int i  = nodes[k];
                const double       ux = r.vx - r.omega * (s.y[i] - r.y);
                const double       uy = r.vy + r.omega * (s.x[i] - r.x);
                const double       gx = -alpha * s.mass[i] * (s.vx[i] - ux);
                const double       gy = -alpha * s.mass[i] * (s.vy[i] - uy);
                s.fx[i] += gx;
                s.fy[i] += gy;
                force[2 * k]     = gx;
                force[2 * k + 1] = gy;
              }
          }
      },
      FreeFragments::fragments_per_chunk);
    // The power summed node by node in fragment order, as one loop would.
    for (unsigned int f = 0; f < nf; ++f)
      if (damped[f])
        for (unsigned int k = fragments->begin(f); k < fragments->end(f); ++k)
          {
            const unsigned int i = nodes[k];
            power_old += force[2 * k] * s.vx[i] + force[2 * k + 1] * s.vy[i];
          }
  }

  void
  FragmentVibrationDamping::end_step(const NodalState &s)
  {
    if (!fragments || fragments->n_free() == 0)
      return;
    // The work with the mean of the old and new half-step velocities.
    const auto &nodes     = fragments->nodes();
    double      power_new = 0;
    for (std::size_t k = 0; k < nodes.size(); ++k)
      power_new +=
        force[2 * k] * s.vx[nodes[k]] + force[2 * k + 1] * s.vy[nodes[k]];
    dissipated -= 0.5 * (power_old + power_new) * last_dt;
  }

  void
  FragmentVibrationDamping::energy(const NodalState &,
                                   std::vector<EnergyTerm> &terms) const
  {
    terms.push_back({"vibration damping", dissipated, EnergyTerm::dissipated});
  }

  void
  FragmentVibrationDamping::transfer(const CheckpointGroup &g,
                                     const bool             loading)
  {
    fdem::transfer(g, loading, "dissipated", dissipated);
  }
} // namespace fdem
