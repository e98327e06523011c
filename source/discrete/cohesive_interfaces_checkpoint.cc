// The checkpoint of the cohesive interfaces: their states, damage,
// histories and crack records.
#include <fdem/base/checkpoint.h>
#include <fdem/discrete/cohesive_interfaces.h>

#include <algorithm>
#include <string>

namespace fdem
{
  void
  CohesiveInterfaces::save(const CheckpointGroup &g) const
  {
    g.write("n_interfaces", static_cast<unsigned long>(n_interfaces()));
    g.write("state", state);
    g.write("damage", damage);
    write_member(g, "previous_o", previous, &PointState::o);
    write_member(g, "previous_s", previous, &PointState::s);
    write_member(g, "previous_sigma", previous, &PointState::sigma);
    write_member(g, "previous_tau", previous, &PointState::tau);
    write_member(g, "previous_D", previous, &PointState::D);
    g.write("energy_I", energy_I);
    g.write("energy_II", energy_II);
    write_member(g, "crack_time", cracks, &Crack::time);
    write_member(g, "crack_mode", cracks, &Crack::mode);
    write_member(g, "crack_mode_I_fraction", cracks, &Crack::mode_I_fraction);
    write_member(g, "crack_energy", cracks, &Crack::energy);
    write_member(g, "crack_length", cracks, &Crack::length);
    g.write("active", active);
    g.write("damaged", damaged_list);
    g.write("broken", broken_list);
    g.write("version", static_cast<unsigned long>(version));
    g.write("broken_energy", broken_energy);
    g.write("broken_length", broken_length);
  }

  void
  CohesiveInterfaces::load(const CheckpointGroup &g)
  {
    unsigned long n = 0;
    g.read("n_interfaces", n);
    if (n != n_interfaces())
      throw InputError(g.file() + ": the checkpoint has " + std::to_string(n) +
                       " cohesive interfaces, the scene " +
                       std::to_string(n_interfaces()));
    g.read("state", state);
    g.read("damage", damage);
    read_member(g, "previous_o", previous, &PointState::o);
    read_member(g, "previous_s", previous, &PointState::s);
    read_member(g, "previous_sigma", previous, &PointState::sigma);
    read_member(g, "previous_tau", previous, &PointState::tau);
    read_member(g, "previous_D", previous, &PointState::D);
    g.read("energy_I", energy_I);
    g.read("energy_II", energy_II);
    read_member(g, "crack_time", cracks, &Crack::time);
    read_member(g, "crack_mode", cracks, &Crack::mode);
    read_member(g, "crack_mode_I_fraction", cracks, &Crack::mode_I_fraction);
    read_member(g, "crack_energy", cracks, &Crack::energy);
    read_member(g, "crack_length", cracks, &Crack::length);
    g.read("active", active);
    g.read("damaged", damaged_list);
    g.read("broken", broken_list);
    g.read("version", version);
    g.read("broken_energy", broken_energy);
    g.read("broken_length", broken_length);
    if (state.size() != n || damage.size() != 2 * n ||
        previous.size() != 2 * n || cracks.size() != n)
      throw InputError(g.file() +
                       ": the cohesive interfaces of the checkpoint do not "
                       "match the scene");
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
