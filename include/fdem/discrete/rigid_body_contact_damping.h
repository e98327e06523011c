#ifndef fdem_discrete_rigid_body_contact_damping_h
#define fdem_discrete_rigid_body_contact_damping_h

#include <fdem/base/flat_map.h>
#include <fdem/base/nodal_state.h>
#include <fdem/base/paged_vector.h>
#include <fdem/discrete/free_fragments.h>

#include <cstdint>
#include <utility>
#include <vector>

namespace fdem
{
  class CheckpointGroup;

  // Dissipation of contacts in the rigid-body motion of the fragments they
  // join (doc/contact.md, "Restitution and contact damping"). A penalty
  // contact between deformable bodies stores only part of an impact's
  // energy in its spring (at p = E most of it goes into the bodies and comes
  // back as rebound and vibration), so a law on the contact spring alone
  // (Lisjak & Grasselli 2010) cannot set the rebound of the bodies; and the
  // bodies' rigid modes on their contact springs (bounce, shear, rocking)
  // are undamped, which lets Coulomb friction ratchet a block down a slope.
  // Two effects act on the relative motion of the fragments as rigid
  // bodies at each contact (a free fragment's velocity field V + omega x r;
  // a supported body, one with a boundary condition, moves with its local
  // velocity at the contact and takes the reaction at its nodes there, with
  // their mass; a rigid wall moves as prescribed and takes no reaction):
  //
  //  - restitution (Newton's law, e.g. Goldsmith 1960): in each approach and
  //    rebound cycle of a pair of fragments, the rebound rate of the pair
  //    (the normal-force weighted relative normal velocity at its contacts)
  //    is held at e times the largest approach rate of the cycle by a brake
  //    that cancels at most the contact's own push; the bounce of a resting
  //    block decays by e per cycle, and nothing holds bodies that separate
  //    for another reason (a support accelerating away faster than g);
  //  - a tangential dashpot per contact, a fraction xi of the critical
  //    damping of the pair's tangential rigid mode on its stick springs,
  //    within the Coulomb (or joint) cap, so that it damps stick vibration
  //    and adds nothing to sliding friction (Cundall & Strack 1979 damp
  //    contacts likewise, on the relative velocity of rigid particles).
  //
  // Both are explicit in the rigid modes of the pair; the damping ratio is
  // lowered where the pair's mode would otherwise limit the step (damped
  // central difference: omega dt <= 2 (sqrt(1 + xi^2) - xi)), so they never
  // lower the stable step. The work they do is computed exactly from the
  // rigid modes with the mean of the old and new half-step velocities.
  class RigidBodyContactDamping
  {
  public:
    // The free fragments (owned by the caller, updated when fragments
    // break apart; call again then).
    void
    set_fragments(const FreeFragments &f);

    bool
    enabled() const
    {
      return fragments != nullptr && fragments->n_free() > 0;
    }

    // Per free fragment: whether it is in the first approach and rebound
    // of an impact at this step.
    const std::vector<char> &
    impacting_fragments() const
    {
      return impacting;
    }

    // One active contact of the step, on its contactor side c and target
    // side t: owners of the two sides' first nodes (node index; >= n_nodes
    // for a wall), the force-weighted point, the unit normal n of the force
    // on c and the tangent, the normal force magnitude (on c along n), the
    // tangential force T along t on c and its cap, the stick stiffness, the
    // local velocities of the two sides at the point (old half-step), and
    // the law's restitution and tangential damping ratio.
    struct Contact
    {
      unsigned int node_c, node_t;
      unsigned int owner_c, owner_t;
      double       P[2], n[2], t[2];
      double       N, T, Tmax, kt;
      double       vc[2], vt[2];
      double       restitution, tangential_ratio;
      // The forces this adds on c at P (normal brake, tangential dashpot),
      // filled by add_forces(); the opposite acts on t.
      double brake = 0, dashpot = 0;
      // The contact's levers levers[lever_begin] ... levers[lever_end - 1]
      // (the caller's list, valid through add_forces()): (node, c) with the
      // velocity at P of side c minus that of side t the sum of c v(node),
      // and a force g on c at P (-g on t) the nodal forces c g.
      const std::pair<unsigned int, double> *levers      = nullptr;
      unsigned int                           lever_begin = 0, lever_end = 0;
    };

