#include <fdem/base/parallel.h>
#include <fdem/core/central_difference.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <random>
#include <type_traits>

namespace fdem
{
  void
  CentralDifference::set_up_damping()
  {
    damped.clear();
    damping_parts.clear();
    std::vector<int> index_of_node;
    for (unsigned int c = 0; c < contributors.size(); ++c)
      {
        std::vector<NodalDamping> d;
        contributors[c]->nodal_damping(d);
        for (const auto &e : d)
          {
            if (e.node >= index_of_node.size())
              index_of_node.resize(e.node + 1, -1);
            if (index_of_node[e.node] < 0)
              {
                index_of_node[e.node] = damped.size();
                damped.push_back({e.node, 0, 0, 0});
              }
            auto &n = damped[index_of_node[e.node]];
            n.cxx += e.cxx;
            n.cxy += e.cxy;
            n.cyy += e.cyy;
            damping_parts.push_back(
              {c, unsigned(index_of_node[e.node]), e.cxx, e.cxy, e.cyy});
          }
      }
  }

  void
  CentralDifference::compute_forces(NodalState &s, const double dt)
  {
    static std::atomic<unsigned long> evaluations{0};
    s.evaluation = ++evaluations;
    // The first constant load (gravity's weights) starts the sum in the
    // pass that would zero it; the others add theirs in the list's order.
    const std::vector<double> *lx = nullptr, *ly = nullptr;
    const ForceContributor    *first_load = nullptr;
    for (const auto *c : contributors)
      if (c->constant_load(lx, ly))
        {
          if (lx->size() == s.n_nodes() && ly->size() == s.n_nodes())
            first_load = c;
          break;
        }
    parallel::for_range(
      s.n_nodes(), [&](const std::size_t i0, const std::size_t i1) {
        if (first_load != nullptr)
          {
            std::copy(lx->begin() + i0, lx->begin() + i1, s.fx.begin() + i0);
            std::copy(ly->begin() + i0, ly->begin() + i1, s.fy.begin() + i0);
          }
        else
          {
            std::fill(s.fx.begin() + i0, s.fx.begin() + i1, 0.);
            std::fill(s.fy.begin() + i0, s.fy.begin() + i1, 0.);
          }
      });
    for (auto *c : contributors)
      if (c != first_load)
        c->add_forces(s, dt);
    s.evaluation = 0;
  }

