#include <fdem/base/checkpoint_transfer.h>
#include <fdem/discrete/rigid_body_contact_damping.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace fdem
{
  namespace
  {
    // Labels of the sides of a pair: a fragment's label, or one per rigid
    // wall (owner) above every fragment label.
    constexpr std::uint32_t wall_label_base = 0xF0000000u;

    std::uint64_t
    pair_key(const std::uint32_t a, const std::uint32_t b)
    {
      return a < b ? (std::uint64_t(a) << 32) | b :
                     (std::uint64_t(b) << 32) | a;
    }

    // Largest damping ratio xi that keeps omega dt within the limit of the
    // damped central difference scheme, omega dt <= 2 (sqrt(1 + xi^2) - xi),
    // with a margin of 10 %: xi <= (4 - (omega dt)^2) / (4 omega dt).
    double
    stable_ratio(const double xi, const double omega_dt)
    {
      if (!(omega_dt > 0))
        return xi;
      const double w = omega_dt / 0.9;
      if (w >= 2)
        return 0;
      return std::min(xi, (4 - w * w) / (4 * w));
    }
  } // namespace

  void
  RigidBodyContactDamping::set_fragments(const FreeFragments &f)
  {
    fragments = &f;
    rigid.assign(f.n_free(), FreeFragments::Rigid());
    loads.assign(f.n_free(), Load());
    loaded.assign(f.n_free(), 0);
    impacting.assign(f.n_free(), 0);
  }

  void
  RigidBodyContactDamping::velocity_at(const unsigned int node,
                                       const double      *P,
                                       const double      *local,
                                       double            *v) const
  {
    const int f = fragments->of_node(node);
    if (f < 0)
      {
        v[0] = local[0];
        v[1] = local[1];
        return;
      }
    const auto &r = rigid[f];
    v[0]          = r.vx - r.omega * (P[1] - r.y);
    v[1]          = r.vy + r.omega * (P[0] - r.x);
  }

  // Long on purpose: the hot loop kept in one piece for the compiler.
  void
  RigidBodyContactDamping::add_forces(NodalState                   &s,
                                      const double                  dt,
                                      const std::vector<Contact *> &contacts)
  {
    last_dt = dt;
    for (const auto &sn : support)
      support_slot[sn.node] = -1;
    support.clear();
    std::fill(loaded.begin(), loaded.end(), 0);
    std::fill(impacting.begin(), impacting.end(), 0);
    std::fill(loads.begin(), loads.end(), Load());
    step_support_work[0] = step_support_work[1] = 0;
    if (!(dt > 0))
      return;
    const unsigned int nn       = fragments->n_nodes();
    auto               fragment = [&](const unsigned int node) {
      return fragments->of_node(node);
    };
    auto label = [&](const unsigned int node, const unsigned int owner) {
      return node < nn ? fragments->label(node) : wall_label_base + owner;
    };
    // Only contacts with a free fragment on one side and another fragment
    // (or a wall) on the other take part.
    bool any = false;
    for (const Contact *cp : contacts)
      {
        const Contact &c  = *cp;
        const int      fc = fragment(c.node_c), ft = fragment(c.node_t);
        if ((fc >= 0 || ft >= 0) &&
            label(c.node_c, c.owner_c) != label(c.node_t, c.owner_t))
          {
            any = true;
            if (fc >= 0)
              loaded[fc] = 1;
            if (ft >= 0)
              loaded[ft] = 1;
          }
      }
    if (!any)
      return;
    fragments->rigid_states(s, loaded, rigid);
    // The forces of the step so far (the continuum, gravity, the contact)
    // predict the rigid motion at the end of the step.
    fragments->accelerations(s, loaded, rigid);

    // A pair keeps its cycle through short losses of contact (the surface
    // of a stiff body chatters within one impact); it is forgotten only
    // after a long separation, and a new approach starts a new cycle. A
    // forgotten cycle is one last seen more than forget_after steps ago
    // (stale() below, when the pair's cycle is read); the map is swept of them
    // now and then only, as a pass over it in every step cost more than
    // the rest of the damping in a cracking body.
    const auto stale = [&s](const Cycle &c) {
      return s.step - c.last_step > forget_after;
    };
    if (s.step % forget_after == 0)
      {
        PagedVector<Cycle>    kept;
        FlatMap<unsigned int> kept_of;
        cycle_of.for_each([&](const std::uint64_t key, const unsigned int i) {
          if (!stale(cycles[i]))
            {
              kept_of[key] = kept.size();
              kept.push_back(cycles[i]);
            }
        });
        cycles   = std::move(kept);
        cycle_of = std::move(kept_of);
      }

    // The pairs of the step (sums over their contacts), in buffers kept
    // from step to step. A pair is found by its cycle, which holds its
    // index in this step's list: one look-up per contact.
    pairs.clear();
    ++pass;
    std::uint64_t last_key   = 0;
    Cycle        *last_cycle = nullptr;
    contact_pair.assign(contacts.size(), -1);
    contact_supported.assign(contacts.size(), 0);
    wn.resize(contacts.size());
    wt.resize(contacts.size());
    for (std::size_t k = 0; k < contacts.size(); ++k)
      {
        auto &c = *contacts[k];
        c.brake = c.dashpot    = 0;
        const int           fc = fragment(c.node_c), ft = fragment(c.node_t);
        const std::uint32_t lc = label(c.node_c, c.owner_c),
                            lt = label(c.node_t, c.owner_t);
        if ((fc < 0 && ft < 0) || lc == lt || !(c.N > 0))
          continue;
        double va[2], vb[2];
        velocity_at(c.node_c, c.P, c.vc, va);
        velocity_at(c.node_t, c.P, c.vt, vb);
        wn[k] = (va[0] - vb[0]) * c.n[0] + (va[1] - vb[1]) * c.n[1];
        // Rate of change of wn from the free sides' rigid accelerations
        // and a supported body's nodal ones (a wall's velocity taken as it
        // is).
        double dw = 0;
        for (unsigned int side = 0; side < 2; ++side)
          {
            const int f = side == 0 ? fc : ft;
            if (f < 0)
              continue;
            const auto  &r  = rigid[f];
            const double gx = r.ax - r.alpha * (c.P[1] - r.y);
            const double gy = r.ay + r.alpha * (c.P[0] - r.x);
            dw += (side == 0 ? 1 : -1) * (gx * c.n[0] + gy * c.n[1]);
          }
        // A supported body's nodes at the contact: their accelerations
        // from the forces of the step so far (without them the brake,
        // blind to the base's own ringing, made an elastic block shaken on
        // a base slide 20 % beyond rigid-block Newmark at the default step
        // and 0.4 % at 0.3 of it).
        contact_supported[k] =
          (fc < 0 && c.node_c < nn) || (ft < 0 && c.node_t < nn);
        for (unsigned int l = c.lever_begin;
             contact_supported[k] && l < c.lever_end;
             ++l)
          {
            const auto [node, w] = c.levers[l];
            if (fragment(node) < 0 && s.mass[node] > 0)
              dw +=
                w * (s.fx[node] * c.n[0] + s.fy[node] * c.n[1]) / s.mass[node];
          }
        wt[k] = (va[0] - vb[0]) * c.t[0] + (va[1] - vb[1]) * c.t[1];
        // Contacts in key order come in runs of one pair of fragments (the
        // triangles of one face against the body beyond): the run's cycle
        // is looked up once, not once per contact (a look-up is two cache
        // misses, the map's slot and the cycle). It saves two look-ups in
        // three in the rubble bench, whose blocks have faces of several
        // triangles, and one in thirteen in the cracked one, whose
        // fragments have four triangles on average. (The pair's key has
        // its sides in label order, so that its sums do not depend on
        // which side was the contactor.)
        const std::uint64_t key = pair_key(lc, lt);
        if (key != last_key || last_cycle == nullptr)
          {
            bool          inserted;
            unsigned int &ci = cycle_of.insert(key, inserted);
            if (inserted)
              {
                ci = cycles.size();
                cycles.emplace_back();
              }
            last_key   = key;
            last_cycle = &cycles[ci];
          }
        Cycle &cycle = *last_cycle;
        if (cycle.pass != pass)
          {
            // The pair's first contact in this step.
            cycle.pass = pass;
            cycle.pair = pairs.size();
            pairs.push_back(Pair());
            pairs.back().key   = key;
            pairs.back().cycle = &cycle;
          }
        auto &p         = pairs[cycle.pair];
        contact_pair[k] = cycle.pair;
        p.N += c.N;
        p.Nw += c.N * wn[k];
        p.Ndw += c.N * dw;
        p.Kt += c.kt;
        p.e                = c.restitution;
        p.xi               = c.tangential_ratio;
        const bool c_first = lc < lt;
        for (unsigned int side = 0; side < 2; ++side)
          {
            const int f = side == 0 ? fc : ft;
            if (f < 0)
              continue;
            // The normal of the force on this side.
            const double       sgn = side == 0 ? 1 : -1;
            const auto        &r   = rigid[f];
            const unsigned int j   = (side == 0) == c_first ? 0 : 1;
            p.f[j]                 = f;
            p.Nn[j][0] += sgn * c.N * c.n[0];
            p.Nn[j][1] += sgn * c.N * c.n[1];
            p.Nrn[j] +=
              sgn * c.N * ((c.P[0] - r.x) * c.n[1] - (c.P[1] - r.y) * c.n[0]);
          }
      }

    // The supported bodies' nodes at each pair's contacts, which take the
    // reactions: their inverse mass for an impulse distributed like the
    // normal force, sum over nodes of |sum_k (N_k / N) c_kp n_k|^2 / m_p
    // (the brake's impulse moves them too), and their largest dashpot
    // rate sum_k |c_kp| kt_k / m_p (the dashpot's explicit limit on them).
    if (support_slot.size() < s.mass.size())
      support_slot.resize(s.mass.size(), -1);
    pair_begin.assign(pairs.size() + 1, 0);
    for (std::size_t k = 0; k < contacts.size(); ++k)
      if (contact_pair[k] >= 0)
        ++pair_begin[contact_pair[k] + 1];
    for (std::size_t q = 0; q < pairs.size(); ++q)
      pair_begin[q + 1] += pair_begin[q];
    pair_fill.assign(pair_begin.begin(), pair_begin.end() - 1);
    pair_contacts.resize(pair_begin.back());
    for (std::size_t k = 0; k < contacts.size(); ++k)
      if (contact_pair[k] >= 0)
        pair_contacts[pair_fill[contact_pair[k]]++] = k;
    for (std::size_t q = 0; q < pairs.size(); ++q)
      {
        touched.clear();
        auto        &pq = pairs[q];
        const double N  = pq.N;
        for (unsigned int i = pair_begin[q]; i < pair_begin[q + 1]; ++i)
          {
            if (!contact_supported[pair_contacts[i]])
              continue;
            const auto &c = *contacts[pair_contacts[i]];
            for (unsigned int l = c.lever_begin; l < c.lever_end; ++l)
              {
                const auto [p, w] = c.levers[l];
                if (fragment(p) >= 0)
                  continue;
                int &slot = support_slot[p];
                if (slot < 0)
                  {
                    slot = support.size();
                    support.emplace_back();
                    support.back().node = p;
                    support.back().vx   = s.vx[p];
                    support.back().vy   = s.vy[p];
                  }
                auto &sn = support[slot];
                if (sn.mark != int(q))
                  {
                    sn.mark = q;
                    sn.ax = sn.ay = sn.rate = 0;
                    touched.push_back(slot);
                  }
                sn.ax += c.N / N * w * c.n[0];
                sn.ay += c.N / N * w * c.n[1];
                sn.rate += std::abs(w) * c.kt;
              }
          }
        for (const auto slot : touched)
          {
            const auto  &sn = support[slot];
            const double m  = s.mass[sn.node];
            if (!(m > 0))
              continue;
            pq.support_inv_m += (sn.ax * sn.ax + sn.ay * sn.ay) / m;
            pq.support_rate = std::max(pq.support_rate, sn.rate / m);
          }
      }

    // Restitution: per pair, its approach rate w (normal-force weighted
    // relative normal velocity, < 0 approaching); in the rebound of a
    // cycle the brake J holds w at e times the cycle's largest approach
    // rate, and cancels at most the contact's own push N dt.
    brake.assign(pairs.size(), 0.);
    dash_beta.assign(pairs.size(), 0.);
    for (std::size_t q = 0; q < pairs.size(); ++q)
      {
        const auto &p = pairs[q];
        // Effective mass of the pair for an impulse distributed like the
        // normal force, and its translational mass for the tangent.
        double inv_m = 0, inv_mt = 0;
        for (unsigned int j = 0; j < 2; ++j)
          if (p.f[j] >= 0)
            {
              const auto  &r  = rigid[p.f[j]];
              const double nx = p.Nn[j][0] / p.N, ny = p.Nn[j][1] / p.N;
              const double rn = p.Nrn[j] / p.N;
              inv_m +=
                (nx * nx + ny * ny) / r.M + (r.I > 0 ? rn * rn / r.I : 0);
              inv_mt += 1 / r.M;
            }
        inv_m += p.support_inv_m;
        const double w = p.Nw / p.N;
        // A cycle ends when its rebound has reached the cap (the brake
        // held it): a new approach then starts the next cycle. A dip of w
        // within one impact (a stiff or rotating body rocks on its
        // contacts) keeps the cycle and its largest approach.
        auto &cycle = *p.cycle;
        if (stale(cycle))
          cycle = Cycle();
        // A new approach after the pair left contact in a rebound is a new
        // event (the next bounce); a loss of contact while approaching (the
        // surface of a stiff body chatters) is not.
        const bool returned =
          cycle.seen && cycle.rebound && s.step > cycle.last_step + 1;
        if (!cycle.seen || (returned && w < 0))
          cycle = {std::min(0., w), false, true, s.step, false, true};
        else if (w < 0)
          {
            if (cycle.rebound && cycle.capped)
              cycle = {w, false, true, s.step, false, false};
            else
              {
                cycle.approach = std::min(cycle.approach, w);
                cycle.rebound  = false;
              }
          }
        else
          cycle.rebound = true;
        cycle.last_step = s.step;
        if (cycle.rebound && inv_m > 0)
          {
            const double cap = -p.e * cycle.approach;
            // The brake that brings the rate predicted at the end of the
            // step (all forces of the step) down to the cap, at most the
            // contact's own push: a body at rest, whose forces balance,
            // is not braked.
            const double w_end = w + dt * p.Ndw / p.N;
            if (p.e < 1)
              brake[q] = std::clamp((w_end - cap) / inv_m, 0., p.N * dt) / dt;
            cycle.capped = cycle.capped || brake[q] > 0 || w_end >= cap;
          }
        // The first cycle of an event is an impact: its fragments' own
        // vibration is left to the impact (FragmentVibrationDamping).
        if (cycle.first)
          for (unsigned int j = 0; j < 2; ++j)
            if (p.f[j] >= 0)
              impacting[p.f[j]] = 1;
        // Tangential dashpot: xi of critical on the pair's tangential
        // rigid mode (stick stiffness Kt on the translational mass).
        if (p.xi > 0 && p.Kt > 0 && inv_mt > 0)
          {
            const double omega = std::sqrt(p.Kt * inv_mt);
            dash_beta[q]       = 2 * stable_ratio(p.xi, omega * dt) / omega;
            // On a supported body's node the dashpot is explicit in the
            // node's own velocity: beta sum |c| kt dt / m <= 1 keeps it
            // well within the limit 2.
            if (p.support_rate > 0)
              dash_beta[q] = std::min(dash_beta[q], 1 / (p.support_rate * dt));
          }
      }

    // The forces on the free sides, as rigid-body fields.
    for (std::size_t k = 0; k < contacts.size(); ++k)
      {
        const int q = contact_pair[k];
        if (q < 0)
          continue;
        auto &c = *contacts[k];
        c.brake = brake[q] * c.N / pairs[q].N;
        // The brake lowers the normal force the fragments feel, and with
        // it the cap of the tangential force: friction beyond it is given
        // back (else a braked rebound would drag as if pressed harder).
        const double cap = c.Tmax * (c.N - c.brake) / c.N;
        const double eased =
          std::abs(c.T) > cap ? -std::copysign(std::abs(c.T) - cap, c.T) : 0;
        if (dash_beta[q] > 0)
          {
            // Within the cap: |T + f| <= cap, and opposing the motion.
            const double T = c.T + eased;
            double       f = -dash_beta[q] * c.kt * wt[k];
            f              = std::clamp(f, -cap - T, cap - T);
            if (f * wt[k] > 0)
              f = 0;
            c.dashpot = f;
          }
        if (c.brake == 0 && eased == 0 && c.dashpot == 0)
          continue;
        // On c: -brake n + eased t (restitution) and dashpot t; on t the
        // opposite.
        const double g[2][2]   = {{-c.brake * c.n[0] + eased * c.t[0],
                                   -c.brake * c.n[1] + eased * c.t[1]},
                                  {c.dashpot * c.t[0], c.dashpot * c.t[1]}};
        const int    side_f[2] = {fragment(c.node_c), fragment(c.node_t)};
        double       va[2], vb[2];
        velocity_at(c.node_c, c.P, c.vc, va);
        velocity_at(c.node_t, c.P, c.vt, vb);
        for (unsigned int side = 0; side < 2; ++side)
          {
            const int    f   = side_f[side];
            const double sgn = side == 0 ? 1 : -1;
            // A supported body takes the reaction at its nodes (below).
            if (f < 0 && (side == 0 ? c.node_c : c.node_t) < nn)
              continue;
            if (f < 0)
              {
                // A wall: no reaction; what the force on the free side
                // does against the wall's motion is the wall's work.
                const double *vs = side == 0 ? va : vb;
                for (unsigned int m = 0; m < 2; ++m)
                  step_support_work[m] +=
                    -sgn * (g[m][0] * vs[0] + g[m][1] * vs[1]) * dt;
                continue;
              }
            const auto &r = rigid[f];
            auto       &l = loads[f];
            for (unsigned int m = 0; m < 2; ++m)
              {
                l.F[m][0] += sgn * g[m][0];
                l.F[m][1] += sgn * g[m][1];
                l.tau[m] +=
                  sgn * ((c.P[0] - r.x) * g[m][1] - (c.P[1] - r.y) * g[m][0]);
              }
          }
        if (contact_supported[k])
          for (unsigned int l = c.lever_begin; l < c.lever_end; ++l)
            {
              const auto [p, w] = c.levers[l];
              if (fragment(p) >= 0)
                continue;
              auto &sn = support[support_slot[p]];
              for (unsigned int m = 0; m < 2; ++m)
                {
                  sn.F[m][0] += w * g[m][0];
                  sn.F[m][1] += w * g[m][1];
                }
            }
      }
    for (const auto &sn : support)
      {
        s.fx[sn.node] += sn.F[0][0] + sn.F[1][0];
        s.fy[sn.node] += sn.F[0][1] + sn.F[1][1];
      }
    const auto &nodes = fragments->nodes();
    for (std::size_t f = 0; f < rigid.size(); ++f)
      {
        if (!loaded[f])
          continue;
        const auto  &r     = rigid[f];
        const auto  &l     = loads[f];
        const double ax    = (l.F[0][0] + l.F[1][0]) / r.M,
                     ay    = (l.F[0][1] + l.F[1][1]) / r.M;
        const double alpha = r.I > 0 ? (l.tau[0] + l.tau[1]) / r.I : 0;
        if (ax == 0 && ay == 0 && alpha == 0)
          {
            loaded[f] = 0;
            continue;
          }
        for (unsigned int k = fragments->begin(f); k < fragments->end(f); ++k)
          {
            const unsigned int i = nodes[k];
            s.fx[i] += s.mass[i] * (ax - alpha * (s.y[i] - r.y));
            s.fy[i] += s.mass[i] * (ay + alpha * (s.x[i] - r.x));
          }
      }
  }

  void
  RigidBodyContactDamping::end_step(const NodalState &s)
  {
    // The work of the rigid-body forces with the mean of the old and new
    // half-step rigid velocities (positions moved by dt v(n+1/2) in
    // between: the centre and rotation of a fragment at n+1 give the same
    // momenta, so the rigid state is recomputed from the new arrays).
    if (!enabled())
      return;
    // The reactions on supported bodies' nodes, on their mean velocity.
    double support_nodes_work[2] = {0, 0};
    for (const auto &sn : support)
      {
        const double vx = 0.5 * (sn.vx + s.vx[sn.node]),
                     vy = 0.5 * (sn.vy + s.vy[sn.node]);
        for (unsigned int m = 0; m < 2; ++m)
          support_nodes_work[m] +=
            (sn.F[m][0] * vx + sn.F[m][1] * vy) * last_dt;
      }
    now = rigid;
    fragments->rigid_states(s, loaded, now);
    double work[2] = {0, 0};
    for (std::size_t f = 0; f < rigid.size(); ++f)
      {
        if (!loaded[f])
          continue;
        const auto &a = rigid[f], &b = now[f];
        const auto &l = loads[f];
        // Nodal forces m_i (F / M + (tau / I) z x r_i) work on the momentum
        // and on the angular momentum L = I omega.
        const double vx = 0.5 * (a.vx + b.vx), vy = 0.5 * (a.vy + b.vy),
                     L = 0.5 * (a.I * a.omega + b.I * b.omega);
        for (unsigned int m = 0; m < 2; ++m)
          work[m] += (l.F[m][0] * vx + l.F[m][1] * vy +
                      (a.I > 0 ? l.tau[m] / a.I * L : 0)) *
                     last_dt;
      }
    // Dissipated = -(work on the free fragments and on the supported
    // bodies' nodes) + the walls' work (the force on the free side times
    // the wall's velocity, with the old velocities), so that the balance
    // closes exactly.
    for (unsigned int m = 0; m < 2; ++m)
      {
        const double d =
          -work[m] - support_nodes_work[m] + step_support_work[m];
        (m == 0 ? dissipated_restitution : dissipated_dashpot) += d;
        support_work += step_support_work[m];
      }
    std::fill(loaded.begin(), loaded.end(), 0);
  }
} // namespace fdem

