#include <fdem/base/checkpoint.h>
#include <fdem/base/parallel.h>
#include <fdem/discrete/potential_contact_force.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

namespace fdem
{
  namespace
  {
    inline double
    cross(const double *o, const double *a, const double *b)
    {
      return (a[0] - o[0]) * (b[1] - o[1]) - (b[0] - o[0]) * (a[1] - o[1]);
    }

    // Barycentric coordinates of P in the counter-clockwise triangle T,
    // clipped to [0, 1] (P is in the overlap of two triangles, so only
    // round-off takes it outside).
    inline void
    barycentric(const double T[3][2], const double *P, double b[3])
    {
      const double area2 = cross(T[0], T[1], T[2]);
      double       sum   = 0;
      for (unsigned int j = 0; j < 3; ++j)
        {
          b[j] = std::max(0., cross(P, T[(j + 1) % 3], T[(j + 2) % 3]) / area2);
          sum += b[j];
        }
      for (unsigned int j = 0; j < 3; ++j)
        b[j] = sum > 0 ? b[j] / sum : 1. / 3;
    }

    // Along the contactor edge A + s (B - A), s in [0, 1], the potential of
    // the target triangle T (counter-clockwise) is phi = 3 min_j b_j, b_j
    // its barycentric coordinates, linear in s. Integrates phi (1 - s),
    // phi s and phi b_j over the part of the edge inside T. phi is linear
    // between the points where two b_j are equal, so Simpson's rule on those
    // pieces is exact for the quadratic integrands.
    bool
    edge_integrals(const double *A,
                   const double *B,
                   const double  T[3][2],
                   double       &I0,
                   double       &I1,
                   double        Ib[3])
    {
      const double area2 = cross(T[0], T[1], T[2]);
      if (!(area2 > 0))
        return false;
      double bA[3], bB[3], d[3];
      for (unsigned int j = 0; j < 3; ++j)
        {
          const unsigned int k = (j + 1) % 3, l = (j + 2) % 3;
          bA[j] = cross(A, T[k], T[l]) / area2;
          bB[j] = cross(B, T[k], T[l]) / area2;
          d[j]  = bB[j] - bA[j];
        }
      double s0 = 0, s1 = 1;
      for (unsigned int j = 0; j < 3; ++j)
        if (d[j] == 0)
          {
            if (bA[j] < 0)
              return false;
          }
        else
          {
            const double sc = -bA[j] / d[j];
            if (d[j] > 0)
              s0 = std::max(s0, sc);
            else
              s1 = std::min(s1, sc);
          }
      if (!(s1 > s0))
        return false;
      double       br[5];
      unsigned int n = 0;
      br[n++]        = s0;
      for (unsigned int j = 0; j < 3; ++j)
        for (unsigned int k = j + 1; k < 3; ++k)
          {
            const double den = d[j] - d[k];
            if (den != 0)
              {
                const double sc = (bA[k] - bA[j]) / den;
                if (sc > s0 && sc < s1)
                  br[n++] = sc;
              }
          }
      br[n++] = s1;
      for (unsigned int i = 1; i < n; ++i)
        for (unsigned int j = i; j > 0 && br[j] < br[j - 1]; --j)
          std::swap(br[j], br[j - 1]);
      I0 = I1 = Ib[0] = Ib[1] = Ib[2] = 0;
      for (unsigned int q = 0; q + 1 < n; ++q)
        {
          const double sa = br[q], sb = br[q + 1];
          if (!(sb > sa))
            continue;
          const double h     = (sb - sa) / 6;
          const double sp[3] = {sa, 0.5 * (sa + sb), sb};
          const double wp[3] = {h, 4 * h, h};
          for (unsigned int r = 0; r < 3; ++r)
            {
              const double s = sp[r];
              double       b[3];
              for (unsigned int j = 0; j < 3; ++j)
                b[j] = bA[j] + s * d[j];
              const double phi = 3 * std::max(0., std::min({b[0], b[1], b[2]}));
              const double w   = wp[r] * phi;
              I0 += w * (1 - s);
              I1 += w * s;
              for (unsigned int j = 0; j < 3; ++j)
                Ib[j] += w * b[j];
            }
        }
      return I0 + I1 > 0;
    }

    // The normal force of one pair of triangles: the first three points are
    // the contactor c, the last three the target t; each acts as contactor
    // with its free edges in turn. f: forces on the six points; F: their sum
    // on c; P: the force-weighted point of application; w: the total force
    // magnitude sum.
    struct PairForce
    {
      double       f[6][2];
      double       F[2];
      double       P[2];
      double       w;
      unsigned int target;
      double       bc[3], bt[3];
    };

