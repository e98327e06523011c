#ifndef fdem_discrete_wall_loads_h
#define fdem_discrete_wall_loads_h

#include <fdem/base/checkpoint.h>
#include <fdem/base/nodal_state.h>

#include <vector>

namespace fdem
{
  // What a rigid wall receives from the bodies in contact with it: the
  // force of the last step [N/m], its impulse since the start [N s/m] and
  // the work the bodies have done on it [J/m] (the energy their contacts
  // with it took: elastic while pressed, then what the impact law and
  // friction dissipated), and the largest force magnitude so far.
  struct WallLoad
  {
    double fx = 0, fy = 0;
    double impulse_x = 0, impulse_y = 0;
    double energy     = 0;
    double peak_force = 0;
  };

  // The bookkeeping of PotentialContactForce for its walls: the forces
  // that contacts with a wall put on body nodes in a step (with their
  // power at the old half-step velocities) and, at the end of the step,
  // the walls' loads from them.
  class WallLoads
  {
  public:
    // A force of a wall contact on a body node.
    struct Add
    {
      unsigned int node, wall;
      double       gx, gy;
      double       power_old;
    };

    // Per owner (only walls, owners of rigid triangles, are filled).
    void
    set_n_owners(unsigned int n)
    {
      loads_.assign(n, WallLoad());
    }
    const std::vector<WallLoad> &
    loads() const
    {
      return loads_;
    }

    // The forces of this step, appended chunk by chunk in loop order.
    void
    clear_step()
    {
      adds_.clear();
    }
    void
    append(const std::vector<Add> &adds)
    {
      adds_.insert(adds_.end(), adds.begin(), adds.end());
    }
    // The wall takes the opposite of its contacts' forces on the bodies,
    // and the work they do on the bodies with the new half-step
    // velocities.
    void
    end_step(const NodalState &s, double dt);

    // Throws InputError if the checkpoint has another number of owners.
    void
    transfer(const CheckpointGroup &g, bool loading);

  private:
    std::vector<Add>      adds_;
    std::vector<WallLoad> loads_;
  };
} // namespace fdem

#endif
