// The checkpoint of the cohesive interfaces: their states, damage,
// histories and crack records.
#include <fdem/base/checkpoint_transfer.h>
#include <fdem/discrete/cohesive_interfaces.h>

#include <algorithm>
#include <string>

namespace fdem
{
  void
  CohesiveInterfaces::transfer(const CheckpointGroup &g, const bool loading)
  {
    unsigned long n = n_interfaces();
    fdem::transfer(g, loading, "n_interfaces", n);
    if (loading && n != n_interfaces())
      throw InputError(g.file() + ": the checkpoint has " + std::to_string(n) +
                       " cohesive interfaces, the scene " +
                       std::to_string(n_interfaces()));
    fdem::transfer(g, loading, "state", state);
    fdem::transfer(g, loading, "damage", damage);
    transfer_member(g, loading, "previous_o", previous, &PointState::o);
    transfer_member(g, loading, "previous_s", previous, &PointState::s);
    transfer_member(g, loading, "previous_sigma", previous, &PointState::sigma);
    transfer_member(g, loading, "previous_tau", previous, &PointState::tau);
    transfer_member(g, loading, "previous_D", previous, &PointState::D);
    fdem::transfer(g, loading, "energy_I", energy_I);
    fdem::transfer(g, loading, "energy_II", energy_II);
    transfer_member(g, loading, "crack_time", cracks, &Crack::time);
    transfer_member(g, loading, "crack_mode", cracks, &Crack::mode);
    transfer_member(
      g, loading, "crack_mode_I_fraction", cracks, &Crack::mode_I_fraction);
    transfer_member(g, loading, "crack_energy", cracks, &Crack::energy);
    transfer_member(g, loading, "crack_length", cracks, &Crack::length);
    fdem::transfer(g, loading, "active", active);
    fdem::transfer(g, loading, "damaged", damaged_list);
    fdem::transfer(g, loading, "broken", broken_list);
    fdem::transfer(g, loading, "version", version);
    fdem::transfer(g, loading, "broken_energy", broken_energy);
    fdem::transfer(g, loading, "broken_length", broken_length);
    if (loading)
      after_load(g.file());
  }

  void
  CohesiveInterfaces::after_load(const std::string &file)
  {
    const std::size_t n = n_interfaces();
    if (state.size() != n || damage.size() != 2 * n ||
        previous.size() != 2 * n || cracks.size() != n)
      throw InputError(file +
                       ": the cohesive interfaces of the checkpoint do not "
                       "match the scene");
    // What the next add_forces rebuilds: no trial state, the broken
    // interfaces' force slots zero.
    trial.assign(2 * n, PointState());
    newly_damaged.clear();
    have_trial = false;
    for (const unsigned int i : broken_list)
      {
        std::fill_n(buffer_x.begin() + 4 * i, 4, 0.);
        std::fill_n(buffer_y.begin() + 4 * i, 4, 0.);
      }
  }
} // namespace fdem
