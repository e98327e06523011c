#include <deal.II/base/index_set.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <fdem/base/mpi_session.h>
#include <fdem/boundary/kinematic_constraints.h>
#include <fdem/driver/geostatic_solver.h>
#include <fdem/fe/body.h>

#include <cmath>
#include <memory>

namespace fdem
{
  using namespace dealii;

  namespace
  {
    // Boundary constraints on the displacement increments (cm), and
    // whether the held directions stop the three rigid motions of the
    // body.
    bool
    increment_constraints(const Body                 &body,
                          const NodalState           &s,
                          const KinematicConstraints &constraints,
                          AffineConstraints<double>  &cm)
    {
      // Whether the held directions stop the three rigid motions of the
      // body: the Gram matrix of the rigid modes (x, y, rotation about the
      // centroid) restricted to the held directions must be regular.
      double xc = 0, yc = 0;
      for (unsigned int k = 0; k < body.n_nodes; ++k)
        {
          xc += s.X[body.first_node + k] / body.n_nodes;
          yc += s.Y[body.first_node + k] / body.n_nodes;
        }
      double Lc = 0;
      for (unsigned int k = 0; k < body.n_nodes; ++k)
        Lc = std::max(Lc,
                      std::hypot(s.X[body.first_node + k] - xc,
                                 s.Y[body.first_node + k] - yc));
      Lc             = std::max(Lc, 1e-300);
      double G[3][3] = {};
      auto   held =
        [&](const unsigned int node, const double dx_, const double dy_) {
          const double r[3] = {
            dx_, dy_, (-dx_ * (s.Y[node] - yc) + dy_ * (s.X[node] - xc)) / Lc};
          for (unsigned int a = 0; a < 3; ++a)
            for (unsigned int b = 0; b < 3; ++b)
              G[a][b] += r[a] * r[b];
        };
      for (const auto &e : constraints.entries())
        {
          if (e.node < body.first_node ||
              e.node >= body.first_node + body.n_nodes)
            continue;
          const unsigned int k  = e.node - body.first_node;
          const auto         dx = body.node_dof_x[k], dy = body.node_dof_y[k];
          if (e.kind == KinematicConstraints::Entry::fixed ||
              (e.kind == KinematicConstraints::Entry::prescribed &&
               e.holds_x()))
            held(e.node, 1, 0);
          if (e.kind == KinematicConstraints::Entry::fixed ||
              (e.kind == KinematicConstraints::Entry::prescribed &&
               e.holds_y()))
            held(e.node, 0, 1);
          if (e.kind == KinematicConstraints::Entry::normal)
            held(e.node, e.nx, e.ny);
          if (e.kind == KinematicConstraints::Entry::fixed)
            {
              cm.add_line(dx);
              cm.add_line(dy);
            }
          else if (e.kind == KinematicConstraints::Entry::normal)
            {
              if (std::abs(e.nx) >= std::abs(e.ny))
                {
                  cm.add_line(dx);
                  cm.add_entry(dx, dy, -e.ny / e.nx);
                }
              else
                {
                  cm.add_line(dy);
                  cm.add_entry(dy, dx, -e.nx / e.ny);
                }
            }
          else
            {
              if (e.holds_x())
                cm.add_line(dx);
              if (e.holds_y())
                cm.add_line(dy);
            }
        }
      cm.close();
      {
        const double det = G[0][0] * (G[1][1] * G[2][2] - G[1][2] * G[2][1]) -
                           G[0][1] * (G[1][0] * G[2][2] - G[1][2] * G[2][0]) +
                           G[0][2] * (G[1][0] * G[2][1] - G[1][1] * G[2][0]);
        const double tr = G[0][0] + G[1][1] + G[2][2];
        if (!(det > 1e-12 * tr * tr * tr))
          return false; // a body free to move has no static solution
      }
      return true;
    }