  // Long on purpose: the hot loop kept in one piece for the compiler.
  void
  CentralDifference::step(NodalState &s, const double dt, const bool keep)
  {
    compute_forces(s, dt);
    const std::size_t n = s.n_nodes();
    have_old            = keep;
    // Without local or kinetic damping (the run, not the relaxation) the
    // positions advance in the pass of the velocities.
    const bool fused = local_damping == 0 && !kinetic_damping;
    // The level kept: v(n-1/2) and x(n) (the positions change only in the
    // drift below). In the fused pass each node's values are written as it
    // reads them; four copies of the arrays before it were a seventh of a
    // step of the intact block at 80,000 triangles, on the main thread,
    // when kept every tenth step (the bench).
    if (keep)
      {
        for (auto *v : {&vx_old, &vy_old, &x_old, &y_old})
          v->resize(n);
        if (!fused)
          parallel::for_range(
            n, [&](const std::size_t i0, const std::size_t i1) {
              std::copy(s.vx.begin() + i0,
                        s.vx.begin() + i1,
                        vx_old.begin() + i0);
              std::copy(s.vy.begin() + i0,
                        s.vy.begin() + i1,
                        vy_old.begin() + i0);
              std::copy(s.x.begin() + i0, s.x.begin() + i1, x_old.begin() + i0);
              std::copy(s.y.begin() + i0, s.y.begin() + i1, y_old.begin() + i0);
            });
      }
    if (constraints)
      constraints->save_velocities(s);
    const std::size_t nd = nodal_damping ? damped.size() : 0;
    auto             &vm = damp_vm, &vf = damp_vf;
    vm.resize(2 * nd);
    vf.resize(2 * nd);
    for (std::size_t k = 0; k < nd; ++k)
      {
        vm[2 * k]     = s.vx[damped[k].node];
        vm[2 * k + 1] = s.vy[damped[k].node];
      }

    double       *vx = s.vx.data(), *vy = s.vy.data();
    const double *fx = s.fx.data(), *fy = s.fy.data(), *im = s.inv_mass.data();
    bool          fused_finite = true;
    if (local_damping > 0)
      {
        // Local damping opposes each node's own unbalanced force; for tied
        // nodes that is their share of the group's (one body's side alone
        // would lock the tie).
        if (constraints && constraints->n_ties() > 0)
          {
            tie_fx = s.fx;
            tie_fy = s.fy;
            constraints->share_tie_forces(s, tie_fx, tie_fy);
            fx = tie_fx.data();
            fy = tie_fy.data();
          }
        const double a = local_damping;
        parallel::for_range(n, [&](const std::size_t i0, const std::size_t i1) {
          for (std::size_t i = i0; i < i1; ++i)
            {
              const double gx = fx[i] - a * std::abs(fx[i]) *
                                          (vx[i] > 0 ? 1 :
                                           vx[i] < 0 ? -1 :
                                                       0);
              const double gy = fy[i] - a * std::abs(fy[i]) *
                                          (vy[i] > 0 ? 1 :
                                           vy[i] < 0 ? -1 :
                                                       0);
              vx[i] += dt * gx * im[i];
              vy[i] += dt * gy * im[i];
            }
        });
      }
    else if (!fused)
      parallel::for_range(n, [&](const std::size_t i0, const std::size_t i1) {
        for (std::size_t i = i0; i < i1; ++i)
          {
            vx[i] += dt * fx[i] * im[i];
            vy[i] += dt * fy[i] * im[i];
          }
      });
    else
      {
        // One pass for the velocities and the positions of every node, as
        // the roofline probe does; the nodes that the damping or the
        // constraints change after the update (`special`) are put back
        // where they were and drift after them, below. The same
        // operations on the same values as the two passes.
        // (Listed every step, as the constraints may change between
        // steps; a node listed twice is put back and drifted from its
        // saved position twice, to the same place.)
        special.clear();
        for (const auto &d : damped)
          special.push_back(d.node);
        if (constraints)
          constraints->nodes(special);
        special_x.resize(2 * special.size());
        for (std::size_t k = 0; k < special.size(); ++k)
          {
            special_x[2 * k]     = s.x[special[k]];
            special_x[2 * k + 1] = s.y[special[k]];
          }
        double           *x = s.x.data(), *y = s.y.data();
        std::atomic<bool> finite{true};
        const auto        pass =
          [&](const std::size_t i0, const std::size_t i1, auto kept) {
            // Distinct arrays, and the step in a register: the compiler may
            // keep each node's values in registers and vectorise.
            double *__restrict ux = vx, *__restrict uy = vy;
            double *__restrict px = x, *__restrict py = y;
            const double *__restrict gx = fx, *__restrict gy = fy;
            const double *__restrict w = im;
            double *__restrict ox      = vx_old.data();
            double *__restrict oy      = vy_old.data();
            double *__restrict qx_old  = x_old.data();
            double *__restrict qy_old  = y_old.data();
            const double h             = dt;
            // x 0 + y 0 is zero if both are finite and NaN if not; an
            // integer flag per node, not a sum of them, so that no chain of
            // additions runs through the loop.
            int bad = 0;
            for (std::size_t i = i0; i < i1; ++i)
              {
                if constexpr (decltype(kept)::value)
                  {
                    ox[i]     = ux[i];
                    oy[i]     = uy[i];
                    qx_old[i] = px[i];
                    qy_old[i] = py[i];
                  }
                const double ax = ux[i] + h * gx[i] * w[i];
                const double ay = uy[i] + h * gy[i] * w[i];
                ux[i]           = ax;
                uy[i]           = ay;
                const double qx = px[i] + h * ax, qy = py[i] + h * ay;
                px[i] = qx;
                py[i] = qy;
                bad |= !(qx * 0 + qy * 0 == 0);
              }
            if (bad)
              finite.store(false, std::memory_order_relaxed);
          };
        parallel::for_range(n, [&](const std::size_t i0, const std::size_t i1) {
          if (keep)
            pass(i0, i1, std::true_type());
          else
            pass(i0, i1, std::false_type());
        });
        fused_finite = finite.load();
        for (std::size_t k = 0; k < special.size(); ++k)
          {
            x[special[k]] = special_x[2 * k];
            y[special[k]] = special_x[2 * k + 1];
          }
      }
    // Damped nodes: (M + dt/2 C) v+ = M v* - dt/2 C v-, where
    // M v* = M v- + dt f is the undamped update just made.
    // One node per damped entry: independent work items.
    parallel::for_range(nd, [&](const std::size_t k0, const std::size_t k1) {
      for (std::size_t k = k0; k < k1; ++k)
        {
          const auto  &d = damped[k];
          const double m = s.mass[d.node], h = 0.5 * dt;
          const double ax = vm[2 * k], ay = vm[2 * k + 1];
          const double rx  = m * vx[d.node] - h * (d.cxx * ax + d.cxy * ay);
          const double ry  = m * vy[d.node] - h * (d.cxy * ax + d.cyy * ay);
          const double a11 = m + h * d.cxx, a12 = h * d.cxy,
                       a22 = m + h * d.cyy;
          const double det = a11 * a22 - a12 * a12;
          vx[d.node]       = (a22 * rx - a12 * ry) / det;
          vy[d.node]       = (a11 * ry - a12 * rx) / det;
          vf[2 * k]        = vx[d.node];
          vf[2 * k + 1]    = vy[d.node];
        }
    });
    if (constraints)
      constraints->apply(s, s.time + 0.5 * dt);
    if (kinetic_damping)
      {
        // Summed in node order on one thread: the same for any thread
        // count.
        double        ke = 0;
        const double *m  = s.mass.data();
        for (std::size_t i = 0; i < n; ++i)
          ke += m[i] * (vx[i] * vx[i] + vy[i] * vy[i]);
        if (ke < kinetic_last)
          {
            std::fill(s.vx.begin(), s.vx.end(), 0.);
            std::fill(s.vy.begin(), s.vy.end(), 0.);
            ke = 0;
          }
        kinetic_last = ke;
      }
    else
      kinetic_last = 0;
    // Energy dissipated by each contributor's damping: the damping force
    // used, C (v- + v*)/2 with v* the damped update, working on the mean
    // of the two half-step velocities actually taken (they differ only at
    // nodes with prescribed motion).
    if (nd > 0)
      {
        std::vector<double> dissipated(contributors.size(), 0.);
        for (const auto &p : damping_parts)
          {
            const unsigned int i = damped[p.damped_index].node;
            const unsigned int k = p.damped_index;
            // Velocity in the damping force, and mean velocity taken.
            const double wx = 0.5 * (vm[2 * k] + vf[2 * k]);
            const double wy = 0.5 * (vm[2 * k + 1] + vf[2 * k + 1]);
            const double ux = 0.5 * (vm[2 * k] + vx[i]);
            const double uy = 0.5 * (vm[2 * k + 1] + vy[i]);
            dissipated[p.contributor] += dt * ((p.cxx * wx + p.cxy * wy) * ux +
                                               (p.cxy * wx + p.cyy * wy) * uy);
          }
        for (unsigned int c = 0; c < contributors.size(); ++c)
          if (dissipated[c] != 0)
            contributors[c]->add_damping_dissipation(dissipated[c]);
      }

    // The drift is where a NaN or Inf of any force, velocity or prescribed
    // motion reaches the positions, which the contact search casts to
    // grid cells in the next step: a bad value is flagged here, every step
    // (one comparison per node), and the driver stops before using it.
    double *x = s.x.data(), *y = s.y.data();
    if (fused)
      {
        // The special nodes' drift from their saved positions, after their
        // damping and constraints.
        double sum = 0;
        for (std::size_t k = 0; k < special.size(); ++k)
          {
            const unsigned int i = special[k];
            x[i]                 = special_x[2 * k] + dt * vx[i];
            y[i]                 = special_x[2 * k + 1] + dt * vy[i];
            sum += x[i] * 0 + y[i] * 0;
          }
        finite_ = fused_finite && sum == 0;
        // The fused pass saw the special nodes before their constraints,
        // which may have replaced a bad velocity: a flag from it counts
        // only if the positions now show it.
        if (!fused_finite)
          {
            sum = 0;
            for (std::size_t i = 0; i < n; ++i)
              sum += x[i] * 0 + y[i] * 0;
            finite_ = sum == 0;
          }
      }
    else
      {
        std::atomic<bool> finite{true};
        parallel::for_range(n, [&](const std::size_t i0, const std::size_t i1) {
          int bad = 0;
          for (std::size_t i = i0; i < i1; ++i)
            {
              x[i] += dt * vx[i];
              y[i] += dt * vy[i];
              bad |= !(x[i] * 0 + y[i] * 0 == 0);
            }
          if (bad)
            finite.store(false, std::memory_order_relaxed);
        });
        finite_ = finite.load();
      }
    s.time += dt;
    ++s.step;
    for (auto *c : contributors)
      c->end_step(s);
  }