    // Whether the closed half-plane behind one edge of a triangle holds
    // the other triangle whole: an edge normal of one of them separates
    // them (separating axis theorem; for two convex polygons the edge
    // normals suffice). Triangles that only touch are separated too: the
    // potential of a triangle vanishes on its boundary, so their contact
    // force is zero. X as in pair_force(), both counter-clockwise.
    inline bool
    separated(const double X[6][2])
    {
      for (unsigned int o = 0; o < 6; o += 3)
        {
          const unsigned int other = 3 - o;
          for (unsigned int e = 0; e < 3; ++e)
            {
              const double *a  = X[o + e];
              const double *b  = X[o + (e + 1) % 3];
              const double  nx = b[1] - a[1], ny = a[0] - b[0]; // outward
              const double  d   = nx * a[0] + ny * a[1];
              bool          out = true;
              for (unsigned int k = 0; k < 3; ++k)
                out &= nx * X[other + k][0] + ny * X[other + k][1] >= d;
              if (out)
                return true;
            }
        }
      return false;
    }

    bool
    pair_force(const double        X[6][2],
               const unsigned char free_c,
               const unsigned char free_t,
               const double        p,
               PairForce          &out)
    {
      for (auto &f : out.f)
        f[0] = f[1] = 0;
      double wsum = 0, Px = 0, Py = 0;
      for (unsigned int dir = 0; dir < 2; ++dir)
        {
          const unsigned int  oc   = dir ? 3 : 0;
          const unsigned int  ot   = dir ? 0 : 3;
          const unsigned char mask = dir ? free_t : free_c;
          if (!mask)
            continue;
          const double T[3][2] = {{X[ot][0], X[ot][1]},
                                  {X[ot + 1][0], X[ot + 1][1]},
                                  {X[ot + 2][0], X[ot + 2][1]}};
          for (unsigned int e = 0; e < 3; ++e)
            {
              if (!(mask & (1u << e)))
                continue;
              const unsigned int a = oc + e, b = oc + (e + 1) % 3;
              double             I0, I1, Ib[3];
              if (!edge_integrals(X[a], X[b], T, I0, I1, Ib))
                continue;
              // L n, n the outward normal of the counter-clockwise edge.
              const double nx = X[b][1] - X[a][1];
              const double ny = -(X[b][0] - X[a][0]);
              out.f[a][0] -= p * I0 * nx;
              out.f[a][1] -= p * I0 * ny;
              out.f[b][0] -= p * I1 * nx;
              out.f[b][1] -= p * I1 * ny;
              for (unsigned int j = 0; j < 3; ++j)
                {
                  out.f[ot + j][0] += p * Ib[j] * nx;
                  out.f[ot + j][1] += p * Ib[j] * ny;
                }
              const double w  = p * std::sqrt(nx * nx + ny * ny) * (I0 + I1);
              const double sb = I1 / (I0 + I1);
              Px += w * (X[a][0] + sb * (X[b][0] - X[a][0]));
              Py += w * (X[a][1] + sb * (X[b][1] - X[a][1]));
              wsum += w;
            }
        }
      if (!(wsum > 0))
        return false;
      out.F[0] = out.f[0][0] + out.f[1][0] + out.f[2][0];
      out.F[1] = out.f[0][1] + out.f[1][1] + out.f[2][1];
      out.P[0] = Px / wsum;
      out.P[1] = Py / wsum;
      out.w    = wsum;
      return true;
    }

    // Sutherland-Hodgman: the part of polygon `poly` inside the
    // counter-clockwise triangle S.
    std::vector<std::array<double, 2>>
    clip(std::vector<std::array<double, 2>> poly, const double S[3][2])
    {
      for (unsigned int e = 0; e < 3 && !poly.empty(); ++e)
        {
          const double                      *a = S[e], *b = S[(e + 1) % 3];
          std::vector<std::array<double, 2>> out;
          for (std::size_t i = 0; i < poly.size(); ++i)
            {
              const auto  &P  = poly[i];
              const auto  &Q  = poly[(i + 1) % poly.size()];
              const double dp = cross(a, b, P.data());
              const double dq = cross(a, b, Q.data());
              if (dp >= 0)
                out.push_back(P);
              if ((dp >= 0) != (dq >= 0))
                {
                  const double r = dp / (dp - dq);
                  out.push_back(
                    {{P[0] + r * (Q[0] - P[0]), P[1] + r * (Q[1] - P[1])}});
                }
            }
          poly = std::move(out);
        }
      return poly;
    }