    // Adds the forces of the step for `contacts` (the active contacts, in
    // a fixed order; the caller's records, whose brake and dashpot this
    // fills) to s.fx, s.fy.
    void
    add_forces(NodalState                   &s,
               double                        dt,
               const std::vector<Contact *> &contacts);

    // The work of the forces of the step (exact, from the rigid modes).
    void
    end_step(const NodalState &s);

    // Dissipated by the restitution brake and by the tangential dashpots;
    // the work the supports did through them [J/m].
    double dissipated_restitution = 0, dissipated_dashpot = 0, support_work = 0;

    void
    transfer(const CheckpointGroup &g, bool loading);

  private:
    // Force and torque of the step on each free fragment, per mechanism
    // (0: restitution brake, 1: tangential dashpot).
    struct Load
    {
      double F[2][2] = {{0, 0}, {0, 0}}, tau[2] = {0, 0};
    };
    // Velocity of side `node` at P: rigid for a free fragment, else the
    // local velocity given.
    void
    velocity_at(unsigned int  node,
                const double *P,
                const double *local,
                double       *v) const;

    const FreeFragments              *fragments = nullptr;
    std::vector<FreeFragments::Rigid> rigid, now;
    std::vector<Load>                 loads;
    std::vector<char>                 loaded, impacting;

    // Per pair of fragments (labels, the lower first) in contact: the
    // largest approach rate of the current cycle, and whether the cycle is
    // in its rebound.
    struct Cycle
    {
      double        approach  = 0;
      bool          rebound   = false;
      bool          seen      = false;
      unsigned long last_step = 0;
      bool          capped    = false; // the rebound reached its cap
      bool          first     = true;  // the first cycle of an event
      // The pass of add_forces() that last listed the pair, and its index
      // in that pass's list of pairs (not checkpointed: valid only within
      // one pass).
      unsigned long pass = 0;
      unsigned int  pair = 0;
    };
    // Steps out of contact after which a pair's cycle is forgotten.
    static constexpr unsigned long forget_after = 100000;
    // The cycles, in pages that never move (a pair's record points to its
    // cycle), and per pair key its cycle's index.
    PagedVector<Cycle>    cycles;
    FlatMap<unsigned int> cycle_of;
    unsigned long         pass = 0;

    // The pairs of a step: sums over their contacts.
    struct Pair
    {
      std::uint64_t key;
      Cycle        *cycle = nullptr;
      double        N = 0, Nw = 0;
      // Per side (0, 1 in the key's order): the fragment, sum N n and
      // sum N r x n.
      int    f[2]     = {-1, -1};
      double Nn[2][2] = {{0, 0}, {0, 0}}, Nrn[2] = {0, 0};
      double Kt = 0;
      double e = 1, xi = 0;
      double Ndw = 0; // sum N dw/dt, the predicted change of the rate
      // Its supported bodies' nodes: their inverse mass for the brake's
      // impulse and their largest dashpot rate sum |c| kt / m.
      double support_inv_m = 0, support_rate = 0;
    };
    // Buffers of add_forces(), kept so that a step allocates nothing.
    std::vector<Pair>   pairs;
    std::vector<int>    contact_pair;
    std::vector<char>   contact_supported; // a side is a supported body
    std::vector<double> wn, wt, brake, dash_beta;

    // The work of the step: dissipation estimates against walls.
    double last_dt = 0, step_support_work[2] = {0, 0};

    // Supported bodies' nodes at the step's contacts: the reaction forces
    // of the step on them per mechanism and their old velocity, for the
    // work; slot of a node in `support` (-1: none).
    struct SupportNode
    {
      unsigned int node;
      double       F[2][2] = {{0, 0}, {0, 0}};
      double       vx = 0, vy = 0;
      double       ax = 0, ay = 0, rate = 0; // per pair, scratch
      int          mark = -1;                // the pair of the scratch
    };
    std::vector<SupportNode>  support;
    std::vector<int>          support_slot;
    std::vector<unsigned int> pair_begin, pair_fill, pair_contacts, touched;
  };
} // namespace fdem

#endif
