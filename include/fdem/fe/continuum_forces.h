#ifndef fdem_fe_continuum_forces_h
#define fdem_fe_continuum_forces_h

#include <fdem/base/force_contributor.h>
#include <fdem/base/parallel.h>

#include <array>
#include <string>
#include <vector>

namespace fdem
{
  class Body;

  // Internal forces of the deforming bodies: total Lagrangian, deformation
  // gradient F per quadrature point, compressible neo-Hookean law
  //   P = mu (F - F^-T) + lambda ln(J) F^-T   (plane strain),
  // whose small-strain limit is isotropic linear elasticity with the given E
  // and nu, and which gives zero stress under rigid rotations of any size.
  // Optional viscosity adds the Cauchy stress 2 eta D, D = sym(dF/dt F^-1).
  // Constant-strain triangles (one point) and bilinear quadrilaterals (2x2
  // Gauss points). Shape gradients and weights are computed once with deal.II
  // FEValues; the per-step loop runs on these flat arrays.
  class ContinuumForces : public ForceContributor
  {
  public:
    // Adds the cells of a body, whose nodes are numbered from
    // body.first_node in the nodal arrays; also adds the lumped masses.
    void
    add_body(const Body &body, std::vector<double> &lumped_mass);

    std::string
    name() const override
    {
      return "continuum";
    }

    void
    add_forces(NodalState &s, double dt) override;

    void
    energy(const NodalState &s, std::vector<EnergyTerm> &terms) const override;

    // The viscous dissipation so far.
    void
    transfer(const CheckpointGroup &g, bool loading) override;

    double
    damping_ratio_at(double omega) const override;

    // Cauchy stress (xx, yy, xy, zz) [Pa] of every cell of body b, averaged
    // over its quadrature points, in the body's active cell order.
    std::vector<std::array<double, 4>>
    cell_stress(const NodalState &s, unsigned int b) const;

    // Smallest Jacobian det(F) over all quadrature points, and where.
    double
    min_jacobian(const NodalState &s,
                 unsigned int     &block,
                 unsigned int     &cell) const;

    unsigned int
    n_cells() const;

    // One block per body: cells of one shape and one material.
    struct Block
    {
      unsigned int              body;
      unsigned int              nodes_per_cell;
      unsigned int              n_q;
      double                    mu, lambda, eta;
      std::vector<unsigned int> nodes; // n_cells * nodes_per_cell
      // Triangles: (dN1/dX, dN1/dY, dN2/dX, dN2/dY) per cell, dN0 = -dN1-dN2.
      // Quadrilaterals: dN_a/dX, dN_a/dY for every point and node.
      std::vector<double> grad;
      std::vector<double> JxW; // n_cells * n_q
      // Cells that share nodes (or have several points) write their nodal
      // forces into buffer_x, buffer_y (one slot per cell, point and node)
      // and a gather per node adds them; nodes are numbered from first_node.
      // incidence.slots lists per node the buffer entry of its first point
      // in each of its cells.
      bool                    buffered   = false;
      unsigned int            first_node = 0;
      parallel::NodeIncidence incidence;
      std::vector<double>     buffer_x, buffer_y;
      // On P > 1 threads an elastic block is cut into P runs of cells, one
      // per thread; a cell adds to a node straight if its run is the first
      // to touch the node, else it writes the slot (deferred) and the
      // deferred slots are added after the runs, run by run in slot order:
      // each node sums its terms in the serial order.
      unsigned int                           split_for = 0;  // P, 0: none
      std::vector<unsigned int>              run_begin;      // P + 1 cells
      std::vector<unsigned char>             deferred;       // per slot
      std::vector<std::vector<unsigned int>> deferred_slots; // per run
      unsigned int
      n_cells() const
      {
        return JxW.size() / n_q;
      }
    };
    const std::vector<Block> &
    blocks() const
    {
      return blocks_;
    }

  private:
    std::vector<Block> blocks_;
    // Runs [begin, end) of consecutive blocks of at most one chunk of cells
    // each (many small bodies), with their cells: add_forces() runs each on
    // the threads block by block; and each block's viscous power of the
    // step, summed in block order.
    struct SmallRun
    {
      std::size_t begin, end, cells;
    };
    std::vector<SmallRun> small_runs_;
    std::vector<double>   block_rate_;
    double                viscous_dissipation = 0;
    double                max_eta_over_mu     = 0;
  };
} // namespace fdem

#endif
