#ifndef fdem_core_central_difference_h
#define fdem_core_central_difference_h

#include <fdem/base/force_contributor.h>
#include <fdem/base/motion_constraints.h>

#include <vector>

namespace fdem
{
  // Explicit central difference (leap-frog) with lumped mass:
  //   v(n+1/2) = v(n-1/2) + dt M^-1 f(n),  x(n+1) = x(n) + dt v(n+1/2),
  // with prescribed motion applied to v(n+1/2). Nodal viscous damping C
  // (2x2 per node, from any contributor) is taken at the mid step,
  //   (M + dt/2 C) v(n+1/2) = (M - dt/2 C) v(n-1/2) + dt f(n),
  // which is unconditionally stable in C, so dashpots do not lower the
  // stable step (Belytschko, Liu & Moran 2000, sec. 6.2). It only sums the
  // force contributors; it knows nothing of the physics behind them.
  class CentralDifference
  {
  public:
    std::vector<ForceContributor *> contributors;
    MotionConstraints              *constraints = nullptr;
    // Local non-viscous damping coefficient (Cundall): f -= alpha |f|
    // sign(v); used by dynamic relaxation only.
    double local_damping = 0;
    // Whether the contributors' nodal dashpots (absorbing boundaries) act.
    // Dynamic relaxation turns them off: they carry no static load, and a
    // node held only by a dashpot along a free direction creeps to
    // equilibrium at the rate (force) / (rho c A) instead of settling with
    // the rest under local damping.
    bool nodal_damping = true;
    // Kinetic damping (Cundall 1976): the motion is left free, and all
    // velocities are set to zero whenever the total kinetic energy has
    // passed a peak, where the state is near the minimum of the potential
    // energy along the motion. Used by dynamic relaxation.
    bool kinetic_damping = false;

    // Collects the contributors' nodal damping (call after the
    // contributors are set up, before the first step).
    void
    set_up_damping();

    // s.f = sum of the contributors' forces at the current state.
    void
    compute_forces(NodalState &s, double dt);

    // One step of length dt. With keep_level, the velocities v(n-1/2) and
    // the positions x(n) before the update are kept, so that the energy can
    // be evaluated at the integer time level n (see kinetic_energy).
    void
    step(NodalState &s, double dt, bool keep_level = false);

    // Whether every position after the last step is finite (no NaN or Inf
    // came in through a force, a velocity or a prescribed motion).
    bool
    state_finite() const
    {
      return finite_;
    }

    // Kinetic energy at the integer time level n of the last step, in the
    // product form 1/2 m v(n-1/2).v(n+1/2): together with the potential
    // energy at x(n) it is exactly conserved by leap-frog for a linear
    // system.
    double
    kinetic_energy(const NodalState &s) const;

    // Whether the last step kept level n; then swap_level() exchanges the
    // positions in s with the kept x(n) (call it twice to restore).
    bool
    kept_level() const
    {
      return have_old;
    }
    void
    swap_level(NodalState &s);
    // Forgets the kept level (after the state was edited by hand).
    void
    forget_level()
    {
      have_old = false;
    }

    // Largest eigenvalue of M^-1 K [1/s^2] for the linearisation of the
    // forces at the current positions, by power iteration on finite
    // differences of compute_forces (constrained components held).
    double
    max_eigenvalue(NodalState &s, unsigned int iterations = 300);

    // Per node, an estimate of the diagonal of the stiffness K of the
    // linearised forces at the current positions (the mean of its x and y
    // entries) [N/m per unit thickness], from `probes` random-sign finite
    // differences of compute_forces; for the fictitious masses of the
    // dynamic relaxation.
    std::vector<double>
    diagonal_stiffness(NodalState &s, unsigned int probes);

    // Critical step 2/omega (sqrt(1+xi^2) - xi) of the damped scheme for
    // the given largest eigenvalue, xi from the contributors' damping.
    double
    critical_time_step(double max_eigenvalue) const;

    // Velocities v(n-1/2) kept by the last step with keep_velocities (for
    // probes: the mean and the difference of the two half steps).
    bool
    has_old_velocities() const
    {
      return have_old;
    }
    const std::vector<double> &
    old_vx() const
    {
      return vx_old;
    }
    const std::vector<double> &
    old_vy() const
    {
      return vy_old;
    }

  private:
    std::vector<double> vx_old, vy_old, x_old, y_old;
    bool                have_old = false;
    bool                finite_  = true;
    // Kinetic energy (times 2) of the last step's half-step velocities,
    // for kinetic damping.
    double kinetic_last = 0;

    // Damped nodes: the summed matrix per node and the contributors that
    // fed it, with their own parts (for the dissipation of each).
    struct DampedNode
    {
      unsigned int node;
      double       cxx, cxy, cyy;
    };
    std::vector<DampedNode> damped;
    struct DampingPart
    {
      unsigned int contributor;
      unsigned int damped_index;
      double       cxx, cxy, cyy;
    };
    std::vector<DampingPart> damping_parts;
    // Per damped node: v(n-1/2) and the damped update, x and y.
    std::vector<double> damp_vm, damp_vf;
    // The damped and constrained nodes, whose positions advance after
    // their velocities are final, and their positions before the step.
    std::vector<unsigned int> special;
    std::vector<double>       special_x;
    // Forces with tie groups shared out, for local damping.
    std::vector<double> tie_fx, tie_fy;
  };
} // namespace fdem

#endif
