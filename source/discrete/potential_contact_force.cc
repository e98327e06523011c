#include <fdem/base/checkpoint.h>
#include <fdem/base/parallel.h>
#include <fdem/discrete/contact_geometry.h>
#include <fdem/discrete/contact_laws.h>
#include <fdem/discrete/potential_contact_force.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>

namespace fdem
{
  using namespace contact_geometry;

  void
  PotentialContactForce::set_n_owners(const unsigned int n)
  {
    n_owners = n;
    laws.assign(n * n, Law());
    walls_.set_n_owners(n);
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

  // Long on purpose: the hot loop kept in one piece for the compiler.
  void
  PotentialContactForce::add_forces(NodalState &s, const double dt)
  {
    const auto t0 = std::chrono::steady_clock::now();
    prepare_triangles(s);
    if (!bonds_.built())
      bonds_.build(s, search_.triangles(), joints);
    bonds_.add_forces(s, joints);
    if (search_.update(s) || keys_for != search_.n_rebuilds())
      rebuild_keys();
    const auto t1 = std::chrono::steady_clock::now();
    seconds_search += std::chrono::duration<double>(t1 - t0).count();
    last_dt      = dt;
    active_pairs = 0;
    sum_normal   = 0;

    const auto        &tris  = search_.triangles();
    const auto        &cands = search_.candidates();
    const unsigned int nn    = search_.n_nodes_total();
    auto               vel   = [&](const unsigned int p, const unsigned int d) {
      return p < nn ? (d ? s.vy[p] : s.vx[p]) : 0.;
    };
    // On one thread the forces go straight to the nodes, in the order the
    // chunks' lists would add them.
    const bool one_chunk = parallel::n_threads() == 1;
    double    *fx = s.fx.data(), *fy = s.fy.data();
    auto       add = [&](ContactChunk      &out,
                   const unsigned int p,
                   const double       gx,
                   const double       gy) {
      if (p < nn)
        {
          if (one_chunk)
            {
              fx[p] += gx;
              fy[p] += gy;
            }
          else
            {
              // Written in place: a record built on the stack and copied
              // in stalled on its store forwarding (perf annotate).
              NodalAdd &a = out.adds->emplace_back();
              a.node      = p;
              a.gx        = gx;
              a.gy        = gy;
            }
        }
    };

    // The contacts (runs of candidates with one first triangle) in chunks
    // of a fixed size over threads. Each chunk lists its nodal forces in
    // the order of a serial loop; they are added below chunk by chunk, so
    // the forces are those of the serial loop, bit for bit, for any thread
    // count.
    // (One chunk on one thread. Chunks beyond those of this step are let
    // go: a chunk's lists keep what they held at their largest.)
    const std::size_t n_keys = key_group.size();
    // On threads at most about a thousand chunks: a cracking body has
    // hundreds of thousands of keys, nine in ten touching nothing, and the
    // lists of 21,000 chunks of 32 held 45 MB at 80,000 triangles (any
    // chunking adds the same terms in the same order).
    keys_per_chunk = one_chunk ? std::max<std::size_t>(n_keys, 1) :
                                 std::max(parallel::contact_chunk_size,
                                          (n_keys + 1023) / 1024);
    contact_chunks.resize((n_keys + keys_per_chunk - 1) / keys_per_chunk);
    for (auto &c : contact_chunks)
      {
        c.wall_adds.clear();
        c.removed.clear();
        c.levers.clear();
        c.pend.clear();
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
      const std::size_t chunk = k0 / keys_per_chunk;
      ContactChunk     &out   = contact_chunks[chunk];
      out.k0                  = k0;
      out.k1                  = k1;
      out.adds                = &batch_adds[chunk % batch_adds.size()];
      out.adds->clear();
      // The pairs of one contact, the first n_pf of a buffer kept by each
      // thread across chunks and steps (it was allocated per chunk, every
      // step), each computed in place (a copy of each pair's record into
      // the buffer was 4 % of the contact loop).
      thread_local std::vector<PairForce> pf;
      std::size_t                         n_pf = 0;
      for (std::size_t k = k0; k < k1; ++k)
        {
          const unsigned int ci = key_tri[k];
          const double      *cb = &box[4 * ci];
          // Most contacts have no candidate whose box overlaps the
          // contactor's in a given step (in a cracking body nine in ten):
          // they are passed over on the boxes alone, before the contactor's
          // points and history are read.
          unsigned int q0 = key_begin[k];
          for (; q0 < key_begin[k + 1]; ++q0)
            {
              const double *tb = &box[4 * cands[q0].second];
              if (!((tb[1] < cb[0]) | (tb[0] > cb[1]) | (tb[3] < cb[2]) |
                    (tb[2] > cb[3])))
                break;
            }
          if (q0 == key_begin[k + 1])
            continue;
          const History old = history_of(k);
          const auto   &tc  = tris[ci];
          double        X[6][2];
          for (unsigned int i = 0; i < 3; ++i)
            {
              X[i][0] = search_.px(s, tc.point[i]);
              X[i][1] = search_.py(s, tc.point[i]);
            }
          n_pf        = 0;
          double N[2] = {0, 0}, wsum = 0, vr[2] = {0, 0};
          // Force-weighted point and the two sides' velocities there.
          double       Pw[2] = {0, 0}, vcw[2] = {0, 0}, vtw[2] = {0, 0};
          unsigned int other = 0;
          for (unsigned int q = q0; q < key_begin[k + 1]; ++q)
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
              const Law &law = laws[tc.owner * n_owners + tt.owner];
              if (n_pf == pf.size())
                pf.emplace_back();
              PairForce &r = pf[n_pf];
              if (!pair_force(X, tc.free_edges, tt.free_edges, law.penalty, r))
                continue;
              if (n_pf == 0)
                other = tt.owner;
              ++n_pf;
              r.target              = tj;
              const double Tc[3][2] = {{X[0][0], X[0][1]},
                                       {X[1][0], X[1][1]},
                                       {X[2][0], X[2][1]}};
              const double Tt[3][2] = {{X[3][0], X[3][1]},
                                       {X[4][0], X[4][1]},
                                       {X[5][0], X[5][1]}};
              barycentric(Tc, r.area2[0], r.P, r.bc);
              barycentric(Tt, r.area2[1], r.P, r.bt);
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
            }
          const int jp =
            tri_joint_point[ci] >= 0 &&
                joints[joint_points_[tri_joint_point[ci]].joint].owner_b ==
                  other ?
                 tri_joint_point[ci] :
                 -1;
          // Contact lost (or none): the energy of the stick spring is
          // released in end_step().
          if (n_pf == 0)
            continue;
          Pending pd;
          pd.joint_point = jp;
          pd.tri         = ci;
          pd.key         = k;
          const Law &law = laws[tc.owner * n_owners + other];
          out.active_pairs += n_pf;
          const double Nn = std::sqrt(N[0] * N[0] + N[1] * N[1]);
          const double nx = Nn > 0 ? N[0] / Nn : 0, ny = Nn > 0 ? N[1] / Nn : 0;
          const double tx = -ny, ty = nx;

          // Dissipative impact law on the normalised overlap a.
          const double a = Nn / (law.penalty * tri_length[ci]);
          pd.a_max       = std::max(a, old.a_max);
          if (a > out.overlap.a)
            {
              out.overlap.a     = a;
              out.overlap.owner = tc.owner;
              out.overlap.other = other;
              out.overlap.x     = (X[0][0] + X[1][0] + X[2][0]) / 3;
              out.overlap.y     = (X[0][1] + X[1][1] + X[2][1]) / 3;
            }
          const double scale  = law.normal_factor(a, old.a_max);
          const double normal = scale * Nn;
          pd.dc.N             = normal;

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
              kt   = law.stick_stiffness(tri_length[ci], tri_height[ci]);
              Tmax = law.tangential_cap(normal);
            }
          const double du = (vr[0] * tx + vr[1] * ty) / wsum * dt;
          const auto   sp =
            TangentialSpring::update(old.T, old.k, kt, du, Tmax, settling_);
          const double T = sp.T;
          pd.slip        = sp.slip;
          pd.dc.T        = T;
          pd.dc.kt       = kt;
          pd.dc.Tmax     = sp.Tmax;
          pd.dc.node_c   = tc.point[0];
          pd.dc.node_t   = tris[pf.front().target].point[0];
          pd.dc.owner_c  = tc.owner;
          pd.dc.owner_t  = other;
          // (No brake while the initial state settles: settling().)
          pd.dc.restitution      = settling_ ? 1. : law.restitution;
          pd.dc.tangential_ratio = law.tangential_damping;
          for (unsigned int d = 0; d < 2; ++d)
            {
              pd.dc.P[d]  = Pw[d] / wsum;
              pd.dc.vc[d] = vcw[d] / wsum;
              pd.dc.vt[d] = vtw[d] / wsum;
            }
          pd.vt_old         = (vr[0] * tx + vr[1] * ty) / wsum;
          pd.dc.t[0]        = tx;
          pd.dc.t[1]        = ty;
          pd.dc.n[0]        = nx;
          pd.dc.n[1]        = ny;
          pd.dc.lever_begin = out.levers.size();

          for (std::size_t ip = 0; ip < n_pf; ++ip)
            {
              const PairForce &r  = pf[ip];
              const auto      &tt = tris[r.target];
              const double     om = r.w / wsum;
              // A pair with a wall: its forces on the body are kept for
              // what the wall receives.
              const int  wall = tt.rigid ? int(tt.owner) :
                                   tc.rigid ? int(tc.owner) :
                                              -1;
              const auto add_w =
                [&](const unsigned int p, const double gx, const double gy) {
                  add(out, p, gx, gy);
                  if (wall >= 0 && p < nn)
                    {
                      WallAdd &w  = out.wall_adds.emplace_back();
                      w.node      = p;
                      w.wall      = unsigned(wall);
                      w.gx        = gx;
                      w.gy        = gy;
                      w.power_old = gx * s.vx[p] + gy * s.vy[p];
                    }
                };
              // The normal force, and the tangential force at the pair's
              // point (on c through its barycentric coordinates, on t
              // against them), added to each node as one force: twelve
              // scattered additions a pair were six too many.
              const double gx = om * T * tx;
              const double gy = om * T * ty;
              for (unsigned int i = 0; i < 6; ++i)
                {
                  const unsigned int p = i < 3 ? tc.point[i] : tt.point[i - 3];
                  const double       c = i < 3 ? r.bc[i] : -r.bt[i - 3];
                  add_w(p,
                        scale * r.f[i][0] + c * gx,
                        scale * r.f[i][1] + c * gy);
                  if (scale < 1 && p < nn)
                    {
                      const double hx = (1 - scale) * r.f[i][0],
                                   hy = (1 - scale) * r.f[i][1];
                      NodalForce &f   = out.removed.emplace_back();
                      f.node          = p;
                      f.gx            = hx;
                      f.gy            = hy;
                      f.power_old     = hx * s.vx[p] + hy * s.vy[p];
                    }
                }
              for (unsigned int i = 0; i < 3; ++i)
                {
                  if (tc.point[i] < nn)
                    {
                      auto &l  = out.levers.emplace_back();
                      l.first  = tc.point[i];
                      l.second = om * r.bc[i];
                    }
                  if (tt.point[i] < nn)
                    {
                      auto &l  = out.levers.emplace_back();
                      l.first  = tt.point[i];
                      l.second = -om * r.bt[i];
                    }
                }
            }
          pd.dc.lever_end = out.levers.size();
          out.pend.push_back(pd);
        }
      // A list far larger than it now needs (its contacts have come
      // apart, or the keys changed) gives back its memory.
      const auto trim = [](auto &v) {
        if (v.capacity() > 64 && v.capacity() > 4 * v.size())
          v.shrink_to_fit();
      };
      trim(out.wall_adds);
      trim(out.removed);
      trim(out.levers);
      trim(out.pend);
    };
    // The chunks in batches: each batch's chunks on the threads, then
    // their lists added in chunk order (for_range hands a range of one
    // chunk, or everything on one thread, to one call).
    const std::size_t n_chunks = contact_chunks.size();
    const std::size_t batch    = std::min(n_chunks, chunks_per_batch);
    batch_adds.resize(std::max<std::size_t>(batch, 1));
    batch_adds_peak.assign(batch_adds.size(), 0);
    walls_.clear_step();
    for (std::size_t c0 = 0; c0 < n_chunks; c0 += batch)
      {
        const std::size_t c1 = std::min(n_chunks, c0 + batch);
        const std::size_t b0 = c0 * keys_per_chunk;
        const std::size_t b1 = std::min(n_keys, c1 * keys_per_chunk);
        parallel::for_range(
          b1 - b0,
          [&](const std::size_t k0, const std::size_t k1) {
            contacts(b0 + k0, b0 + k1);
          },
          keys_per_chunk);
        for (std::size_t ic = c0; ic < c1; ++ic)
          {
            auto &c = contact_chunks[ic];

            walls_.append(c.wall_adds);
            if (c.overlap.a > largest_overlap_.a)
              largest_overlap_ = c.overlap;
            auto &peak = batch_adds_peak[ic % batch_adds.size()];
            peak       = std::max(peak, c.adds->size());
            for (const auto &a : *c.adds)
              {
                fx[a.node] += a.gx;
                fy[a.node] += a.gy;
              }
            // The levers and removed forces stay in the chunk's lists until
            // end_step(), each held once: copying them into one list for
            // the step, and letting the chunk's go, cost a reallocation of
            // every chunk's lists at every step (on two threads a tenth of
            // the rubble's step in malloc and free, doc/performance.md).
            active_pairs += c.active_pairs;
            for (auto &pd : c.pend)
              pd.dc.levers = c.levers.data();
          }
      }
    // A batch's list of nodal forces serves several chunks of different
    // sizes in a step: it gives back its memory only if it is far larger
    // than the largest of them. (Trimmed to each chunk as it was, the
    // lists were freed and grown again at every step: on two threads
    // malloc and free were 3.7 % of the rubble's samples, 0.8 % after.)
    for (std::size_t b = 0; b < batch_adds.size(); ++b)
      if (batch_adds[b].capacity() > 64 &&
          batch_adds[b].capacity() > 4 * batch_adds_peak[b])
        batch_adds[b].shrink_to_fit();
    for (const auto &c : contact_chunks)
      for (const auto &pd : c.pend)
        sum_normal += pd.dc.N;

