// One cohesive interface sheared under a held compressive normal stress:
// the four-triangle block of cohesive_mode_I, its two rows moved as rigid
// pieces by prescribing every node (the test sets the positions before
// each step): the lower row held, the upper row pressed down by
// sigma_n / p_n, so that the normal stress on the horizontal interface is
// exactly sigma_n = 2 MPa, then slid sideways in 20 000 equal increments.
// The peak shear traction (the force on the upper row over the edge
// length) must be c + sigma_n tan(phi), and the energy dissipated until
// the interface breaks G_II times its length.
#include <fdem/discrete/cohesive_interfaces.h>
#include <fdem/driver/simulation.h>

#include "../tests.h"

#include <cmath>
#include <set>

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  const double L = 0.1, E = 1e10, c = 2e6, phi = 30 * M_PI / 180, sigma_n = 2e6,
               GII = 100;
  fdem_test::write_text("block.geo", fdem_test::rectangle_geo(L, L, 1, 2));
  const std::string prm =
    "subsection Scene\n set Mesh file = block.geo\n set Gravity = 0, 0\nend\n"
    "subsection Bodies\n set Names = rock\nend\n"
    "subsection Body rock\n set Kind = fracturable\n"
    " set Young modulus = 1e10\n set Poisson ratio = 0.25\n"
    " set Bond penalty factor = 50\n"
    " subsection Fracture\n  set Model = munjiza\n"
    "  set Tensile strength = 5e6\n  set Cohesion = 2e6\n"
    "  set Friction angle = 30\n"
    "  set Mode I fracture energy = 100\n"
    "  set Mode II fracture energy = 100\n end\nend\n";
  fdem::Simulation sim(fdem::Parameters::from_string(prm, "."));
  sim.initialize();
  const auto  &ci  = sim.cohesive_interfaces();
  auto        &s   = sim.state();
  unsigned int mid = 0;
  for (unsigned int i = 0; i < ci.n_interfaces(); ++i)
    if (std::abs(s.Y[ci.nodes(i)[0]] - L / 2) < 1e-9 &&
        std::abs(s.Y[ci.nodes(i)[1]] - L / 2) < 1e-9)
      mid = i;
  // Nodes of the upper row, from the cells nearest to points in it.
  std::set<unsigned int> upper;
  for (const double X : {0.2 * L, 0.8 * L})
    for (const double Y : {0.6 * L, 0.9 * L})
      for (const unsigned int n : sim.cell_nodes_near(X, Y, 0))
        upper.insert(n);
  // p_n = factor E / h, h = (A1 + A2) / L = L / 2 for this mesh.
  const double pn = 50 * E / (L / 2), d = sigma_n / pn;
  const double fs = c + sigma_n * std::tan(phi);
  // Slide to well past the residual slip of the calibration.
  const double       s_end = 2 * (fs / pn + GII / (fs * 0.3863));
  const unsigned int n     = 20000;
  double             peak  = 0;
  for (unsigned int k = 0; k <= n && !ci.broken(mid); ++k)
    {
      const double u = s_end * k / n;
      for (std::size_t i = 0; i < s.n_nodes(); ++i)
        {
          const bool up = upper.count(i);
          s.x[i]        = s.X[i] + (up ? u : 0.);
          s.y[i]        = s.Y[i] - (up ? d : 0.);
          s.vx[i] = s.vy[i] = 0;
        }
      sim.advance(1);
      double R = 0;
      for (const unsigned int i : upper)
        R -= s.fx[i];
      peak = std::max(peak, R / L);
    }
  log.check_true("the interface broke", ci.broken(mid));
  log.check_true("mode shear",
                 ci.crack(mid).mode == fdem::CohesiveInterfaces::Mode::shear);
  log.check_relative("peak shear traction [Pa] against c + sigma_n tan(phi)",
                     peak,
                     fs,
                     0.01);
  log.check_relative("dissipated energy [J/m] against G_II L",
                     ci.crack(mid).energy,
                     GII * L,
                     0.02);
}
