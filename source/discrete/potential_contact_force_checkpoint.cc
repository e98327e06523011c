#include <fdem/base/checkpoint.h>
#include <fdem/base/errors.h>
#include <fdem/discrete/potential_contact_force.h>

// The contact's part of a checkpoint: the search (triangles, candidates),
// the contact keys and histories, the joint points and bonds, the
// dissipated energies, the rigid-body damping and the walls' loads.
namespace fdem
{
  void
  PotentialContactForce::save(const CheckpointGroup &g) const
  {
    search_.save(g.group("search"));
    write_member(g, "key_owner", keys, &Key::owner);
    write_member(g, "key_cell", keys, &Key::cell);
    write_member(g, "key_group", keys, &Key::group);
    g.write("key_begin", key_begin);
    write_member(g, "history_T", history, &History::T);
    write_member(g, "history_a_max", history, &History::a_max);
    write_member(g, "history_k", history, &History::k);
    const auto &jp = joint_points_;
    write_member(g, "joint_point_joint", jp, &JointPoint::joint);
    write_member(g, "joint_point_owner", jp, &JointPoint::owner);
    write_member(g, "joint_point_cell", jp, &JointPoint::cell);
    write_member(g, "joint_point_a", jp, &JointPoint::a);
    write_member(g, "joint_point_b", jp, &JointPoint::b);
    write_member(g, "joint_point_length", jp, &JointPoint::length);
    write_member(g, "joint_point_slip", jp, &JointPoint::slip);
    write_member(g, "joint_point_shear", jp, &JointPoint::shear);
    write_member(g, "joint_point_normal", jp, &JointPoint::normal);
    write_member(g, "joint_point_in_contact", jp, &JointPoint::in_contact);
    write_member(g, "joint_point_touched", jp, &JointPoint::touched);
    bonds_.save(g);
    g.write("dissipated_friction", dissipated_friction);
    g.write("dissipated_impact", dissipated_impact);
    g.write("dissipated_joint", dissipated_joint);
    rigid_damping.save(g.group("rigid_body_damping"));
    const auto &o = largest_overlap_;
    g.write(
      "largest_overlap",
      std::vector<double>{o.a, double(o.owner), double(o.other), o.x, o.y});
    walls_.save(g);
  }

  void
  PotentialContactForce::load(const CheckpointGroup &g)
  {
    search_.load(g.group("search"));
    read_member(g, "key_owner", keys, &Key::owner);
    read_member(g, "key_cell", keys, &Key::cell);
    read_member(g, "key_group", keys, &Key::group);
    g.read("key_begin", key_begin);
    read_member(g, "history_T", history, &History::T);
    read_member(g, "history_a_max", history, &History::a_max);
    read_member(g, "history_k", history, &History::k);
    auto &jp = joint_points_;
    read_member(g, "joint_point_joint", jp, &JointPoint::joint);
    read_member(g, "joint_point_owner", jp, &JointPoint::owner);
    read_member(g, "joint_point_cell", jp, &JointPoint::cell);
    read_member(g, "joint_point_a", jp, &JointPoint::a);
    read_member(g, "joint_point_b", jp, &JointPoint::b);
    read_member(g, "joint_point_length", jp, &JointPoint::length);
    read_member(g, "joint_point_slip", jp, &JointPoint::slip);
    read_member(g, "joint_point_shear", jp, &JointPoint::shear);
    read_member(g, "joint_point_normal", jp, &JointPoint::normal);
    read_member(g, "joint_point_in_contact", jp, &JointPoint::in_contact);
    read_member(g, "joint_point_touched", jp, &JointPoint::touched);
    bonds_.load(g);
    if (history.size() != keys.size() ||
        key_begin.size() != (keys.empty() ? key_begin.size() : keys.size() + 1))
      throw InputError(g.file() + ": bad contact state in the checkpoint");
    for (const auto &p : jp)
      if (p.joint >= joints.size())
        throw InputError(g.file() + ": the checkpoint has joints that the "
                                    "scene does not have");
    g.read("dissipated_friction", dissipated_friction);
    g.read("dissipated_impact", dissipated_impact);
    g.read("dissipated_joint", dissipated_joint);
    rigid_damping.load(g.group("rigid_body_damping"));
    std::vector<double> o;
    g.read("largest_overlap", o);
    if (o.size() == 5)
      largest_overlap_ = {o[0], unsigned(o[1]), unsigned(o[2]), o[3], o[4]};
    walls_.load(g);
    // Per-triangle arrays and the contact keys follow from the restored
    // search at the next step (the keys come out as saved, with their
    // histories).
    prepared_for = static_cast<unsigned long>(-1);
    keys_for     = static_cast<unsigned long>(-1);
    // The contactor triangle of each key, from the restored candidates.
    const auto &cands = search_.candidates();
    key_tri.resize(keys.size());
    for (std::size_t k = 0; k < keys.size(); ++k)
      {
        if (key_begin[k] >= cands.size())
          throw InputError(g.file() + ": bad contact keys in the checkpoint");
        key_tri[k] = cands[key_begin[k]].first;
      }
    pending.assign(keys.size(), Pending());
  }
} // namespace fdem
