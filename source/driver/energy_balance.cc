// The energy balance of a run (doc/architecture.md, "Energy at integer
// levels"): kinetic + stored + dissipated - work, and its relative error
// against the reference taken after the initial state.
#include "simulation_impl.h"

#include <cmath>

namespace fdem
{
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

  void
  Simulation::reset_energy_balance()
  {
    // A state set by hand has no previous half step to pair with.
    impl->integrator.forget_level();
    std::vector<EnergyTerm> terms;
    impl->energy0      = impl->total_energy(terms);
    impl->energy_scale = 0;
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

} // namespace fdem
