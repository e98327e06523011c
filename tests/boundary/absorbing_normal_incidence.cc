// A compression (P) pulse and a shear (S) pulse travel down a strip and
// meet an absorbing (Lysmer-Kuhlemeyer) base at normal incidence. The side
// conditions make the wave one-dimensional: rollers (vx held) for the P
// wave, vy held for the S wave. For a plane wave at normal incidence the
// dashpots rho c_p and rho c_s are the impedance of the rock, so nothing
// is reflected (theory: 0); the energy left in the strip once the pulse has
// passed the base is the reflected energy, checked below 1 % of the
// incident. The energy absorbed by the dashpots must account for the rest.
#include <fdem/driver/simulation.h>

#include "../tests.h"
#include "plane_wave.h"

#include <cmath>

namespace
{
  std::string
  scene(const bool shear)
  {
    const std::string sides =
      shear ? " set Type = velocity\n set Constrain x = false\n" :
              " set Type = roller\n";
    return "subsection Scene\n set Mesh file = strip.geo\n"
           " set Gravity = 0, 0\nend\n"
           "subsection Bodies\n set Names = rock\nend\n"
           "subsection Body rock\n set Density = 2700\n"
           " set Young modulus = 1e9\n set Poisson ratio = 0.25\nend\n"
           "subsection Boundaries\n set Names = bottom, left, right\nend\n"
           "subsection Boundary bottom\n set Type = absorbing\nend\n"
           "subsection Boundary left\n" +
           sides + "end\nsubsection Boundary right\n" + sides +
           "end\n"
           "subsection Initial state\n set Static solve = false\nend\n";
  }
} // namespace

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  // Strip 1 m wide, 60 m high, h = 0.5 m; the pulse is 10 m long (20
  // elements) and starts between y = 25 m and 35 m.
  const double L = 60, y1 = 25, width = 10;
  fdem_test::write_text("strip.geo", fdem_test::rectangle_geo(1, L, 2, 120));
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

      // The pulse's tail leaves the base at (y1 + width)/c; a reflection
      // would then be travelling up, well below the free top.
      const double        t_end = (y1 + width + 5) / c;
      const unsigned long n     = std::ceil(t_end / sim.time_step());
      sim.advance(n);
      const double E1 = fdem_test::wave_energy(sim);
      const double absorbed =
        fdem_test::energy_term(sim, "absorbing boundaries");
      std::printf("%s: E0 %.6g J/m, left %.6g J/m, absorbed %.6g J/m\n",
                  wave.c_str(),
                  E0,
                  E1,
                  absorbed);
      log.check_below(wave + " pulse, normal incidence: reflected energy / "
                             "incident energy",
                      E1 / E0,
                      0.01);
      log.check_below(wave + " pulse: energy balance |absorbed - (incident "
                             "- left)| / incident",
                      std::abs(absorbed - (E0 - E1)) / E0,
                      0.01);
    }
}
