#include <fdem/base/checkpoint_transfer.h>
#include <fdem/base/errors.h>
#include <fdem/discrete/potential_contact_force.h>

#include <cstring>

// The contact's part of a checkpoint: the search (triangles, candidates),
// the contact keys and histories, the joint points and bonds, the
// dissipated energies, the rigid-body damping and the walls' loads.
namespace fdem
{
  void
  PotentialContactForce::transfer(const CheckpointGroup &g, const bool loading)
  {
    search_.transfer(g.group("search"), loading);
    {
      // Each key's owner and cell follow from its triangle (after_load());
      // the file keeps them as before.
      std::vector<unsigned int> owner, cell;
      if (!loading)
        for (const unsigned int i : key_tri)
          {
            owner.push_back(search_.triangles()[i].owner);
            cell.push_back(search_.triangles()[i].cell);
          }
      fdem::transfer(g, loading, "key_owner", owner);
      fdem::transfer(g, loading, "key_cell", cell);
      fdem::transfer(g, loading, "key_group", key_group);
    }
    fdem::transfer(g, loading, "key_begin", key_begin);
    // One history per key in the file (the initial one for the keys that
    // were not in contact); in memory only those of the contacts.
    std::vector<History> history;
    if (!loading)
      {
        history.assign(key_group.size(), History());
        for (const Committed &c : committed)
          history[c.key] = c.h;
      }
    transfer_member(g, loading, "history_T", history, &History::T);
    transfer_member(g, loading, "history_a_max", history, &History::a_max);
    transfer_member(g, loading, "history_k", history, &History::k);
    if (loading)
      {
        if (history.size() != key_group.size())
          throw InputError(g.file() + ": bad contact state in the checkpoint");
        // The contacts of the saved step: the keys whose history is not
        // the initial one.
        committed.clear();
        key_slot.assign(key_group.size(), -1);
        const History fresh;
        for (std::size_t k = 0; k < history.size(); ++k)
          if (std::memcmp(&history[k], &fresh, sizeof(History)) != 0)
            {
              key_slot[k] = committed.size();
              committed.push_back({unsigned(k), history[k]});
            }
      }
    using P  = JointPoint;
    auto &jp = joint_points_;
    transfer_member(g, loading, "joint_point_joint", jp, &P::joint);
    transfer_member(g, loading, "joint_point_owner", jp, &P::owner);
    transfer_member(g, loading, "joint_point_cell", jp, &P::cell);
    transfer_member(g, loading, "joint_point_a", jp, &P::a);
    transfer_member(g, loading, "joint_point_b", jp, &P::b);
    transfer_member(g, loading, "joint_point_length", jp, &P::length);
    transfer_member(g, loading, "joint_point_slip", jp, &P::slip);
    transfer_member(g, loading, "joint_point_shear", jp, &P::shear);
    transfer_member(g, loading, "joint_point_normal", jp, &P::normal);
    transfer_member(g, loading, "joint_point_in_contact", jp, &P::in_contact);
    transfer_member(g, loading, "joint_point_touched", jp, &P::touched);
    bonds_.transfer(g, loading);
    fdem::transfer(g, loading, "dissipated_friction", dissipated_friction);
    fdem::transfer(g, loading, "dissipated_impact", dissipated_impact);
    fdem::transfer(g, loading, "dissipated_joint", dissipated_joint);
    rigid_damping.transfer(g.group("rigid_body_damping"), loading);
    transfer_overlap(g, loading);
    walls_.transfer(g, loading);
    if (loading)
      after_load(g.file());
  }

  void
  PotentialContactForce::transfer_overlap(const CheckpointGroup &g,
                                          const bool             loading)
  {
    // Five numbers: the overlap, its two owners, where it was.
    const auto         &o = largest_overlap_;
    std::vector<double> v;
    if (!loading)
      v = {o.a, double(o.owner), double(o.other), o.x, o.y};
    fdem::transfer(g, loading, "largest_overlap", v);
    if (loading && v.size() == 5)
      largest_overlap_ = {v[0], unsigned(v[1]), unsigned(v[2]), v[3], v[4]};
  }

  void
  PotentialContactForce::after_load(const std::string &file)
  {
    const std::size_t n_keys = key_group.size();
    if (key_begin.size() != (n_keys == 0 ? key_begin.size() : n_keys + 1))
      throw InputError(file + ": bad contact state in the checkpoint");
    for (const auto &p : joint_points_)
      if (p.joint >= joints.size())
        throw InputError(file + ": the checkpoint has joints that the "
                                "scene does not have");
    // Per-triangle arrays and the contact keys follow from the restored
    // search at the next step (the keys come out as saved, with their
    // histories).
    prepared_for = static_cast<unsigned long>(-1);
    keys_for     = static_cast<unsigned long>(-1);
    // The contactor triangle of each key, from the restored candidates.
    const auto &cands = search_.candidates();
    key_tri.resize(n_keys);
    for (std::size_t k = 0; k < n_keys; ++k)
      {
        if (key_begin[k] >= cands.size())
          throw InputError(file + ": bad contact keys in the checkpoint");
        key_tri[k] = cands[key_begin[k]].first;
      }
  }
} // namespace fdem
