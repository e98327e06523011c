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
  WallLoads::save(const CheckpointGroup &g) const
  {
    const auto &w = loads_;
    write_member(g, "wall_fx", w, &WallLoad::fx);
    write_member(g, "wall_fy", w, &WallLoad::fy);
    write_member(g, "wall_impulse_x", w, &WallLoad::impulse_x);
    write_member(g, "wall_impulse_y", w, &WallLoad::impulse_y);
    write_member(g, "wall_energy", w, &WallLoad::energy);
    write_member(g, "wall_peak_force", w, &WallLoad::peak_force);
  }

  void
  WallLoads::load(const CheckpointGroup &g)
  {
    const std::size_t n_walls = loads_.size();
    auto             &w       = loads_;
    read_member(g, "wall_fx", w, &WallLoad::fx);
    read_member(g, "wall_fy", w, &WallLoad::fy);
    read_member(g, "wall_impulse_x", w, &WallLoad::impulse_x);
    read_member(g, "wall_impulse_y", w, &WallLoad::impulse_y);
    read_member(g, "wall_energy", w, &WallLoad::energy);
    read_member(g, "wall_peak_force", w, &WallLoad::peak_force);
    if (w.size() != n_walls)
      throw InputError(g.file() + ": the checkpoint has the loads of " +
                       std::to_string(w.size()) + " owners, the scene " +
                       std::to_string(n_walls));
  }
} // namespace fdem