  void
  CentralDifference::swap_level(NodalState &s)
  {
    std::swap(s.x, x_old);
    std::swap(s.y, y_old);
  }

  double
  CentralDifference::kinetic_energy(const NodalState &s) const
  {
    double K = 0;
    for (std::size_t i = 0; i < s.n_nodes(); ++i)
      K += have_old ? s.mass[i] * (vx_old[i] * s.vx[i] + vy_old[i] * s.vy[i]) :
                      s.mass[i] * (s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i]);
    return 0.5 * K;
  }

  namespace
  {
    // A finite-difference probe of the forces about the current positions
    // at rest: the state to restore, the forces at x0 and the probe's size
    // (1e-7 of the model's extent). `forces` computes them into s.fx, s.fy.
    struct ForceProbe
    {
      std::vector<double> x0, y0, vx0, vy0, f0x, f0y;
      double              eps = 0;

      template <typename Forces>
      ForceProbe(NodalState &s, const Forces &forces)
          : x0(s.x)
          , y0(s.y)
          , vx0(s.vx)
          , vy0(s.vy)
      {
        std::fill(s.vx.begin(), s.vx.end(), 0.);
        std::fill(s.vy.begin(), s.vy.end(), 0.);
        forces();
        f0x      = s.fx;
        f0y      = s.fy;
        double L = 0;
        for (std::size_t i = 0; i < x0.size(); ++i)
          L = std::max({L, std::abs(x0[i] - x0[0]), std::abs(y0[i] - y0[0])});
        eps = 1e-7 * std::max(L, 1e-3);
      }

      // Positions x0 + eps w.
      void
      displace(NodalState                &s,
               const std::vector<double> &wx,
               const std::vector<double> &wy) const
      {
        for (std::size_t i = 0; i < x0.size(); ++i)
          {
            s.x[i] = x0[i] + eps * wx[i];
            s.y[i] = y0[i] + eps * wy[i];
          }
      }

      void
      restore(NodalState &s) const
      {
        s.x  = x0;
        s.y  = y0;
        s.vx = vx0;
        s.vy = vy0;
      }
    };
  } // namespace

  double
  CentralDifference::max_eigenvalue(NodalState        &s,
                                    const unsigned int iterations)
  {
    const std::size_t n = s.n_nodes();
    if (n == 0)
      return 0;
    const ForceProbe probe(s, [&] { compute_forces(s, 0); });
    const auto      &f0x = probe.f0x, &f0y = probe.f0y;
    const double     eps = probe.eps;

    // Power iteration in the mass-weighted inner product on w.
    std::mt19937                           gen(42);
    std::uniform_real_distribution<double> dist(-1, 1);
    std::vector<double>                    wx(n), wy(n);
    for (std::size_t i = 0; i < n; ++i)
      {
        wx[i] = dist(gen);
        wy[i] = dist(gen);
      }
    double lambda = 0;
    for (unsigned int it = 0; it < iterations; ++it)
      {
        if (constraints)
          constraints->project(wx, wy);
        double wmax = 0;
        for (std::size_t i = 0; i < n; ++i)
          wmax = std::max({wmax, std::abs(wx[i]), std::abs(wy[i])});
        if (wmax == 0)
          break;
        for (std::size_t i = 0; i < n; ++i)
          {
            wx[i] /= wmax;
            wy[i] /= wmax;
          }
        probe.displace(s, wx, wy);
        compute_forces(s, 0);
        // K w = -(f(x0 + eps w) - f(x0)) / eps; Rayleigh quotient
        // w.K w / w.M w, then w <- M^-1 K w.
        double num = 0, den = 0;
        for (std::size_t i = 0; i < n; ++i)
          {
            const double kx = -(s.fx[i] - f0x[i]) / eps;
            const double ky = -(s.fy[i] - f0y[i]) / eps;
            num += wx[i] * kx + wy[i] * ky;
            den += s.mass[i] * (wx[i] * wx[i] + wy[i] * wy[i]);
            wx[i] = kx * s.inv_mass[i];
            wy[i] = ky * s.inv_mass[i];
          }
        const double lambda_new = den > 0 ? num / den : 0;
        // A NaN (forces of an element that the probe inverted) is a failed
        // estimate, not a frequency to skip.
        if (!std::isfinite(lambda_new))
          {
            lambda = lambda_new;
            break;
          }
        const bool converged =
          it > 20 && std::abs(lambda_new - lambda) < 1e-5 * lambda_new;
        lambda = std::max(lambda, lambda_new);
        if (converged)
          break;
      }
    probe.restore(s);
    return lambda;
  }

  std::vector<double>
  CentralDifference::diagonal_stiffness(NodalState        &s,
                                        const unsigned int probes)
  {
    const std::size_t   n = s.n_nodes();
    std::vector<double> d(n, 0.);
    if (n == 0 || probes == 0)
      return d;
    const ForceProbe probe(s, [&] { compute_forces(s, 0); });
    const auto      &f0x = probe.f0x, &f0y = probe.f0y;
    const double     eps = probe.eps;
    // Random signs w (+-1 per component): the mean of w_i (K w)_i over the
    // probes tends to K_ii, the couplings averaging out.
    std::mt19937        gen(7);
    std::vector<double> wx(n), wy(n);
    for (unsigned int p = 0; p < probes; ++p)
      {
        for (std::size_t i = 0; i < n; ++i)
          {
            wx[i] = gen() & 1 ? 1. : -1.;
            wy[i] = gen() & 1 ? 1. : -1.;
          }
        probe.displace(s, wx, wy);
        compute_forces(s, 0);
        for (std::size_t i = 0; i < n; ++i)
          d[i] += 0.5 *
                  (-(s.fx[i] - f0x[i]) * wx[i] - (s.fy[i] - f0y[i]) * wy[i]) /
                  eps;
      }
    for (auto &v : d)
      v = std::max(v / probes, 0.);
    probe.restore(s);
    return d;
  }

  double
  CentralDifference::critical_time_step(const double max_eigenvalue) const
  {
    if (max_eigenvalue <= 0)
      return 1e30;
    const double omega = std::sqrt(max_eigenvalue);
    double       xi    = 0;
    for (auto *c : contributors)
      xi += c->damping_ratio_at(omega);
    return 2. / omega * (std::sqrt(1 + xi * xi) - xi);
  }
} // namespace fdem
