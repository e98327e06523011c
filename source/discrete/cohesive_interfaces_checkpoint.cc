// The checkpoint of the cohesive interfaces: their states, damage,
// histories and crack records.
#include <fdem/base/checkpoint_transfer.h>
#include <fdem/discrete/cohesive_interfaces.h>

#include <algorithm>
#include <string>

namespace fdem
{
  // The checkpoint keeps its layout of one entry per interface (and end)
  // for the states that memory holds only for damaged and broken
  // interfaces: a broken interface's committed end states are written as
  // zero with D = 1 (nothing reads them again), its energies and crack
  // record as they are.
  void
  CohesiveInterfaces::transfer(const CheckpointGroup &g, const bool loading)
  {
    unsigned long n = n_interfaces();
    fdem::transfer(g, loading, "n_interfaces", n);
    if (loading && n != n_interfaces())
      throw InputError(g.file() + ": the checkpoint has " + std::to_string(n) +
                       " cohesive interfaces, the scene " +
                       std::to_string(n_interfaces()));
    std::vector<double> damage(2 * n, 0.), energy_I(n, 0.), energy_II(n, 0.);
    std::vector<PointState> previous(2 * n, PointState{0, 0, 0, 0, 0});
    std::vector<Crack> per_interface(n, Crack{0, Mode::tensile, 0, 0, 0, 0, 0});
    for (unsigned int i = 0; i < n && !loading; ++i)
      if (state[i] == damaged_state)
        {
          const Softening &sf = softening_states[slot[i]];
          for (unsigned int e = 0; e < 2; ++e)
            {
              previous[2 * i + e] = sf.previous[e];
              damage[2 * i + e]   = sf.previous[e].D;
            }
          energy_I[i]  = sf.energy_I;
          energy_II[i] = sf.energy_II;
        }
      else if (state[i] == broken_state)
        {
          const Crack &c = cracks[slot[i]];
          for (unsigned int e = 0; e < 2; ++e)
            {
              previous[2 * i + e].D = 1;
              damage[2 * i + e]     = 1;
            }
          energy_I[i]      = c.energy_I;
          energy_II[i]     = c.energy_II;
          per_interface[i] = c;
        }
    fdem::transfer(g, loading, "state", state);
    fdem::transfer(g, loading, "damage", damage);
    transfer_member(g, loading, "previous_o", previous, &PointState::o);
    transfer_member(g, loading, "previous_s", previous, &PointState::s);
    transfer_member(g, loading, "previous_sigma", previous, &PointState::sigma);
    transfer_member(g, loading, "previous_tau", previous, &PointState::tau);
    transfer_member(g, loading, "previous_D", previous, &PointState::D);
    fdem::transfer(g, loading, "energy_I", energy_I);
    fdem::transfer(g, loading, "energy_II", energy_II);
    transfer_member(g, loading, "crack_time", per_interface, &Crack::time);
    transfer_member(g, loading, "crack_mode", per_interface, &Crack::mode);
    transfer_member(g,
                    loading,
                    "crack_mode_I_fraction",
                    per_interface,
                    &Crack::mode_I_fraction);
    transfer_member(g, loading, "crack_energy", per_interface, &Crack::energy);
    transfer_member(g, loading, "crack_length", per_interface, &Crack::length);
    fdem::transfer(g, loading, "active", active);
    fdem::transfer(g, loading, "damaged", damaged_list);
    fdem::transfer(g, loading, "broken", broken_list);
    fdem::transfer(g, loading, "version", version);
    fdem::transfer(g, loading, "broken_energy", broken_energy);
    fdem::transfer(g, loading, "broken_length", broken_length);
    if (!loading)
      return;
    if (state.size() != n || damage.size() != 2 * n ||
        previous.size() != 2 * n || per_interface.size() != n ||
        energy_I.size() != n || energy_II.size() != n)
      throw InputError(g.file() +
                       ": the cohesive interfaces of the checkpoint do not "
                       "match the scene");
    // The damaged interfaces' states and the broken ones' cracks into
    // their slots, in the order of the lists.
    std::fill(slot.begin(), slot.end(), no_slot);
    softening_states.clear();
    free_softening.clear();
    cracks.clear();
    for (const unsigned int i : damaged_list)
      {
        if (i >= n || state[i] != damaged_state)
          throw InputError(g.file() + ": the damaged list of the checkpoint "
                                      "does not match its states");
        slot[i]       = softening_states.size();
        Softening &sf = softening_states.emplace_back();
        for (unsigned int e = 0; e < 2; ++e)
          sf.trial[e] = sf.previous[e] = previous[2 * i + e];
        sf.energy_I  = energy_I[i];
        sf.energy_II = energy_II[i];
      }
    for (const unsigned int i : broken_list)
      {
        if (i >= n || state[i] != broken_state)
          throw InputError(g.file() + ": the broken list of the checkpoint "
                                      "does not match its states");
        slot[i]     = cracks.size();
        Crack &c    = cracks.push_back(per_interface[i]);
        c.energy_I  = energy_I[i];
        c.energy_II = energy_II[i];
      }
    // What the next add_forces rebuilds: no trial state, the runs on
    // threads cut again.
    for (auto &list : newly_damaged_per_chunk)
      list.clear();
    have_trial = false;
    buffer.clear();
    split_for = 0;
  }
} // namespace fdem
