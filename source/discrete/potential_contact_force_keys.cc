// What the contact kernel (potential_contact_force.cc) works from, made
// again when the contact triangles or the candidate list change: each
// triangle's length and height and its joint point, and the contacts'
// keys with their histories carried over.
#include <fdem/discrete/contact_geometry.h>
#include <fdem/discrete/potential_contact_force.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>

namespace fdem
{
  using contact_geometry::cross;

  namespace
  {
    // The reference coordinates X of a contact triangle's points and the
    // lengths L[e] of its edges (point[e], point[e + 1]).
    void
    reference_edges(const ContactSearch           &search,
                    const NodalState              &s,
                    const ContactSearch::Triangle &t,
                    double                         X[3][2],
                    double                         L[3])
    {
      for (unsigned int e = 0; e < 3; ++e)
        {
          X[e][0] = search.reference_px(s, t.point[e]);
          X[e][1] = search.reference_py(s, t.point[e]);
        }
      for (unsigned int e = 0; e < 3; ++e)
        L[e] =
          std::hypot(X[(e + 1) % 3][0] - X[e][0], X[(e + 1) % 3][1] - X[e][1]);
    }
  } // namespace

  void
  PotentialContactForce::prepare_triangles(const NodalState &s)
  {
    if (prepared_for == search_.version())
      return;
    // A loaded checkpoint or new joints: everything again.
    if (prepared_for == static_cast<unsigned long>(-1))
      prepared_edges.clear();
    prepared_for     = search_.version();
    const auto &tris = search_.triangles();
    const auto  nt   = tris.size();
    // The length and height of a triangle change only with its free edges
    // (crack faces opened on it) or when it is new: after a step in which
    // interfaces broke, only those are computed again.
    const std::size_t n_prepared =
      std::min<std::size_t>(prepared_edges.size(), nt);
    tri_length.resize(nt, 0);
    tri_height.resize(nt, 0);
    prepared_edges.resize(nt);
    for (std::size_t i = 0; i < nt; ++i)
      {
        const auto &t = tris[i];
        if (i < n_prepared && prepared_edges[i] == t.free_edges)
          continue;
        prepared_edges[i] = t.free_edges;
        double L[3];
        double X[3][2];
        reference_edges(search_, s, t, X, L);
        double longest = 0, free_length = 0;
        for (unsigned int e = 0; e < 3; ++e)
          {
            longest = std::max(longest, L[e]);
            if (t.free_edges & (1u << e))
              free_length += L[e];
          }
        tri_length[i] = free_length > 0 ? free_length : longest;
        tri_height[i] = cross(X[0], X[1], X[2]) / longest;
      }
    tri_joint_point.assign(nt, -1);
    keys_for = static_cast<unsigned long>(-1);
    if (!joints.empty() || !joint_points_.empty())
      map_joint_points(s);
  }

  void
  PotentialContactForce::map_joint_points(const NodalState &s)
  {
    const auto &tris = search_.triangles();
    const auto  nt   = tris.size();
    std::map<std::pair<unsigned int, unsigned int>, unsigned int> old;
    for (unsigned int k = 0; k < joint_points_.size(); ++k)
      old[{joint_points_[k].owner, joint_points_[k].cell}] = k;
    std::vector<JointPoint> kept;
    // A joint line drawn on the side of the second owner only (its points
    // are not the first owner's): the joint points are then all free edges
    // of the first owner that touch the second.
    std::vector<bool> use_edges(joints.size(), false);
    for (unsigned int j = 0; j < joints.size(); ++j)
      for (const auto &[a, b] : joints[j].edges)
        if (a < s.n_nodes() && b < s.n_nodes() &&
            s.body[a] == joints[j].owner_a && s.body[b] == joints[j].owner_a)
          use_edges[j] = true;
    for (std::size_t i = 0; i < nt; ++i)
      {
        const auto &t = tris[i];
        double      L[3];
        double      X[3][2];
        reference_edges(search_, s, t, X, L);
        for (unsigned int j = 0; j < joints.size(); ++j)
          {
            const auto &J = joints[j];
            if (t.rigid || t.owner != J.owner_a || !t.free_edges)
              continue;
            double       length = 0;
            unsigned int ea = 0, eb = 0;
            for (unsigned int e = 0; e < 3; ++e)
              {
                if (!(t.free_edges & (1u << e)))
                  continue;
                const unsigned int a = t.point[e], b = t.point[(e + 1) % 3];
                if (!use_edges[j] || J.edges.count({a, b}) ||
                    J.edges.count({b, a}))
                  {
                    if (length == 0)
                      {
                        ea = a;
                        eb = b;
                      }
                    length += L[e];
                  }
              }
            if (length == 0)
              continue;
            JointPoint jp;
            const auto it = old.find({t.owner, t.cell});
            if (it != old.end())
              jp = joint_points_[it->second];
            jp.joint           = j;
            jp.owner           = t.owner;
            jp.cell            = t.cell;
            jp.a               = ea;
            jp.b               = eb;
            jp.length          = length;
            tri_joint_point[i] = kept.size();
            kept.push_back(jp);
            break;
          }
      }
    joint_points_ = std::move(kept);
  }

  void
  PotentialContactForce::rebuild_keys()
  {
    keys_for          = search_.n_rebuilds();
    const auto &tris  = search_.triangles();
    const auto &cands = search_.candidates();
    // The histories carry over by key: contactor triangle and group of the
    // other. Triangles keep their index for good (crack faces are
    // appended, a restart restores the order), and both the old and the
    // new keys come sorted by (triangle, group): a merge. Only histories
    // that are not the initial one need carrying (most contacts of a
    // cracking body touch nothing); they are copied out and the old
    // arrays freed before the new ones are made, so that the key arrays,
    // the largest of the contact, never exist twice.
    struct Carried
    {
      unsigned int  tri;
      std::uint64_t group;
      History       h;
    };
    std::vector<Carried> carried;
    carried.reserve(committed.size());
    for (const Committed &c : committed)
      carried.push_back({key_tri[c.key], key_group[c.key], c.h});
    committed.clear();
    std::vector<std::uint64_t>().swap(key_group);
    std::vector<unsigned int>().swap(key_tri);
    std::vector<unsigned int>().swap(key_begin);
    std::vector<int>().swap(key_slot);
    // As many keys as candidates at most.
    key_group.reserve(cands.size());
    key_tri.reserve(cands.size());
    key_begin.reserve(cands.size() + 1);
    key_slot.reserve(cands.size());
    std::size_t   o      = 0; // merge position in the carried histories
    unsigned int  last_i = std::numeric_limits<unsigned int>::max();
    std::uint64_t last_g = 0;
    for (unsigned int q = 0; q < cands.size(); ++q)
      {
        const unsigned int  i = cands[q].first;
        const std::uint64_t g = tris[cands[q].second].group;
        if (i == last_i && g == last_g)
          continue;
        last_i = i;
        last_g = g;
        key_group.push_back(g);
        key_tri.push_back(i);
        key_begin.push_back(q);
        while (
          o < carried.size() &&
          (carried[o].tri < i || (carried[o].tri == i && carried[o].group < g)))
          ++o;
        if (o < carried.size() && carried[o].tri == i && carried[o].group == g)
          {
            key_slot.push_back(committed.size());
            committed.push_back({unsigned(key_group.size() - 1), carried[o].h});
          }
        else
          key_slot.push_back(-1);
      }
    key_begin.push_back(cands.size());
  }

} // namespace fdem
