#ifndef fdem_discrete_potential_contact_force_h
#define fdem_discrete_potential_contact_force_h

#include <fdem/base/force_contributor.h>
#include <fdem/discrete/contact_laws.h>
#include <fdem/discrete/contact_search.h>
#include <fdem/discrete/joint_bonds.h>
#include <fdem/discrete/joint_shear_law.h>
#include <fdem/discrete/rigid_body_contact_damping.h>
#include <fdem/discrete/wall_loads.h>

#include <array>
#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace fdem
{
  // Contact between triangles of different bodies, fragments and rigid
  // walls: the distributed potential contact force of Munjiza & Andrews
  // (2000) (Munjiza 2004, ch. 2): each triangle carries the potential
  // phi = 3 min(barycentric coordinates), and a contactor edge inside a
  // target triangle takes the force density -p phi n, integrated exactly
  // (Simpson on the pieces where phi is linear) and applied to the target
  // nodes through their barycentric coordinates; both triangles of a pair
  // act as contactor in turn.
  //
  // Per contact (a triangle and the group it touches) a history holds the
  // tangential force of an elastic stick spring capped by tan(phi) times
  // the normal force (Coulomb, Mahabadi et al. 2010), or by the strength of
  // the joint shear law on a joint (JointShearLaw), and the largest
  // normalised overlap a_max of the dissipative impact law of Lisjak &
  // Grasselli (2010): loading sigma = p a, unloading sigma = A a^B,
  // A = p a_max^(1-B), applied as the factor (a / a_max)^(B-1) on the
  // contact's normal force. The restitution of the bodies' rebound and the
  // tangential damping act in the fragments' rigid motion
  // (RigidBodyContactDamping, fed the active contacts of each step).
  class PotentialContactForce : public ForceContributor
  {
  public:
    // The law of a pair of owners (discrete/contact_laws.h).
    using Law = ContactLaw;

    ContactSearch &
    search()
    {
      return search_;
    }
    const ContactSearch &
    search() const
    {
      return search_;
    }

    // Owners are bodies and walls (numbered as in ContactSearch).
    void
    set_n_owners(unsigned int n);
    void
    set_law(unsigned int a, unsigned int b, const Law &law);

    // The fragments for the restitution and damping in their rigid motion
    // (see RigidBodyContactDamping::set_fragments); called again when
    // fragments break apart.
    void
    set_fragments(const FreeFragments &f)
    {
      rigid_damping.set_fragments(f);
    }
    // The free fragments in the first approach and rebound of an impact.
    const std::vector<char> &
    impacting_fragments() const
    {
      return rigid_damping.impacting_fragments();
    }

    // A joint between two owners. The joint points are the contact
    // triangles of the owner of lower index with a free edge whose two
    // nodes are in `edges`; if no edge of that owner is in `edges` (empty,
    // or a line drawn on the other owner only), every free edge of it that
    // touches the other owner.
    unsigned int
    add_joint(const std::string                                     &name,
              const JointShearLaw                                   &law,
              unsigned int                                           owner_a,
              unsigned int                                           owner_b,
              const std::set<std::pair<unsigned int, unsigned int>> &edges);

    // Whether the initial state is settling (the dynamic relaxation). Then
    //  - the tangential forces are held without a cap (no friction slip, no
    //    joint degradation), so that it is the elastic gravity equilibrium
    //    whatever the path of the relaxation, and a piece that cannot stand
    //    moves from time zero on (the practice of block codes: equilibrium
    //    with strong joints first);
    //  - the restitution brake is off (RigidBodyContactDamping): it is an
    //    impact law, and the relaxation's kinetic damping zeroes the
    //    velocities at each peak of the kinetic energy, so a cycle's largest
    //    approach is tiny and the brake held an over-pressed contact's
    //    return to e times it; the rock fall at e = 0.3 crept towards rest
    //    and stopped at 200,000 steps with 6e-3 of a weight unbalanced,
    //    where e = 0.5 settled in 30,840 steps (30,580 without the brake at
    //    either e). The tangential dashpot stays: it damps the contacts'
    //    stick modes, which the kinetic damping alone settles more slowly
    //    (33,070 steps without either).
    // The static state depends on neither.
    void
    settling(const bool on)
    {
      settling_ = on;
    }

    std::string
    name() const override
    {
      return "contact";
    }

    void
    add_forces(NodalState &s, double dt) override;

    void
    end_step(const NodalState &s) override;

    void
    energy(const NodalState &s, std::vector<EnergyTerm> &terms) const override;

    void
    add_stiffness_bound(const NodalState    &s,
                        std::vector<double> &k) const override;

    void
    joint_values(
      const NodalState                            &s,
      std::vector<std::pair<std::string, double>> &out) const override;

    // The search (triangles, candidates), the contact keys and histories,
    // the joint points and bonds, the dissipated energies.
    void
    transfer(const CheckpointGroup &g, bool loading) override;

    // Figures of the last step, for tests and benchmarks.
    unsigned int
    n_active_pairs() const
    {
      return active_pairs;
    }
    // Total normal force magnitude of the last step.
    double
    total_normal_force() const
    {
      return sum_normal;
    }
    // The largest normalised overlap a = N / (p L) since the last reset
    // (a = 3 d / h for a flat penetration d into triangles of altitude h:
    // a = 1 is a contactor edge at the target's centroid), the owners
    // (bodies, or walls) of the contact and the centre of its contactor
    // triangle; a = 0 without contact. Kept as a running maximum so that a
    // check every few steps sees the deepest overlap in between.
    struct Overlap
    {
      double       a     = 0;
      unsigned int owner = 0, other = 0;
      double       x = 0, y = 0;
    };
    const Overlap &
    largest_overlap() const
    {
      return largest_overlap_;
    }
    void
    reset_largest_overlap()
    {
      largest_overlap_ = Overlap();
    }
    // Wall time spent in add_forces, and in it in the broad phase [s].
    double
    seconds() const
    {
      return seconds_total;
    }
    double
    search_seconds() const
    {
      return seconds_search;
    }

    // What a rigid wall receives from the bodies in contact with it
    // (discrete/wall_loads.h).
    using WallLoad = fdem::WallLoad;
    // Per owner (only walls, owners of rigid triangles, are filled).
    const std::vector<WallLoad> &
    wall_loads() const
    {
      return walls_.loads();
    }

    using JointState = ContactJoint;
    // Per joint point: its joint, contact length, accumulated plastic slip,
    // and the last tangential and normal force.
    struct JointPoint
    {
      unsigned int joint;
      unsigned int owner, cell;
      unsigned int a, b; // end points of its (first) joint edge
      double       length;
      double       slip  = 0;
      double       shear = 0, normal = 0;
      bool         in_contact = false;
      bool         touched    = false; // has been in contact
    };
    const std::vector<JointPoint> &
    joint_points() const
    {
      return joint_points_;
    }

    // Bonds of joints with a tensile strength (discrete/joint_bonds.h).
    using JointBond = fdem::JointBond;
    const std::vector<JointBond> &
    joint_bonds() const
    {
      return bonds_.bonds();
    }
    // Shear displacement u = slip + |T| / k_t of a joint point [m].
    double
    joint_displacement(const JointPoint &jp) const;

  private:
    // The largest overlap as five numbers of the checkpoint.
    void
    transfer_overlap(const CheckpointGroup &g, bool loading);
    // The checks of a loaded checkpoint against the scene, and what
    // follows from the loaded keys.
    void
    after_load(const std::string &file);

    bool settling_ = false;
    struct History
    {
      double T     = 0; // tangential force [N/m], along the contact tangent
      double a_max = 0; // largest normalised overlap
      double k     = 0; // stiffness of the stick spring [N/m^2]
    };
    struct Pending
    {
      // The new history is (dc.T, a_max, dc.kt).
      double a_max = 0;
      double slip  = 0;
      // Relative tangential velocity at the contact with the old
      // half-step velocities: the work of the contact's forces over
      // the step uses the mean of the old and new half-step velocities,
      // (x(n+1) - x(n-1)) / (2 dt), which is what the central difference
      // scheme's kinetic energy takes (with the new ones alone the work
      // is biased by dt^2 f M^-1 f / 2 per step, first order in dt).
      double vt_old = 0;
      // The contact as RigidBodyContactDamping takes it (tangential force
      // T, its cap, the stick stiffness kt, the first node of the first
      // target, the other owner, the force-weighted point and the two
      // sides' velocities there (old half-step), the frame, the normal
      // force N, its levers), kept here rather than copied for it.
      RigidBodyContactDamping::Contact dc;
      int                              joint_point = -1;
      unsigned int                     tri = 0; // the contactor triangle
      unsigned int                     key = 0;
    };

    void
    prepare_triangles(const NodalState &s);
    // The joint points of the contact triangles (prepare_triangles()):
    // those of the joints' first owners on the joints' edges, keeping the
    // slip of a point that was one before.
    void
    map_joint_points(const NodalState &s);
    void
    rebuild_keys();

    ContactSearch           search_;
    unsigned int            n_owners = 0;
    std::vector<Law>        laws; // n_owners^2
    std::vector<JointState> joints;
    std::vector<JointPoint> joint_points_;
    JointBonds              bonds_;

    // Per contact triangle (aligned with search_.triangles()).
    std::vector<double> tri_length, tri_height;
    // Bounding box of each search triangle at this step (x min, x max,
    // y min, y max), for the first test of every candidate pair.
    std::vector<double> tri_box;
    std::vector<int>    tri_joint_point;
    // The free edges each triangle's length and height were computed for.
    std::vector<unsigned char> prepared_edges;
    unsigned long              prepared_for = static_cast<unsigned long>(-1);
    unsigned long              keys_for     = static_cast<unsigned long>(-1);

    // Contacts: runs of candidates with the same first triangle and group
    // of the other triangles; per contact that group (with the triangle,
    // key_tri, its key).
    std::vector<std::uint64_t> key_group;
    std::vector<unsigned int>  key_begin; // into candidates, n_keys + 1
    // The contactor triangle of each key (keys come sorted by triangle,
    // then group).
    std::vector<unsigned int> key_tri;
    // The histories of the contacts that were active in the last step, in
    // key order, and per key its place among them (or -1). A contact not
    // in touch in a step releases its spring and starts again from the
    // initial history (end_step), so these are all the histories that are
    // not the initial one: most candidate contacts of a cracking body touch
    // nothing, and a history per key (24 bytes, read and reset every step)
    // was a tenth of its memory.
    struct Committed
    {
      unsigned int key;
      History      h;
    };
    std::vector<Committed> committed, next_committed;
    std::vector<int>       key_slot;
    // The keys per chunk of this step's loop (all of them on one thread).
    std::size_t keys_per_chunk = 1;
    // The history key k starts the step from.
    History
    history_of(const std::size_t k) const
    {
      const int slot = key_slot[k];
      return slot < 0 ? History() : committed[slot].h;
    }

    // A nodal force and its power with the old half-step velocities.
    struct NodalForce
    {
      unsigned int node;
      double       gx, gy;
      double       power_old;
    };
    double last_dt = 0;
    // What one chunk of contacts adds, in the order of a serial loop:
    // nodal forces; the nodal forces removed by the impact law's unloading
    // factor this step, whose work over the step is the impact
    // dissipation; per contact the nodes its tangential and damping forces
    // act on and their weights (levers), for the work of those forces over
    // the step; and its active contacts. The removed forces and levers are
    // read in end_step().
    struct NodalAdd
    {
      unsigned int node;
      double       gx, gy;
    };
    using WallAdd = WallLoads::Add;
    // Forces of wall contacts on body nodes this step, and the walls'
    // loads.
    WallLoads walls_;
    struct ContactChunk
    {
      std::vector<NodalAdd>                       *adds = nullptr;
      std::vector<WallAdd>                         wall_adds;
      std::vector<NodalForce>                      removed;
      std::vector<std::pair<unsigned int, double>> levers;
      std::vector<Pending>                         pend; // active, key order
      unsigned int                                 active_pairs = 0;
      std::size_t                                  k0 = 0, k1 = 0;
      Overlap overlap; // deepest in this chunk, first in loop order
    };
    std::vector<ContactChunk> contact_chunks;
    // The nodal force lists of a batch of chunks, which are computed on the
    // threads and then added before the next batch: what the lists hold at
    // once is bounded by the batch, not by the contacts of the step (on
    // two threads they were a tenth of a cracking body's memory).
    static constexpr std::size_t       chunks_per_batch = 256;
    std::vector<std::vector<NodalAdd>> batch_adds;
    // The largest list each of them held this step.
    std::vector<std::size_t> batch_adds_peak;

    double dissipated_friction = 0, dissipated_impact = 0, dissipated_joint = 0;
    RigidBodyContactDamping                         rigid_damping;
    std::vector<RigidBodyContactDamping::Contact *> damped_contacts;
    unsigned int                                    active_pairs   = 0;
    double                                          seconds_total  = 0;
    double                                          seconds_search = 0;
    double                                          sum_normal     = 0;
    Overlap                                         largest_overlap_;
  };
} // namespace fdem

#endif
