#include <deal.II/base/numbers.h>

#include <fdem/discrete/cohesive_interfaces.h>
#include <fdem/discrete/fragments.h>
#include <fdem/fe/body.h>

#include <numeric>

namespace fdem
{
  void
  Fragments::add_body(const Body &body)
  {
    const unsigned int n_cells =
      first_cell.empty() ? 0 :
                           first_cell.back() + body_cell_nodes.back().size();
    first_cell.push_back(n_cells);
    body_cell_nodes.push_back(body.cell_nodes);
    body_first_node.push_back(body.first_node);
    body_fracturable.push_back(body.fracturable);
    n_nodes = std::max(n_nodes, body.first_node + body.n_nodes);
    built   = false;
  }

  bool
  Fragments::update(const CohesiveInterfaces &interfaces)
  {
    if (built && interfaces.topology_version() == version)
      return false;
    const unsigned int n_bodies = first_cell.size();
    const unsigned int n_cells =
      n_bodies == 0 ? 0 : first_cell.back() + body_cell_nodes.back().size();

    // Union-find with path halving over all cells; cells of an elastic
    // body are all joined, cells of a fracturable body through their
    // unbroken interfaces.
    std::vector<unsigned int> parent(n_cells);
    std::iota(parent.begin(), parent.end(), 0u);
    const auto find = [&parent](unsigned int c) {
      while (parent[c] != c)
        {
          parent[c] = parent[parent[c]];
          c         = parent[c];
        }
      return c;
    };
    const auto join = [&](const unsigned int a, const unsigned int b) {
      const unsigned int ra = find(a), rb = find(b);
      if (ra != rb)
        parent[std::max(ra, rb)] = std::min(ra, rb);
    };
    for (unsigned int b = 0; b < n_bodies; ++b)
      if (!body_fracturable[b])
        for (unsigned int c = 1; c < body_cell_nodes[b].size(); ++c)
          join(first_cell[b], first_cell[b] + c);
    for (unsigned int i = 0; i < interfaces.n_interfaces(); ++i)
      if (!interfaces.broken(i))
        {
          const auto &l = interfaces.location(i);
          join(first_cell[l.body] + l.cell_a, first_cell[l.body] + l.cell_b);
        }

    const unsigned int        invalid = dealii::numbers::invalid_unsigned_int;
    std::vector<unsigned int> id_of_root(n_cells, invalid);
    cell_fragment.assign(n_bodies, {});
    node_fragment_.assign(n_nodes, invalid);
    fragment_body.clear();
    fragment_cells.clear();
    fragment_parent.clear();
    n_fragments_ = 0;
    for (unsigned int b = 0; b < n_bodies; ++b)
      {
        auto &cf = cell_fragment[b];
        cf.resize(body_cell_nodes[b].size());
        for (unsigned int c = 0; c < cf.size(); ++c)
          {
            const unsigned int r = find(first_cell[b] + c);
            if (id_of_root[r] == invalid)
              {
                id_of_root[r] = n_fragments_++;
                fragment_body.push_back(b);
                fragment_cells.push_back(0);
                fragment_parent.push_back(built ? initial_fragment[b][c] :
                                                  n_fragments_ - 1);
              }
            cf[c] = id_of_root[r];
            ++fragment_cells[cf[c]];
            for (const unsigned int k : body_cell_nodes[b][c])
              node_fragment_[body_first_node[b] + k] = cf[c];
          }
      }
    if (!built)
      initial_fragment = cell_fragment;
    version = interfaces.topology_version();
    built   = true;
    return true;
  }

  std::vector<Fragments::Fragment>
  Fragments::compute(const NodalState &s) const
  {
    std::vector<Fragment> f(n_fragments_);
    for (unsigned int k = 0; k < n_fragments_; ++k)
      f[k] = {fragment_body[k],
              fragment_cells[k],
              0,
              0,
              0,
              0,
              0,
              0,
              0,
              fragment_parent[k]};
    for (unsigned int i = 0; i < node_fragment_.size(); ++i)
      {
        const unsigned int k = node_fragment_[i];
        if (k >= n_fragments_)
          continue;
        const double m = s.mass[i];
        f[k].mass += m;
        f[k].x += m * s.x[i];
        f[k].y += m * s.y[i];
        f[k].vx += m * s.vx[i];
        f[k].vy += m * s.vy[i];
      }
    for (auto &g : f)
      if (g.mass > 0)
        {
          g.x /= g.mass;
          g.y /= g.mass;
          g.vx /= g.mass;
          g.vy /= g.mass;
        }
    std::vector<double> inertia(n_fragments_, 0);
    for (unsigned int i = 0; i < node_fragment_.size(); ++i)
      {
        const unsigned int k = node_fragment_[i];
        if (k >= n_fragments_)
          continue;
        const double rx = s.x[i] - f[k].x, ry = s.y[i] - f[k].y;
        f[k].omega +=
          s.mass[i] * (rx * (s.vy[i] - f[k].vy) - ry * (s.vx[i] - f[k].vx));
        inertia[k] += s.mass[i] * (rx * rx + ry * ry);
        f[k].kinetic +=
          0.5 * s.mass[i] * (s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i]);
      }
    for (unsigned int k = 0; k < n_fragments_; ++k)
      f[k].omega = inertia[k] > 0 ? f[k].omega / inertia[k] : 0;
    return f;
  }
} // namespace fdem