    // Restitution and tangential damping in the fragments' rigid motion,
    // on the active contacts in key order (serial: the same for any thread
    // count).
    if (rigid_damping.enabled())
      {
        damped_contacts.clear();
        // The chunks' active contacts in key order.
        for (auto &chunk : contact_chunks)
          for (Pending &pd : chunk.pend)
            if (pd.dc.N > 0)
              damped_contacts.push_back(&pd.dc);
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
    // what friction (or the joint) dissipated. The contacts of the last
    // step and those of this one, both in key order, merged: in the order
    // of the keys, as a loop over all keys would add them.
    const auto E_of = [](const History &h) {
      return h.k > 0 ? 0.5 * h.T * h.T / h.k : 0.;
    };
    // Not in contact any more: the spring's energy is released, the
    // history starts again.
    const auto release = [&](const Committed &c) {
      (tri_joint_point[key_tri[c.key]] >= 0 ? dissipated_joint :
                                              dissipated_friction) += E_of(c.h);
      key_slot[c.key] = -1;
    };
    next_committed.clear();
    std::size_t o = 0;
    for (const auto &chunk : contact_chunks)
      for (const Pending &pd : chunk.pend)
        {
          const unsigned int k = pd.key;
          for (; o < committed.size() && committed[o].key < k; ++o)
            release(committed[o]);
          double E0 = 0;
          if (o < committed.size() && committed[o].key == k)
            E0 = E_of(committed[o++].h);
          const double E1 = 0.5 * pd.dc.T * pd.dc.T / pd.dc.kt;
          double       vt = 0;
          for (unsigned int q = pd.dc.lever_begin; q < pd.dc.lever_end; ++q)
            {
              const auto &[p, c] = chunk.levers[q];
              vt += c * (pd.dc.t[0] * s.vx[p] + pd.dc.t[1] * s.vy[p]);
            }
          const double work_t = pd.dc.T * 0.5 * (vt + pd.vt_old) * last_dt;
          const double d      = -work_t - (E1 - E0);
          (pd.joint_point >= 0 ? dissipated_joint : dissipated_friction) += d;
          key_slot[k] = next_committed.size();
          next_committed.push_back({k, {pd.dc.T, pd.a_max, pd.dc.kt}});
          if (pd.joint_point >= 0)
            {
              auto &jp = joint_points_[pd.joint_point];
              jp.slip += pd.slip;
              jp.shear      = pd.dc.T;
              jp.normal     = pd.dc.N;
              jp.in_contact = true;
              jp.touched    = true;
            }
        }
    for (; o < committed.size(); ++o)
      release(committed[o]);
    committed.swap(next_committed);
    for (const auto &chunk : contact_chunks)
      for (const auto &r : chunk.removed)
        dissipated_impact +=
          0.5 * (r.gx * s.vx[r.node] + r.gy * s.vy[r.node] + r.power_old) *
          last_dt;
    walls_.end_step(s, last_dt);
    bonds_.end_step(s, joints, dissipated_joint);
  }
} // namespace fdem
