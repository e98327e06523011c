#ifndef fdem_base_nodal_state_h
#define fdem_base_nodal_state_h

#include <cstddef>
#include <vector>

namespace fdem
{
  // The state of every node of every deformable body, as flat arrays (one
  // entry per node, x and y apart), which is what the per-step kernels read
  // and write. Velocities are at the half step t - dt/2 of the leap-frog
  // scheme; forces are those at t.
  struct NodalState
  {
    std::vector<double>       X, Y;   // reference coordinates [m]
    std::vector<double>       x, y;   // current coordinates [m]
    std::vector<double>       vx, vy; // velocities [m/s]
    std::vector<double>       fx, fy; // forces per unit thickness [N/m]
    std::vector<double>       mass;   // lumped mass per unit thickness [kg/m]
    std::vector<double>       inv_mass;
    std::vector<unsigned int> body; // index of the body the node belongs to

    double        time = 0; // [s]
    unsigned long step = 0;
    // The force evaluation in progress (CentralDifference::compute_forces
    // numbers each one, unique in the process), 0 outside one. Within one
    // evaluation the positions and velocities do not change, so what the
    // contributors derive from them may be shared among them (the free
    // fragments' rigid states: FreeFragments::rigid_states).
    unsigned long evaluation = 0;

    std::size_t
    n_nodes() const
    {
      return x.size();
    }

    void
    resize(const std::size_t n)
    {
      for (auto *v : {&X, &Y, &x, &y, &vx, &vy, &fx, &fy, &mass, &inv_mass})
        v->assign(n, 0.);
      body.assign(n, 0);
    }
  };
} // namespace fdem

#endif