    // Integral of the potential of T over the overlap of C and T: on the
    // sub-triangle of T made of edge (T[i+1], T[i+2]) and the centroid,
    // phi = 3 b_i is linear, so the integral is the clipped area times
    // phi at the centroid of the clipped polygon.
    double
    overlap_potential(const double C[3][2], const double T[3][2])
    {
      const double G[2] = {(T[0][0] + T[1][0] + T[2][0]) / 3,
                           (T[0][1] + T[1][1] + T[2][1]) / 3};
      double       sum  = 0;
      for (unsigned int i = 0; i < 3; ++i)
        {
          const unsigned int k = (i + 1) % 3, l = (i + 2) % 3;
          const double       S[3][2] = {{T[k][0], T[k][1]},
                                        {T[l][0], T[l][1]},
                                        {G[0], G[1]}};
          const auto         poly    = clip({{{C[0][0], C[0][1]}},
                                             {{C[1][0], C[1][1]}},
                                             {{C[2][0], C[2][1]}}},
                                 S);
          if (poly.size() < 3)
            continue;
          double a = 0, cx = 0, cy = 0;
          for (std::size_t j = 1; j + 1 < poly.size(); ++j)
            {
              const double t =
                0.5 * cross(poly[0].data(), poly[j].data(), poly[j + 1].data());
              a += t;
              cx += t * (poly[0][0] + poly[j][0] + poly[j + 1][0]) / 3;
              cy += t * (poly[0][1] + poly[j][1] + poly[j + 1][1]) / 3;
            }
          if (!(a > 0))
            continue;
          const double P[2] = {cx / a, cy / a};
          sum += a * 3 *
                 std::max(0., cross(P, T[k], T[l]) / cross(T[0], T[1], T[2]));
        }
      return sum;
    }
  } // namespace

  void
  PotentialContactForce::set_n_owners(const unsigned int n)
  {
    n_owners = n;
    laws.assign(n * n, Law());
    wall_loads_.assign(n, WallLoad());
  }

  void
  PotentialContactForce::set_law(const unsigned int a,
                                 const unsigned int b,
                                 const Law         &law)
  {
    laws[a * n_owners + b] = law;
    laws[b * n_owners + a] = law;
  }

  unsigned int
  PotentialContactForce::add_joint(
    const std::string                                     &name,
    const JointShearLaw                                   &law,
    const unsigned int                                     owner_a,
    const unsigned int                                     owner_b,
    const std::set<std::pair<unsigned int, unsigned int>> &edges)
  {
    joints.push_back({name,
                      law,
                      std::min(owner_a, owner_b),
                      std::max(owner_a, owner_b),
                      edges});
    prepared_for = static_cast<unsigned long>(-1);
    return joints.size() - 1;
  }

  double
  PotentialContactForce::joint_displacement(const JointPoint &jp) const
  {
    return jp.slip + std::abs(jp.shear) /
                       (joints[jp.joint].law.tangential_penalty * jp.length);
  }

  void
  PotentialContactForce::prepare_triangles(const NodalState &s)
  {
    if (prepared_for == search_.version())
      return;
    prepared_for     = search_.version();
    const auto &tris = search_.triangles();
    const auto  nt   = tris.size();
    tri_length.assign(nt, 0);
    tri_height.assign(nt, 0);
    tri_joint_point.assign(nt, -1);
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
        for (unsigned int e = 0; e < 3; ++e)
          {
            const unsigned int p = t.point[e];
            X[e][0]              = search_.reference_px(s, p);
            X[e][1]              = search_.reference_py(s, p);
          }
        double longest = 0, free_length = 0;
        for (unsigned int e = 0; e < 3; ++e)
          {
            L[e]    = std::hypot(X[(e + 1) % 3][0] - X[e][0],
                              X[(e + 1) % 3][1] - X[e][1]);
            longest = std::max(longest, L[e]);
            if (t.free_edges & (1u << e))
              free_length += L[e];
          }
        tri_length[i] = free_length > 0 ? free_length : longest;
        tri_height[i] = cross(X[0], X[1], X[2]) / longest;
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
    keys_for      = static_cast<unsigned long>(-1);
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
    // new keys come sorted by (triangle, group): a merge.
    std::vector<Key>          old_keys    = std::move(keys);
    std::vector<unsigned int> old_tri     = std::move(key_tri);
    std::vector<History>      old_history = std::move(history);
    keys.clear();
    key_tri.clear();
    key_begin.clear();
    history.clear();
    std::size_t o = 0; // merge position in the old keys
    for (unsigned int q = 0; q < cands.size(); ++q)
      {
        const unsigned int i = cands[q].first;
        const auto        &c = tris[i];
        const Key          key{c.owner, c.cell, tris[cands[q].second].group};
        if (q > 0 && i == cands[q - 1].first &&
            tris[cands[q - 1].second].group == key.group)
          continue;
        keys.push_back(key);
        key_tri.push_back(i);
        key_begin.push_back(q);
        while (o < old_keys.size() &&
               (old_tri[o] < i ||
                (old_tri[o] == i && old_keys[o].group < key.group)))
          ++o;
        history.push_back(o < old_keys.size() && old_tri[o] == i &&
                              old_keys[o].group == key.group ?
                            old_history[o] :
                            History());
      }
    key_begin.push_back(cands.size());
    pending.assign(keys.size(), Pending());
  }

