#ifndef fdem_base_motion_constraints_h
#define fdem_base_motion_constraints_h

#include <fdem/base/nodal_state.h>

#include <vector>

namespace fdem
{
  // What the integrator needs of the prescribed motion of a scene (fixed
  // and roller nodes, prescribed velocities, ties): the one interface
  // between core/ and boundary/, so that the integrator depends on no
  // concrete boundary type (KinematicConstraints implements it).
  class MotionConstraints
  {
  public:
    virtual ~MotionConstraints() = default;

    // Remembers the velocities of the constrained nodes before an update.
    virtual void
    save_velocities(const NodalState &s) = 0;

    // Replaces the constrained velocity components by their prescribed
    // values at time t (the half step) and adds the reaction work done over
    // the step since save_velocities().
    virtual void
    apply(NodalState &s, double t) = 0;

    // Appends every node whose velocity apply() may set, or whose position
    // it may read (the integrator advances the other nodes' positions in
    // the pass that updates their velocities).
    virtual void
    nodes(std::vector<unsigned int> &list) const = 0;

    // Removes the constrained components of a nodal field (a displacement
    // direction, or unbalanced forces).
    virtual void
    project(std::vector<double> &ux, std::vector<double> &uy) const = 0;

    // Number of tie groups.
    virtual unsigned int
    n_ties() const = 0;

    // The forces that a per-node law (local damping) must see at tied
    // nodes: each member's share of its group's total; other nodes keep
    // theirs.
    virtual void
    share_tie_forces(const NodalState    &s,
                     std::vector<double> &fx,
                     std::vector<double> &fy) const = 0;
  };
} // namespace fdem

#endif
