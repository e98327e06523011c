// The element arrays of a body (reference shape gradients, JxW, the
// row-sum lumped mass) from FEValues, its buffer and gather, and the
// checkpoint of the continuum forces.
#include <deal.II/fe/fe_values.h>

#include <fdem/base/checkpoint_transfer.h>
#include <fdem/fe/body.h>
#include <fdem/fe/continuum_forces.h>

#include <algorithm>
#include <vector>

namespace fdem
{
  void
  ContinuumForces::add_body(const Body &body, std::vector<double> &lumped_mass)
  {
    const auto &mat = body.parameters.material;
    Block       blk;
    blk.body           = body.index;
    blk.nodes_per_cell = body.simplex ? 3 : 4;
    blk.n_q            = body.quadrature->size();
    blk.mu             = mat.lame_mu();
    blk.lambda         = mat.lame_lambda();
    blk.eta            = mat.viscosity;
    max_eta_over_mu    = std::max(max_eta_over_mu, blk.eta / blk.mu);

    dealii::FEValues<2> fe_values(*body.mapping,
                                  *body.fe,
                                  *body.quadrature,
                                  dealii::update_gradients |
                                    dealii::update_values |
                                    dealii::update_JxW_values);
    const auto         &fe = *body.fe;
    for (const auto &cell : body.dof_handler.active_cell_iterators())
      {
        fe_values.reinit(cell);
        const auto &cn = body.cell_nodes[cell->active_cell_index()];
        for (const unsigned int n : cn)
          blk.nodes.push_back(body.first_node + n);
        for (unsigned int q = 0; q < blk.n_q; ++q)
          {
            blk.JxW.push_back(fe_values.JxW(q));
            for (unsigned int k = 0; k < blk.nodes_per_cell; ++k)
              {
                const unsigned int i = fe.component_to_system_index(0, k);
                const auto grad      = fe_values.shape_grad_component(i, q, 0);
                if (blk.n_q > 1 || blk.nodes_per_cell != 3 || k > 0)
                  {
                    blk.grad.push_back(grad[0]);
                    blk.grad.push_back(grad[1]);
                  }
                // Row-sum lumping: m_k = int rho N_k.
                lumped_mass[body.first_node + cn[k]] +=
                  mat.density * fe_values.shape_value_component(i, q, 0) *
                  fe_values.JxW(q);
              }
          }
      }
    // Cells that share nodes (continuous bodies) scatter through a buffer
    // and a gather per node, so that threads never add to the same node
    // and each node sums its terms in the same order for any thread count.
    const auto [lo, hi] =
      std::minmax_element(blk.nodes.begin(), blk.nodes.end());
    blk.first_node                  = blk.nodes.empty() ? 0 : *lo;
    const std::size_t n_block_nodes = blk.nodes.empty() ? 0 : *hi - *lo + 1;
    std::vector<unsigned int> node_of_slot(blk.nodes.size());
    for (std::size_t j = 0; j < blk.nodes.size(); ++j)
      node_of_slot[j] = blk.nodes[j] - blk.first_node;
    std::vector<unsigned int> count(n_block_nodes, 0);
    bool                      shared = false;
    for (const unsigned int i : node_of_slot)
      shared = shared || ++count[i] > 1;
    blk.buffered = shared || !(blk.n_q == 1 && blk.nodes_per_cell == 3);
    if (blk.buffered)
      {
        blk.incidence.build(node_of_slot, n_block_nodes);
        // Slot e nn + k (node k of cell e) becomes the buffer entry of its
        // first point, (nq e) nn + k: the gather then needs no division
        // (and for one point per cell the two are the same).
        const unsigned int nn = blk.nodes_per_cell, nq = blk.n_q;
        for (auto &slot : blk.incidence.slots)
          slot = nq * (slot / nn) * nn + slot % nn;
        blk.buffer_x.resize(blk.nodes.size() * blk.n_q);
        blk.buffer_y.resize(blk.nodes.size() * blk.n_q);
      }
    const std::size_t cells = blk.n_cells();
    blocks_.push_back(std::move(blk));
    if (cells <= parallel::chunk_size)
      {
        const std::size_t b = blocks_.size() - 1;
        if (small_runs_.empty() || small_runs_.back().end != b)
          small_runs_.push_back({b, b, 0});
        small_runs_.back().end = b + 1;
        small_runs_.back().cells += cells;
      }
    block_rate_.resize(blocks_.size());
  }

  void
  ContinuumForces::transfer(const CheckpointGroup &g, const bool loading)
  {
    fdem::transfer(g, loading, "viscous_dissipation", viscous_dissipation);
  }
} // namespace fdem
