#ifndef fdem_discrete_fragment_vibration_damping_h
#define fdem_discrete_fragment_vibration_damping_h

#include <fdem/base/force_contributor.h>
#include <fdem/discrete/free_fragments.h>

#include <vector>

namespace fdem
{
  // Damping of the elastic vibration of free fragments (blocks, boulders,
  // pieces): a mass-proportional dashpot on each node's velocity relative
  // to its fragment's rigid-body motion, f_i = -alpha m_i (v_i - V -
  // omega x r_i), alpha = 2 xi omega_1 with omega_1 = pi c_s / L the
  // fragment's lowest elastic frequency (an estimate from its size L). It
  // keeps the fragment's momentum and angular momentum, so free flight,
  // sliding and rolling are not damped, and it damps the low modes that a
  // stiff penalty contact with friction excites (the flutter that ratchets
  // an elastic block down a slope, doc/contact.md), with a ratio alpha /
  // (2 omega) that falls off for the higher modes. Mass-proportional and
  // explicit, it is stable for alpha dt < 2 whatever the mesh (alpha dt is
  // capped at 1). Supported bodies (the slope, the base) are not damped:
  // their waves are the seismic input. A fragment in the first approach
  // and rebound of an impact is not damped in that time: the restitution
  // coefficient sets its rebound (RigidBodyContactDamping).
  class FragmentVibrationDamping : public ForceContributor
  {
  public:
    // The free fragments (owned by the caller) and each node's damping
    // ratio xi (its body's); a fragment takes the largest of its nodes.
    void
    set_fragments(const FreeFragments &f, const std::vector<double> &xi);
    // Fragments to leave undamped in a step (those in the first approach
    // and rebound of an impact, whose rebound the restitution law sets:
    // damped, the compression mode that pushes a stiff body off would be
    // lost). Read at each step; may be null.
    void
    set_exempt(const std::vector<char> *f)
    {
      exempt = f;
    }

    std::string
    name() const override
    {
      return "vibration damping";
    }
    void
    add_forces(NodalState &s, double dt) override;
    void
    end_step(const NodalState &s) override;
    void
    energy(const NodalState &, std::vector<EnergyTerm> &terms) const override;
    void
    transfer(const CheckpointGroup &g, bool loading) override;

  private:
    const FreeFragments              *fragments = nullptr;
    const std::vector<char>          *exempt    = nullptr;
    std::vector<double>               ratio; // per free fragment
    std::vector<FreeFragments::Rigid> rigid;
    std::vector<char>                 damped; // per fragment, this step
    std::vector<double>               force;  // per free node (x, y)
    std::vector<double>               power;  // per fragment, this step
    double                            power_old = 0, last_dt = 0;
    double                            dissipated = 0;
  };
} // namespace fdem

#endif
