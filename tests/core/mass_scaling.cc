// Selective mass scaling ('Time/Mass scaling step'). A cantilever 2 x 0.5 m
// clamped at its left end, meshed at 0.125 m but refined to 0.02 m at its
// free end's lower corner (as a toe's tip is), elastic and fracturable
// (default bond penalty). The target is twice the stable step of the
// physical masses. Checks:
// - the stable step reaches the target, no node gets lighter, fewer than
//   a tenth of the nodes get heavier, and the inertia added is below 1 %
//   of the beam's mass;
// - the weights are those of the physical masses: the static deflection
//   under gravity (static solve of the elastic beam; the weights are set
//   the same way for every kind) is the same to 1e-9;
// - the first bending period, from a free vibration (no gravity, an
//   initial velocity field) over 1.5 periods, moves by what the added
//   masses predict (Rayleigh: T^2 grows with the modal mass, M / 4 for the
//   clamped beam's first mode phi normalised to 1 at the tip, by
//   sum dm_i phi(x_i)^2), within 0.3 %; the added mass sits where the mode
//   moves most, the worst place, and the period moves by under 2 %;
// - the energy balance closes to 1e-3 with the scaled masses;
// - a checkpoint keeps the scaled masses: n steps, a checkpoint, a new
//   Simulation from it and n more steps give the run of 2n steps exactly.
#include <fdem/base/checkpoint.h>
#include <fdem/driver/simulation.h>

#include "../tests.h"

#include <cmath>
#include <sstream>

namespace
{
  const double L = 2;

  // First bending mode of a clamped-free beam, 1 at the free end.
  double
  mode(const double x)
  {
    const double b = 1.875104069 / L, sigma = 0.734095514;
    auto         phi = [&](const double z) {
      return std::cosh(b * z) - std::cos(b * z) -
             sigma * (std::sinh(b * z) - std::sin(b * z));
    };
    return phi(x) / phi(L);
  }

  std::string
  beam_geo()
  {
    // A local refinement: 0.02 m within 0.02 m of the corner, growing to
    // the 0.125 m of the rest of the beam at 0.2 m from it.
    return "L = 2; H = 0.5; lc = 0.125;\n"
           "Point(1) = {0, 0, 0, lc}; Point(2) = {L, 0, 0, lc};\n"
           "Point(3) = {L, H, 0, lc}; Point(4) = {0, H, 0, lc};\n"
           "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4};\n"
           "Line(4) = {4, 1};\n"
           "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
           "Field[1] = Distance; Field[1].PointsList = {2};\n"
           "Field[2] = Threshold; Field[2].InField = 1;\n"
           "Field[2].SizeMin = 0.02; Field[2].SizeMax = lc;\n"
           "Field[2].DistMin = 0.02; Field[2].DistMax = 0.2;\n"
           "Background Field = 2;\n"
           "Mesh.MeshSizeExtendFromBoundary = 0;\n"
           "Physical Surface(\"rock\") = {1};\n"
           "Physical Curve(\"left\") = {4};\n";
  }

  std::string
  scene(const std::string &kind,
        const bool         gravity,
        const double       target,
        const bool         static_solve)
  {
    std::ostringstream p;
    p.precision(17);
    p << "subsection Scene\n set Mesh file = beam.geo\n set Gravity = 0, "
      << (gravity ? "-9.81" : "0") << "\nend\n"
      << "subsection Bodies\n set Names = rock\nend\n"
      << "subsection Body rock\n set Kind = " << kind
      << "\n set Young modulus = 1e9\n set Density = 2700\nend\n"
      << "subsection Boundaries\n set Names = left\nend\n"
      << "subsection Boundary left\n set Type = fixed\nend\n"
      << "subsection Initial state\n set Static solve = "
      << (static_solve ? "true" : "false")
      << "\n set Dynamic relaxation = false\nend\n"
      << "subsection Output\n set Progress = false\nend\n"
      << "subsection Time\n set Safety factor = 0.5\n set Mass scaling step = "
      << target << "\nend\n";
    return p.str();
  }

  fdem::Parameters
  parameters(const std::string &kind,
             const bool         gravity,
             const double       target,
             const bool         static_solve = false)
  {
    return fdem::Parameters::from_string(
      scene(kind, gravity, target, static_solve), ".");
  }

  unsigned int
  node_near(const fdem::NodalState &s, const double x, const double y)
  {
    unsigned int best = 0;
    for (unsigned int i = 0; i < s.n_nodes(); ++i)
      if (std::hypot(s.X[i] - x, s.Y[i] - y) <
          std::hypot(s.X[best] - x, s.Y[best] - y))
        best = i;
    return best;
  }

