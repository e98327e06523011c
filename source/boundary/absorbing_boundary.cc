#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>

#include <fdem/base/checkpoint.h>
#include <fdem/base/checkpoint_transfer.h>
#include <fdem/base/parallel.h>
#include <fdem/boundary/absorbing_boundary.h>
#include <fdem/fe/body.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <utility>

namespace fdem
{
  namespace
  {
    // The dashpots of the body's boundary faces on the line's segments:
    // rho (c_p n n + c_s (I - n n)) per unit length, lumped onto the nodes
    // by row sums, and the face normals summed the same way; returns the
    // number of faces.
    unsigned int
    lumped_face_dashpots(
      const Body                                            &body,
      const std::set<std::pair<unsigned int, unsigned int>> &segments,
      std::map<unsigned int, NodalDamping>                  &at_node,
      std::map<unsigned int, std::array<double, 2>>         &normal_at_node)
    {
      const auto  &mat = body.parameters.material;
      const double rho = mat.density;
      const double cp = mat.p_wave_speed(), cs = mat.s_wave_speed();

      const dealii::QGauss<1> face_quadrature(2);
      dealii::FEFaceValues<2> fe_face(*body.mapping,
                                      *body.fe,
                                      face_quadrature,
                                      dealii::update_values |
                                        dealii::update_JxW_values |
                                        dealii::update_normal_vectors);
      const auto             &fe      = *body.fe;
      unsigned int            n_faces = 0;
      for (const auto &cell : body.dof_handler.active_cell_iterators())
        for (const unsigned int f : cell->face_indices())
          {
            if (!cell->at_boundary(f))
              continue;
            const auto         face = cell->face(f);
            const unsigned int p0   = body.vertex_point[face->vertex_index(0)];
            const unsigned int p1   = body.vertex_point[face->vertex_index(1)];
            const std::pair<unsigned int, unsigned int> key(std::min(p0, p1),
                                                            std::max(p0, p1));
            if (segments.count(key) == 0)
              continue;
            ++n_faces;
            fe_face.reinit(cell, f);
            const auto &cn = body.cell_nodes[cell->active_cell_index()];
            for (unsigned int q = 0; q < face_quadrature.size(); ++q)
              {
                const auto   n = fe_face.normal_vector(q);
                const double w = rho * fe_face.JxW(q);
                // rho (c_p n n + c_s (I - n n)) per unit length.
                const double dxx = cs + (cp - cs) * n[0] * n[0];
                const double dxy = (cp - cs) * n[0] * n[1];
                const double dyy = cs + (cp - cs) * n[1] * n[1];
                for (unsigned int k = 0; k < cn.size(); ++k)
                  {
                    const double N = fe_face.shape_value_component(
                      fe.component_to_system_index(0, k), q, 0);
                    if (N == 0)
                      continue;
                    const unsigned int node = body.first_node + cn[k];
                    auto &d = at_node.emplace(node, NodalDamping{node, 0, 0, 0})
                                .first->second;
                    // Row-sum lumping of the consistent face matrix: the
                    // shape functions sum to one on the face.
                    d.cxx += w * N * dxx;
                    d.cxy += w * N * dxy;
                    d.cyy += w * N * dyy;
                    auto &nn = normal_at_node[node];
                    nn[0] += w * N * n[0];
                    nn[1] += w * N * n[1];
                  }
              }
          }
      return n_faces;
    }
  } // namespace

  unsigned int
  AbsorbingBoundary::add_faces(const Body                        &body,
                               const SceneMesh::Region           &line,
                               std::shared_ptr<const TimeHistory> vx_in,
                               std::shared_ptr<const TimeHistory> vy_in,
                               const bool static_reactions)
  {
    // The line's segments as pairs of scene mesh points.
    std::set<std::pair<unsigned int, unsigned int>> segments;
    for (const auto &seg : line.cells)
      segments.insert({std::min(seg[0], seg[1]), std::max(seg[0], seg[1])});

    std::map<unsigned int, NodalDamping>          at_node;
    std::map<unsigned int, std::array<double, 2>> normal_at_node;
    const unsigned int                            n_faces =
      lumped_face_dashpots(body, segments, at_node, normal_at_node);

    auto index = [this](std::shared_ptr<const TimeHistory> h) {
      if (!h)
        return -1;
      histories.push_back(std::move(h));
      return int(histories.size() - 1);
    };
    const int ix = index(vx_in), iy = index(vy_in);
    has_incident = has_incident || ix >= 0 || iy >= 0;
    for (const auto &[node, d] : at_node)
      {
        damping_.push_back(d);
        hx.push_back(ix);
        hy.push_back(iy);
        const auto  &nn = normal_at_node[node];
        const double l  = std::hypot(nn[0], nn[1]);
        normal_x.push_back(l > 0 ? nn[0] / l : 0.);
        normal_y.push_back(l > 0 ? nn[1] / l : 0.);
        holds.push_back(static_reactions);
      }
    return n_faces;
  }

