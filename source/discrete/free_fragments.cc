#include <fdem/base/parallel.h>
#include <fdem/discrete/free_fragments.h>

#include <algorithm>
#include <cmath>

namespace fdem
{
  namespace
  {
    // body(f) for the fragments f < n with want[f] (all if want is empty),
    // on the threads, fragment by fragment: each fragment's sums are one
    // thread's, in its node order, the same for any thread count.
    template <typename Body>
    void
    for_wanted(const std::size_t        n,
               const std::vector<char> &want,
               const Body              &body)
    {
      parallel::for_range(
        n,
        [&](const std::size_t f0, const std::size_t f1) {
          for (std::size_t f = f0; f < f1; ++f)
            if (want.empty() || want[f])
              body(f);
        },
        FreeFragments::fragments_per_chunk);
    }
  } // namespace

  namespace
  {
    // The distinct labels in ascending order and each node's rank among
    // them. Labels are cell indices over the scene, so a table by label is
    // about the size of the node arrays; a scene with larger labels gets
    // them ranked by a sort. This runs after every step in which fragments
    // break apart: no tree.
    void
    rank_labels(const std::vector<std::uint32_t> &node_label,
                std::vector<std::uint32_t>       &distinct,
                std::vector<int>                 &node_rank)
    {
      const std::size_t nn        = node_label.size();
      std::uint32_t     max_label = 0;
      for (const std::uint32_t l : node_label)
        max_label = std::max(max_label, l);
      distinct.clear();
      if (max_label < 8 * nn + 1024)
        {
          std::vector<int> rank_of(std::size_t(max_label) + 1, -1);
          for (const std::uint32_t l : node_label)
            rank_of[l] = 0;
          for (std::size_t l = 0; l < rank_of.size(); ++l)
            if (rank_of[l] == 0)
              {
                rank_of[l] = distinct.size();
                distinct.push_back(l);
              }
          for (std::size_t i = 0; i < nn; ++i)
            node_rank[i] = rank_of[node_label[i]];
          return;
        }
      distinct = node_label;
      std::sort(distinct.begin(), distinct.end());
      distinct.erase(std::unique(distinct.begin(), distinct.end()),
                     distinct.end());
      for (std::size_t i = 0; i < nn; ++i)
        node_rank[i] =
          std::lower_bound(distinct.begin(), distinct.end(), node_label[i]) -
          distinct.begin();
    }
  } // namespace

  void
  FreeFragments::set(const std::vector<std::uint32_t> &node_label,
                     const std::vector<bool>          &supported,
                     const std::vector<double>        &X,
                     const std::vector<double>        &Y,
                     const std::vector<double>        &shear_wave_speed)
  {
    label_of_node                 = node_label;
    const std::size_t          nn = node_label.size();
    std::vector<std::uint32_t> distinct; // rank -> label
    std::vector<int>           node_rank(nn);
    rank_labels(node_label, distinct, node_rank);
    std::vector<char> has_support(distinct.size(), 0);
    for (std::size_t i = 0; i < nn; ++i)
      has_support[node_rank[i]] |= supported[i] ? 1 : 0;
    // Free fragments in the order of their labels.
    std::vector<int> index(distinct.size(), -1);
    labels.clear();
    shared_for.clear();
    for (std::size_t r = 0; r < distinct.size(); ++r)
      if (!has_support[r])
        {
          index[r] = labels.size();
          labels.push_back(distinct[r]);
        }
    fragment_of_node.assign(nn, -1);
    std::vector<unsigned int> count(labels.size() + 1, 0);
    for (std::size_t i = 0; i < nn; ++i)
      {
        const int f = index[node_rank[i]];
        if (f >= 0)
          {
            fragment_of_node[i] = f;
            ++count[f + 1];
          }
      }
    begin_.assign(labels.size() + 1, 0);
    for (std::size_t f = 0; f < labels.size(); ++f)
      begin_[f + 1] = begin_[f] + count[f + 1];
    nodes_.resize(begin_.back());
    std::vector<unsigned int> pos(begin_.begin(), begin_.end() - 1);
    for (std::size_t i = 0; i < nn; ++i)
      if (fragment_of_node[i] >= 0)
        nodes_[pos[fragment_of_node[i]]++] = i;
    omega1.assign(labels.size(), 0.);
    for (std::size_t f = 0; f < labels.size(); ++f)
      {
        double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300, cs = 0;
        for (unsigned int k = begin_[f]; k < begin_[f + 1]; ++k)
          {
            const unsigned int i = nodes_[k];
            x0                   = std::min(x0, X[i]);
            x1                   = std::max(x1, X[i]);
            y0                   = std::min(y0, Y[i]);
            y1                   = std::max(y1, Y[i]);
            cs                   = std::max(cs, shear_wave_speed[i]);
          }
        const double L = std::max(x1 - x0, y1 - y0);
        omega1[f]      = L > 0 ? M_PI * cs / L : 0;
      }
  }

