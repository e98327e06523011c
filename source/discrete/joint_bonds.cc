#include <fdem/base/checkpoint_transfer.h>
#include <fdem/base/errors.h>
#include <fdem/discrete/joint_bonds.h>

#include <cmath>
#include <map>

namespace fdem
{
  void
  JointBonds::build(const NodalState                           &s,
                    const std::vector<ContactSearch::Triangle> &tris,
                    const std::vector<ContactJoint>            &joints)
  {
    built_      = true;
    auto &bonds = bonds_;
    // Nodes of each joint's second side by reference position.
    std::map<std::pair<double, double>, unsigned int> node_at;
    for (const auto &t : tris)
      for (const unsigned int p : t.point)
        if (p < s.n_nodes())
          for (const auto &J : joints)
            if (J.law.tensile_strength > 0 && s.body[p] == J.owner_b)
              node_at[{s.X[p], s.Y[p]}] = p;
    std::map<std::pair<unsigned int, unsigned int>, unsigned int> index;
    for (const auto &t : tris)
      for (unsigned int e = 0; e < 3; ++e)
        {
          if (t.rigid || !(t.free_edges & (1u << e)))
            continue;
          const unsigned int a = t.point[e], b = t.point[(e + 1) % 3];
          for (unsigned int j = 0; j < joints.size(); ++j)
            {
              const auto &J = joints[j];
              if (J.law.tensile_strength <= 0 || t.owner != J.owner_a ||
                  !(J.edges.count({a, b}) || J.edges.count({b, a})))
                continue;
              const double dx = s.X[b] - s.X[a], dy = s.Y[b] - s.Y[a];
              const double L = std::hypot(dx, dy);
              for (const unsigned int p : {a, b})
                {
                  const auto it = node_at.find({s.X[p], s.Y[p]});
                  if (it == node_at.end())
                    continue;
                  const auto key = std::make_pair(p, it->second);
                  auto       pos = index.find(key);
                  if (pos == index.end())
                    {
                      pos = index.emplace(key, bonds.size()).first;
                      bonds.push_back({j, p, it->second, 0, {0, 0}, true});
                    }
                  auto &bd = bonds[pos->second];
                  bd.length += 0.5 * L;
                  bd.n[0] += 0.5 * dy;
                  bd.n[1] -= 0.5 * dx;
                }
            }
        }
    for (auto &bd : bonds)
      {
        const double l = std::hypot(bd.n[0], bd.n[1]);
        bd.n[0] /= l;
        bd.n[1] /= l;
      }
  }


  void
  JointBonds::add_forces(NodalState                      &s,
                         const std::vector<ContactJoint> &joints) const
  {
    for (const auto &bd : bonds_)
      {
        if (!bd.intact)
          continue;
        const double o =
          (s.x[bd.b] - s.x[bd.a]) * bd.n[0] + (s.y[bd.b] - s.y[bd.a]) * bd.n[1];
        if (o <= 0)
          continue;
        const double F =
          joints[bd.joint].law.tangential_penalty * bd.length * o;
        s.fx[bd.a] += F * bd.n[0];
        s.fy[bd.a] += F * bd.n[1];
        s.fx[bd.b] -= F * bd.n[0];
        s.fy[bd.b] -= F * bd.n[1];
      }
  }


  void
  JointBonds::end_step(const NodalState                &s,
                       const std::vector<ContactJoint> &joints,
                       double                          &dissipated)
  {
    for (auto &bd : bonds_)
      if (bd.intact)
        {
          const auto  &law = joints[bd.joint].law;
          const double o   = (s.x[bd.b] - s.x[bd.a]) * bd.n[0] +
                           (s.y[bd.b] - s.y[bd.a]) * bd.n[1];
          if (law.tangential_penalty * o >= law.tensile_strength)
            {
              bd.intact = false;
              dissipated += 0.5 * law.tangential_penalty * bd.length * o * o;
            }
        }
  }

  void
  JointBonds::add_energy(const NodalState                &s,
                         const std::vector<ContactJoint> &joints,
                         double                          &E) const
  {
    for (const auto &bd : bonds_)
      if (bd.intact)
        {
          const double o = (s.x[bd.b] - s.x[bd.a]) * bd.n[0] +
                           (s.y[bd.b] - s.y[bd.a]) * bd.n[1];
          if (o > 0)
            E +=
              0.5 * joints[bd.joint].law.tangential_penalty * bd.length * o * o;
        }
  }

  void
  JointBonds::transfer(const CheckpointGroup &g, const bool loading)
  {
    fdem::transfer(g, loading, "bonds_built", built_);
    transfer_member(g, loading, "bond_joint", bonds_, &JointBond::joint);
    transfer_member(g, loading, "bond_a", bonds_, &JointBond::a);
    transfer_member(g, loading, "bond_b", bonds_, &JointBond::b);
    transfer_member(g, loading, "bond_length", bonds_, &JointBond::length);
    transfer_member(g, loading, "bond_intact", bonds_, &JointBond::intact);
    // Two values per bond, after a member that sized the list.
    transfer_member(g, loading, "bond_normal", bonds_, &JointBond::n);
  }
} // namespace fdem
