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
    power_old             = 0;
    last_dt               = dt;
    const unsigned int nf = fragments ? fragments->n_free() : 0;
    damped.assign(nf, 0);
    if (nf == 0 || !(dt > 0))
      return;
    fragments->rigid_states(s, {}, rigid);
    const auto &nodes = fragments->nodes();
    power.assign(nf, 0.);
    // Fragments share no nodes: on the threads, fragment by fragment, each
    // fragment's power summed in its node order as its forces are made
    // (a second pass over the nodes did it in one sum), and the fragments'
    // added in their order: the same for any thread count. The forces of
    // the fragments not damped are not kept: end_step() passes over them.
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
            double      p = 0;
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
                p += gx * s.vx[i] + gy * s.vy[i];
              }
            power[f] = p;
          }
      },
      FreeFragments::fragments_per_chunk);
    for (unsigned int f = 0; f < nf; ++f)
      power_old += power[f];
  }

  void
  FragmentVibrationDamping::end_step(const NodalState &s)
  {
    if (!fragments || fragments->n_free() == 0)
      return;
    // The work with the mean of the old and new half-step velocities (the
    // fragments damped in the step, each summed in its node order).
    const auto &nodes     = fragments->nodes();
    double      power_new = 0;
    for (unsigned int f = 0; f < damped.size(); ++f)
      if (damped[f])
        {
          double p = 0;
          for (unsigned int k = fragments->begin(f); k < fragments->end(f); ++k)
            p +=
              force[2 * k] * s.vx[nodes[k]] + force[2 * k + 1] * s.vy[nodes[k]];
          power_new += p;
        }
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