  std::vector<AbsorbingBoundary::HeldNode>
  AbsorbingBoundary::held_nodes() const
  {
    std::vector<HeldNode> held;
    for (std::size_t k = 0; k < damping_.size(); ++k)
      if (holds[k])
        held.push_back({damping_[k].node, normal_x[k], normal_y[k]});
    return held;
  }

  void
  AbsorbingBoundary::set_static_loads(const std::vector<unsigned int> &nodes,
                                      const std::vector<double>       &fx,
                                      const std::vector<double>       &fy,
                                      const NodalState                &s)
  {
    load_node = nodes;
    load_fx   = fx;
    load_fy   = fy;
    load_x0.resize(nodes.size());
    load_y0.resize(nodes.size());
    for (std::size_t k = 0; k < nodes.size(); ++k)
      {
        load_x0[k] = s.x[nodes[k]];
        load_y0[k] = s.y[nodes[k]];
      }
  }

  void
  AbsorbingBoundary::add_forces(NodalState &s, const double dt)
  {
    for (std::size_t k = 0; k < load_node.size(); ++k)
      {
        s.fx[load_node[k]] += load_fx[k];
        s.fy[load_node[k]] += load_fy[k];
      }
    if (!has_incident)
      return;
    auto &v = v_in;
    v.resize(histories.size());
    for (std::size_t k = 0; k < histories.size(); ++k)
      v[k] = histories[k]->value(s.time);
    const std::size_t n = damping_.size();
    fx_in.resize(n);
    fy_in.resize(n);
    vx_before.resize(n);
    vy_before.resize(n);
    step_dt = dt;
    // One node per entry: the entries are independent work items.
    parallel::for_range(n, [&](const std::size_t k0, const std::size_t k1) {
      for (std::size_t k = k0; k < k1; ++k)
        {
          const auto  &d  = damping_[k];
          const double ux = hx[k] >= 0 ? v[hx[k]] : 0.;
          const double uy = hy[k] >= 0 ? v[hy[k]] : 0.;
          fx_in[k]        = 2 * (d.cxx * ux + d.cxy * uy);
          fy_in[k]        = 2 * (d.cxy * ux + d.cyy * uy);
          s.fx[d.node] += fx_in[k];
          s.fy[d.node] += fy_in[k];
          vx_before[k] = s.vx[d.node];
          vy_before[k] = s.vy[d.node];
        }
    });
  }

  void
  AbsorbingBoundary::end_step(const NodalState &s)
  {
    if (!has_incident)
      return;
    // Work of f(n) over the step: f(n) . (v(n-1/2) + v(n+1/2))/2 dt.
    double W = 0;
    for (std::size_t k = 0; k < damping_.size(); ++k)
      {
        const unsigned int i = damping_[k].node;
        W += fx_in[k] * 0.5 * (vx_before[k] + s.vx[i]) +
             fy_in[k] * 0.5 * (vy_before[k] + s.vy[i]);
      }
    incident_work += W * step_dt;
  }

  void
  AbsorbingBoundary::energy(const NodalState        &s,
                            std::vector<EnergyTerm> &terms) const
  {
    terms.push_back({"absorbing boundaries", absorbed, EnergyTerm::dissipated});
    if (!load_node.empty())
      {
        // Constant loads: their work is F . (x - x0).
        double W = 0;
        for (std::size_t k = 0; k < load_node.size(); ++k)
          W += load_fx[k] * (s.x[load_node[k]] - load_x0[k]) +
               load_fy[k] * (s.y[load_node[k]] - load_y0[k]);
        terms.push_back({"static reactions work", W, EnergyTerm::work});
      }
    if (has_incident)
      terms.push_back({"incident wave work", incident_work, EnergyTerm::work});
  }

  void
  AbsorbingBoundary::nodal_damping(std::vector<NodalDamping> &damping) const
  {
    damping.insert(damping.end(), damping_.begin(), damping_.end());
  }

  void
  AbsorbingBoundary::add_damping_dissipation(const double energy)
  {
    absorbed += energy;
  }

  void
  AbsorbingBoundary::transfer(const CheckpointGroup &g, const bool loading)
  {
    fdem::transfer(g, loading, "absorbed", absorbed);
    fdem::transfer(g, loading, "incident_work", incident_work);
    // The static loads come from the initial state, which a restart does
    // not run again.
    fdem::transfer(g, loading, "load_node", load_node);
    fdem::transfer(g, loading, "load_fx", load_fx);
    fdem::transfer(g, loading, "load_fy", load_fy);
    fdem::transfer(g, loading, "load_x0", load_x0);
    fdem::transfer(g, loading, "load_y0", load_y0);
  }
} // namespace fdem
