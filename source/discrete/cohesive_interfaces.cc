#include <deal.II/base/quadrature_lib.h>

#include <fdem/base/parallel.h>
#include <fdem/discrete/cohesive_interfaces.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fdem
{
  double
  munjiza_softening(const double D)
  {
    if (D <= 0)
      return 1;
    if (D >= 1)
      return 0;
    constexpr double a = 0.63, b = 1.8, c = 6.0;
    const double     r = 1 - D, r3 = r * r * r;
    return (1 - (a + b - 1) / (a + b) *
                  std::exp(D * (a + c * b) / ((a + b) * (1 - a - b)))) *
           (a * r + b * r3 * r3); // c = 6
  }

  double
  munjiza_softening_integral()
  {
    static const double value = []() {
      // z is smooth on [0, 1]: a 20-point Gauss rule is exact to round-off.
      const dealii::QGauss<1> q(20);
      double                  I = 0;
      for (unsigned int k = 0; k < q.size(); ++k)
        I += q.weight(k) * munjiza_softening(q.point(k)[0]);
      return I;
    }();
    return value;
  }

  namespace
  {
    // The softening curve as used in the step loop: z interpolated
    // linearly on 1024 intervals (within 1e-5 of z, and no exp per point
    // and step), with the exact area of that interpolant, so that the
    // calibration o_r - o_p = (G_f - f_t o_p / 2) / (f_t I) holds for the
    // curve actually used.
    struct SofteningTable
    {
      static constexpr unsigned int n = 1024;
      double                        z[n + 2];
      double                        integral = 0;
      SofteningTable()
      {
        for (unsigned int k = 0; k <= n; ++k)
          z[k] = munjiza_softening(double(k) / n);
        z[n + 1] = 0;
        for (unsigned int k = 0; k < n; ++k)
          integral += 0.5 * (z[k] + z[k + 1]) / n;
      }
      // For 0 < D < 1.
      double
      operator()(const double D) const
      {
        const double       u = D * n;
        const unsigned int k = static_cast<unsigned int>(u);
        return z[k] + (u - k) * (z[k + 1] - z[k]);
      }
    };
    const SofteningTable softening;
  } // namespace

  inline void
  CohesiveInterfaces::evaluate(const unsigned int i,
                               const double       o,
                               const double       s,
                               const double       D_hist,
                               const bool         grow,
                               PointState        &p) const
  {
    const Law   &L  = laws[law[i]];
    const double pn = penalty[i], pt = L.tangential_ratio * pn;
    const double sigma_el = pn * o;
    p.o                   = o;
    p.s                   = s;
    if (!L.breakable)
      {
        p.sigma = sigma_el;
        p.tau   = pt * s;
        p.D     = 0;
        return;
      }
    const double I  = softening.integral;
    const double ft = tensile[i];
    const double fs = cohesion[i] + (sigma_el < 0 ? -sigma_el * L.tan_phi : 0);
    const double op = ft / pn, sp = fs / pt;
    const double dor = (L.G_I - 0.5 * ft * op) / (ft * I);
    // Under a high compression the elastic energy at the shear peak can
    // exceed G_II: the softening is then brittle (a short drop).
    const double dsr = std::max((L.G_II - 0.5 * fs * sp) / (fs * I), 1e-3 * sp);
    double       D   = D_hist;
    if (grow)
      {
        const double as = std::abs(s);
        const double Do = o > op ? (o - op) / dor : 0.;
        const double Ds = as > sp ? (as - sp) / dsr : 0.;
        D               = std::max(D, std::sqrt(Do * Do + Ds * Ds));
      }
    p.D = D;
    if (D <= 0)
      {
        p.sigma = sigma_el;
        p.tau   = pt * s;
      }
    else if (D >= 1)
      {
        // Fully softened end of an interface whose other end still holds:
        // it resists closing only.
        p.sigma = o < 0 ? sigma_el : 0.;
        p.tau   = 0;
      }
    else
      {
        const double z  = softening(D);
        const double oD = op + D * dor, sD = sp + D * dsr;
        p.sigma = o >= 0 ? z * ft * o / oD : sigma_el;
        p.tau   = z * fs * s / sD;
      }
  }

  namespace
  {
    // Opening and sliding at both ends of an interface in its current
    // frame (tangent along the mid-line of the two edges).
    struct Kinematics
    {
      double nx, ny, tx, ty;
      double o[2], s[2];
    };

    inline void
    kinematics(const unsigned int *nd,
               const double       *x,
               const double       *y,
               Kinematics         &k)
    {
      const unsigned int a0 = nd[0], a1 = nd[1], b0 = nd[2], b1 = nd[3];
      double             tx = 0.5 * (x[a1] + x[b1] - x[a0] - x[b0]);
      double             ty = 0.5 * (y[a1] + y[b1] - y[a0] - y[b0]);
      // When the two edges have turned against each other (a hinge at an
      // end that still holds, the other end broken) the mid-line shrinks to
      // nothing and has no direction: take the edge of cell a then, which
      // an element that is not inverted always has.
      const double ex = x[a1] - x[a0], ey = y[a1] - y[a0];
      if (tx * tx + ty * ty < 1e-2 * (ex * ex + ey * ey))
        {
          tx = ex;
          ty = ey;
        }
      const double il = 1. / std::sqrt(tx * tx + ty * ty);
      tx *= il;
      ty *= il;
      k.tx             = tx;
      k.ty             = ty;
      k.nx             = -ty;
      k.ny             = tx;
      const double dx0 = x[b0] - x[a0], dy0 = y[b0] - y[a0];
      const double dx1 = x[b1] - x[a1], dy1 = y[b1] - y[a1];
      k.o[0] = dx0 * k.nx + dy0 * k.ny;
      k.s[0] = dx0 * tx + dy0 * ty;
      k.o[1] = dx1 * k.nx + dy1 * k.ny;
      k.s[1] = dx1 * tx + dy1 * ty;
    }

    // Whether the two edges of an interface (a0 a1 and b0 b1, parallel at
    // the start) have turned more than 45 degrees against each other, or
    // an end has closed by more than half the edge length.
    inline bool
    torn(const unsigned int *nd,
         const double       *x,
         const double       *y,
         const Kinematics   &k,
         const double        length)
    {
      const unsigned int a0 = nd[0], a1 = nd[1], b0 = nd[2], b1 = nd[3];
      const double       ax = x[a1] - x[a0], ay = y[a1] - y[a0];
      const double       bx = x[b1] - x[b0], by = y[b1] - y[b0];
      const double       dot = ax * bx + ay * by;
      if (dot <= 0 ||
          dot * dot < 0.5 * (ax * ax + ay * ay) * (bx * bx + by * by))
        return true;
      return k.o[0] < -0.5 * length || k.o[1] < -0.5 * length;
    }
  } // namespace

  void
  CohesiveInterfaces::add_forces(NodalState &s, const double dt)
  {
    const bool grow = dt > 0;
    if (grow)
      {
        have_trial = true;
        trial_time = s.time;
      }
    const std::size_t n_chunks =
      (active.size() + parallel::chunk_size - 1) / parallel::chunk_size;
    if (newly_damaged_per_chunk.size() < n_chunks)
      newly_damaged_per_chunk.resize(n_chunks);
    // (Only a step with dt > 0 finds new softening, the one end_step
    // commits.)
    if (grow)
      for (auto &list : newly_damaged_per_chunk)
        list.clear();
    // On one thread straight to the nodes; on several, one run of whole
    // chunks per thread, straight to the nodes it touches first among the
    // runs and to the buffer for the rest, which is added after the runs
    // in their order: each node sums its terms in the order of the
    // interfaces either way.
    const unsigned int P = parallel::n_threads();
    if (P == 1)
      {
        interface_forces(s, grow, 0, active.size(), nullptr);
        return;
      }
    if (split_for != P || split_version != version ||
        split_size != active.size())
      split_runs(P);
    if (buffer.size() != node_list.size())
      buffer.assign(node_list.size(), 0.);
    const std::size_t C = parallel::chunk_size;
    parallel::for_range(
      P,
      [&](const std::size_t r0, const std::size_t r1) {
        for (std::size_t r = r0; r < r1; ++r)
          // Chunk by chunk: each chunk's list of newly damaged interfaces
          // is filled by one thread.
          for (std::size_t k0 = run_begin[r]; k0 < run_begin[r + 1]; k0 += C)
            interface_forces(
              s, grow, k0, std::min(k0 + C, run_begin[r + 1]), defer.data());
      },
      1);
    const double *bf = buffer.data();
    for (unsigned int r = 1; r < P; ++r)
      for (const unsigned int slot : deferred_slots[r])
        {
          // End slot % 2 of interface slot / 4, on cell b's node (the
          // opposite force) for slot % 4 >= 2.
          const unsigned int node = node_list[slot];
          const double      *g    = &bf[4 * (slot >> 2) + 2 * (slot & 1)];
          if (slot & 2)
            {
              s.fx[node] += -g[0];
              s.fy[node] += -g[1];
            }
          else
            {
              s.fx[node] += g[0];
              s.fy[node] += g[1];
            }
        }
  }

  void
  CohesiveInterfaces::split_runs(const unsigned int n_runs)
  {
    const std::size_t n = active.size(), C = parallel::chunk_size;
    const std::size_t chunks = (n + C - 1) / C;
    run_begin.assign(n_runs + 1, n);
    for (unsigned int r = 0; r < n_runs; ++r)
      run_begin[r] = std::min(n, r * chunks / n_runs * C);
    parallel::defer_slots_of_later_runs(
      run_begin,
      node_list.size(),
      n_local_nodes,
      [&](const std::size_t k, const auto &visit) {
        for (unsigned int j = 0; j < 4; ++j)
          {
            const unsigned int slot = 4 * active[k] + j;
            visit(slot, node_list[slot] - first_node);
          }
      },
      defer,
      deferred_slots);
    split_for     = n_runs;
    split_version = version;
    split_size    = n;
  }

  // Long on purpose: the hot loop kept in one piece for the compiler.
  void
  CohesiveInterfaces::interface_forces(NodalState          &s,
                                       const bool           grow,
                                       const std::size_t    k0,
                                       const std::size_t    k1,
                                       const unsigned char *defer)
  {
    const double *x  = s.x.data();
    const double *y  = s.y.data();
    double       *bf = buffer.data();
    double       *fx = s.fx.data();
    double       *fy = s.fy.data();
    // Slot 4 i + j of interface i acts on node nd[j] (j = 0, 1: cell a;
    // 2, 3: cell b), the force of end e on a_e and its opposite on b_e.
    const auto put = [&](const unsigned int  i,
                         const unsigned int *nd,
                         const unsigned int  e,
                         const double        gx,
                         const double        gy) {
      const bool later_a = defer != nullptr && defer[4 * i + e];
      const bool later_b = defer != nullptr && defer[4 * i + 2 + e];
      if (later_a | later_b)
        {
          // The force on b_e is the opposite: the deferred add negates it.
          bf[4 * i + 2 * e]     = gx;
          bf[4 * i + 2 * e + 1] = gy;
        }
      if (!later_a)
        {
          fx[nd[e]] += gx;
          fy[nd[e]] += gy;
        }
      if (!later_b)
        {
          fx[nd[2 + e]] += -gx;
          fy[nd[2 + e]] += -gy;
        }
    };
    auto &newly = newly_damaged_per_chunk[k0 / parallel::chunk_size];
    for (std::size_t k = k0; k < k1; ++k)
      {
        const unsigned int  i  = active[k];
        const unsigned int *nd = &node_list[4 * i];
        Kinematics          kin;
        bool                have_kin = false;
        PointState         *trial    = nullptr; // where the law's states go
        if (state[i] == intact_state)
          {
            const IntactReach &r  = reach[i];
            const unsigned int a0 = nd[0], a1 = nd[1], b0 = nd[2], b1 = nd[3];
            // Relative displacement d of each end's node pair (b - a).
            const double d0x = x[b0] - x[a0], d0y = y[b0] - y[a0];
            const double d1x = x[b1] - x[a1], d1y = y[b1] - y[a1];
            // |o|, |s| <= |d|: an end with |d| <= min(o_p, s_p0) is inside
            // the strength whatever the frame, so the frame (a square root
            // and a division) and the rest of the bond's data are needed
            // only beyond that radius.
            const bool near =
              (d0x * d0x + d0y * d0y <= r.r2) & (d1x * d1x + d1y * d1y <= r.r2);
            // The strength test without data-dependent branches: in a
            // loaded body the signs of o and s are random from one interface
            // to the next, and mispredicted branches cost more than this.
            bool over = false;
            if (grow && !near)
              {
                const IntactBond &bd = bonds[i];
                kinematics(nd, x, y, kin);
                have_kin = true;
                for (unsigned int e = 0; e < 2; ++e)
                  over = over | (kin.o[e] > bd.o_p) |
                         (std::abs(kin.s[e]) >
                          bd.s_p0 + std::max(-kin.o[e], 0.) * bd.q);
              }
            if (!over)
              {
                if (equal_penalties)
                  {
                    // k_n o n + k_t s t is k d in any orthonormal frame.
                    put(i, nd, 0, r.k_n * d0x, r.k_n * d0y);
                    put(i, nd, 1, r.k_n * d1x, r.k_n * d1y);
                    continue;
                  }
                if (!have_kin)
                  kinematics(nd, x, y, kin);
                const double k_t = bonds[i].k_t;
                for (unsigned int e = 0; e < 2; ++e)
                  {
                    const double fo = r.k_n * kin.o[e];
                    const double fs = k_t * kin.s[e];
                    put(i,
                        nd,
                        e,
                        fo * kin.nx + fs * kin.tx,
                        fo * kin.ny + fs * kin.ty);
                  }
                continue;
              }
            // Beyond the strength (Mohr-Coulomb with tension cut-off) at
            // one end at least: the interface starts to soften. Its trial
            // states wait in the chunk's list until end_step gives it a
            // softening slot.
            Newly &nw = newly.emplace_back();
            nw.i      = i;
            trial     = nw.trial;
          }
        if (!have_kin)
          kinematics(nd, x, y, kin);
        double sg[2], ta[2];
        // (Intact interfaces that are not over their strength are done
        // above: this one is softening, starts to, or dt = 0.)
        Softening *sf =
          state[i] == damaged_state ? &softening_states[slot[i]] : nullptr;
        if (sf)
          trial = sf->trial;
        if (sf && torn(nd, x, y, kin, length[i]))
          {
            // A softening interface whose faces have turned far from each
            // other or closed deep into each other: its frame (the mid-line
            // of its two edges) means nothing any more, so it breaks now,
            // releasing what it still stores; contact between the cells of
            // a crack takes over in compression.
            for (unsigned int e = 0; e < 2; ++e)
              {
                if (grow)
                  {
                    PointState &p = sf->trial[e];
                    p             = sf->previous[e];
                    p.sigma = p.tau = 0;
                    p.D             = 1;
                  }
                sg[e] = ta[e] = 0;
              }
          }
        else
          for (unsigned int e = 0; e < 2; ++e)
            {
              PointState  tmp;
              PointState &p = grow && trial ? trial[e] : tmp;
              evaluate(
                i, kin.o[e], kin.s[e], sf ? sf->previous[e].D : 0., grow, p);
              sg[e] = p.sigma;
              ta[e] = p.tau;
            }
        const double w = 0.5 * length[i];
        for (unsigned int e = 0; e < 2; ++e)
          put(i,
              nd,
              e,
              w * (sg[e] * kin.nx + ta[e] * kin.tx),
              w * (sg[e] * kin.ny + ta[e] * kin.ty));
      }
  }

  void
  CohesiveInterfaces::end_step(const NodalState &)
  {
    if (!have_trial)
      return;
    have_trial = false;
    for (auto &list : newly_damaged_per_chunk)
      {
        for (const Newly &nw : list)
          {
            const unsigned int i = nw.i;
            state[i]             = damaged_state;
            damaged_list.push_back(i);
            if (free_softening.empty())
              {
                slot[i] = softening_states.size();
                softening_states.emplace_back();
              }
            else
              {
                slot[i] = free_softening.back();
                free_softening.pop_back();
                softening_states[slot[i]] = Softening();
              }
            Softening &sf = softening_states[slot[i]];
            for (unsigned int e = 0; e < 2; ++e)
              sf.trial[e] = sf.previous[e] = nw.trial[e];
          }
        // (A list far larger than the step needs gives its memory back.)
        if (list.capacity() > 64 && list.capacity() > 4 * list.size())
          std::vector<Newly>().swap(list);
        else
          list.clear();
      }
    bool any_broken = false;
    for (const unsigned int i : damaged_list)
      {
        Softening   &sf = softening_states[slot[i]];
        const double w  = 0.5 * length[i];
        for (unsigned int e = 0; e < 2; ++e)
          {
            const PointState &p = sf.trial[e];
            PointState       &q = sf.previous[e];
            // Work of the tractions over the step (trapezoidal) minus the
            // change of the secant energy sigma o / 2 + tau s / 2.
            sf.energy_I += w * 0.5 * (q.sigma * p.o - p.sigma * q.o);
            sf.energy_II += w * 0.5 * (q.tau * p.s - p.tau * q.s);
            q = p;
          }
        if (sf.previous[0].D >= 1 && sf.previous[1].D >= 1)
          {
            state[i]        = broken_state;
            const double E  = sf.energy_I + sf.energy_II;
            const double fI = E > 0 ? sf.energy_I / E : 1.;
            cracks.push_back({trial_time,
                              fI > 0.8 ? Mode::tensile :
                              fI < 0.2 ? Mode::shear :
                                         Mode::mixed,
                              fI,
                              E,
                              length[i],
                              sf.energy_I,
                              sf.energy_II});
            free_softening.push_back(slot[i]);
            slot[i] = cracks.size() - 1;
            broken_energy += E;
            broken_length += length[i];
            broken_list.push_back(i);
            any_broken = true;
          }
      }
    if (any_broken)
      {
        ++version;
        const auto is_broken = [this](const unsigned int i) {
          return state[i] == broken_state;
        };
        damaged_list.erase(std::remove_if(damaged_list.begin(),
                                          damaged_list.end(),
                                          is_broken),
                           damaged_list.end());
        active.erase(std::remove_if(active.begin(), active.end(), is_broken),
                     active.end());
      }
  }

  void
  CohesiveInterfaces::energy(const NodalState        &s,
                             std::vector<EnergyTerm> &terms) const
  {
    double W = 0;
    for (const unsigned int i : active)
      {
        Kinematics k;
        kinematics(&node_list[4 * i], s.x.data(), s.y.data(), k);
        for (unsigned int e = 0; e < 2; ++e)
          {
            PointState p;
            evaluate(i, k.o[e], k.s[e], damage_history(i, e), true, p);
            W += 0.5 * length[i] * 0.5 * (p.sigma * p.o + p.tau * p.s);
          }
      }
    terms.push_back({"cohesive elastic", W, EnergyTerm::stored});
    terms.push_back({"fracture", fracture_energy(), EnergyTerm::dissipated});
  }

  void
  CohesiveInterfaces::series(
    std::vector<std::pair<std::string, double>> &values) const
  {
    values.emplace_back("crack_length", crack_length());
    values.emplace_back("broken_interfaces", broken_list.size());
  }

  double
  CohesiveInterfaces::crack_length() const
  {
    return broken_length;
  }

  double
  CohesiveInterfaces::fracture_energy() const
  {
    double E = broken_energy;
    for (const unsigned int i : damaged_list)
      E += softening_states[slot[i]].energy_I +
           softening_states[slot[i]].energy_II;
    return E;
  }

  std::pair<double, double>
  CohesiveInterfaces::traction(const NodalState  &s,
                               const unsigned int i,
                               const unsigned int e) const
  {
    if (state[i] == broken_state)
      return {0., 0.};
    Kinematics k;
    kinematics(&node_list[4 * i], s.x.data(), s.y.data(), k);
    PointState p;
    evaluate(i, k.o[e], k.s[e], damage_history(i, e), false, p);
    return {p.sigma, p.tau};
  }
} // namespace fdem