    // Small-strain stiffness at the reference configuration, into K set
    // up on the pattern by `reinit`.
    template <typename Matrix, typename Reinit>
    void
    assemble_stiffness(const Body                      &body,
                       const AffineConstraints<double> &cm,
                       Matrix                          &K,
                       const Reinit                    &reinit)
    {
      const auto            &dh = body.dof_handler;
      const auto             n  = dh.n_dofs();
      DynamicSparsityPattern dsp(n);
      DoFTools::make_sparsity_pattern(dh, dsp, cm, false);
      reinit(dsp);
      const auto        &mat = body.parameters.material;
      const double       mu = mat.lame_mu(), lambda = mat.lame_lambda();
      FEValues<2>        fe_values(*body.mapping,
                            *body.fe,
                            *body.quadrature,
                            update_gradients | update_JxW_values);
      const unsigned int dpc = body.fe->n_dofs_per_cell();
      FullMatrix<double> cell_matrix(dpc, dpc);
      std::vector<types::global_dof_index> local(dpc);
      const FEValuesExtractors::Vector     u(0);
      for (const auto &cell : dh.active_cell_iterators())
        {
          fe_values.reinit(cell);
          cell_matrix = 0;
          for (unsigned int q = 0; q < fe_values.n_quadrature_points; ++q)
            for (unsigned int i = 0; i < dpc; ++i)
              {
                const auto   ei = fe_values[u].symmetric_gradient(i, q);
                const double di = fe_values[u].divergence(i, q);
                for (unsigned int j = 0; j < dpc; ++j)
                  cell_matrix(i, j) +=
                    (2 * mu * (ei * fe_values[u].symmetric_gradient(j, q)) +
                     lambda * di * fe_values[u].divergence(j, q)) *
                    fe_values.JxW(q);
              }
          cell->get_dof_indices(local);
          cm.distribute_local_to_global(cell_matrix, local, K);
        }
    }

    // The AMG preconditioner of the stiffness, with the body's rigid
    // translations as its near null space.
    void
    set_up_amg(const Body                           &body,
               const TrilinosWrappers::SparseMatrix &K,
               TrilinosWrappers::PreconditionAMG    &amg)
    {
      const auto                                       &dh = body.dof_handler;
      TrilinosWrappers::PreconditionAMG::AdditionalData data;
      data.elliptic              = true;
      data.higher_order_elements = false;
      data.smoother_sweeps       = 2;
      data.aggregation_threshold = 0.02;
      std::vector<std::vector<bool>> modes;
      DoFTools::extract_constant_modes(dh, ComponentMask(), modes);
      data.constant_modes = modes;
      amg.initialize(K, data);
    }

    // Bodies up to this many unknowns are solved by a sparse LU
    // factorisation (UMFPACK), made once for all Newton iterations: exact,
    // a few milliseconds for the bodies of a small scene, and without MPI,
    // whose start (0.1 s and a helper process) was a fifth of such a run.
    // Larger bodies, whose factors would grow past memory, keep CG with
    // Trilinos' AMG. A 2D factor of 200,000 unknowns takes some 10^7
    // entries.
    constexpr types::global_dof_index direct_limit = 200000;

    // The increment solve K du = r of the Newton iterations, by either
    // way.
    class IncrementSolver
    {
    public:
      IncrementSolver(const Body &body, const AffineConstraints<double> &cm)
          : direct(body.dof_handler.n_dofs() <= direct_limit)
      {
        if (direct)
          {
            assemble_stiffness(body,
                               cm,
                               Kd,
                               [&](const DynamicSparsityPattern &dsp) {
                                 pattern.copy_from(dsp);
                                 Kd.reinit(pattern);
                               });
            lu.initialize(Kd);
          }
        else
          {
            // Trilinos' matrices and AMG need MPI (on MPI_COMM_SELF).
            ensure_mpi();
            Kt  = std::make_unique<TrilinosWrappers::SparseMatrix>();
            amg = std::make_unique<TrilinosWrappers::PreconditionAMG>();
            assemble_stiffness(body,
                               cm,
                               *Kt,
                               [&](const DynamicSparsityPattern &dsp) {
                                 Kt->reinit(dsp);
                               });
            Kt->compress(VectorOperation::add);
            set_up_amg(body, *Kt, *amg);
          }
      }

