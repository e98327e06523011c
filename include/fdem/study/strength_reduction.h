// The factor of safety of a scene by strength reduction (Dawson, Roth &
// Drescher 1999; Matsui & San 1992 for the shear strength reduction
// technique): the joints' strength is divided by a trial factor F,
//   tan phi_F = tan phi / F (peak and residual), c_F = c / F,
// (and, as an option, that of the cohesive interfaces of fracturable
// bodies), the scene is run under gravity alone, and the factor at which
// it fails is found by bisection. What `fdem --method strength-reduction
// scene.prm` runs (doc/studies.md).
#ifndef fdem_study_strength_reduction_h
#define fdem_study_strength_reduction_h

#include <fdem/scene/parameters.h>

#include <iosfwd>
#include <string>
#include <vector>

namespace fdem::study
{
  struct StrengthReductionSettings
  {
    // Bracket of F: the scene must hold at low and fail at high.
    double low  = 0.5;
    double high = 4.0;
    // Bisection until (high - low) <= tolerance * low.
    double tolerance = 0.005;
    // Failure criterion: at the end time of the scene (run from its
    // initial state, the seismic inputs switched off) the largest slip of
    // any joint ("<joint> max slip" of joints.csv, measured from the
    // reference state) exceeds this [m]. A trial stopped by a blow-up
    // check counts as failed.
    double slip_limit = 0.05;
    // Failure also when the largest displacement of any node from the
    // reference state exceeds this [m] at the end time (0: off). Catches
    // bodies that slide or roll on Coulomb contacts rather than on a joint
    // (the rock fall's boulders).
    double displacement_limit = 0.;
    // Also reduce the cohesion, friction angle and tensile strength of the
    // cohesive interfaces of fracturable bodies.
    bool interfaces = false;
    // Also reduce the Coulomb friction of the contacts (the default law and
    // every pair's): tan phi / F. Discontinuities carried by contact rather
    // than by a joint line (loose blocks on a slope) then lose strength as
    // the joints do.
    bool contact = false;
  };

  struct StrengthReductionTrial
  {
    double      factor       = 0.;
    bool        failed       = false;
    double      slip         = 0.; // largest joint slip at the end [m]
    double      displacement = 0.; // largest nodal displacement at the end [m]
    std::string note;              // the blow-up message, if any
  };

  struct StrengthReductionResult
  {
    // The bracket [low, high] of the factor of safety after bisection and
    // its midpoint; bracketed is false if the scene failed at `low` or held
    // at `high` (then factor is that bound).
    double                              factor    = 0.;
    double                              low       = 0.;
    double                              high      = 0.;
    bool                                bracketed = false;
    std::vector<StrengthReductionTrial> trials;
  };

  // The scene with its joints' (and optionally interfaces') strength
  // divided by F and its seismic inputs switched off.
  Parameters
  reduced_strength(const Parameters                &prm,
                   const double                     factor,
                   const StrengthReductionSettings &what);

  // Runs the trials into <Output directory>/<Name>_srm/F<factor>/ and
  // writes strength_reduction.csv there; progress goes to out.
  StrengthReductionResult
  strength_reduction(const Parameters                &prm,
                     const StrengthReductionSettings &settings,
                     std::ostream                    &out);
} // namespace fdem::study

#endif
