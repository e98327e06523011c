#ifndef fdem_boundary_kinematic_constraints_h
#define fdem_boundary_kinematic_constraints_h

#include <fdem/base/motion_constraints.h>
#include <fdem/base/nodal_state.h>
#include <fdem/scene/time_history.h>

#include <memory>
#include <string>
#include <vector>

namespace fdem
{
  class CheckpointGroup;

  // Prescribed motion of nodes: fixed (both components at rest), roller (the
  // component along a normal at rest) and prescribed velocity components
  // given as expressions of t, x, y or as time histories (records, with
  // accelerations integrated and baseline corrected by TimeHistory): the
  // seismic source at nodes of Lisjak & Grasselli (2011, sec. 3.2) and the
  // rigid base motion. Applied to the half-step velocities of
  // the central difference scheme after each update; the reaction forces'
  // work is accumulated for the energy balance.
  class KinematicConstraints : public MotionConstraints
  {
  public:
    KinematicConstraints();
    ~KinematicConstraints();

    void
    fix(unsigned int node);
    // Holds the velocity component along the unit normal (nx, ny). A node
    // already held along another direction becomes fixed.
    void
    roller(unsigned int node, double nx, double ny);
    // Prescribes the chosen components of the velocity of a node.
    void
    prescribe(unsigned int       node,
              const std::string &vx_expression,
              const std::string &vy_expression,
              bool               constrain_x,
              bool               constrain_y);

    // Prescribes velocity components of a node by time histories v(t)
    // [m/s]; a null history leaves that component as it was (free, or
    // prescribed by an expression).
    void
    prescribe(unsigned int                       node,
              std::shared_ptr<const TimeHistory> vx,
              std::shared_ptr<const TimeHistory> vy);

    // Ties nodes (of different bodies at one point of a line) so that they
    // move as one: after each update they all take the mass-weighted mean of
    // their free velocities, which is the update of a single node carrying
    // their summed mass and force, so momentum is kept and the tie does no
    // work. A node in two ties joins them. A tie with a constrained node
    // follows that node.
    void
    tie(const std::vector<unsigned int> &nodes);

    // Number of tie groups.
    unsigned int
    n_ties() const override;

    // While at rest, prescribed velocity components are held at zero (the
    // seismic input is off): used to settle a model before time zero.
    void
    set_at_rest(const bool rest)
    {
      at_rest = rest;
    }

    // Remembers the velocities of the constrained nodes before an update.
    void
    save_velocities(const NodalState &s) override;

    // Replaces the constrained velocity components by their prescribed
    // values at time t (the half step) and adds the reaction work done over
    // the step since save_velocities().
    void
    apply(NodalState &s, double t) override;

    // The constrained nodes and the members of the ties.
    void
    nodes(std::vector<unsigned int> &list) const override;

    // Zeroes the constrained components of a nodal vector (forces or
    // displacement increments); ties are left alone (each body's own
    // residual, as the static solve of one body needs).
    void
    zero_constrained(std::vector<double> &ux, std::vector<double> &uy) const;

    // Projects a nodal vector onto the motions the constraints allow: tied
    // nodes get their mean, then constrained components are zeroed and
    // ties follow their constrained member (a displacement direction of
    // the whole scene, or its unbalanced forces).
    void
    project(std::vector<double> &ux, std::vector<double> &uy) const override;

    // Work done by the reactions so far [J/m].
    double
    work() const
    {
      return work_;
    }
    // Checkpoints: the reactions' work.
    void
    transfer(const CheckpointGroup &g, bool loading);

    struct Entry
    {
      // What an entry holds of its node's motion: all of it, the part
      // along the normal (nx, ny) (a roller), or the prescribed components;
      // `unset` is a new entry before its kind is given, `removed` one that
      // release() deletes.
      enum Kind : unsigned int
      {
        fixed      = 0,
        normal     = 1,
        prescribed = 2,
        unset      = 3,
        removed    = 4
      };
      unsigned int node;
      Kind         kind;
      double       nx, ny;
      int          fx, fy; // expression index per component, -1 if none
      int          hx, hy; // history index per component, -1 if none
      // For prescribed entries: whether the x (y) component is prescribed.
      bool
      holds_x() const
      {
        return fx >= 0 || hx >= 0;
      }
      bool
      holds_y() const
      {
        return fy >= 0 || hy >= 0;
      }
    };
    const std::vector<Entry> &
    entries() const
    {
      return entries_;
    }
    // Shares the summed force of each tie group out to its nodes in
    // proportion to their masses (what the update of the group as one node
    // gives each of them); other nodes keep theirs. A per-node law such as
    // local damping must see these, not one body's side of the tie.
    void
    share_tie_forces(const NodalState    &s,
                     std::vector<double> &fx,
                     std::vector<double> &fy) const override;

    // Removes the constraints of the given nodes (ties stay).
    void
    release(const std::vector<unsigned int> &nodes);

    // Whether node i is constrained at all.
    bool
    is_constrained(unsigned int node) const;

  private:
    Entry &
    entry(unsigned int node);
    int
    add_expression(const std::string &expr);

    std::vector<Entry>  entries_;
    std::vector<double> vx_before, vy_before;
    std::vector<int>    index_of_node;
    struct Expressions;
    std::unique_ptr<Expressions>                    expressions;
    std::vector<std::shared_ptr<const TimeHistory>> histories;
    // Tie groups (empty when merged into another) and the group of a node.
    std::vector<std::vector<unsigned int>> ties;
    std::vector<int>                       tie_of_node;
    // Gives every node of a tie the velocity of its constrained member, if
    // it has one.
    void
    follow_constrained(std::vector<double> &ux, std::vector<double> &uy) const;
    double work_   = 0;
    bool   at_rest = false;
  };
} // namespace fdem

#endif
