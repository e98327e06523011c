#include <deal.II/base/function_parser.h>

#include <fdem/base/checkpoint_transfer.h>
#include <fdem/base/errors.h>
#include <fdem/boundary/kinematic_constraints.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace fdem
{
  struct KinematicConstraints::Expressions
  {
    std::vector<std::unique_ptr<dealii::FunctionParser<2>>> functions;
    std::map<std::string, int>                              index;
  };

  KinematicConstraints::KinematicConstraints()
      : expressions(std::make_unique<Expressions>())
  {
  }

  KinematicConstraints::~KinematicConstraints() = default;

  KinematicConstraints::Entry &
  KinematicConstraints::entry(const unsigned int node)
  {
    if (node >= index_of_node.size())
      index_of_node.resize(node + 1, -1);
    if (index_of_node[node] < 0)
      {
        index_of_node[node] = entries_.size();
        entries_.push_back({node, Entry::unset, 0, 0, -1, -1, -1, -1});
      }
    return entries_[index_of_node[node]];
  }

  bool
  KinematicConstraints::is_constrained(const unsigned int node) const
  {
    return node < index_of_node.size() && index_of_node[node] >= 0;
  }

  void
  KinematicConstraints::share_tie_forces(const NodalState    &s,
                                         std::vector<double> &fx,
                                         std::vector<double> &fy) const
  {
    for (const auto &g : ties)
      {
        double m = 0, gx = 0, gy = 0;
        for (const unsigned int n : g)
          {
            m += s.mass[n];
            gx += fx[n];
            gy += fy[n];
          }
        for (const unsigned int n : g)
          {
            fx[n] = gx * s.mass[n] / m;
            fy[n] = gy * s.mass[n] / m;
          }
      }
  }

  void
  KinematicConstraints::release(const std::vector<unsigned int> &nodes)
  {
    for (const unsigned int n : nodes)
      if (is_constrained(n))
        entries_[index_of_node[n]].kind = Entry::removed;
    entries_.erase(std::remove_if(entries_.begin(),
                                  entries_.end(),
                                  [](const Entry &e) {
                                    return e.kind == Entry::removed;
                                  }),
                   entries_.end());
    std::fill(index_of_node.begin(), index_of_node.end(), -1);
    for (std::size_t k = 0; k < entries_.size(); ++k)
      index_of_node[entries_[k].node] = k;
  }

  void
  KinematicConstraints::fix(const unsigned int node)
  {
    auto &e = entry(node);
    e.kind  = Entry::fixed;
  }

  void
  KinematicConstraints::roller(const unsigned int node,
                               const double       nx,
                               const double       ny)
  {
    auto &e = entry(node);
    if (e.kind == Entry::fixed || e.kind == Entry::prescribed)
      return;
    if (e.kind == Entry::normal)
      {
        // Already held along a normal: a second, different normal fixes it.
        if (std::abs(e.nx * ny - e.ny * nx) > 1e-6)
          e.kind = Entry::fixed;
        return;
      }
    e.kind = Entry::normal;
    e.nx   = nx;
    e.ny   = ny;
  }

  int
  KinematicConstraints::add_expression(const std::string &expr)
  {
    const auto it = expressions->index.find(expr);
    if (it != expressions->index.end())
      return it->second;
    auto f = std::make_unique<dealii::FunctionParser<2>>(1);
    try
      {
        f->initialize("x,y,t", expr, {{"pi", M_PI}}, true);
        // muparser parses on first use: evaluate once to find errors now.
        f->value(dealii::Point<2>());
      }
    catch (...)
      {
        throw InputError("cannot parse the velocity expression '" + expr +
                         "': expected a muparser expression of t, x, y");
      }
    const int i = expressions->functions.size();
    expressions->functions.push_back(std::move(f));
    expressions->index[expr] = i;
    return i;
  }

  void
  KinematicConstraints::prescribe(const unsigned int node,
                                  const std::string &vx_expression,
                                  const std::string &vy_expression,
                                  const bool         constrain_x,
                                  const bool         constrain_y)
  {
    const int fx = constrain_x ? add_expression(vx_expression) : -1;
    const int fy = constrain_y ? add_expression(vy_expression) : -1;
    auto     &e  = entry(node);
    e.kind       = Entry::prescribed;
    e.fx         = fx;
    e.fy         = fy;
  }

  void
  KinematicConstraints::prescribe(const unsigned int                 node,
                                  std::shared_ptr<const TimeHistory> vx,
                                  std::shared_ptr<const TimeHistory> vy)
  {
    auto index = [this](std::shared_ptr<const TimeHistory> h) {
      for (std::size_t k = 0; k < histories.size(); ++k)
        if (histories[k] == h)
          return int(k);
      histories.push_back(std::move(h));
      return int(histories.size() - 1);
    };
    auto &e = entry(node);
    if (e.kind != Entry::prescribed)
      {
        e.kind = Entry::prescribed;
        e.fx = e.fy = -1;
      }
    if (vx)
      e.hx = index(vx);
    if (vy)
      e.hy = index(vy);
  }

  void
  KinematicConstraints::tie(const std::vector<unsigned int> &nodes)
  {
    if (nodes.size() < 2)
      return;
    int group = -1;
    for (const unsigned int n : nodes)
      if (n < tie_of_node.size() && tie_of_node[n] >= 0)
        {
          const int g = tie_of_node[n];
          if (group < 0)
            group = g;
          else if (g != group)
            {
              // Merge group g into group.
              for (const unsigned int m : ties[g])
                {
                  tie_of_node[m] = group;
                  ties[group].push_back(m);
                }
              ties[g].clear();
            }
        }
    if (group < 0)
      {
        group = ties.size();
        ties.emplace_back();
      }
    for (const unsigned int n : nodes)
      {
        if (n >= tie_of_node.size())
          tie_of_node.resize(n + 1, -1);
        if (tie_of_node[n] != group)
          {
            tie_of_node[n] = group;
            ties[group].push_back(n);
          }
      }
  }

  unsigned int
  KinematicConstraints::n_ties() const
  {
    unsigned int n = 0;
    for (const auto &g : ties)
      n += !g.empty();
    return n;
  }

  void
  KinematicConstraints::follow_constrained(std::vector<double> &ux,
                                           std::vector<double> &uy) const
  {
    for (const auto &g : ties)
      for (const unsigned int n : g)
        if (is_constrained(n))
          {
            for (const unsigned int m : g)
              {
                ux[m] = ux[n];
                uy[m] = uy[n];
              }
            break;
          }
  }

  void
  KinematicConstraints::nodes(std::vector<unsigned int> &list) const
  {
    for (const auto &e : entries_)
      list.push_back(e.node);
    for (const auto &g : ties)
      list.insert(list.end(), g.begin(), g.end());
  }

  void
  KinematicConstraints::save_velocities(const NodalState &s)
  {
    vx_before.resize(entries_.size());
    vy_before.resize(entries_.size());
    for (std::size_t k = 0; k < entries_.size(); ++k)
      {
        vx_before[k] = s.vx[entries_[k].node];
        vy_before[k] = s.vy[entries_[k].node];
      }
  }

  void
  KinematicConstraints::apply(NodalState &s, const double t)
  {
    for (auto &f : expressions->functions)
      f->set_time(t);
    for (const auto &g : ties)
      {
        double m = 0, px = 0, py = 0;
        for (const unsigned int n : g)
          {
            m += s.mass[n];
            px += s.mass[n] * s.vx[n];
            py += s.mass[n] * s.vy[n];
          }
        for (const unsigned int n : g)
          {
            s.vx[n] = px / m;
            s.vy[n] = py / m;
          }
      }
    double W = 0;
    for (std::size_t k = 0; k < entries_.size(); ++k)
      {
        const auto        &e  = entries_[k];
        const unsigned int i  = e.node;
        const double       wx = s.vx[i], wy = s.vy[i]; // free update
        double             px = wx, py = wy;
        switch (e.kind)
          {
            case Entry::fixed:
              px = py = 0;
              break;
              case Entry::normal: {
                const double vn = wx * e.nx + wy * e.ny;
                px              = wx - vn * e.nx;
                py              = wy - vn * e.ny;
                break;
              }
              case Entry::prescribed: {
                if (at_rest)
                  {
                    px = e.holds_x() ? 0. : wx;
                    py = e.holds_y() ? 0. : wy;
                    break;
                  }
                const dealii::Point<2> p(s.x[i], s.y[i]);
                if (e.hx >= 0)
                  px = histories[e.hx]->value(t);
                else if (e.fx >= 0)
                  px = expressions->functions[e.fx]->value(p);
                if (e.hy >= 0)
                  py = histories[e.hy]->value(t);
                else if (e.fy >= 0)
                  py = expressions->functions[e.fy]->value(p);
                break;
              }
            default:
              break;
          }
        // Reaction R = m (v_prescribed - v_free) / dt, working over the
        // step on the mean velocity.
        const double m = s.mass[i];
        W += m * ((px - wx) * 0.5 * (px + vx_before[k]) +
                  (py - wy) * 0.5 * (py + vy_before[k]));
        s.vx[i] = px;
        s.vy[i] = py;
      }
    work_ += W;
    follow_constrained(s.vx, s.vy);
  }

  void
  KinematicConstraints::zero_constrained(std::vector<double> &ux,
                                         std::vector<double> &uy) const
  {
    for (const auto &e : entries_)
      {
        const unsigned int i = e.node;
        if (e.kind == Entry::fixed)
          ux[i] = uy[i] = 0;
        else if (e.kind == Entry::normal)
          {
            const double un = ux[i] * e.nx + uy[i] * e.ny;
            ux[i] -= un * e.nx;
            uy[i] -= un * e.ny;
          }
        else if (e.kind == Entry::prescribed)
          {
            if (e.holds_x())
              ux[i] = 0;
            if (e.holds_y())
              uy[i] = 0;
          }
      }
  }

  void
  KinematicConstraints::project(std::vector<double> &ux,
                                std::vector<double> &uy) const
  {
    for (const auto &g : ties)
      {
        double mx = 0, my = 0;
        for (const unsigned int n : g)
          {
            mx += ux[n];
            my += uy[n];
          }
        for (const unsigned int n : g)
          {
            ux[n] = mx / g.size();
            uy[n] = my / g.size();
          }
      }
    zero_constrained(ux, uy);
    follow_constrained(ux, uy);
  }

  void
  KinematicConstraints::transfer(const CheckpointGroup &g, const bool loading)
  {
    fdem::transfer(g, loading, "work", work_);
  }
} // namespace fdem
