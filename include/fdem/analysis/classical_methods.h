#ifndef fdem_analysis_classical_methods_h
#define fdem_analysis_classical_methods_h

#include <fdem/analysis/newmark.h>
#include <fdem/scene/parameters.h>

#include <iosfwd>
#include <string>

namespace fdem
{
  // The classical analyses of a planar slide scene (limit equilibrium,
  // pseudo-static, Newmark sliding block; doc/classical_methods.md), with
  // the geometry from the scene's 'Classical methods' subsection and the
  // joint strength from its joint: what `fdem --method lem|pseudo-static|
  // newmark scene.prm` runs.
  class ClassicalMethods
  {
  public:
    explicit ClassicalMethods(const Parameters &prm);

    analysis::PlanarSlopeGeometry
    geometry() const;

    analysis::JointFriction
    friction() const;

    const JointParameters &
    joint() const;

    // The horizontal acceleration record [m/s^2] of the Newmark analysis
    // (ground into the slope positive when the face looks to -x).
    analysis::GroundMotion
    record() const;

    // Writes the summary of a method ("lem", "pseudo-static", "newmark") to
    // out and, for newmark, newmark.csv into the scene's output folder.
    void
    run(const std::string &method, std::ostream &out) const;

  private:
    const Parameters &prm;
  };
} // namespace fdem

#endif
