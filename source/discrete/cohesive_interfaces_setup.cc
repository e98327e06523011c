// The cohesive interfaces of a body: one per inner face, with its nodes,
// penalties, law and (for a fracturable body) its scattered strengths.
#include <fdem/discrete/cohesive_interfaces.h>
#include <fdem/fe/body.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

namespace fdem
{
  namespace
  {
    // A uniform number in (0, 1) from the 53 high bits of a 64-bit
    // Mersenne twister, whose sequence is fixed by the C++ standard: the
    // scatter is the same on every platform for a given seed.
    double
    uniform(std::mt19937_64 &gen)
    {
      return ((gen() >> 11) + 0.5) * (1. / 9007199254740992.);
    }

    double
    strength_factor(const FractureParameters &fp, std::mt19937_64 &gen)
    {
      switch (fp.scatter)
        {
            case FractureParameters::Scatter::weibull: {
              // Weibull of modulus m scaled to mean 1.
              const double m = fp.weibull_modulus;
              return std::pow(-std::log(uniform(gen)), 1 / m) /
                     std::tgamma(1 + 1 / m);
            }
            case FractureParameters::Scatter::normal: {
              // Box-Muller.
              const double u1 = uniform(gen), u2 = uniform(gen);
              const double z =
                std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
              return std::max(0.05, 1 + fp.coefficient_of_variation * z);
            }
          default:
            return 1;
        }
    }

    // The four nodes of the interface on face f of a cell and its
    // neighbour: the cell's at the face's ends 0 and 1, then the other's,
    // the ends ordered so that the normal (-t_y, t_x) of the tangent from
    // end 0 to end 1 points from the cell to the other.
    template <typename Cell, typename Neighbor>
    std::array<unsigned int, 4>
    interface_nodes(const Body        &body,
                    const Cell        &cell,
                    const unsigned int f,
                    const Neighbor    &other)
    {
      const auto &na = body.cell_nodes[cell->active_cell_index()];
      const auto &nb = body.cell_nodes[other->active_cell_index()];
      // The face's two vertices, and the node of each cell at each.
      unsigned int ends[2][2];
      unsigned int vertex[2];
      for (unsigned int k = 0; k < 2; ++k)
        {
          const unsigned int v = cell->face(f)->vertex_index(k);
          vertex[k]            = k;
          ends[k][0] = ends[k][1] = 0;
          for (unsigned int i = 0; i < 3; ++i)
            {
              if (cell->vertex_index(i) == v)
                ends[k][0] = na[i];
              if (other->vertex_index(i) == v)
                ends[k][1] = nb[i];
            }
        }
      const auto   p0 = cell->face(f)->vertex(0);
      const auto   p1 = cell->face(f)->vertex(1);
      const auto   dc = other->center() - cell->center();
      const double tx = p1[0] - p0[0], ty = p1[1] - p0[1];
      if (-ty * dc[0] + tx * dc[1] < 0)
        std::swap(vertex[0], vertex[1]);
      return {{body.first_node + ends[vertex[0]][0],
               body.first_node + ends[vertex[1]][0],
               body.first_node + ends[vertex[0]][1],
               body.first_node + ends[vertex[1]][1]}};
    }

    // The tensile strength and cohesion of an interface, scattered; keeps
    // the largest ratio of the elastic energy at the peak to G_f (the
    // softening branch needs G_f above it).
    std::pair<double, double>
    scattered_strengths(const FractureParameters &fp,
                        std::mt19937_64          &gen,
                        const double              pn,
                        double                   &worst_ratio,
                        double                   &worst_required)
    {
      const double k        = strength_factor(fp, gen);
      const double tensile  = k * fp.tensile_strength;
      const double cohesion = k * fp.cohesion;
      const double required = 0.5 * tensile * tensile / pn;
      if (required / fp.mode_I_energy > worst_ratio)
        {
          worst_ratio    = required / fp.mode_I_energy;
          worst_required = required;
        }
      return {tensile, cohesion};
    }