  void
  PotentialContactForce::add_forces(NodalState &s, const double dt)
  {
    const auto t0 = std::chrono::steady_clock::now();
    prepare_triangles(s);
    if (!bonds_built)
      build_bonds(s);
    add_bond_forces(s);
    if (search_.update(s) || keys_for != search_.n_rebuilds())
      rebuild_keys();
    const auto t1 = std::chrono::steady_clock::now();
    seconds_search += std::chrono::duration<double>(t1 - t0).count();
    last_dt = dt;
    removed.clear();
    levers.clear();
    active_pairs = 0;
    sum_normal   = 0;

    const auto        &tris  = search_.triangles();
    const auto        &cands = search_.candidates();
    const unsigned int nn    = search_.n_nodes_total();
    auto               vel   = [&](const unsigned int p, const unsigned int d) {
      return p < nn ? (d ? s.vy[p] : s.vx[p]) : 0.;
    };
    auto add = [&](ContactChunk      &out,
                   const unsigned int p,
                   const double       gx,
                   const double       gy) {
      if (p < nn)
        out.adds.push_back({p, gx, gy});
    };

    // The contacts (runs of candidates with one first triangle) in chunks
    // of a fixed size over threads. Each chunk lists its nodal forces in
    // the order of a serial loop; they are added below chunk by chunk, so
    // the forces are those of the serial loop, bit for bit, for any thread
    // count.
    const std::size_t n_chunks =
      (keys.size() + parallel::contact_chunk_size - 1) /
      parallel::contact_chunk_size;
    if (contact_chunks.size() < n_chunks)
      contact_chunks.resize(n_chunks);
    for (auto &c : contact_chunks)
      {
        c.adds.clear();
        c.wall_adds.clear();
        c.removed.clear();
        c.levers.clear();
        c.active_pairs = 0;
        c.k0 = c.k1 = 0;
        c.overlap   = Overlap();
      }
    // The boxes of the triangles once per step, not once per candidate.
    tri_box.resize(4 * tris.size());
    parallel::for_range(tris.size(),
                        [&](const std::size_t i0, const std::size_t i1) {
                          for (std::size_t i = i0; i < i1; ++i)
                            {
                              const auto  &t  = tris[i];
                              const double x0 = search_.px(s, t.point[0]),
                                           x1 = search_.px(s, t.point[1]),
                                           x2 = search_.px(s, t.point[2]);
                              const double y0 = search_.py(s, t.point[0]),
                                           y1 = search_.py(s, t.point[1]),
                                           y2 = search_.py(s, t.point[2]);
                              double *b       = &tri_box[4 * i];
                              b[0]            = std::min({x0, x1, x2});
                              b[1]            = std::max({x0, x1, x2});
                              b[2]            = std::min({y0, y1, y2});
                              b[3]            = std::max({y0, y1, y2});
                            }
                        });
    const double *box      = tri_box.data();
    const auto    contacts = [&](const std::size_t k0, const std::size_t k1) {
      ContactChunk &out = contact_chunks[k0 / parallel::contact_chunk_size];
      out.k0            = k0;
      out.k1            = k1;
      std::vector<PairForce> pf;
      pf.reserve(16);
      for (std::size_t k = k0; k < k1; ++k)
        {
          Pending       &pd     = pending[k];
          const History &old    = history[k];
          pd                    = Pending();
          const unsigned int ci = cands[key_begin[k]].first;
          const auto        &tc = tris[ci];
          double             X[6][2];
          for (unsigned int i = 0; i < 3; ++i)
            {
              X[i][0] = search_.px(s, tc.point[i]);
              X[i][1] = search_.py(s, tc.point[i]);
            }
          const double *cb = &box[4 * ci];
          pf.clear();
          double N[2] = {0, 0}, wsum = 0, vr[2] = {0, 0};
          // Force-weighted point and the two sides' velocities there.
          double       Pw[2] = {0, 0}, vcw[2] = {0, 0}, vtw[2] = {0, 0};
          unsigned int other = 0;
          for (unsigned int q = key_begin[k]; q < key_begin[k + 1]; ++q)
            {
              const unsigned int tj = cands[q].second;
              const double      *tb = &box[4 * tj];
              // One branch for the four tests: about half the candidates
              // are rejected here, at random.
              if ((tb[1] < cb[0]) | (tb[0] > cb[1]) | (tb[3] < cb[2]) |
                  (tb[2] > cb[3]))
                continue;
              const auto &tt = tris[tj];
              for (unsigned int i = 0; i < 3; ++i)
                {
                  X[3 + i][0] = search_.px(s, tt.point[i]);
                  X[3 + i][1] = search_.py(s, tt.point[i]);
                }
              if (separated(X))
                continue;
              const Law &law = laws[tc.owner * n_owners + tt.owner];
              PairForce  r;
              if (!pair_force(X, tc.free_edges, tt.free_edges, law.penalty, r))
                continue;
              if (pf.empty())
                other = tt.owner;
              r.target              = tj;
              const double Tc[3][2] = {{X[0][0], X[0][1]},
                                       {X[1][0], X[1][1]},
                                       {X[2][0], X[2][1]}};
              const double Tt[3][2] = {{X[3][0], X[3][1]},
                                       {X[4][0], X[4][1]},
                                       {X[5][0], X[5][1]}};
              barycentric(Tc, r.P, r.bc);
              barycentric(Tt, r.P, r.bt);
              for (unsigned int d = 0; d < 2; ++d)
                {
                  double vc = 0, vt = 0;
                  for (unsigned int i = 0; i < 3; ++i)
                    {
                      vc += r.bc[i] * vel(tc.point[i], d);
                      vt += r.bt[i] * vel(tt.point[i], d);
                    }
                  vr[d] += r.w * (vc - vt);
                  vcw[d] += r.w * vc;
                  vtw[d] += r.w * vt;
                  Pw[d] += r.w * r.P[d];
                }
              N[0] += r.F[0];
              N[1] += r.F[1];
              wsum += r.w;
              pf.push_back(r);
            }
          const int jp =
            tri_joint_point[ci] >= 0 &&
                joints[joint_points_[tri_joint_point[ci]].joint].owner_b ==
                  other ?
                 tri_joint_point[ci] :
                 -1;
          if (pf.empty())
            {
              // Contact lost: the energy of the stick spring is released.
              pd.joint_point = tri_joint_point[ci];
              continue;
            }
          pd.active      = true;
          pd.joint_point = jp;
          const Law &law = laws[tc.owner * n_owners + other];
          out.active_pairs += pf.size();
          const double Nn = std::sqrt(N[0] * N[0] + N[1] * N[1]);
          const double nx = Nn > 0 ? N[0] / Nn : 0, ny = Nn > 0 ? N[1] / Nn : 0;
          const double tx = -ny, ty = nx;

          // Dissipative impact law on the normalised overlap a.
          const double a     = Nn / (law.penalty * tri_length[ci]);
          double       scale = 1;
          pd.h.a_max         = std::max(a, old.a_max);
          if (a > out.overlap.a)
            {
              out.overlap.a     = a;
              out.overlap.owner = tc.owner;
              out.overlap.other = other;
              out.overlap.x     = (X[0][0] + X[1][0] + X[2][0]) / 3;
              out.overlap.y     = (X[0][1] + X[1][1] + X[2][1]) / 3;
            }
          if (a < old.a_max && law.exponent != 1)
            scale = std::pow(a / old.a_max, law.exponent - 1);
          const double normal = scale * Nn;
          pd.normal           = normal;

          // Tangential stick spring, capped by Coulomb or by the joint law.
          double kt, Tmax;
          if (jp >= 0)
            {
              const auto &J = joints[joint_points_[jp].joint];
              const auto  L = joint_points_[jp].length;
              kt            = J.law.tangential_penalty * L;
              const double u =
                joint_points_[jp].slip + (old.k > 0 ? std::abs(old.T) / kt : 0);
              Tmax = J.law.strength(normal / L, u) * L;
            }
          else
            {
              kt = law.tangential_ratio * 3 * law.penalty * tri_length[ci] /
                   tri_height[ci];
              Tmax = law.tan_friction * normal;
            }
          const double du = (vr[0] * tx + vr[1] * ty) / wsum * dt;
          // A change of stiffness (a new joint point length) rescales the
          // spring at constant elastic displacement.
          const double T0 = old.k > 0 ? old.T * kt / old.k : 0;
          const double Tt = T0 - kt * du;
          double       T  = Tt;
          // While the initial state settles the contacts stick: the
          // gravity equilibrium forms with elastic joints, and the strength
          // acts from time zero on.
          if (hold_tangential_)
            Tmax = std::max(Tmax, std::abs(Tt));
          if (std::abs(Tt) > Tmax)
            {
              // Return mapping: the plastic slip is the excess of the trial
              // force over the stiffness.
              T       = std::copysign(Tmax, Tt);
              pd.slip = std::abs(Tt - T) / kt;
            }
          pd.h.T    = T;
          pd.h.k    = kt;
          pd.Tmax   = Tmax;
          pd.node_t = tris[pf.front().target].point[0];
          pd.other  = other;
          for (unsigned int d = 0; d < 2; ++d)
            {
              pd.P[d]  = Pw[d] / wsum;
              pd.vc[d] = vcw[d] / wsum;
              pd.vt[d] = vtw[d] / wsum;
            }
          pd.vt_old = (vr[0] * tx + vr[1] * ty) / wsum;
          pd.t[0]   = tx;
          pd.t[1]   = ty;
          pd.n[0]   = nx;
          pd.n[1]   = ny;
          pd.begin  = out.levers.size();

          for (const auto &r : pf)
            {
              const auto  &tt = tris[r.target];
              const double om = r.w / wsum;
              // A pair with a wall: its forces on the body are kept for
              // what the wall receives.
              const int  wall = tt.rigid ? int(tt.owner) :
                                   tc.rigid ? int(tc.owner) :
                                              -1;
              const auto add_w =
                [&](const unsigned int p, const double gx, const double gy) {
                  add(out, p, gx, gy);
                  if (wall >= 0 && p < nn)
                    out.wall_adds.push_back(
                      {p, unsigned(wall), gx, gy, gx * s.vx[p] + gy * s.vy[p]});
                };
              for (unsigned int i = 0; i < 6; ++i)
                {
                  const unsigned int p = i < 3 ? tc.point[i] : tt.point[i - 3];
                  add_w(p, scale * r.f[i][0], scale * r.f[i][1]);
                  if (scale < 1 && p < nn)
                    {
                      const double gx = (1 - scale) * r.f[i][0],
                                   gy = (1 - scale) * r.f[i][1];
                      out.removed.push_back(
                        {p, gx, gy, gx * s.vx[p] + gy * s.vy[p]});
                    }
                }
              // Tangential forces at the pair's point, on c through its
              // barycentric coordinates, on t against them.
              const double gx = om * T * tx;
              const double gy = om * T * ty;
              for (unsigned int i = 0; i < 3; ++i)
                {
                  add_w(tc.point[i], r.bc[i] * gx, r.bc[i] * gy);
                  add_w(tt.point[i], -r.bt[i] * gx, -r.bt[i] * gy);
                  if (tc.point[i] < nn)
                    out.levers.push_back({tc.point[i], om * r.bc[i]});
                  if (tt.point[i] < nn)
                    out.levers.push_back({tt.point[i], -om * r.bt[i]});
                }
            }
          pd.end = out.levers.size();
        }
    };
    parallel::for_range(keys.size(), contacts, parallel::contact_chunk_size);

    double *fx = s.fx.data(), *fy = s.fy.data();
    wall_adds.clear();
    for (auto &c : contact_chunks)
      {
        wall_adds.insert(wall_adds.end(),
                         c.wall_adds.begin(),
                         c.wall_adds.end());
        if (c.overlap.a > largest_overlap_.a)
          largest_overlap_ = c.overlap;
        for (const auto &a : c.adds)
          {
            fx[a.node] += a.gx;
            fy[a.node] += a.gy;
          }
        const unsigned int offset = levers.size();
        levers.insert(levers.end(), c.levers.begin(), c.levers.end());
        removed.insert(removed.end(), c.removed.begin(), c.removed.end());
        active_pairs += c.active_pairs;
        for (std::size_t k = c.k0; k < c.k1; ++k)
          if (pending[k].active)
            {
              pending[k].begin += offset;
              pending[k].end += offset;
            }
      }
    for (std::size_t k = 0; k < keys.size(); ++k)
      if (pending[k].active)
        sum_normal += pending[k].normal;

    // Restitution and tangential damping in the fragments' rigid motion,
    // on the active contacts in key order (serial: the same for any thread
    // count).
    if (rigid_damping.enabled())
      {
        damped_contacts.clear();
        for (std::size_t k = 0; k < keys.size(); ++k)
          {
            const Pending &pd = pending[k];
            if (!pd.active || !(pd.normal > 0))
              continue;
            const auto &tc  = tris[key_tri[k]];
            const Law  &law = laws[tc.owner * n_owners + pd.other];
            RigidBodyContactDamping::Contact c;
            c.node_c  = tc.point[0];
            c.node_t  = pd.node_t;
            c.owner_c = tc.owner;
            c.owner_t = pd.other;
            for (unsigned int d = 0; d < 2; ++d)
              {
                c.P[d]  = pd.P[d];
                c.n[d]  = pd.n[d];
                c.t[d]  = pd.t[d];
                c.vc[d] = pd.vc[d];
                c.vt[d] = pd.vt[d];
              }
            c.N                = pd.normal;
            c.T                = pd.h.T;
            c.Tmax             = pd.Tmax;
            c.kt               = pd.h.k;
            c.restitution      = law.restitution;
            c.tangential_ratio = law.tangential_damping;
            damped_contacts.push_back(c);
          }
        rigid_damping.add_forces(s, dt, damped_contacts);
      }
    seconds_total +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
        .count();
  }

