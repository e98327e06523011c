// Two elastic blocks, no gravity, move towards each other at +-v and
// collide face to face. They must separate with their momenta exchanged
// (equal masses, elastic contact: the centre-of-mass velocities swap to
// within 2 %), the total momentum stays zero, and the largest overlap of the
// two faces stays below the overlap of the penalty for rigid blocks,
// d = v_rel sqrt(m_r / k), k = 3 p (1/h_a + 1/h_b) L the stiffness of the
// Munjiza-Andrews potential on a face of length L between triangles of
// altitudes h_a, h_b (elastic blocks overlap less: their own compliance is
// in series), and above half of it (the contact is not stiffer than its
// penalty).
#include <fdem/discrete/potential_contact_force.h>
#include <fdem/driver/simulation.h>

#include "../tests.h"
#include "contact_scenes.h"

#include <cmath>

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  const double   v = 2, E = 1e10, rho = 2700, W = 1, H = 1;
  const double   pf = 0.01; // penalty factor
  fdem_test::write_text(
    "pair.geo",
    fdem_test::block_geo("a", 1, 0, 0, W, H, 4, 4) +
      fdem_test::block_geo("b", 2, W + 0.01, 0, W, H, 4, 4));
  const std::string prm =
    "subsection Scene\n set Mesh file = pair.geo\n set Gravity = 0, 0\nend\n"
    "subsection Bodies\n set Names = a, b\nend\n" +
    fdem_test::body_prm("a", E, rho, std::to_string(v) + ", 0") +
    fdem_test::body_prm("b", E, rho, std::to_string(-v) + ", 0") +
    "subsection Initial state\n set Static solve = false\nend\n"
    "subsection Contact\n set Penalty factor = " +
    std::to_string(pf) +
    "\n set Friction angle = 0\n set Restitution coefficient = 1\nend\n";
  fdem::Simulation sim(fdem::Parameters::from_string(prm, "."));
  sim.initialize();
  const auto &s = sim.state();
  // Nodes on the facing edges.
  std::vector<unsigned int> face_a, face_b;
  for (std::size_t i = 0; i < s.n_nodes(); ++i)
    {
      if (s.body[i] == 0 && std::abs(s.X[i] - W) < 1e-9)
        face_a.push_back(i);
      if (s.body[i] == 1 && std::abs(s.X[i] - W - 0.01) < 1e-9)
        face_b.push_back(i);
    }
  auto vcm = [&](const unsigned int b) {
    double p = 0, m = 0;
    for (std::size_t i = 0; i < s.n_nodes(); ++i)
      if (s.body[i] == b)
        {
          p += s.mass[i] * s.vx[i];
          m += s.mass[i];
        }
    return p / m;
  };
  double overlap = 0;
  bool   touched = false;
  for (unsigned int k = 0; k < 100000; ++k)
    {
      sim.advance(5);
      double xa = -1e30, xb = 1e30;
      for (const unsigned int i : face_a)
        xa = std::max(xa, s.x[i]);
      for (const unsigned int i : face_b)
        xb = std::min(xb, s.x[i]);
      overlap               = std::max(overlap, xa - xb);
      const bool in_contact = sim.contact().n_active_pairs() > 0;
      touched               = touched || in_contact;
      if (touched && !in_contact && vcm(0) < 0)
        break;
    }
  sim.advance(5);
  const double h = 0.25; // altitude of the structured triangles to the face
  const double k = 3 * pf * E * (2 / h) * H;
  const double m = rho * W * H;
  const double d = 2 * v * std::sqrt(0.5 * m / k);
  log.check_below("largest overlap / rigid-block penalty overlap",
                  overlap / d,
                  1.0);
  log.check_below("- largest overlap / rigid-block penalty overlap",
                  -overlap / d,
                  -0.5);
  log.check_relative("velocity of block a after the impact", vcm(0), -v, 0.02);
  log.check_relative("velocity of block b after the impact", vcm(1), v, 0.02);
  log.check_absolute("total momentum / (m v)", (vcm(0) + vcm(1)) / v, 0, 1e-9);
  log.check_below("energy balance error", sim.energy_balance_error(), 0.01);
}
