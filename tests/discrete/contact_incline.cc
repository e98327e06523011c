// A block of bilinear quadrilaterals on a rigid incline of angle theta with
// Coulomb friction phi = 30 deg. Below the friction angle (theta = 20 deg)
// the block, settled by dynamic relaxation, stays put: drift along the
// slope below 1 mm over 5 s. Above it (theta = 40 deg) the block slides with
// the acceleration g (sin theta - tan phi cos theta) of a rigid block, to
// 2 %, measured from the centre-of-mass velocity between 0.2 s and 1.2 s.
// Both at the scene defaults (no viscosity: the contact's restitution and
// damping and the block's vibration damping keep Coulomb friction on the
// stiff penalty from exciting a flutter, doc/contact.md).
#include <fdem/discrete/potential_contact_force.h>
#include <fdem/driver/simulation.h>

#include "../tests.h"
#include "contact_scenes.h"

#include <cmath>

namespace
{
  const double g = 9.81, phi = 30 * M_PI / 180;

  std::string
  scene(const double theta, const bool relax)
  {
    const double L = 12, c = std::cos(theta), s = std::sin(theta);
    char         wall[128];
    std::snprintf(wall, sizeof(wall), "0, 0; %.15g, %.15g", L * c, -L * s);
    return std::string("subsection Scene\n set Mesh file = block.geo\n"
                       " set Gravity = 0, -9.81\nend\n"
                       "subsection Bodies\n set Names = block\nend\n") +
           fdem_test::body_prm("block", 1e9, 2700) +
           "subsection Initial state\n set Static solve = false\n"
           " set Dynamic relaxation = " +
           (relax ? "true" : "false") +
           "\n set Relaxation tolerance = 1e-6\nend\n"
           "subsection Rigid walls\n set Names = incline\nend\n"
           "subsection Rigid wall incline\n set Points = " +
           wall +
           "\nend\n"
           "subsection Contact\n set Friction angle = 30\nend\n";
  }

  // Centre-of-mass position and velocity along the slope (downhill).
  void
  along_slope(fdem::Simulation &sim, const double theta, double &u, double &v)
  {
    const auto  &st = sim.state();
    const double c = std::cos(theta), s = -std::sin(theta);
    double       M = 0, x = 0, vx = 0;
    for (std::size_t i = 0; i < st.n_nodes(); ++i)
      {
        M += st.mass[i];
        x += st.mass[i] * (st.x[i] * c + st.y[i] * s);
        vx += st.mass[i] * (st.vx[i] * c + st.vy[i] * s);
      }
    u = x / M;
    v = vx / M;
  }
} // namespace

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  for (const double theta_deg : {20., 40.})
    {
      const double theta = theta_deg * M_PI / 180;
      fdem_test::write_text(
        "block.geo",
        fdem_test::block_geo(
          "block", 1, 2, 0, 1, 0.5, 4, 2, true, -theta, 0, 0));
      const bool       stick = theta < phi;
      fdem::Simulation sim(
        fdem::Parameters::from_string(scene(theta, stick), "."));
      sim.initialize();
      const double dt = sim.time_step();
      double       u0, v0;
      along_slope(sim, theta, u0, v0);
      const std::string what =
        "theta = " + fdem_test::Log::round(theta_deg) + " deg";
      if (stick)
        {
          const unsigned long n     = std::ceil(5 / dt);
          double              drift = 0;
          for (unsigned long k = 0; k < n; k += 1000)
            {
              sim.advance(1000);
              double u, v;
              along_slope(sim, theta, u, v);
              drift = std::max(drift, std::abs(u - u0));
            }
          log.check_below(what + ": largest drift along the slope over 5 s [m]",
                          drift,
                          1e-3);
        }
      else
        {
          double u1, v1, u2, v2;
          sim.advance(std::lround(0.2 / dt));
          along_slope(sim, theta, u1, v1);
          const double t1 = sim.state().time;
          sim.advance(std::lround(1.0 / dt));
          along_slope(sim, theta, u2, v2);
          const double t2 = sim.state().time;
          log.check_relative(what + ": acceleration along the slope [m/s^2]",
                             (v2 - v1) / (t2 - t1),
                             g * (std::sin(theta) -
                                  std::tan(phi) * std::cos(theta)),
                             0.02);
        }
      log.check_below(what + ": energy balance error",
                      sim.energy_balance_error(),
                      0.01);
    }
}
