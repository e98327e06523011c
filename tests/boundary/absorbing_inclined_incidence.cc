// A plane P pulse and a plane S pulse travelling down meet an absorbing
// (Lysmer-Kuhlemeyer) base inclined 30 degrees to the wavefront. The sides
// are mirrors for the wave (vx held for P, vy held for S), so the model is
// a slice of a plane wave on an infinite saw-tooth base. The viscous
// boundary is exact only at normal incidence; at 30 degrees Lysmer &
// Kuhlemeyer (1969) give a few per cent of reflected energy at most.
// The energy left in the model once the pulse has passed the lowest point
// of the base is the reflected energy, checked below 5 % of the incident.
#include <fdem/driver/simulation.h>

#include "../tests.h"
#include "plane_wave.h"

#include <cmath>

namespace
{
  std::string
  geo(const double W, const double b, const double H, const double h)
  {
    std::string g = "h = " + std::to_string(h) + ";\n";
    g += "Point(1) = {0, " + std::to_string(b) + ", 0, h};\n";
    g += "Point(2) = {" + std::to_string(W) + ", 0, 0, h};\n";
    g += "Point(3) = {" + std::to_string(W) + ", " + std::to_string(H) +
         ", 0, h};\n";
    g += "Point(4) = {0, " + std::to_string(H) + ", 0, h};\n";
    g += "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; "
         "Line(4) = {4, 1};\n"
         "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
         "Physical Surface(\"rock\") = {1};\n"
         "Physical Curve(\"bottom\") = {1}; Physical Curve(\"sides\") = {2, "
         "4};\n";
    return g;
  }

  std::string
  scene(const bool shear)
  {
    const std::string sides =
      shear ? " set Type = velocity\n set Constrain x = false\n" :
              " set Type = roller\n";
    return "subsection Scene\n set Mesh file = inclined.geo\n"
           " set Gravity = 0, 0\nend\n"
           "subsection Bodies\n set Names = rock\nend\n"
           "subsection Body rock\n set Density = 2700\n"
           " set Young modulus = 1e9\n set Poisson ratio = 0.25\nend\n"
           "subsection Boundaries\n set Names = bottom, sides\nend\n"
           "subsection Boundary bottom\n set Type = absorbing\nend\n"
           "subsection Boundary sides\n" +
           sides +
           "end\n"
           "subsection Initial state\n set Static solve = false\nend\n";
  }
} // namespace

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  // Base from (0, b) down to (W, 0): 30 degrees to the horizontal
  // wavefront. The pulse (10 m long) starts 8 m above the highest point of
  // the base; the free top is 40 m above it.
  const double W = 20, b = W * std::tan(M_PI / 6), H = b + 40, width = 10;
  const double y1 = b + 8;
  fdem_test::write_text("inclined.geo", geo(W, b, H, 0.5));
  for (const bool shear : {false, true})
    {
      const std::string wave = shear ? "S" : "P";
      fdem::Simulation  sim(fdem::Parameters::from_string(scene(shear), "."));
      sim.initialize();
      const auto  &mat = sim.parameters().bodies[0].material;
      const double c   = shear ? mat.s_wave_speed() : mat.p_wave_speed();
      const fdem_test::DownGoingPulse pulse{
        1e-3, y1, width, c, shear ? 0u : 1u};
      pulse.lay_on(sim);
      const double E0 = fdem_test::wave_energy(sim);

      // The tail passes the lowest point of the base (y = 0) at
      // (y1 + width)/c; 4 m later. The reflections travel up and sideways
      // (mirrored by the sides) and have not come back to the base.
      const double        t_end = (y1 + width + 4) / c;
      const unsigned long n     = std::ceil(t_end / sim.time_step());
      sim.advance(n);
      const double E1 = fdem_test::wave_energy(sim);
      const double absorbed =
        fdem_test::energy_term(sim, "absorbing boundaries");
      std::printf("%s: %u cells, E0 %.6g J/m, left %.6g J/m, absorbed %.6g "
                  "J/m\n",
                  wave.c_str(),
                  sim.n_cells(),
                  E0,
                  E1,
                  absorbed);
      log.check_below(wave + " pulse, base inclined 30 degrees: reflected "
                             "energy / incident energy",
                      E1 / E0,
                      0.05);
      log.check_below(wave + " pulse: energy balance |absorbed - (incident "
                             "- left)| / incident",
                      std::abs(absorbed - (E0 - E1)) / E0,
                      0.01);
    }
}
