// P-wave arrival in a long bar held on rollers along its long sides (a 1D
// wave in plane strain): the front travels at
// c_p = sqrt(E (1 - nu) / (rho (1 + nu) (1 - 2 nu))). Measured between two
// stations by the time the velocity reaches half the imposed step, for
// elastic triangles, elastic quadrilaterals and the fracturable
// (penalty-bonded, element-wise nodes) body, which must match the
// elastic one within 2 %.
#include <fdem/driver/simulation.h>

#include "../tests.h"

#include <cmath>

namespace
{
  // Arrival speed between x = 5 m and x = 15 m of a 20 m bar.
  double
  measured_speed(const std::string &kind,
                 const bool         quads,
                 const double       penalty)
  {
    fdem_test::write_text("bar.geo",
                          fdem_test::rectangle_geo(20, 0.5, 200, 5, quads));
    const std::string prm =
      "subsection Scene\n set Mesh file = bar.geo\n set Gravity = 0, 0\nend\n"
      "subsection Bodies\n set Names = rock\nend\n"
      "subsection Body rock\n set Kind = " +
      kind +
      "\n set Density = 2700\n set Young modulus = 1e9\n set Poisson ratio = "
      "0.25\n"
      " set Bond penalty factor = " +
      std::to_string(penalty) +
      "\nend\n"
      "subsection Boundaries\n set Names = left, top, bottom\nend\n"
      "subsection Boundary left\n set Type = velocity\n set Velocity x = 0.01\n"
      " set Constrain y = false\nend\n"
      "subsection Boundary top\n set Type = roller\nend\n"
      "subsection Boundary bottom\n set Type = roller\nend\n"
      "subsection Initial state\n set Static solve = false\nend\n";
    fdem::Simulation sim(fdem::Parameters::from_string(prm, "."));
    sim.initialize();
    const auto        &s    = sim.state();
    const unsigned int n1   = sim.nearest_node(5, 0.25);
    const unsigned int n2   = sim.nearest_node(15, 0.25);
    const double       half = 0.005;
    double             t1 = -1, t2 = -1, v1 = 0, v2 = 0;
    while (t2 < 0 && s.time < 0.1)
      {
        const double tb = s.time;
        sim.advance(1);
        // Velocities are at half steps: v(n+1/2) belongs to t + dt/2.
        const double th      = 0.5 * (tb + s.time);
        const double th_prev = th - sim.time_step();
        if (t1 < 0 && s.vx[n1] >= half)
          t1 = th_prev + (half - v1) / (s.vx[n1] - v1) * sim.time_step();
        if (t2 < 0 && s.vx[n2] >= half)
          t2 = th_prev + (half - v2) / (s.vx[n2] - v2) * sim.time_step();
        v1 = s.vx[n1];
        v2 = s.vx[n2];
      }
    return (s.X[n2] - s.X[n1]) / (t2 - t1);
  }
} // namespace

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  const double   E = 1e9, nu = 0.25, rho = 2700;
  const double   cp = std::sqrt(E * (1 - nu) / (rho * (1 + nu) * (1 - 2 * nu)));
  const double   c_tri  = measured_speed("elastic", false, 50);
  const double   c_quad = measured_speed("elastic", true, 50);
  // The bonds add a compliance of about one interface per element size:
  // with penalty alpha E/h the speed is lower by about 1/alpha (two
  // interfaces per element, each compliance h/(alpha E), halved by the
  // square root). 100 E/h keeps it within 1 %.
  const double c_dg = measured_speed("fracturable", false, 100);
  log.check_relative("elastic triangles: P-wave speed [m/s]", c_tri, cp, 0.02);
  log.check_relative("elastic quadrilaterals: P-wave speed [m/s]",
                     c_quad,
                     cp,
                     0.02);
  log.check_relative(
    "fracturable triangles, penalty 100 E/h: P-wave speed [m/s]",
    c_dg,
    cp,
    0.02);
  log.check_relative("fracturable against elastic triangles: speed ratio",
                     c_dg / c_tri,
                     1.0,
                     0.02);
}
