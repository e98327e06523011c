// A column of height H under gravity, fixed at its base, on rollers at its
// sides (uniaxial strain): sigma_yy = -rho g (H - y) and
// sigma_xx = nu/(1-nu) sigma_yy. Checked from the static solve and from
// dynamic relaxation, and the dynamic run started from the static state
// stays at rest. The relaxation's fictitious masses change its path, not
// the static state, and the physical masses are back at time zero.
#include <fdem/driver/simulation.h>

#include "../tests.h"

#include <cmath>

namespace
{
  std::string
  scene(const bool static_solve)
  {
    return std::string(
             "subsection Scene\n set Mesh file = column.geo\n"
             " set Gravity = 0, -9.81\nend\n"
             "subsection Time\n set End time = 0.5\nend\n"
             "subsection Bodies\n set Names = rock\nend\n"
             "subsection Body rock\n set Density = 2700\n"
             " set Young modulus = 1e9\n set Poisson ratio = 0.25\n"
             "end\n"
             "subsection Boundaries\n set Names = bottom, left, right\n"
             "end\n"
             "subsection Boundary bottom\n set Type = fixed\nend\n"
             "subsection Boundary left\n set Type = roller\nend\n"
             "subsection Boundary right\n set Type = roller\nend\n"
             "subsection Initial state\n set Static solve = ") +
           (static_solve ? "true" : "false") +
           "\n set Dynamic relaxation = " + (static_solve ? "false" : "true") +
           "\n set Relaxation tolerance = 1e-7\nend\n";
  }

  // The column graded from 1.4 m rows at its base to 0.1 m at its top, with
  // the relaxation's masses fictitious or physical.
  std::string
  graded_scene(const bool fictitious)
  {
    std::string prm = scene(false);
    prm.replace(prm.find("column.geo"), 10, "graded.geo");
    return prm + "subsection Initial state\n set Relaxation mass scaling = " +
           (fictitious ? "true" : "false") +
           "\n set Maximum relaxation steps = 2000000\nend\n";
  }
} // namespace

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  const double   H = 10, rho = 2700, g = 9.81, nu = 0.25;
  fdem_test::write_text("column.geo", fdem_test::rectangle_geo(2, H, 4, 20));
  for (const bool static_solve : {true, false})
    {
      const std::string how =
        static_solve ? "static solve" : "dynamic relaxation";
      fdem::Simulation sim(
        fdem::Parameters::from_string(scene(static_solve), "."));
      sim.initialize();
      // A constant-strain triangle of the structured mesh spans one row
      // [j h, (j + 1) h]; its strain is exact at the row's middle. Checked
      // at depths of a quarter of the height and more: in the top rows the
      // linear triangles cannot follow the quadratic displacement exactly
      // and the stress, small there, has a larger relative error (up to
      // 0.6 % of the stress at the base in the top row).
      const double h        = 0.5;
      double       worst_yy = 0, worst_xx = 0;
      for (const unsigned int j : {0u, 4u, 10u, 14u})
        for (const double x : {h / 3, 1.5 + 2 * h / 3})
          for (const double dy : {h / 3, 2 * h / 3})
            {
              const auto   st  = sim.stress_near(x, j * h + dy, 0);
              const double ref = -rho * g * (H - (j + 0.5) * h);
              worst_yy =
                std::max(worst_yy, std::abs(st[1] - ref) / std::abs(ref));
              worst_xx =
                std::max(worst_xx,
                         std::abs(st[0] - nu / (1 - nu) * ref) / std::abs(ref));
            }
      log.check_below(
        how + ": sigma_yy against -rho g (H - y), largest relative error",
        worst_yy,
        0.01);
      log.check_below(
        how + ": sigma_xx against nu/(1-nu) sigma_yy, largest relative error",
        worst_xx,
        0.01);
      if (static_solve)
        {
          // 0.5 s of dynamics from the static state.
          const unsigned long n    = std::ceil(0.5 / sim.time_step());
          double              vmax = 0;
          for (unsigned long k = 0; k < n; k += 100)
            {
              sim.advance(100);
              const auto &s = sim.state();
              for (std::size_t i = 0; i < s.n_nodes(); ++i)
                vmax = std::max(vmax, std::hypot(s.vx[i], s.vy[i]));
            }
          // For scale: the velocity of a free fall over one time step is
          // g dt; a column dropped from the unstressed state would reach
          // about rho g H / sqrt(E rho) = 2.6 mm/s.
          log.check_below(
            "dynamic run from the static state: largest speed over 0.5 s [m/s]",
            vmax,
            1e-6);
        }
    }

  // Where the rows are thin the nodes' own steps are short, and the
  // relaxation gives them more mass (up to 8 times); the state it settles
  // to is the same static equilibrium, node by node, to the relaxation's
  // tolerance, and the masses of the run are the physical ones.
  std::string geo = fdem_test::rectangle_geo(2, H, 4, 20);
  geo.replace(geo.find("Transfinite Curve{2, 4} = 21;"),
              29,
              "Transfinite Curve{2} = 21 Using Progression 0.87;\n"
              "Transfinite Curve{4} = 21 Using Progression 1.149;");
  fdem_test::write_text("graded.geo", geo);
  fdem::Simulation fictitious(
    fdem::Parameters::from_string(graded_scene(true), "."));
  fdem::Simulation physical(
    fdem::Parameters::from_string(graded_scene(false), "."));
  fictitious.initialize();
  physical.initialize();
  const auto &a = fictitious.state(), &b = physical.state();
  double      du = 0, umax = 0, dm = 0;
  for (std::size_t i = 0; i < b.n_nodes(); ++i)
    {
      du   = std::max(du, std::hypot(a.x[i] - b.x[i], a.y[i] - b.y[i]));
      umax = std::max(umax, std::hypot(b.x[i] - b.X[i], b.y[i] - b.Y[i]));
      dm   = std::max(dm, std::abs(a.mass[i] - b.mass[i]));
    }
  log.check_below("graded column, relaxed on fictitious against physical "
                  "masses: largest nodal difference / largest displacement",
                  du / umax,
                  1e-5);
  log.check_true("graded column: the run's masses are the physical ones",
                 dm == 0);
}
