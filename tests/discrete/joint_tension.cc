// A block hanging under a fixed block by a rock joint with a tensile
// strength (the two blocks share the joint line, so their vertices there are
// bonded): under its own weight, suddenly applied, the bonds carry up to
// twice the static stress rho g H. With f_t = 3 rho g H the block hangs (it
// moves less than 1 mm in 0.2 s and every bond is intact); with
// f_t = rho g H / 2 the bonds break and it falls freely (g t^2 / 2 within
// 5 % after 0.2 s). The energy balance closes in both cases.
#include <fdem/discrete/potential_contact_force.h>
#include <fdem/driver/simulation.h>

#include "../tests.h"

#include <cmath>

namespace
{
  const char *geo = R"(
Point(1) = {0, -0.5, 0}; Point(2) = {1, -0.5, 0}; Point(3) = {1, 0, 0};
Point(4) = {0, 0, 0}; Point(5) = {1, 0.5, 0}; Point(6) = {0, 0.5, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Line(5) = {3, 5}; Line(6) = {5, 6}; Line(7) = {6, 4};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Curve Loop(2) = {-3, 5, 6, 7}; Plane Surface(2) = {2};
Transfinite Curve{1, 3, 6} = 5; Transfinite Curve{2, 4, 5, 7} = 3;
Transfinite Surface{1}; Transfinite Surface{2};
Physical Surface("hanging") = {1}; Physical Surface("ceiling") = {2};
Physical Curve("joint") = {3}; Physical Curve("top") = {6};
)";
} // namespace

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  fdem_test::write_text("hang.geo", geo);
  const double rho = 2700, g = 9.81, H = 0.5, t_end = 0.2;
  for (const double factor : {3., 0.5})
    {
      const std::string prm =
        "subsection Scene\n set Mesh file = hang.geo\n"
        " set Gravity = 0, -9.81\nend\n"
        "subsection Bodies\n set Names = hanging, ceiling\nend\n"
        "subsection Body hanging\n set Young modulus = 1e9\nend\n"
        "subsection Body ceiling\n set Young modulus = 1e9\nend\n"
        "subsection Boundaries\n set Names = top\nend\n"
        "subsection Boundary top\n set Type = fixed\nend\n"
        "subsection Initial state\n set Static solve = false\nend\n"
        "subsection Joints\n set Names = joint\nend\n"
        "subsection Joint joint\n set Line = joint\n"
        " set Tangential penalty = 1e9\n set Tensile strength = " +
        std::to_string(factor * rho * g * H) + "\nend\n";
      fdem::Simulation sim(fdem::Parameters::from_string(prm, "."));
      sim.initialize();
      const auto  &s  = sim.state();
      const auto   y0 = s.y;
      const double b  = sim.body_index("hanging");
      sim.advance(std::lround(t_end / sim.time_step()));
      double drop = 0, m = 0;
      for (std::size_t i = 0; i < s.n_nodes(); ++i)
        if (s.body[i] == b)
          {
            drop += s.mass[i] * (y0[i] - s.y[i]);
            m += s.mass[i];
          }
      drop /= m;
      unsigned int intact = 0;
      for (const auto &bd : sim.contact().joint_bonds())
        intact += bd.intact;
      const std::string what =
        "f_t = " + fdem_test::Log::round(factor) + " rho g H";
      log.check_true(what + ": five bonds along the joint",
                     sim.contact().joint_bonds().size() == 5);
      if (factor > 2)
        {
          log.check_below(what + ": drop of the block in 0.2 s [m]",
                          drop,
                          1e-3);
          log.check_true(what + ": all bonds intact", intact == 5);
        }
      else
        {
          log.check_true(what + ": all bonds broken", intact == 0);
          log.check_relative(what + ": drop of the block in 0.2 s [m]",
                             drop,
                             0.5 * g * t_end * t_end,
                             0.05);
        }
      log.check_below(what + ": energy balance error",
                      sim.energy_balance_error(),
                      0.01);
    }
}
