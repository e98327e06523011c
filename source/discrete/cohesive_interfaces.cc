#include <fdem/discrete/cohesive_interfaces.h>
#include <fdem/fe/body.h>

#include <cmath>

namespace fdem
{
  void
  CohesiveInterfaces::add_body(const Body &body)
  {
    const double E      = body.parameters.material.youngs_modulus;
    const double factor = body.parameters.bond_penalty_factor;
    for (const auto &cell : body.triangulation.active_cell_iterators())
      for (const unsigned int f : cell->face_indices())
        {
          if (cell->at_boundary(f))
            continue;
          const auto other = cell->neighbor(f);
          if (other->active_cell_index() < cell->active_cell_index())
            continue;
          const auto &na = body.cell_nodes[cell->active_cell_index()];
          const auto &nb = body.cell_nodes[other->active_cell_index()];
          // The face's two vertices, and the node of each cell at each.
          unsigned int ends[2][2];
          for (unsigned int k = 0; k < 2; ++k)
            {
              const unsigned int v = cell->face(f)->vertex_index(k);
              ends[k][0] = ends[k][1] = 0;
              for (unsigned int i = 0; i < 3; ++i)
                {
                  if (cell->vertex_index(i) == v)
                    ends[k][0] = na[i];
                  if (other->vertex_index(i) == v)
                    ends[k][1] = nb[i];
                }
            }
          const double L = cell->face(f)->measure();
          const double h = (cell->measure() + other->measure()) / L;
          nodes.push_back(body.first_node + ends[0][0]);
          nodes.push_back(body.first_node + ends[1][0]);
          nodes.push_back(body.first_node + ends[0][1]);
          nodes.push_back(body.first_node + ends[1][1]);
          length.push_back(L);
          penalty.push_back(factor * E / h);
        }
  }

  void
  CohesiveInterfaces::add_forces(NodalState &s, double)
  {
    const unsigned int n  = length.size();
    const double      *x  = s.x.data();
    const double      *y  = s.y.data();
    double            *fx = s.fx.data();
    double            *fy = s.fy.data();
    for (unsigned int i = 0; i < n; ++i)
      {
        const unsigned int a0 = nodes[4 * i], a1 = nodes[4 * i + 1],
                           b0 = nodes[4 * i + 2], b1 = nodes[4 * i + 3];
        // Current frame: tangent along the mid-line of the two edges.
        double       tx = 0.5 * (x[a1] + x[b1] - x[a0] - x[b0]);
        double       ty = 0.5 * (y[a1] + y[b1] - y[a0] - y[b0]);
        const double il = 1. / std::sqrt(tx * tx + ty * ty);
        tx *= il;
        ty *= il;
        const double nx = -ty, ny = tx;
        const double k = 0.5 * length[i] * penalty[i];
        for (unsigned int e = 0; e < 2; ++e)
          {
            const unsigned int a = e ? a1 : a0, b = e ? b1 : b0;
            const double       dx = x[b] - x[a], dy = y[b] - y[a];
            const double       o  = dx * nx + dy * ny;
            const double       sl = dx * tx + dy * ty;
            // Intact branch: sigma = p o, tau = p s.
            const double gx = k * (o * nx + sl * tx);
            const double gy = k * (o * ny + sl * ty);
            fx[a] += gx;
            fy[a] += gy;
            fx[b] -= gx;
            fy[b] -= gy;
          }
      }
  }

  void
  CohesiveInterfaces::energy(const NodalState        &s,
                             std::vector<EnergyTerm> &terms) const
  {
    double W = 0;
    for (unsigned int i = 0; i < length.size(); ++i)
      for (unsigned int e = 0; e < 2; ++e)
        {
          const unsigned int a = nodes[4 * i + e], b = nodes[4 * i + 2 + e];
          const double       dx = s.x[b] - s.x[a], dy = s.y[b] - s.y[a];
          W += 0.25 * length[i] * penalty[i] * (dx * dx + dy * dy);
        }
    terms.push_back({"cohesive elastic", W, EnergyTerm::stored});
  }
} // namespace fdem