  void
  PotentialContactForce::end_step(const NodalState &s)
  {
    if (rigid_damping.enabled())
      rigid_damping.end_step(s);
    for (auto &jp : joint_points_)
      jp.in_contact = false;
    // The work of the tangential forces over the step, with the
    // new half-step velocities, less the change of the springs' energy, is
    // what friction (or the joint) dissipated.
    for (unsigned int k = 0; k < keys.size(); ++k)
      {
        const Pending &pd = pending[k];
        const double   E0 = history[k].k > 0 ?
                              0.5 * history[k].T * history[k].T / history[k].k :
                              0.;
        double         E1 = 0, work_t = 0;
        if (pd.active)
          {
            E1        = 0.5 * pd.h.T * pd.h.T / pd.h.k;
            double vt = 0;
            for (unsigned int q = pd.begin; q < pd.end; ++q)
              {
                const auto &[p, c] = levers[q];
                vt += c * (pd.t[0] * s.vx[p] + pd.t[1] * s.vy[p]);
              }
            work_t = pd.h.T * 0.5 * (vt + pd.vt_old) * last_dt;
          }
        const double d = -work_t - (E1 - E0);
        (pd.joint_point >= 0 ? dissipated_joint : dissipated_friction) += d;
        history[k] = pd.h;
        if (pd.joint_point >= 0 && pd.active)
          {
            auto &jp = joint_points_[pd.joint_point];
            jp.slip += pd.slip;
            jp.shear      = pd.h.T;
            jp.normal     = pd.normal;
            jp.in_contact = true;
            jp.touched    = true;
          }
      }
    for (const auto &r : removed)
      dissipated_impact +=
        0.5 * (r.gx * s.vx[r.node] + r.gy * s.vy[r.node] + r.power_old) *
        last_dt;
    // The wall takes the opposite of its contacts' forces on the bodies,
    // and the work they do on the bodies with the new half-step velocities.
    for (auto &w : wall_loads_)
      w.fx = w.fy = 0;
    for (const auto &a : wall_adds)
      {
        auto &w = wall_loads_[a.wall];
        w.fx -= a.gx;
        w.fy -= a.gy;
        w.energy -= 0.5 *
                    (a.gx * s.vx[a.node] + a.gy * s.vy[a.node] + a.power_old) *
                    last_dt;
      }
    for (auto &w : wall_loads_)
      {
        w.impulse_x += w.fx * last_dt;
        w.impulse_y += w.fy * last_dt;
        w.peak_force = std::max(w.peak_force, std::hypot(w.fx, w.fy));
      }
    // A bond whose tensile stress reached the strength breaks; its elastic
    // energy is released.
    for (auto &bd : bonds)
      if (bd.intact)
        {
          const auto  &law = joints[bd.joint].law;
          const double o   = (s.x[bd.b] - s.x[bd.a]) * bd.n[0] +
                           (s.y[bd.b] - s.y[bd.a]) * bd.n[1];
          if (law.tangential_penalty * o >= law.tensile_strength)
            {
              bd.intact = false;
              dissipated_joint +=
                0.5 * law.tangential_penalty * bd.length * o * o;
            }
        }
  }

