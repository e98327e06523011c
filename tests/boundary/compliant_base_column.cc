// An elastic column of height H on a compliant (absorbing) base with an
// incident vertical S wave v_in(t) = V sin^2(pi t / T), 0 <= t <= T. The
// base gets the dashpot traction and the incident traction 2 rho c_s v_in
// (Mejia & Dawkins 1992). In one dimension the up-going wave is v_in(t -
// y/c_s), the free surface doubles it,
//   v_surface(t) = 2 v_in(t - H/c_s),
// and the down-going reflection leaves through the base, after which the
// column is at rest. Checked: the peak surface velocity against 2 V (3 %),
// the delay of the pulse's centroid against H/c_s (2 %) and the energy
// after the wave has left against the peak energy (1 %), and the energy
// balance (absorbed energy and incident work included). The surface
// velocity and the analytic one go to column_surface_velocity.csv
// (tools/plot_column_surface_velocity.py makes the chart).
#include <fdem/driver/simulation.h>

#include "../tests.h"
#include "plane_wave.h"

#include <cmath>
#include <fstream>

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  const double   H = 50, V = 0.1, T = 0.05;
  fdem_test::write_text("column.geo", fdem_test::rectangle_geo(1, H, 2, 100));
  const std::string prm =
    "subsection Scene\n set Mesh file = column.geo\n set Gravity = 0, 0\nend\n"
    "subsection Time\n set End time = 0.5\nend\n"
    "subsection Bodies\n set Names = rock\nend\n"
    "subsection Body rock\n set Density = 2700\n set Young modulus = 1e9\n"
    " set Poisson ratio = 0.25\nend\n"
    "subsection Boundaries\n set Names = bottom, left, right\nend\n"
    "subsection Boundary bottom\n set Type = absorbing\n"
    " subsection Ground motion x\n  set Type = expression\n"
    "  set Expression = t < 0.05 ? 0.1*sin(pi*t/0.05)^2 : 0\n end\nend\n"
    "subsection Boundary left\n set Type = velocity\n set Constrain x = false\n"
    "end\n"
    "subsection Boundary right\n set Type = velocity\n"
    " set Constrain x = false\nend\n"
    "subsection Initial state\n set Static solve = false\nend\n";
  fdem::Simulation sim(fdem::Parameters::from_string(prm, "."));
  sim.initialize();
  const double       cs   = sim.parameters().bodies[0].material.s_wave_speed();
  const double       dt   = sim.time_step();
  const unsigned int top  = sim.nearest_node(0.5, H);
  auto               v_in = [&](const double t) {
    return t >= 0 && t <= T ? V * std::pow(std::sin(M_PI * t / T), 2) : 0.;
  };

  std::ofstream csv("column_surface_velocity.csv");
  csv << "time,surface_vx,analytic_vx\n";
  double              v_peak = 0, E_peak = 0, m0 = 0, m1 = 0;
  const unsigned long n = std::ceil(0.5 / dt);
  for (unsigned long k = 0; k < n; ++k)
    {
      sim.advance(1);
      // v(n+1/2) belongs to t - dt/2.
      const double t = sim.state().time - 0.5 * dt;
      const double v = sim.state().vx[top];
      v_peak         = std::max(v_peak, std::abs(v));
      m0 += v * dt;
      m1 += t * v * dt;
      E_peak = std::max(E_peak, fdem_test::wave_energy(sim));
      if (k % 4 == 0)
        csv << t << "," << v << "," << 2 * v_in(t - H / cs) << "\n";
    }
  const double E_end = fdem_test::wave_energy(sim);
  std::printf("c_s %.6g m/s, dt %.4g s, peak %.6g m/s, centroid %.6g s, "
              "E_peak %.6g, E_end %.6g J/m\n",
              cs,
              dt,
              v_peak,
              m1 / m0,
              E_peak,
              E_end);
  log.check_relative("peak free-surface velocity against 2 V [m/s]",
                     v_peak,
                     2 * V,
                     0.03);
  log.check_relative("delay of the surface pulse (centroid) against H/c_s [s]",
                     m1 / m0 - T / 2,
                     H / cs,
                     0.02);
  log.check_below("energy after the wave has left / peak energy",
                  E_end / E_peak,
                  0.01);
  // kinetic + elastic + absorbed - incident work stays at its start value.
  log.check_below("energy balance error with dashpots and incident wave",
                  sim.energy_balance_error(),
                  1e-3);
}
