#include <fdem/base/checkpoint_transfer.h>
#include <fdem/base/errors.h>
#include <fdem/discrete/wall_loads.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace fdem
{
  void
  WallLoads::end_step(const NodalState &s, const double last_dt)
  {
    for (auto &w : loads_)
      w.fx = w.fy = 0;
    for (const auto &a : adds_)
      {
        auto &w = loads_[a.wall];
        w.fx -= a.gx;
        w.fy -= a.gy;
        w.energy -= 0.5 *
                    (a.gx * s.vx[a.node] + a.gy * s.vy[a.node] + a.power_old) *
                    last_dt;
      }
    for (auto &w : loads_)
      {
        w.impulse_x += w.fx * last_dt;
        w.impulse_y += w.fy * last_dt;
        w.peak_force = std::max(w.peak_force, std::hypot(w.fx, w.fy));
      }
  }

  void
  WallLoads::transfer(const CheckpointGroup &g, const bool loading)
  {
    const std::size_t n_walls = loads_.size();
    auto             &w       = loads_;
    transfer_member(g, loading, "wall_fx", w, &WallLoad::fx);
    transfer_member(g, loading, "wall_fy", w, &WallLoad::fy);
    transfer_member(g, loading, "wall_impulse_x", w, &WallLoad::impulse_x);
    transfer_member(g, loading, "wall_impulse_y", w, &WallLoad::impulse_y);
    transfer_member(g, loading, "wall_energy", w, &WallLoad::energy);
    transfer_member(g, loading, "wall_peak_force", w, &WallLoad::peak_force);
    if (w.size() != n_walls)
      throw InputError(g.file() + ": the checkpoint has the loads of " +
                       std::to_string(w.size()) + " owners, the scene " +
                       std::to_string(n_walls));
  }
} // namespace fdem
