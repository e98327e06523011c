// Two fragments of one broken body collide and separate. A fracturable bar
// is torn in two by a velocity field that jumps at its middle; the crack
// faces become contact surfaces (the fracture layer hands them to the
// contact search). The two halves are then sent back against each other:
// they must bounce apart again (the centre-of-mass velocities reverse), and
// the largest overlap area between triangles of different fragments must
// stay below the rigid-body penalty estimate d H, with
// d = v_rel sqrt(m_r / k), k = 3 p (2 / h) H (see contact_collision.cc).
#include <fdem/discrete/cohesive_interfaces.h>
#include <fdem/discrete/fragments.h>
#include <fdem/discrete/potential_contact_force.h>
#include <fdem/driver/simulation.h>

#include "../tests.h"
#include "contact_scenes.h"

#include <cmath>

namespace
{
  using Poly = std::vector<std::array<double, 2>>;

  // Area of the intersection of two counter-clockwise triangles
  // (Sutherland-Hodgman clipping).
  double
  overlap_area(const Poly &a, const Poly &b)
  {
    Poly out = a;
    for (std::size_t e = 0; e < b.size() && !out.empty(); ++e)
      {
        const auto &p = b[e], &q = b[(e + 1) % b.size()];
        auto        side = [&](const std::array<double, 2> &r) {
          return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
        };
        Poly in = out;
        out.clear();
        for (std::size_t k = 0; k < in.size(); ++k)
          {
            const auto  &c = in[k], &n = in[(k + 1) % in.size()];
            const double sc = side(c), sn = side(n);
            if (sc >= 0)
              out.push_back(c);
            if ((sc >= 0) != (sn >= 0))
              {
                const double t = sc / (sc - sn);
                out.push_back(
                  {c[0] + t * (n[0] - c[0]), c[1] + t * (n[1] - c[1])});
              }
          }
      }
    double A = 0;
    for (std::size_t k = 0; k < out.size(); ++k)
      A += out[k][0] * out[(k + 1) % out.size()][1] -
           out[(k + 1) % out.size()][0] * out[k][1];
    return 0.5 * std::abs(A);
  }
} // namespace

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  const double   v = 0.1, E = 1e10, rho = 2700, W = 2, H = 1, pf = 0.01;
  fdem_test::write_text("bar.geo",
                        fdem_test::block_geo("bar", 1, 0, 0, W, H, 8, 4));
  const std::string prm =
    "subsection Scene\n set Mesh file = bar.geo\n set Gravity = 0, 0\nend\n"
    "subsection Bodies\n set Names = bar\nend\n" +
    fdem_test::body_prm("bar",
                        E,
                        rho,
                        "0, 0",
                        " set Kind = fracturable\n"
                        " subsection Fracture\n  set Model = munjiza\n"
                        "  set Tensile strength = 3e5\n  set Cohesion = 3e6\n"
                        "  set Mode I fracture energy = 0.1\n end\n") +
    "subsection Initial state\n set Static solve = false\nend\n"
    "subsection Contact\n set Penalty factor = " +
    std::to_string(pf) + "\n set Friction angle = 0\nend\n";
  fdem::Simulation sim(fdem::Parameters::from_string(prm, "."));
  sim.initialize();
  auto &s = sim.state();
  // Tear: the cells left of the middle move at -v, those right of it at
  // +v (a fracturable body numbers the three nodes of a cell together).
  for (std::size_t c = 0; 3 * c < s.n_nodes(); ++c)
    {
      const double xc = (s.X[3 * c] + s.X[3 * c + 1] + s.X[3 * c + 2]) / 3;
      for (unsigned int j = 0; j < 3; ++j)
        s.vx[3 * c + j] = xc < 1 ? -v : v;
    }
  sim.reset_energy_balance();
  const auto &frag = sim.fragments();
  for (unsigned int k = 0;
       k < 2000 && sim.cohesive_interfaces().n_broken() == 0;
       ++k)
    sim.advance(10);
  sim.advance(2000);
  log.check_true("the bar broke into fragments", frag.n_fragments() >= 2);

  // The two largest fragments, left and right of the middle.
  const auto   list = frag.compute(s);
  unsigned int left = 0, right = 0;
  double       ml = 0, mr = 0;
  for (unsigned int f = 0; f < list.size(); ++f)
    if (list[f].x < 1 && list[f].mass > ml)
      ml = list[f].mass, left = f;
    else if (list[f].x >= 1 && list[f].mass > mr)
      mr = list[f].mass, right = f;
  std::printf("%u fragments, left %g kg/m, right %g kg/m\n",
              frag.n_fragments(),
              ml,
              mr);
  log.check_true("the two largest fragments hold most of the mass",
                 ml + mr > 0.9 * rho * W * H);
  // Send them back at each other.
  for (std::size_t i = 0; i < s.n_nodes(); ++i)
    {
      const unsigned int f = frag.node_fragment(i);
      s.vx[i]              = f == left ? v : f == right ? -v : 0;
      s.vy[i]              = 0;
    }
  sim.reset_energy_balance();
  auto vcm = [&](const unsigned int which) {
    double p = 0, m = 0;
    for (std::size_t i = 0; i < s.n_nodes(); ++i)
      if (frag.node_fragment(i) == which)
        {
          p += s.mass[i] * s.vx[i];
          m += s.mass[i];
        }
    return p / m;
  };
  // Triangles of the two fragments (three consecutive nodes per cell).
  const auto &bodies_cells = frag.cell_fragments(0);
  double      worst        = 0;
  bool        touched      = false;
  for (unsigned int k = 0; k < 20000; ++k)
    {
      sim.advance(5);
      const bool in_contact = sim.contact().n_active_pairs() > 0;
      touched               = touched || in_contact;
      if (in_contact)
        {
          double A = 0;
          for (unsigned int c = 0; c < bodies_cells.size(); ++c)
            for (unsigned int d = 0; d < bodies_cells.size(); ++d)
              if (bodies_cells[c] == left && bodies_cells[d] == right)
                {
                  Poly a, b;
                  for (unsigned int j = 0; j < 3; ++j)
                    {
                      a.push_back({s.x[3 * c + j], s.y[3 * c + j]});
                      b.push_back({s.x[3 * d + j], s.y[3 * d + j]});
                    }
                  A += overlap_area(a, b);
                }
          worst = std::max(worst, A);
        }
      if (touched && !in_contact && vcm(left) < 0)
        break;
    }
  const double h = W / 8; // altitude of the structured triangles to the face
  const double k = 3 * pf * E * (2 / h) * H;
  const double m = rho * 0.5 * W * H;
  const double d = 2 * v * std::sqrt(0.5 * m / k);
  std::printf("largest overlap area %g m^2, rigid estimate %g m^2\n",
              worst,
              d * H);
  log.check_true("the fragments touched", touched);
  log.check_below("largest overlap area / (d H)", worst / (d * H), 1.0);
  log.check_true("they bounced apart (left fragment moves left)",
                 vcm(left) < -0.5 * v);
  log.check_true("and the right one right", vcm(right) > 0.5 * v);
  log.check_below("energy balance error", sim.energy_balance_error(), 0.01);
}