  void
  PotentialContactForce::build_bonds(const NodalState &s)
  {
    bonds_built = true;
    // Nodes of each joint's second side by reference position.
    std::map<std::pair<double, double>, unsigned int> node_at;
    for (const auto &t : search_.triangles())
      for (const unsigned int p : t.point)
        if (p < s.n_nodes())
          for (const auto &J : joints)
            if (J.law.tensile_strength > 0 && s.body[p] == J.owner_b)
              node_at[{s.X[p], s.Y[p]}] = p;
    std::map<std::pair<unsigned int, unsigned int>, unsigned int> index;
    for (const auto &t : search_.triangles())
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
  PotentialContactForce::add_bond_forces(NodalState &s)
  {
    for (const auto &bd : bonds)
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
        const double p = laws[tc.owner * n_owners + tt.owner].penalty;
        if (tc.free_edges)
          En += p * overlap_potential(C, T);
        if (tt.free_edges)
          En += p * overlap_potential(T, C);
      }
    double Et = 0;
    for (const auto &h : history)
      if (h.k > 0)
        Et += 0.5 * h.T * h.T / h.k;
    for (const auto &bd : bonds)
      if (bd.intact)
        {
          const double o = (s.x[bd.b] - s.x[bd.a]) * bd.n[0] +
                           (s.y[bd.b] - s.y[bd.a]) * bd.n[1];
          if (o > 0)
            En +=
              0.5 * joints[bd.joint].law.tangential_penalty * bd.length * o * o;
        }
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

  double
  PotentialContactForce::eigenvalue_bound(const NodalState &s) const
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
      return 0;
    // One group only (a single body, no walls): nothing can ever touch.
    bool several = false;
    for (const auto &t : tris)
      several = several || t.group != tris.front().group;
    if (!several)
      return 0;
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
    std::vector<double> k(nn, 0.);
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
    double lambda = 0;
    for (unsigned int i = 0; i < nn; ++i)
      if (k[i] > 0)
        lambda = std::max(lambda, k[i] * s.inv_mass[i]);
    return lambda;
  }

