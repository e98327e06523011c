// Strength reduction on the small slide: a dry slab on a plane joint
// dipping psi = atan(1/2) with peak friction 40 deg (residual 32 deg) has,
// by limit equilibrium, FS = tan(phi_p) / tan(psi) = 1.678. The bisection
// on the reduced joint strength (1 s under gravity per trial after the
// relaxed initial state; failure: slip above 1 cm) must find it within 2 %.

#include <fdem/driver/simulation.h>
#include <fdem/study/strength_reduction.h>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "study_scene.h"

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv, 1);
  fdem_test::Log log;
  std::filesystem::remove_all("results");
  fdem_test::write_small_slide(1.0,
                               "subsection Scene\n"
                               "  set Output directory = results\n"
                               "end\n"
                               "subsection Joint joint\n"
                               "  set Peak friction angle     = 40\n"
                               "  set Residual friction angle = 32\n"
                               "end\n"
                               "subsection Initial state\n"
                               "  set Dynamic relaxation = true\n"
                               "  set Maximum relaxation steps = 40000\n"
                               "end\n"
                               "subsection Output\n"
                               "  set Progress = false\n"
                               "end\n");
  const auto prm = fdem::Parameters::from_file("small.prm");

  // The reduced scene: tan(phi) / F for both angles, no seismic input.
  fdem::study::StrengthReductionSettings joints_only;
  const auto reduced = fdem::study::reduced_strength(prm, 2, joints_only);
  log.check_relative("tan(phi_p) divided by F = 2",
                     std::tan(reduced.contact.joints[0].peak_friction_angle *
                              M_PI / 180),
                     std::tan(40 * M_PI / 180) / 2,
                     1e-12);

  fdem::study::StrengthReductionSettings s;
  s.low        = 1.4;
  s.high       = 2.0;
  s.tolerance  = 0.01;
  s.slip_limit = 0.01;
  const auto r = fdem::study::strength_reduction(prm, s, std::cout);
  log.check_true("bracketed: holds at 1.4, fails at 2.0", r.bracketed);
  log.check_relative("factor of safety against limit equilibrium",
                     r.factor,
                     std::tan(40 * M_PI / 180) / 0.5,
                     0.02);
  return 0;
}