  // First bending period from the tip's vertical displacement: the mean
  // time between its zero crossings (linear interpolation), over three
  // periods, and the largest energy balance error on the way.
  std::pair<double, double>
  period(fdem::Simulation &sim, const double expected)
  {
    auto &s = sim.state();
    for (std::size_t i = 0; i < s.n_nodes(); ++i)
      s.vy[i] = 0.1 * (s.X[i] / L) * (s.X[i] / L);
    sim.reset_energy_balance();
    const unsigned int  tip = node_near(s, L, 0.25);
    std::vector<double> crossings;
    double              u_old = 0, t_old = 0, worst = 0;
    unsigned long       k = 0;
    while (s.time < 1.6 * expected)
      {
        sim.advance(1);
        const double u = s.y[tip] - s.Y[tip];
        if (k > 0 && ((u_old < 0 && u >= 0) || (u_old > 0 && u <= 0)))
          crossings.push_back(t_old + (s.time - t_old) * u_old / (u_old - u));
        if (++k % 500 == 0)
          worst = std::max(worst, sim.energy_balance_error());
        u_old = u;
        t_old = s.time;
      }
    const double T =
      crossings.size() > 2 ?
        2 * (crossings.back() - crossings.front()) / (crossings.size() - 1) :
        0;
    return {T, worst};
  }
} // namespace

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  fdem_test::write_text("beam.geo", beam_geo());
  for (const std::string kind : {"elastic", "fracturable"})
    {
      // The stable step and the masses of the physical system.
      double              dt0 = 0;
      std::vector<double> physical;
      {
        fdem::Simulation sim(parameters(kind, false, 0));
        sim.initialize();
        dt0      = sim.stable_time_step();
        physical = sim.state().mass;
      }
      const double target = 2 * dt0;
      double       beam = 0, added = 0, modal = 0;
      unsigned int heavier = 0;
      {
        fdem::Simulation sim(parameters(kind, false, target));
        sim.initialize();
        log.check_relative(kind + ": stable step with mass scaling / target",
                           sim.stable_time_step() / target,
                           1,
                           1e-3);
        const auto &m = sim.state().mass;
        for (std::size_t i = 0; i < m.size(); ++i)
          {
            beam += physical[i];
            added += m[i] - physical[i];
            modal += (m[i] - physical[i]) * std::pow(mode(sim.state().X[i]), 2);
            heavier += m[i] > physical[i];
            if (m[i] < physical[i])
              log.check_true(kind + ": no node lighter", false);
          }
        std::printf("%s: step %g -> %g s, %u of %zu nodes heavier\n%s\n",
                    kind.c_str(),
                    dt0,
                    sim.stable_time_step(),
                    heavier,
                    m.size(),
                    sim.mass_scaling_summary().c_str());
      }
      log.check_below(kind + ": added inertia / beam mass", added / beam, 0.01);
      log.check_true(kind + ": only some nodes heavier (under 10 %)",
                     heavier > 0 && heavier < physical.size() / 10);

      // Weights: the static state under gravity.
      if (kind == "elastic")
        {
          fdem::Simulation a(parameters(kind, true, 0, true));
          fdem::Simulation b(parameters(kind, true, target, true));
          a.initialize();
          b.initialize();
          const unsigned int tip = node_near(a.state(), L, 0.25);
          const double       ua  = a.state().y[tip] - a.state().Y[tip];
          const double       ub  = b.state().y[tip] - b.state().Y[tip];
          log.check_true(kind + ": the beam deflects", ua < -1e-6);
          log.check_relative(kind +
                               ": static tip deflection, scaled / physical",
                             ub / ua,
                             1,
                             1e-9);
        }

      // The first bending period and the energy balance.
      {
        fdem::Simulation a(parameters(kind, false, 0));
        fdem::Simulation b(parameters(kind, false, target));
        a.initialize();
        b.initialize();
        const auto [Ta, ea] = period(a, 0.09);
        const auto [Tb, eb] = period(b, 0.09);
        std::printf("%s: period %.6g s physical, %.6g s scaled\n",
                    kind.c_str(),
                    Ta,
                    Tb);
        log.check_true(kind + ": period found", Ta > 0.05 && Ta < 0.15);
        const double predicted = std::sqrt(1 + modal / (0.25 * beam));
        std::printf("%s: period ratio %.6g, predicted %.6g\n",
                    kind.c_str(),
                    Tb / Ta,
                    predicted);
        log.check_relative(kind + ": period scaled / physical, against the "
                                  "added modal mass",
                           Tb / Ta,
                           predicted,
                           3e-3);
        log.check_below(kind + ": period change with mass scaling",
                        Tb / Ta - 1,
                        0.02);
        log.check_below(kind + ": energy balance error with mass scaling",
                        eb,
                        1e-3);
      }

      // Restart keeps the scaled masses.
      {
        const auto          prm = parameters(kind, false, target);
        const unsigned int  n   = 2000;
        std::vector<double> whole, resumed;
        {
          fdem::Simulation sim(prm);
          sim.initialize();
          auto &s = sim.state();
          for (std::size_t i = 0; i < s.n_nodes(); ++i)
            s.vy[i] = 0.1 * (s.X[i] / L) * (s.X[i] / L);
          sim.advance(2 * n);
          whole = sim.state().y;
        }
        {
          fdem::Simulation sim(prm);
          sim.initialize();
          auto &s = sim.state();
          for (std::size_t i = 0; i < s.n_nodes(); ++i)
            s.vy[i] = 0.1 * (s.X[i] / L) * (s.X[i] / L);
          sim.advance(n);
          sim.save_checkpoint("beam.h5");
        }
        {
          fdem::Simulation sim(fdem::checkpoint_parameters("beam.h5"));
          sim.load_checkpoint("beam.h5");
          sim.advance(n);
          resumed = sim.state().y;
        }
        double d = 0;
        for (std::size_t i = 0; i < whole.size(); ++i)
          d = std::max(d, std::abs(whole[i] - resumed[i]));
        log.check_true(kind + ": restart gives the uninterrupted run exactly",
                       whole.size() == resumed.size() && d == 0);
      }
    }
}
