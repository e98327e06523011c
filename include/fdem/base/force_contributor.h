#ifndef fdem_base_force_contributor_h
#define fdem_base_force_contributor_h

#include <fdem/base/nodal_state.h>

#include <string>
#include <utility>
#include <vector>

namespace fdem
{
  class CheckpointGroup;

  // One line of the energy balance: its name (a CSV column), its value [J/m]
  // and what kind of term it is. The balance is
  //   kinetic + sum(stored) + sum(dissipated) - sum(work) = constant.
  struct EnergyTerm
  {
    enum Kind
    {
      stored,
      dissipated,
      work
    };
    std::string name;
    double      value;
    Kind        kind;
  };

  // A viscous damping matrix lumped to one node: the damping force on it is
  // -C v with the symmetric C = [cxx cxy; cxy cyy] [N s/m per m thickness].
  struct NodalDamping
  {
    unsigned int node;
    double       cxx, cxy, cyy;
  };

  // Every physical effect (elasticity of the continuum, cohesive interfaces,
  // gravity, contact, absorbing boundaries, ...) is a force contributor. The
  // integrator only sums contributors; it knows nothing of cracks or contact.
  class ForceContributor
  {
  public:
    virtual ~ForceContributor() = default;

    // A short name, used in messages and timings.
    virtual std::string
    name() const = 0;

    // Adds this effect's forces at the current positions (and half-step
    // velocities) to s.fx, s.fy. The time step is passed for effects that
    // integrate a dissipation rate.
    virtual void
    add_forces(NodalState &s, double dt) = 0;

    // A load that does not depend on the state (gravity's weights), as
    // two arrays of one entry per node, or false. The integrator then
    // starts each step's sum of the forces from it, in the pass that would
    // zero them, and does not call add_forces(): one pass over the nodes
    // fewer per step. Its forces come first in the sum, whatever the
    // contributor's place in the list.
    virtual bool
    constant_load(const std::vector<double> *& /*fx*/,
                  const std::vector<double> *& /*fy*/) const
    {
      return false;
    }
    // Called once after the positions have been advanced to t + dt: update
    // histories (damage, slip, contact lists).
    virtual void
    end_step(const NodalState &)
    {
    }

    // Appends this contributor's terms of the energy balance at state s.
    virtual void
    energy(const NodalState &, std::vector<EnergyTerm> &) const
    {
    }

    // Viscous damping this effect lumps to nodes. The integrator treats it
    // implicitly in v(n+1/2) (see CentralDifference), so it does not lower
    // the stable step; it is not part of add_forces(). Collected once at
    // set-up by CentralDifference::set_up_damping().
    virtual void
    nodal_damping(std::vector<NodalDamping> &) const
    {
    }

    // The integrator reports here the energy [J/m] that this effect's nodal
    // damping dissipated over one step, C v_mid . v_mid dt with v_mid the
    // mean of the two half-step velocities.
    virtual void
    add_damping_dissipation(double)
    {
    }

    // Appends other scalar time series of this effect (name, value) for
    // the CSV beside the energies: crack length, number of contacts, ...
    virtual void
    series(std::vector<std::pair<std::string, double>> &) const
    {
    }

    // Fraction of critical damping this effect adds at the highest
    // frequency omega [rad/s] of the mesh (for the stable time step of a
    // damped central difference scheme). Zero for undamped effects.
    virtual double
    damping_ratio_at(double /*omega*/) const
    {
      return 0.;
    }

    // Upper estimates [N/m] of the nodal stiffness that this effect can add
    // in configurations not present at state s (contacts that form later),
    // added to k (resized to this effect's node count if shorter). The
    // stable step adds the largest k_i / m_i to the power iteration's
    // eigenvalue of M^-1 K (Weyl's inequality: the largest eigenvalue of a
    // sum of symmetric stiffnesses is at most the sum of the largest ones);
    // the selective mass scaling weighs each node by them.
    virtual void
    add_stiffness_bound(const NodalState &, std::vector<double> &) const
    {
    }

    // Appends the named values of this effect's joints (slip, stresses of
    // each joint), a column each of joints.csv (Simulation::joint_values()).
    // Not the 'Probes' points of a scene (their velocities go to
    // probes.csv) nor series() (columns of energy.csv).
    virtual void
    joint_values(const NodalState &,
                 std::vector<std::pair<std::string, double>> &) const
    {
    }

    // Checkpoints (base/checkpoint_transfer.h): writes the state that this
    // effect carries from step to step (damage, contact histories,
    // dissipated energies) into its own group when saving, and reads it
    // back into a contributor set up from the same scene when loading, so
    // that the run continues as if it had not stopped. One function for
    // both ways, so that every name is listed once; saving only reads the
    // members. A restart does not run the initial state
    // (Simulation::initialize()), so what that leaves here is state too.
    // The default: no state.
    virtual void
    transfer(const CheckpointGroup &, bool /*loading*/)
    {
    }
  };
} // namespace fdem

#endif