  std::string
  PotentialContactForce::joint_points_vtu(const NodalState &s) const
  {
    const unsigned int n = joint_points_.size();
    std::ostringstream out;
    out.precision(9);
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" "
           "version=\"0.1\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\""
        << n << "\" NumberOfCells=\"" << n << "\">\n<Points>\n"
        << "<DataArray type=\"Float64\" NumberOfComponents=\"3\" "
           "format=\"ascii\">\n";
    for (const auto &jp : joint_points_)
      out << 0.5 * (s.x[jp.a] + s.x[jp.b]) << " "
          << 0.5 * (s.y[jp.a] + s.y[jp.b]) << " 0\n";
    out << "</DataArray>\n</Points>\n<Cells>\n"
        << "<DataArray type=\"Int32\" Name=\"connectivity\" "
           "format=\"ascii\">\n";
    for (unsigned int i = 0; i < n; ++i)
      out << i << "\n";
    out << "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" "
           "format=\"ascii\">\n";
    for (unsigned int i = 0; i < n; ++i)
      out << i + 1 << "\n";
    out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" "
           "format=\"ascii\">\n";
    for (unsigned int i = 0; i < n; ++i)
      out << "1\n";
    out << "</DataArray>\n</Cells>\n<PointData>\n";
    auto field = [&](const std::string &name, auto value) {
      out << "<DataArray type=\"Float64\" Name=\"" << name
          << "\" format=\"ascii\">\n";
      for (const auto &jp : joint_points_)
        out << value(jp) << "\n";
      out << "</DataArray>\n";
    };
    field("joint", [](const JointPoint &jp) { return double(jp.joint); });
    field("shear_displacement",
          [this](const JointPoint &jp) { return joint_displacement(jp); });
    field("shear_stress", [](const JointPoint &jp) {
      return jp.in_contact ? std::abs(jp.shear) / jp.length : 0.;
    });
    field("normal_stress", [](const JointPoint &jp) {
      return jp.in_contact ? jp.normal / jp.length : 0.;
    });
    field("in_contact",
          [](const JointPoint &jp) { return jp.in_contact ? 1. : 0.; });
    out << "</PointData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
    return out.str();
  }