  void
  FreeFragments::rigid_states(const NodalState        &s,
                              const std::vector<char> &want,
                              std::vector<Rigid>      &out) const
  {
    out.resize(labels.size());
    const unsigned long e = s.evaluation;
    if (e != 0 && shared_for.size() != labels.size())
      {
        shared.assign(labels.size(), Rigid());
        shared_for.assign(labels.size(), 0);
      }
    for_wanted(labels.size(), want, [&](const std::size_t f) {
      auto &r = out[f];
      if (e != 0 && shared_for[f] == e)
        {
          const Rigid &c = shared[f];
          r.M            = c.M;
          r.I            = c.I;
          r.x            = c.x;
          r.y            = c.y;
          r.vx           = c.vx;
          r.vy           = c.vy;
          r.omega        = c.omega;
          return;
        }
      // Moments about the first node (one pass; no cancellation for a
      // fragment far from the origin).
      const unsigned int i0 = nodes_[begin_[f]];
      const double       ox = s.x[i0], oy = s.y[i0];
      double             M = 0, mx = 0, my = 0, px = 0, py = 0, mr2 = 0, l = 0;
      for (unsigned int k = begin_[f]; k < begin_[f + 1]; ++k)
        {
          const unsigned int i = nodes_[k];
          const double       m = s.mass[i];
          const double       x = s.x[i] - ox, y = s.y[i] - oy;
          M += m;
          mx += m * x;
          my += m * y;
          px += m * s.vx[i];
          py += m * s.vy[i];
          mr2 += m * (x * x + y * y);
          l += m * (x * s.vy[i] - y * s.vx[i]);
        }
      r.M             = M;
      r.vx            = px / M;
      r.vy            = py / M;
      const double cx = mx / M, cy = my / M;
      r.x = ox + cx;
      r.y = oy + cy;
      // Parallel axes: about the centre of mass.
      r.I     = mr2 - M * (cx * cx + cy * cy);
      r.omega = r.I > 0 ? (l - (cx * py - cy * px)) / r.I : 0;
      if (e != 0)
        {
          shared[f]     = r;
          shared_for[f] = e;
        }
    });
  }

  void
  FreeFragments::accelerations(const NodalState        &s,
                               const std::vector<char> &want,
                               std::vector<Rigid>      &out) const
  {
    for_wanted(labels.size(), want, [&](const std::size_t f) {
      auto  &r    = out[f];
      double F[2] = {0, 0}, tau = 0;
      for (unsigned int k = begin_[f]; k < begin_[f + 1]; ++k)
        {
          const unsigned int i = nodes_[k];
          F[0] += s.fx[i];
          F[1] += s.fy[i];
          tau += (s.x[i] - r.x) * s.fy[i] - (s.y[i] - r.y) * s.fx[i];
        }
      r.ax    = F[0] / r.M;
      r.ay    = F[1] / r.M;
      r.alpha = r.I > 0 ? tau / r.I : 0;
    });
  }
} // namespace fdem
