
#include <fdem/base/parallel.h>
#include <fdem/fe/continuum_forces.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fdem
{
  namespace
  {
    // ln J for the neo-Hookean law. Rock strains are small, |J - 1| below
    // 1e-3 nearly everywhere: there the series of ln(1 + e) to e^7 is
    // exact to round-off (the first term left out is below 1.3e-22 of the
    // result; J - 1 itself is exact) and several times cheaper than
    // std::log, which took 9 % of the planar slide's step.
    // a b + c, rounded once where the machine has the instruction (the
    // library's fma is a slow exact emulation without it).
    inline double
    multiply_add(const double a, const double b, const double c)
    {
#ifdef __FMA__
      return std::fma(a, b, c);
#else
      return a * b + c;
#endif
    }

    inline double
    log_J(const double J)
    {
      const double e = J - 1;
      if (std::abs(e) < 1e-3)
        {
          // Estrin's scheme, (1 - e/2) + e^2 (1/3 - e/4) + e^4 (1/5 - e/6 +
          // e^2/7), with explicit fused multiply-adds: four dependent
          // operations instead of Horner's fourteen, in the hottest chain
          // of the step.
          const double e2 = e * e, e4 = e2 * e2;
          const double p01 = multiply_add(-0.5, e, 1.);
          const double p23 = multiply_add(-0.25, e, 1. / 3);
          const double p46 =
            multiply_add(e2, 1. / 7, multiply_add(-1. / 6, e, 0.2));
          return e * multiply_add(e4, p46, multiply_add(e2, p23, p01));
        }
      return std::log(J);
    }

    // First Piola-Kirchhoff stress of the neo-Hookean law, plus, when eta is
    // non-zero, the viscous part J (2 eta D) F^-T. F = [a b; c d], Fd its
    // rate. Returns J; writes P and the viscous power per unit reference
    // area.
    template <bool viscous>
    inline double
    piola(const double a,
          const double b,
          const double c,
          const double d,
          const double ad,
          const double bd,
          const double cd,
          const double dd,
          const double mu,
          const double lambda,
          const double eta,
          double      *P,
          double      &power)
    {
      const double J  = a * d - b * c;
      const double iJ = 1. / J;
      // F^-T = iJ [d -c; -b a]
      const double s = (lambda * log_J(J) - mu) * iJ;
      P[0]           = mu * a + s * d;
      P[1]           = mu * b - s * c;
      P[2]           = mu * c - s * b;
      P[3]           = mu * d + s * a;
      if constexpr (viscous)
        {
          // L = Fd F^-1, F^-1 = iJ [d -b; -c a]
          const double L00 = iJ * (ad * d - bd * c);
          const double L01 = iJ * (-ad * b + bd * a);
          const double L10 = iJ * (cd * d - dd * c);
          const double L11 = iJ * (-cd * b + dd * a);
          const double D00 = L00, D11 = L11, D01 = 0.5 * (L01 + L10);
          // sigma_v = 2 eta D; P_v = J sigma_v F^-T = 2 eta D [d -c; -b a]
          const double e2 = 2 * eta;
          P[0] += e2 * (D00 * d - D01 * b);
          P[1] += e2 * (-D00 * c + D01 * a);
          P[2] += e2 * (D01 * d - D11 * b);
          P[3] += e2 * (-D01 * c + D11 * a);
          power = J * e2 * (D00 * D00 + D11 * D11 + 2 * D01 * D01);
        }
      return J;
    }

    inline double
    strain_energy_density(const double a,
                          const double b,
                          const double c,
                          const double d,
                          const double mu,
                          const double lambda)
    {
      const double J  = a * d - b * c;
      const double lj = log_J(J);
      return 0.5 * mu * (a * a + b * b + c * c + d * d - 2) - mu * lj +
             0.5 * lambda * lj * lj;
    }

    // Cells [e0, e1) of a triangle block. Without a buffer (bx == nullptr)
    // the forces are added to the nodes directly, which is safe from
    // several threads when no two cells share a node (fracturable bodies),
    // and on one thread;
    // with one, cell e writes what it adds to its nodes 0, 1, 2 into
    // slots 3e, 3e + 1, 3e + 2 for gather_forces().
    // Long on purpose: the hot loop kept in one piece for the compiler.
    template <bool viscous>
    double
    triangle_forces(const ContinuumForces::Block &blk,
                    NodalState                   &s,
                    const std::size_t             e0,
                    const std::size_t             e1,
                    double                       *bx,
                    double                       *by,
                    const unsigned char          *defer = nullptr)
    {
      const unsigned int *nd = blk.nodes.data();
      const double       *g  = blk.grad.data();
      const double       *w  = blk.JxW.data();
      const double       *x  = s.x.data();
      const double       *y  = s.y.data();
      const double       *vx = s.vx.data();
      const double       *vy = s.vy.data();
      double             *fx = s.fx.data();
      double             *fy = s.fy.data();
      const double        mu = blk.mu, lambda = blk.lambda, eta = blk.eta;
      double              dissipation_rate = 0;
      for (std::size_t e = e0; e < e1; ++e)
        {
          const unsigned int n0 = nd[3 * e], n1 = nd[3 * e + 1],
                             n2 = nd[3 * e + 2];
          const double g1x = g[4 * e], g1y = g[4 * e + 1], g2x = g[4 * e + 2],
                       g2y = g[4 * e + 3];
          const double dx1 = x[n1] - x[n0], dx2 = x[n2] - x[n0];
          const double dy1 = y[n1] - y[n0], dy2 = y[n2] - y[n0];
          const double a = dx1 * g1x + dx2 * g2x, b = dx1 * g1y + dx2 * g2y;
          const double c = dy1 * g1x + dy2 * g2x, d = dy1 * g1y + dy2 * g2y;
          double       ad = 0, bd = 0, cd = 0, dd = 0, power = 0;
          if constexpr (viscous)
            {
              const double u1 = vx[n1] - vx[n0], u2 = vx[n2] - vx[n0];
              const double v1 = vy[n1] - vy[n0], v2 = vy[n2] - vy[n0];
              ad = u1 * g1x + u2 * g2x;
              bd = u1 * g1y + u2 * g2y;
              cd = v1 * g1x + v2 * g2x;
              dd = v1 * g1y + v2 * g2y;
            }
          double P[4];
          piola<viscous>(a, b, c, d, ad, bd, cd, dd, mu, lambda, eta, P, power);
          const double A   = w[e];
          const double f1x = A * (P[0] * g1x + P[1] * g1y);
          const double f1y = A * (P[2] * g1x + P[3] * g1y);
          const double f2x = A * (P[0] * g2x + P[1] * g2y);
          const double f2y = A * (P[2] * g2x + P[3] * g2y);
          if (defer != nullptr)
            {
              // Straight to the nodes this run touches first, else to the
              // slot for the pass after the runs.
              const double       gx[3] = {f1x + f2x, -f1x, -f2x};
              const double       gy[3] = {f1y + f2y, -f1y, -f2y};
              const unsigned int n[3]  = {n0, n1, n2};
              for (unsigned int k = 0; k < 3; ++k)
                if (defer[3 * e + k])
                  {
                    bx[3 * e + k] = gx[k];
                    by[3 * e + k] = gy[k];
                  }
                else
                  {
                    fx[n[k]] += gx[k];
                    fy[n[k]] += gy[k];
                  }
            }
          else if (bx == nullptr)
            {
              fx[n1] -= f1x;
              fy[n1] -= f1y;
              fx[n2] -= f2x;
              fy[n2] -= f2y;
              fx[n0] += f1x + f2x;
              fy[n0] += f1y + f2y;
            }
          else
            {
              bx[3 * e]     = f1x + f2x;
              by[3 * e]     = f1y + f2y;
              bx[3 * e + 1] = -f1x;
              by[3 * e + 1] = -f1y;
              bx[3 * e + 2] = -f2x;
              by[3 * e + 2] = -f2y;
            }
          if constexpr (viscous)
            dissipation_rate += A * power;
        }
      return dissipation_rate;
    }

    // Cells [e0, e1) of any block: what point q of cell e adds to its node
    // k goes to slot (nq e + q) nn + k of the buffer, or straight to the
    // node (bx == nullptr: one thread).
    template <bool viscous>
    double
    general_forces(const ContinuumForces::Block &blk,
                   NodalState                   &s,
                   const std::size_t             e0,
                   const std::size_t             e1,
                   double                       *bx,
                   double                       *by,
                   const unsigned char          *defer = nullptr)
    {
      const unsigned int nn = blk.nodes_per_cell, nq = blk.n_q;
      double             dissipation_rate = 0;
      for (std::size_t e = e0; e < e1; ++e)
        {
          const unsigned int *nd = &blk.nodes[nn * e];
          for (unsigned int q = 0; q < nq; ++q)
            {
              const double *g = &blk.grad[2 * nn * (nq * e + q)];
              double a = 0, b = 0, c = 0, d = 0, ad = 0, bd = 0, cd = 0, dd = 0;
              for (unsigned int k = 0; k < nn; ++k)
                {
                  a += s.x[nd[k]] * g[2 * k];
                  b += s.x[nd[k]] * g[2 * k + 1];
                  c += s.y[nd[k]] * g[2 * k];
                  d += s.y[nd[k]] * g[2 * k + 1];
                  if constexpr (viscous)
                    {
                      ad += s.vx[nd[k]] * g[2 * k];
                      bd += s.vx[nd[k]] * g[2 * k + 1];
                      cd += s.vy[nd[k]] * g[2 * k];
                      dd += s.vy[nd[k]] * g[2 * k + 1];
                    }
                }
              double P[4], power = 0;
              piola<viscous>(a,
                             b,
                             c,
                             d,
                             ad,
                             bd,
                             cd,
                             dd,
                             blk.mu,
                             blk.lambda,
                             blk.eta,
                             P,
                             power);
              const double A = blk.JxW[nq * e + q];
              for (unsigned int k = 0; k < nn; ++k)
                {
                  const double gx =
                    -(A * (P[0] * g[2 * k] + P[1] * g[2 * k + 1]));
                  const double gy =
                    -(A * (P[2] * g[2 * k] + P[3] * g[2 * k + 1]));
                  const std::size_t slot = (nq * e + q) * nn + k;
                  if (bx == nullptr || (defer != nullptr && !defer[slot]))
                    {
                      s.fx[nd[k]] += gx;
                      s.fy[nd[k]] += gy;
                    }
                  else
                    {
                      bx[slot] = gx;
                      by[slot] = gy;
                    }
                }
              if constexpr (viscous)
                dissipation_rate += A * power;
            }
        }
      return dissipation_rate;
    }

    // Deformation gradient of cell e at point q of a block.
    inline void
    deformation_gradient(const ContinuumForces::Block &blk,
                         const NodalState             &s,
                         const unsigned int            e,
                         const unsigned int            q,
                         double                       *F)
    {
      F[0] = F[1] = F[2] = F[3] = 0;
      const unsigned int *nd    = &blk.nodes[blk.nodes_per_cell * e];
      if (blk.n_q == 1 && blk.nodes_per_cell == 3)
        {
          const double *g   = &blk.grad[4 * e];
          const double  dx1 = s.x[nd[1]] - s.x[nd[0]],
                       dx2  = s.x[nd[2]] - s.x[nd[0]];
          const double dy1  = s.y[nd[1]] - s.y[nd[0]],
                       dy2  = s.y[nd[2]] - s.y[nd[0]];
          F[0]              = dx1 * g[0] + dx2 * g[2];
          F[1]              = dx1 * g[1] + dx2 * g[3];
          F[2]              = dy1 * g[0] + dy2 * g[2];
          F[3]              = dy1 * g[1] + dy2 * g[3];
          return;
        }
      const unsigned int nn = blk.nodes_per_cell;
      const double      *g  = &blk.grad[2 * nn * (blk.n_q * e + q)];
      for (unsigned int k = 0; k < nn; ++k)
        {
          F[0] += s.x[nd[k]] * g[2 * k];
          F[1] += s.x[nd[k]] * g[2 * k + 1];
          F[2] += s.y[nd[k]] * g[2 * k];
          F[3] += s.y[nd[k]] * g[2 * k + 1];
        }
    }
    // Adds the buffered cell forces to the nodes [i0, i1) of a block, each
    // node's contributions in the order of its cells and points.
    void
    gather_forces(const ContinuumForces::Block &blk,
                  NodalState                   &s,
                  const std::size_t             i0,
                  const std::size_t             i1)
    {
      const unsigned int nn = blk.nodes_per_cell, nq = blk.n_q;
      const auto        &inc = blk.incidence;
      const double      *bx = blk.buffer_x.data(), *by = blk.buffer_y.data();
      // inc.slots holds, for each of a node's slots, the buffer entry of
      // its first point (set in add_body()); point q is nn entries on.
      for (std::size_t i = i0; i < i1; ++i)
        {
          const std::size_t node = blk.first_node + i;
          double            fx = s.fx[node], fy = s.fy[node];
          for (unsigned int j = inc.begin[i]; j < inc.begin[i + 1]; ++j)
            for (unsigned int q = 0; q < nq; ++q)
              {
                fx += bx[inc.slots[j] + q * nn];
                fy += by[inc.slots[j] + q * nn];
              }
          s.fx[node] = fx;
          s.fy[node] = fy;
        }
    }
  } // namespace

  namespace
  {
    // Cuts a block into P runs of cells and marks the slots whose node a
    // lower run touched first (see Block::deferred).
    void
    split(ContinuumForces::Block &blk, const unsigned int P)
    {
      const std::size_t  n  = blk.n_cells();
      const unsigned int nn = blk.nodes_per_cell, nq = blk.n_q;
      blk.split_for = P;
      blk.run_begin.resize(P + 1);
      for (unsigned int r = 0; r <= P; ++r)
        blk.run_begin[r] = n * r / P;
      parallel::defer_slots_of_later_runs(
        blk.run_begin,
        blk.buffer_x.size(),
        blk.incidence.n_nodes(),
        [&](const std::size_t e, const auto &visit) {
          for (unsigned int q = 0; q < nq; ++q)
            for (unsigned int k = 0; k < nn; ++k)
              visit((nq * e + q) * nn + k,
                    blk.nodes[nn * e + k] - blk.first_node);
        },
        blk.deferred,
        blk.deferred_slots);
    }
  } // namespace

  namespace
  {
    // Cells [e0, e1) of a block, to its nodes straight (bx == nullptr) or
    // to its buffer; returns the viscous power.
    double
    block_forces(const ContinuumForces::Block &blk,
                 NodalState                   &s,
                 const std::size_t             e0,
                 const std::size_t             e1,
                 double                       *bx,
                 double                       *by)
    {
      const bool tri = blk.n_q == 1 && blk.nodes_per_cell == 3;
      if (blk.eta > 0)
        return tri ? triangle_forces<true>(blk, s, e0, e1, bx, by) :
                     general_forces<true>(blk, s, e0, e1, bx, by);
      return tri ? triangle_forces<false>(blk, s, e0, e1, bx, by) :
                   general_forces<false>(blk, s, e0, e1, bx, by);
    }
  } // namespace

  void
  ContinuumForces::add_forces(NodalState &s, const double dt)
  {
    double             rate = 0;
    const unsigned int P    = parallel::n_threads();
    auto               run  = small_runs_.begin();
    for (std::size_t b = 0; b < blocks_.size();)
      {
        // A run of blocks of at most one chunk of cells each (many small
        // bodies: the rubble of a blocky rock mass) runs on the threads
        // block by block, each straight to its nodes: a block is one body
        // and bodies share no nodes, so each node sums its terms in the
        // serial order. (Block by block in turn, each would be one serial
        // call, with the buffer and its gather on top when P > 1: two
        // threads were slower than one on 2,500 bodies.)
        if (run != small_runs_.end() && run->begin == b)
          {
            const std::size_t n = run->end - run->begin;
            parallel::for_range(
              n,
              [&](const std::size_t k0, const std::size_t k1) {
                for (std::size_t k = b + k0; k < b + k1; ++k)
                  {
                    // The next block's arrays (2,500 bodies' each in
                    // their own allocations) on their way while this one
                    // runs: rubble 7 % faster (doc/performance.md).
                    if (k + 1 < b + k1)
                      {
                        const auto &nb = blocks_[k + 1];
                        for (std::size_t o = 0; o < nb.grad.size(); o += 8)
                          __builtin_prefetch(nb.grad.data() + o);
                        for (std::size_t o = 0; o < nb.nodes.size(); o += 16)
                          __builtin_prefetch(nb.nodes.data() + o);
                        __builtin_prefetch(nb.JxW.data());
                      }
                    block_rate_[k] = block_forces(
                      blocks_[k], s, 0, blocks_[k].n_cells(), nullptr, nullptr);
                  }
              },
              std::max<std::size_t>(1,
                                    parallel::chunk_size * n /
                                      std::max<std::size_t>(run->cells, 1)));
            for (std::size_t k = run->begin; k < run->end; ++k)
              rate += block_rate_[k];
            b = run->end;
            ++run;
            continue;
          }
        auto      &blk = blocks_[b++];
        const bool tri = blk.n_q == 1 && blk.nodes_per_cell == 3;
        // An elastic block on several threads: one run of cells per
        // thread, straight to the nodes but for the few deferred slots
        // (a viscous block sums its power chunk by chunk and keeps the
        // buffer, as does a block of less than two chunks a thread).
        if (blk.buffered && P > 1 && blk.eta == 0 &&
            blk.n_cells() >= 2 * P * parallel::chunk_size)
          {
            if (blk.split_for != P)
              split(blk, P);
            double *bx = blk.buffer_x.data(), *by = blk.buffer_y.data();
            const unsigned char *defer = blk.deferred.data();
            parallel::for_range(
              P,
              [&](const std::size_t r0, const std::size_t r1) {
                for (std::size_t r = r0; r < r1; ++r)
                  {
                    const std::size_t e0 = blk.run_begin[r],
                                      e1 = blk.run_begin[r + 1];
                    if (tri)
                      triangle_forces<false>(blk, s, e0, e1, bx, by, defer);
                    else
                      general_forces<false>(blk, s, e0, e1, bx, by, defer);
                  }
              },
              1);
            const unsigned int nn = blk.nodes_per_cell, nq = blk.n_q;
            for (unsigned int r = 1; r < P; ++r)
              for (const unsigned int slot : blk.deferred_slots[r])
                {
                  const unsigned int node =
                    blk.nodes[nn * (slot / (nn * nq)) + slot % nn];
                  s.fx[node] += bx[slot];
                  s.fy[node] += by[slot];
                }
            continue;
          }
        // On one thread the cells add to their nodes straight: in the
        // order of the cells, as the gather adds the buffer, so the
        // results are the same bit for bit (the file is compiled without
        // FMA contraction, which would fuse one way and not the other).
        const bool buffer = blk.buffered && P > 1;
        double    *bx     = buffer ? blk.buffer_x.data() : nullptr;
        double    *by     = buffer ? blk.buffer_y.data() : nullptr;
        const auto cells  = [&](const std::size_t e0, const std::size_t e1) {
          return block_forces(blk, s, e0, e1, bx, by);
        };
        // The viscous power is summed chunk by chunk in a fixed order.
        if (blk.eta > 0)
          rate += parallel::sum_over_chunks(blk.n_cells(), cells);
        else
          parallel::for_range(blk.n_cells(), cells);
        if (buffer)
          parallel::for_range(blk.incidence.n_nodes(),
                              [&](const std::size_t i0, const std::size_t i1) {
                                gather_forces(blk, s, i0, i1);
                              });
      }
    viscous_dissipation += rate * dt;
  }

  void
  ContinuumForces::energy(const NodalState        &s,
                          std::vector<EnergyTerm> &terms) const
  {
    double W = 0;
    for (const auto &blk : blocks_)
      for (unsigned int e = 0; e < blk.n_cells(); ++e)
        for (unsigned int q = 0; q < blk.n_q; ++q)
          {
            double F[4];
            deformation_gradient(blk, s, e, q, F);
            W +=
              blk.JxW[blk.n_q * e + q] *
              strain_energy_density(F[0], F[1], F[2], F[3], blk.mu, blk.lambda);
          }
    terms.push_back({"elastic", W, EnergyTerm::stored});
    terms.push_back({"viscous", viscous_dissipation, EnergyTerm::dissipated});
  }

  double
  ContinuumForces::damping_ratio_at(const double omega) const
  {
    // Viscous stress 2 eta D against the elastic 2 mu eps: a stiffness
    // proportional damping with beta <= eta/mu, ratio beta omega / 2.
    return 0.5 * max_eta_over_mu * omega;
  }

  std::vector<std::array<double, 4>>
  ContinuumForces::cell_stress(const NodalState &s, const unsigned int b) const
  {
    std::vector<std::array<double, 4>> out;
    for (const auto &blk : blocks_)
      {
        if (blk.body != b)
          continue;
        out.resize(blk.n_cells());
        for (unsigned int e = 0; e < blk.n_cells(); ++e)
          {
            std::array<double, 4> sig = {{0, 0, 0, 0}};
            for (unsigned int q = 0; q < blk.n_q; ++q)
              {
                double F[4], P[4], power;
                deformation_gradient(blk, s, e, q, F);
                const double J = piola<false>(F[0],
                                              F[1],
                                              F[2],
                                              F[3],
                                              0,
                                              0,
                                              0,
                                              0,
                                              blk.mu,
                                              blk.lambda,
                                              0,
                                              P,
                                              power);
                // sigma = P F^T / J; sigma_zz = lambda ln J / J.
                sig[0] += (P[0] * F[0] + P[1] * F[1]) / J;
                sig[1] += (P[2] * F[2] + P[3] * F[3]) / J;
                sig[2] += (P[0] * F[2] + P[1] * F[3]) / J;
                sig[3] += blk.lambda * log_J(J) / J;
              }
            for (auto &v : sig)
              v /= blk.n_q;
            out[e] = sig;
          }
      }
    return out;
  }

  double
  ContinuumForces::min_jacobian(const NodalState &s,
                                unsigned int     &block,
                                unsigned int     &cell) const
  {
    double jmin = std::numeric_limits<double>::max();
    for (unsigned int b = 0; b < blocks_.size(); ++b)
      for (unsigned int e = 0; e < blocks_[b].n_cells(); ++e)
        for (unsigned int q = 0; q < blocks_[b].n_q; ++q)
          {
            double F[4];
            deformation_gradient(blocks_[b], s, e, q, F);
            const double J = F[0] * F[3] - F[1] * F[2];
            if (J < jmin)
              {
                jmin  = J;
                block = b;
                cell  = e;
              }
          }
    return jmin;
  }

  unsigned int
  ContinuumForces::n_cells() const
  {
    unsigned int n = 0;
    for (const auto &blk : blocks_)
      n += blk.n_cells();
    return n;
  }
} // namespace fdem
