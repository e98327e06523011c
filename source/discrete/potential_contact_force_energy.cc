#include <fdem/discrete/contact_geometry.h>
#include <fdem/discrete/potential_contact_force.h>

#include <algorithm>
#include <cmath>
#include <limits>

// What the contact reports besides its forces: the stored and dissipated
// energies, the bound of the stable time step, and the joints' values.
namespace fdem
{
  using namespace contact_geometry;

  double
  PotentialContactForce::joint_displacement(const JointPoint &jp) const
  {
    return jp.slip + std::abs(jp.shear) /
                       (joints[jp.joint].law.tangential_penalty * jp.length);
  }

  void
  PotentialContactForce::energy(const NodalState        &s,
                                std::vector<EnergyTerm> &terms) const
  {
    const auto &tris  = search_.triangles();
    const auto &cands = search_.candidates();
    double      En    = 0;
    for (const auto &[i, j] : cands)
      {
        const auto &tc = tris[i], &tt = tris[j];
        double      C[3][2], T[3][2];
        for (unsigned int k = 0; k < 3; ++k)
          {
            C[k][0] = search_.px(s, tc.point[k]);
            C[k][1] = search_.py(s, tc.point[k]);
            T[k][0] = search_.px(s, tt.point[k]);
            T[k][1] = search_.py(s, tt.point[k]);
          }
        // Triangles whose boxes are apart do not overlap: most candidates
        // (the list holds the pairs within the search margin).
        const auto lo_hi = [](const double P[3][2], const unsigned int d) {
          return std::minmax({P[0][d], P[1][d], P[2][d]});
        };
        bool apart = false;
        for (unsigned int d = 0; d < 2 && !apart; ++d)
          {
            const auto c = lo_hi(C, d), t = lo_hi(T, d);
            apart = c.second < t.first || t.second < c.first;
          }
        if (apart)
          continue;
        const double p = laws[tc.owner * n_owners + tt.owner].penalty;
        if (tc.free_edges)
          En += p * overlap_potential(C, T);
        if (tt.free_edges)
          En += p * overlap_potential(T, C);
      }
    double Et = 0;
    for (const auto &c : committed)
      if (c.h.k > 0)
        Et += 0.5 * c.h.T * c.h.T / c.h.k;
    bonds_.add_energy(s, joints, En);
    terms.push_back({"contact normal", En, EnergyTerm::stored});
    terms.push_back({"contact tangential", Et, EnergyTerm::stored});
    terms.push_back({"friction", dissipated_friction, EnergyTerm::dissipated});
    terms.push_back({"impact", dissipated_impact, EnergyTerm::dissipated});
    terms.push_back({"joint", dissipated_joint, EnergyTerm::dissipated});
    terms.push_back({"contact damping",
                     rigid_damping.dissipated_dashpot,
                     EnergyTerm::dissipated});
    terms.push_back({"restitution",
                     rigid_damping.dissipated_restitution,
                     EnergyTerm::dissipated});
    terms.push_back(
      {"support work", rigid_damping.support_work, EnergyTerm::work});
  }

  void
  PotentialContactForce::add_stiffness_bound(const NodalState    &s,
                                             std::vector<double> &k) const
  {
    // A node pressed a distance d into a triangle of altitude h takes
    // p L d / h from its own free edges (L their length) and about as much
    // from the target's edges inside its cells; a node between two contacts
    // twice that. The stick springs add up to ratio 3 p L / h, a joint
    // p_t L. Bound: k_i = ((4 + 3 ratio) p / h_min + p_t) L_i, with L_i
    // the free edges at node i (half the other edges of its triangles).
    const auto        &tris = search_.triangles();
    const unsigned int nn   = search_.n_nodes_total();
    if (tris.empty() || n_owners == 0)
      return;
    // One group only (a single body, no walls): nothing can ever touch.
    bool several = false;
    for (const auto &t : tris)
      several = several || t.group != tris.front().group;
    if (!several)
      return;
    if (k.size() < nn)
      k.resize(nn, 0.);
    double h_min = std::numeric_limits<double>::max();
    for (const auto &t : tris)
      {
        double X[3][2];
        for (unsigned int e = 0; e < 3; ++e)
          {
            X[e][0] = search_.px(s, t.point[e]);
            X[e][1] = search_.py(s, t.point[e]);
          }
        double longest = 0;
        for (unsigned int e = 0; e < 3; ++e)
          longest = std::max(longest,
                             std::hypot(X[(e + 1) % 3][0] - X[e][0],
                                        X[(e + 1) % 3][1] - X[e][1]));
        h_min = std::min(h_min, cross(X[0], X[1], X[2]) / longest);
      }
    std::vector<double> stiff(n_owners, 0.), joint_pt(n_owners, 0.);
    for (unsigned int a = 0; a < n_owners; ++a)
      for (unsigned int b = 0; b < n_owners; ++b)
        {
          const Law &l = laws[a * n_owners + b];
          stiff[a] =
            std::max(stiff[a], l.penalty * (4 + 3 * l.tangential_ratio));
        }
    for (const auto &J : joints)
      for (const unsigned int o : {J.owner_a, J.owner_b})
        joint_pt[o] = std::max(joint_pt[o], J.law.tangential_penalty);
    for (const auto &t : tris)
      {
        if (t.rigid)
          continue;
        for (unsigned int e = 0; e < 3; ++e)
          {
            const unsigned int a = t.point[e], b = t.point[(e + 1) % 3];
            const double       L = std::hypot(s.x[b] - s.x[a], s.y[b] - s.y[a]);
            const double       w = (t.free_edges & (1u << e)) ? 1. : 0.5;
            const double       ke =
              w * L * (stiff[t.owner] / h_min + joint_pt[t.owner]);
            k[a] += ke;
            k[b] += ke;
          }
      }
  }

  void
  PotentialContactForce::joint_values(
    const NodalState &,
    std::vector<std::pair<std::string, double>> &out) const
  {
    for (unsigned int j = 0; j < joints.size(); ++j)
      {
        double       sum = 0, max = 0, T = 0, N = 0, L = 0;
        unsigned int n = 0;
        for (const auto &jp : joint_points_)
          if (jp.joint == j && jp.touched)
            {
              const double u = joint_displacement(jp);
              sum += u;
              max = std::max(max, u);
              ++n;
              if (jp.in_contact)
                {
                  T += std::abs(jp.shear);
                  N += jp.normal;
                  L += jp.length;
                }
            }
        const std::string &nm = joints[j].name;
        out.emplace_back(nm + " mean slip", n ? sum / n : 0.);
        out.emplace_back(nm + " max slip", max);
        out.emplace_back(nm + " shear stress", L > 0 ? T / L : 0.);
        out.emplace_back(nm + " normal stress", L > 0 ? N / L : 0.);
      }
  }
} // namespace fdem