    template <typename State>
    std::vector<unsigned int>
    not_broken(const std::vector<State> &state, const State broken)
    {
      std::vector<unsigned int> list;
      for (unsigned int i = 0; i < state.size(); ++i)
        if (state[i] != broken)
          list.push_back(i);
      return list;
    }

    // The softening branch needs G_f above the elastic energy at the peak.
    [[noreturn]] void
    refuse_fracture_energy(const Body &body, const double worst_required)
    {
      const auto        &fp = body.parameters.fracture;
      std::ostringstream msg;
      msg << "subsection 'Body " << body.parameters.name
          << "/Fracture': 'Mode I fracture energy' = " << fp.mode_I_energy
          << " J/m^2 is not above the elastic energy of an interface at "
             "its peak, f_t^2 / (2 p_n) = "
          << worst_required
          << " J/m^2: raise G_f or 'Bond penalty factor', or lower "
             "'Tensile strength'";
      throw InputError(msg.str());
    }

  } // namespace

  void
  CohesiveInterfaces::add_body(const Body &body)
  {
    const auto  &fp        = body.parameters.fracture;
    const double E         = body.parameters.material.youngs_modulus;
    const double factor    = body.parameters.bond_penalty_factor;
    const bool   breakable = fp.model == FractureParameters::Model::munjiza;
    const double inf       = std::numeric_limits<double>::infinity();
    laws.push_back({breakable,
                    std::tan(fp.friction_angle * M_PI / 180),
                    fp.tangential_penalty_ratio,
                    fp.mode_I_energy,
                    fp.mode_II_energy});
    const unsigned int law_index = laws.size() - 1;
    std::mt19937_64    gen(fp.seed);
    double             worst_ratio = 0, worst_required = 0;

    for (const auto &cell : body.triangulation.active_cell_iterators())
      for (const unsigned int f : cell->face_indices())
        {
          if (cell->at_boundary(f))
            continue;
          const auto other = cell->neighbor(f);
          if (other->active_cell_index() < cell->active_cell_index())
            continue;
          for (const unsigned int n : interface_nodes(body, cell, f, other))
            node_list.push_back(n);
          const double L = cell->face(f)->measure();
          const double h = (cell->measure() + other->measure()) / L;
          length.push_back(L);
          const double pn = factor * E / h;
          penalty.push_back(pn);
          if (breakable)
            {
              const auto [t, c] =
                scattered_strengths(fp, gen, pn, worst_ratio, worst_required);
              tensile.push_back(t);
              cohesion.push_back(c);
            }
          else
            {
              tensile.push_back(inf);
              cohesion.push_back(inf);
            }
          law.push_back(law_index);
          state.push_back(intact_state);
          {
            const double pt  = fp.tangential_penalty_ratio * pn;
            const Law   &lw  = laws[law_index];
            const double o_p = breakable ? tensile.back() / pn : inf;
            const double s_p = breakable ? cohesion.back() / pt : inf;
            const double r   = std::min(o_p, s_p);
            reach.push_back({0.5 * L * pn, r * r});
            bonds.push_back(
              {0.5 * L * pt, o_p, s_p, breakable ? pn * lw.tan_phi / pt : 0.});
            equal_penalties = equal_penalties && pt == pn;
          }
          locations.push_back({body.index,
                               cell->active_cell_index(),
                               f,
                               other->active_cell_index(),
                               cell->neighbor_of_neighbor(f)});
        }
    if (worst_ratio >= 1)
      refuse_fracture_energy(body, worst_required);

    const unsigned int n = length.size();
    slot.resize(n, no_slot);
    active = not_broken(state, broken_state);
    // The runs on threads (cut on the first step on threads): nodes are
    // numbered from first_node.
    {
      const auto [lo, hi] =
        std::minmax_element(node_list.begin(), node_list.end());
      first_node    = node_list.empty() ? 0 : *lo;
      n_local_nodes = node_list.empty() ? 0 : *hi - *lo + 1;
    }
    buffer.clear();
    split_for = 0;
    // The lists of interface numbers do not grow in the step loop.
    damaged_list.reserve(n);
    broken_list.reserve(n);
  }
} // namespace fdem
