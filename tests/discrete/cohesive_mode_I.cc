// One cohesive interface pulled apart in pure mode I: a 0.1 m x 0.1 m
// fracturable block of four triangles (two rows), on rollers at its base,
// its top pulled up at 1 mm/s (ramped over 5 ms; the loading takes about
// 100 P-wave transits, so inertia is below 0.2 % of f_t). The horizontal
// interface between the rows carries the uniaxial stress; the peak of the
// top reaction over the edge length must be f_t, and the energy dissipated
// when the interface has broken G_f times its length.
#include <fdem/discrete/cohesive_interfaces.h>
#include <fdem/driver/simulation.h>

#include "../tests.h"

#include <cmath>

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  const double   L = 0.1, ft = 5e6, Gf = 100;
  fdem_test::write_text("block.geo", fdem_test::rectangle_geo(L, L, 1, 2));
  const std::string prm =
    "subsection Scene\n set Mesh file = block.geo\n set Gravity = 0, 0\nend\n"
    "subsection Time\n set End time = 0.14\nend\n"
    "subsection Bodies\n set Names = rock\nend\n"
    "subsection Body rock\n set Kind = fracturable\n"
    " set Young modulus = 1e10\n set Poisson ratio = 0.25\n"
    " subsection Fracture\n  set Model = munjiza\n"
    "  set Tensile strength = 5e6\n  set Cohesion = 20e6\n"
    "  set Mode I fracture energy = 100\n end\nend\n"
    "subsection Boundaries\n set Names = bottom, top\nend\n"
    "subsection Boundary bottom\n set Type = roller\nend\n"
    "subsection Boundary top\n set Type = velocity\n"
    " set Velocity y = 1e-3 * min(t / 0.005, 1)\n set Constrain x = false\n"
    "end\n";
  fdem::Simulation sim(fdem::Parameters::from_string(prm, "."));
  sim.initialize();
  const auto &ci = sim.cohesive_interfaces();
  const auto &s  = sim.state();
  // The horizontal interface: both ends at Y = L/2.
  unsigned int mid = 0;
  for (unsigned int i = 0; i < ci.n_interfaces(); ++i)
    if (std::abs(s.Y[ci.nodes(i)[0]] - L / 2) < 1e-9 &&
        std::abs(s.Y[ci.nodes(i)[1]] - L / 2) < 1e-9)
      mid = i;
  const unsigned long n_steps =
    std::ceil(sim.parameters().time.end_time / sim.time_step());
  double peak = 0;
  for (unsigned long k = 0; k < n_steps && !ci.broken(mid); ++k)
    {
      sim.advance(1);
      // Forces of the step just taken, at the top nodes: the reaction.
      double R = 0;
      for (std::size_t i = 0; i < s.n_nodes(); ++i)
        if (std::abs(s.Y[i] - L) < 1e-9)
          R -= s.fy[i];
      peak = std::max(peak, R / L);
    }
  log.check_true("the interface broke", ci.broken(mid));
  log.check_true("mode tensile",
                 ci.crack(mid).mode == fdem::CohesiveInterfaces::Mode::tensile);
  log.check_relative("peak traction [Pa] against f_t", peak, ft, 0.01);
  log.check_relative("dissipated energy [J/m] against G_f L",
                     ci.crack(mid).energy,
                     Gf * L,
                     0.02);
  double fracture = 0;
  for (const auto &t : sim.energy_terms())
    if (t.name == "fracture")
      fracture = t.value;
  log.check_relative("fracture term of the energy balance [J/m]",
                     fracture,
                     Gf * L,
                     0.02);
  log.check_relative("crack length [m]", ci.crack_length(), L, 1e-9);
}