namespace fdem
{
  void
  RigidBodyContactDamping::transfer(const CheckpointGroup &g,
                                    const bool             loading)
  {
    // The cycles as columns in key order, so that the file does not depend
    // on the hash table's layout; rebound, capped and first as bits 0-2.
    std::vector<unsigned long> keys, last;
    std::vector<double>        approach;
    std::vector<unsigned char> rebound;
    if (!loading)
      {
        cycle_of.for_each([&](const std::uint64_t k, const unsigned int) {
          keys.push_back(k);
        });
        std::sort(keys.begin(), keys.end());
        for (const auto k : keys)
          {
            const auto &c = cycles[*cycle_of.find(k)];
            approach.push_back(c.approach);
            rebound.push_back(c.rebound + 2 * c.capped + 4 * c.first);
            last.push_back(c.last_step);
          }
      }
    fdem::transfer(g, loading, "cycle_last_step", last);
    fdem::transfer(g, loading, "cycle_key", keys);
    fdem::transfer(g, loading, "cycle_approach", approach);
    fdem::transfer(g, loading, "cycle_rebound", rebound);
    fdem::transfer(g,
                   loading,
                   "dissipated_restitution",
                   dissipated_restitution);
    fdem::transfer(g, loading, "dissipated_dashpot", dissipated_dashpot);
    fdem::transfer(g, loading, "support_work", support_work);
    if (!loading)
      return;
    if (approach.size() != keys.size() || rebound.size() != keys.size() ||
        last.size() != keys.size())
      throw std::runtime_error(g.file() +
                               ": bad contact cycles in the checkpoint");
    cycles.clear();
    cycle_of.clear();
    for (std::size_t i = 0; i < keys.size(); ++i)
      {
        cycle_of[keys[i]] = cycles.size();
        cycles.push_back({approach[i],
                          rebound[i] % 2 != 0,
                          true,
                          last[i],
                          (rebound[i] / 2) % 2 != 0,
                          rebound[i] / 4 != 0});
      }
  }
} // namespace fdem
