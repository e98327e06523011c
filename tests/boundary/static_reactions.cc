// A column of height H under gravity resting on an absorbing bottom, with
// absorbing sides (Itasca's quiet boundaries with static reactions). While
// the initial state settles the boundaries are held along their normals;
// then their reactions stay on as constant loads beside the dashpots.
// Checked:
//  - the settled state is the uniaxial-strain column, sigma_yy = -rho g
//    (H - y), and it stays at rest over 2 s of dynamics on the dashpots;
//  - with 'Static reactions = false' (dashpots only, rollers on the sides
//    so the analytic answer is simple) the column sinks at the speed where
//    the bottom dashpots carry its weight, v = g H / c_p;
//  - the compliant base still works on top of the static loads: an S wave
//    v_in sin(2 pi f t) entering through the bottom gives 2 v_in at the
//    free top surface while the column stays at rest vertically (sides
//    held vertically there, a one-dimensional column).
#include <fdem/driver/simulation.h>

#include "../tests.h"

#include <cmath>

namespace
{
  std::string
  scene(const bool         static_reactions,
        const std::string &side_type,
        const std::string &incident)
  {
    return std::string(
             "subsection Scene\n set Mesh file = column.geo\n"
             " set Gravity = 0, -9.81\nend\n"
             "subsection Time\n set End time = 2\nend\n"
             "subsection Bodies\n set Names = rock\nend\n"
             "subsection Body rock\n set Density = 2700\n"
             " set Young modulus = 1e9\n set Poisson ratio = 0.25\n"
             "end\n"
             "subsection Boundaries\n set Names = bottom, left, right\n"
             "end\n"
             "subsection Boundary bottom\n set Type = absorbing\n"
             " set Static reactions = ") +
           (static_reactions ? "true" : "false") + "\n" + incident +
           "end\n"
           "subsection Boundary left\n set Type = " +
           side_type +
           "\nend\n"
           "subsection Boundary right\n set Type = " +
           side_type +
           "\nend\n"
           "subsection Initial state\n set Static solve = false\n"
           " set Dynamic relaxation = true\n"
           " set Relaxation tolerance = 1e-7\nend\n";
  }

  double
  largest_speed(fdem::Simulation &sim, const double T, double &top_vy)
  {
    const unsigned long n    = std::ceil(T / sim.time_step());
    double              vmax = 0;
    for (unsigned long k = 0; k < n; k += 100)
      {
        sim.advance(100);
        const auto &s = sim.state();
        for (std::size_t i = 0; i < s.n_nodes(); ++i)
          vmax = std::max(vmax, std::hypot(s.vx[i], s.vy[i]));
      }
    const auto &s  = sim.state();
    top_vy         = 0;
    unsigned int m = 0;
    for (std::size_t i = 0; i < s.n_nodes(); ++i)
      if (s.Y[i] > 10 - 1e-9)
        {
          top_vy += s.vy[i];
          ++m;
        }
    top_vy /= m;
    return vmax;
  }
} // namespace

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  const double   H = 10, rho = 2700, g = 9.81, E = 1e9, nu = 0.25;
  const double   lambda = E * nu / ((1 + nu) * (1 - 2 * nu)),
               mu       = E / (2 * (1 + nu));
  const double cp       = std::sqrt((lambda + 2 * mu) / rho);
  fdem_test::write_text("column.geo", fdem_test::rectangle_geo(2, H, 4, 20));

  {
    fdem::Simulation sim(
      fdem::Parameters::from_string(scene(true, "absorbing", ""), "."));
    sim.initialize();
    const double h     = 0.5;
    double       worst = 0;
    for (const unsigned int j : {0u, 4u, 10u, 14u})
      for (const double x : {h / 3, 1.5 + 2 * h / 3})
        {
          const auto   st  = sim.stress_near(x, j * h + h / 3, 0);
          const double ref = -rho * g * (H - (j + 0.5) * h);
          worst = std::max(worst, std::abs(st[1] - ref) / std::abs(ref));
        }
    log.check_below(
      "static reactions: settled sigma_yy against -rho g (H - y), largest "
      "relative error",
      worst,
      0.01);
    double       top_vy = 0;
    const double vmax   = largest_speed(sim, 2, top_vy);
    // For scale: without the static loads the column sinks at
    // g H / c_p = 0.147 m/s (checked below).
    log.check_below(
      "static reactions: largest speed over 2 s on the dashpots [m/s]",
      vmax,
      1e-5);
    log.check_below("static reactions: energy balance error",
                    sim.energy_balance_error(),
                    1e-6);
  }
  {
    fdem::Simulation sim(
      fdem::Parameters::from_string(scene(false, "roller", ""), "."));
    sim.initialize();
    double top_vy = 0;
    largest_speed(sim, 1, top_vy);
    log.check_relative("dashpots only: sinking speed of the top against "
                       "g H / c_p",
                       -top_vy,
                       g * H / cp,
                       0.02);
  }
  {
    // 5 Hz S wave of 0.01 m/s: the top (a free surface) moves at 0.02 m/s
    // once the wave has arrived (H / c_s = 0.026 s).
    const std::string incident =
      " subsection Ground motion x\n  set Type = expression\n"
      "  set Expression = 0.01*sin(2*pi*5*t)\n end\n";
    // Sides held vertically only (a one-dimensional column, as in
    // compliant_base_column): they carry part of the weight, the bottom's
    // static reactions the rest.
    fdem::Simulation sim(fdem::Parameters::from_string(
      scene(true, "velocity\n set Constrain x = false", incident), "."));
    sim.initialize();
    const unsigned long n     = std::ceil(1.0 / sim.time_step());
    double              vxmax = 0, vymax = 0;
    for (unsigned long k = 0; k < n; ++k)
      {
        sim.advance(1);
        const auto &s = sim.state();
        if (s.time < 0.2)
          continue;
        double       vx = 0, vy = 0;
        unsigned int m = 0;
        for (std::size_t i = 0; i < s.n_nodes(); ++i)
          if (s.Y[i] > H - 1e-9)
            {
              vx += s.vx[i];
              vy += s.vy[i];
              ++m;
            }
        vxmax = std::max(vxmax, std::abs(vx / m));
        vymax = std::max(vymax, std::abs(vy / m));
      }
    log.check_relative("compliant base on static loads: peak top velocity "
                       "against 2 v_in",
                       vxmax,
                       0.02,
                       0.03);
    log.check_below("compliant base on static loads: largest vertical "
                    "velocity of the top [m/s]",
                    vymax,
                    1e-4);
  }
}
