// Static check of the planar slide scene prm/planar_slide.prm (Lisjak &
// Grasselli 2011, sec. 4.1) on a coarse mesh, gravity only: the limit
// equilibrium critical friction angle of the block is the joint dip, 25 deg.
// After dynamic relaxation (joints held elastic) the block stays on a
// joint of peak (= residual) friction angle 26 deg (it comes to rest after
// a few mm of slip: below 0.5 mm in the last 0.5 s of 2 s) and slides at
// 24 deg (slip over 1 s above 5 cm; a rigid block would slide 0.09 m). The
// block area of the mesh matches the limit-equilibrium block within 1 %.
#include <fdem/analysis/planar_block.h>
#include <fdem/driver/simulation.h>

#include "../tests.h"

#include <cmath>

namespace
{
  std::string
  scene(const double phi, const double end_time)
  {
    const std::string src = FDEM_SOURCE_DIR;
    return "include " + src + "/prm/planar_slide.prm\n" +
           "subsection Scene\n set Mesh file = coarse.geo\n"
           " set Output directory = results\nend\n"
           "subsection Time\n set End time = " +
           std::to_string(end_time) +
           "\nend\n"
           "subsection Boundary bottom\n subsection Ground motion x\n"
           "  set Expression = 0\n end\nend\n"
           "subsection Joint joint\n set Peak friction angle = " +
           std::to_string(phi) +
           "\n set Residual friction angle = " + std::to_string(phi) +
           "\nend\n"
           "subsection Initial state\n"
           " set Maximum relaxation steps = 100000\nend\n"
           "subsection Output\n set Write VTU = false\n"
           " set Progress = false\nend\n";
  }
} // namespace

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  // The toe's tip at the block's size. The scene meshes it at 0.5 m for
  // the seismic slide, whose displacement depends on how the tip bends
  // over the floor. The static critical angle was measured with the tip at
  // h (24.96-24.99 deg from h 3 to 1.06 m, doc/validation.md 0.2); this
  // check keeps that mesh, and with it its step and relaxation.
  fdem_test::write_text("coarse.geo",
                        "h_block = 3; h_near = 5; h_far = 12; h_toe = 3;"
                        "\nInclude \"" +
                          std::string(FDEM_SOURCE_DIR) +
                          "/prm/planar_slide.geo\";\n");

  fdem::analysis::PlanarSlopeGeometry geometry;
  geometry.height          = 30;
  geometry.face_angle_deg  = 45;
  geometry.joint_angle_deg = 25;
  geometry.unit_weight     = 2700 * 9.81;
  const double phi_c = fdem::analysis::critical_friction_angle_deg(geometry, 0);
  log.check_absolute("limit-equilibrium critical friction angle [deg]",
                     phi_c,
                     25,
                     1e-6);

  for (const double phi : {phi_c + 1, phi_c - 1})
    {
      const bool       stays = phi > phi_c;
      const double     T     = stays ? 2 : 1;
      fdem::Simulation sim(fdem::Parameters::from_string(scene(phi, T), "."));
      sim.initialize();
      if (stays)
        {
          const unsigned int b = sim.body_index("block");
          log.check_relative("block area of the mesh [m^2]",
                             sim.body_mass(b) / 2700,
                             fdem::analysis::planar_block(geometry).area,
                             0.01);
        }
      // The initial state is the equilibrium with elastic (sticking)
      // joints; at time zero the joint's friction acts. A block that can
      // stand slips a few millimetres while the joint's shear stress
      // redistributes, then comes to rest: its slip in the last quarter of
      // the 2 s is below 0.5 mm (0.27 mm measured; 6.8 mm in all). One
      // that cannot keeps accelerating (7.8 cm in 1 s; a rigid block on a
      // plane would slide 9 cm).
      const double u0 = fdem_test::joint_value(sim, "joint mean slip");
      sim.advance(std::lround(0.75 * T / sim.time_step()));
      const double u1 = fdem_test::joint_value(sim, "joint mean slip");
      sim.advance(std::lround(0.25 * T / sim.time_step()));
      const double du = fdem_test::joint_value(sim, "joint mean slip") - u0;
      const std::string what =
        "phi_p = phi_r = " + fdem_test::Log::round(phi) + " deg: joint slip ";
      if (stays)
        {
          log.check_below(what + "from 1.5 to 2 s [m]",
                          fdem_test::joint_value(sim, "joint mean slip") - u1,
                          5e-4);
          log.check_below(what + "over 2 s [m]", du, 0.02);
        }
      else
        log.check_true(what + "over 1 s [m] above 5 cm", du > 0.05);
      log.check_below("phi = " + fdem_test::Log::round(phi) +
                        " deg: energy balance error",
                      sim.energy_balance_error(),
                      0.01);
    }
}