      // Overwrites r (condensed) with the solution; returns the linear
      // iterations (none for the factorisation).
      unsigned int
      solve(Vector<double> &r)
      {
        if (direct)
          {
            lu.solve(r);
            return 0;
          }
        const IndexSet                all = complete_index_set(r.size());
        TrilinosWrappers::MPI::Vector rhs(all, MPI_COMM_SELF),
          sol(all, MPI_COMM_SELF);
        for (types::global_dof_index i = 0; i < r.size(); ++i)
          rhs[i] = r[i];
        rhs.compress(VectorOperation::insert);
        sol = 0;
        SolverControl control(5000, 1e-10 * rhs.l2_norm());
        SolverCG<TrilinosWrappers::MPI::Vector> cg(control);
        cg.solve(*Kt, sol, rhs, *amg);
        for (types::global_dof_index i = 0; i < r.size(); ++i)
          r[i] = sol[i];
        return control.last_step();
      }

    private:
      const bool           direct;
      SparsityPattern      pattern;
      SparseMatrix<double> Kd;
      SparseDirectUMFPACK  lu;
      // (Even constructed, Trilinos' objects call MPI.)
      std::unique_ptr<TrilinosWrappers::SparseMatrix>    Kt;
      std::unique_ptr<TrilinosWrappers::PreconditionAMG> amg;
    };

    // The weight of the body, to measure the residual against.
    double
    body_load(const Body                              &body,
              NodalState                              &s,
              const std::function<void(NodalState &)> &compute_forces)
    {
      std::vector<double> zero_vx(s.n_nodes(), 0.);
      double              weight = 0;
      {
        const auto vx0 = s.vx, vy0 = s.vy;
        s.vx = zero_vx;
        s.vy = zero_vx;
        compute_forces(s);
        // At the reference configuration the internal forces vanish for
        // an unstressed body, so this is the external load.
        for (unsigned int k = 0; k < body.n_nodes; ++k)
          weight +=
            std::hypot(s.fx[body.first_node + k], s.fy[body.first_node + k]);
        s.vx = vx0;
        s.vy = vy0;
      }
      return weight;
    }
  } // namespace

  GeostaticResult
  solve_geostatic(const Body                              &body,
                  NodalState                              &s,
                  const KinematicConstraints              &constraints,
                  const std::function<void(NodalState &)> &compute_forces,
                  const double                             tolerance)
  {
    GeostaticResult result;
    const auto     &dh = body.dof_handler;
    const auto      n  = dh.n_dofs();

    AffineConstraints<double> cm;
    if (!increment_constraints(body, s, constraints, cm))
      return result;
    IncrementSolver solver(body, cm);
    const double    weight = body_load(body, s, compute_forces);
    if (weight == 0)
      return result;
    Vector<double> r(n);
    std::fill(s.vx.begin(), s.vx.end(), 0.);
    std::fill(s.vy.begin(), s.vy.end(), 0.);
    for (unsigned int it = 0; it < 20; ++it)
      {
        compute_forces(s);
        std::vector<double> rx(s.fx), ry(s.fy);
        constraints.zero_constrained(rx, ry);
        double res = 0;
        r          = 0;
        for (unsigned int k = 0; k < body.n_nodes; ++k)
          {
            const unsigned int g  = body.first_node + k;
            r[body.node_dof_x[k]] = s.fx[g];
            r[body.node_dof_y[k]] = s.fy[g];
            res += std::hypot(rx[g], ry[g]);
          }
        result.residual = res / weight;
        if (result.residual < tolerance)
          {
            result.solved = true;
            break;
          }
        cm.condense(r);
        result.linear_iterations += solver.solve(r);
        cm.distribute(r);
        ++result.newton_iterations;
        for (unsigned int k = 0; k < body.n_nodes; ++k)
          {
            const unsigned int g = body.first_node + k;
            s.x[g] += r[body.node_dof_x[k]];
            s.y[g] += r[body.node_dof_y[k]];
          }
      }
    return result;
  }
} // namespace fdem
