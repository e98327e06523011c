#ifndef fdem_driver_geostatic_solver_h
#define fdem_driver_geostatic_solver_h

#include <fdem/base/nodal_state.h>

#include <functional>

namespace fdem
{
  class Body;
  class KinematicConstraints;

  struct GeostaticResult
  {
    unsigned int newton_iterations = 0;
    unsigned int linear_iterations = 0;
    double       residual          = 0; // relative to the body's weight
    bool         solved            = false;
  };

  // Static equilibrium of an elastic body under its own weight and the
  // boundary constraints: Newton iterations on the residual of the explicit
  // scheme's own forces (so the dynamic run starts exactly at rest), with the
  // small-strain stiffness as tangent, assembled with deal.II and solved by
  // its sparse LU factorisation (UMFPACK) up to 200,000 unknowns, by CG
  // preconditioned with Trilinos ML (AMG) beyond. Moves the body's nodes in
  // s.
  GeostaticResult
  solve_geostatic(const Body                              &body,
                  NodalState                              &s,
                  const KinematicConstraints              &constraints,
                  const std::function<void(NodalState &)> &compute_forces,
                  double                                   tolerance);
} // namespace fdem

#endif