  void
  PotentialContactForce::probes(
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
    g.write("bonds_built", static_cast<unsigned long>(bonds_built));
    write_member(g, "bond_joint", bonds, &JointBond::joint);
    write_member(g, "bond_a", bonds, &JointBond::a);
    write_member(g, "bond_b", bonds, &JointBond::b);
    write_member(g, "bond_length", bonds, &JointBond::length);
    write_member(g, "bond_intact", bonds, &JointBond::intact);
    std::vector<double> normals;
    for (const auto &b : bonds)
      normals.insert(normals.end(), {b.n[0], b.n[1]});
    g.write("bond_normal", normals);
    g.write("dissipated_friction", dissipated_friction);
    g.write("dissipated_impact", dissipated_impact);
    g.write("dissipated_joint", dissipated_joint);
    rigid_damping.save(g.group("rigid_body_damping"));
    const auto &o = largest_overlap_;
    g.write(
      "largest_overlap",
      std::vector<double>{o.a, double(o.owner), double(o.other), o.x, o.y});
    const auto &w = wall_loads_;
    write_member(g, "wall_fx", w, &WallLoad::fx);
    write_member(g, "wall_fy", w, &WallLoad::fy);
    write_member(g, "wall_impulse_x", w, &WallLoad::impulse_x);
    write_member(g, "wall_impulse_y", w, &WallLoad::impulse_y);
    write_member(g, "wall_energy", w, &WallLoad::energy);
    write_member(g, "wall_peak_force", w, &WallLoad::peak_force);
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
    g.read("bonds_built", bonds_built);
    read_member(g, "bond_joint", bonds, &JointBond::joint);
    read_member(g, "bond_a", bonds, &JointBond::a);
    read_member(g, "bond_b", bonds, &JointBond::b);
    read_member(g, "bond_length", bonds, &JointBond::length);
    read_member(g, "bond_intact", bonds, &JointBond::intact);
    std::vector<double> normals;
    g.read("bond_normal", normals);
    if (normals.size() != 2 * bonds.size() || history.size() != keys.size() ||
        key_begin.size() != (keys.empty() ? key_begin.size() : keys.size() + 1))
      throw InputError(g.file() + ": bad contact state in the checkpoint");
    for (std::size_t k = 0; k < bonds.size(); ++k)
      {
        bonds[k].n[0] = normals[2 * k];
        bonds[k].n[1] = normals[2 * k + 1];
      }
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
    const std::size_t n_walls = wall_loads_.size();
    auto             &w       = wall_loads_;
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
