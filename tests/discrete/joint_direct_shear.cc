// Direct shear of a rock joint: a block resting under its own weight on a
// fixed base is sheared along the joint by a slow constant velocity of its
// top edge (ramped up over 0.02 s; vertical motion free, so the normal
// stress is what the contact carries, not imposed: the total normal force is
// checked against the weight). The ratio of the joint's shear stress to its
// normal stress, both from the contact forces, follows the joint shear law
// of Lisjak & Grasselli (2011, eqs. 4-5) to 2 % on the peak plateau, at
// u_p, 2 u_p and 5 u_p, u the relative displacement of the two faces.
// The blocks carry a viscosity (3e5 Pa s): without damping, Coulomb-type
// friction between stiff penalty contacts excites a flutter of the elastic
// blocks that makes the normal force oscillate (see doc/contact.md); a
// quasi-static shear test is run damped, as in the laboratory.
#include <fdem/discrete/joint_shear_law.h>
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
  const double   up = 1e-3, vs = 0.05, t0 = 0.3, pt = 1e9;
  // A low block (H / W = 0.1), so that the moment of the shear force about
  // the joint keeps the whole face in compression and the block from
  // tipping, as the platen of a shear box would.
  const double W = 2, H = 0.2;
  fdem_test::write_text(
    "shear.geo",
    fdem_test::block_geo("base", 1, -0.5, -0.5, 3, 0.5, 12, 2) +
      fdem_test::block_geo("top", 2, 0, 0, W, H, 8, 1));
  const std::string prm =
    "subsection Scene\n set Mesh file = shear.geo\n set Gravity = 0, -9.81\n"
    "end\n"
    "subsection Bodies\n set Names = base, top\nend\n" +
    fdem_test::body_prm("base", 1e9, 2700, "0, 0", " set Viscosity = 3e5\n") +
    fdem_test::body_prm("top", 1e9, 2700, "0, 0", " set Viscosity = 3e5\n") +
    "subsection Boundaries\n set Names = base_bottom, top_top\nend\n"
    "subsection Boundary base_bottom\n set Type = fixed\nend\n"
    "subsection Boundary top_top\n set Type = velocity\n"
    " set Velocity x = t < " +
    std::to_string(t0) + " ? 0 : " + std::to_string(vs) + " * min(1, (t - " +
    std::to_string(t0) +
    ") / 0.02)\n set Constrain y = false\nend\n"
    "subsection Initial state\n set Static solve = false\n"
    " set Dynamic relaxation = true\n set Relaxation tolerance = 1e-7\n"
    "end\n"
    "subsection Joints\n set Names = J\nend\n"
    "subsection Joint J\n set Bodies = base, top\n"
    " set Peak friction angle = 40\n set Residual friction angle = 25\n"
    " set Peak displacement = " +
    std::to_string(up) + "\n set Tangential penalty = " + std::to_string(pt) +
    "\nend\n";
  fdem::Simulation sim(fdem::Parameters::from_string(prm, "."));
  sim.initialize();
  const auto               &s = sim.state();
  std::vector<unsigned int> face_top, face_base;
  for (std::size_t i = 0; i < s.n_nodes(); ++i)
    if (std::abs(s.Y[i]) < 1e-9 && s.X[i] > -1e-9 && s.X[i] < W + 1e-9)
      (s.body[i] == 1 ? face_top : face_base).push_back(i);
  auto mean_ux = [&](const std::vector<unsigned int> &nodes) {
    double u = 0;
    for (const unsigned int i : nodes)
      u += s.x[i] - s.X[i];
    return u / nodes.size();
  };
  auto probe = [&](const std::string &name) {
    for (const auto &[n, v] : sim.joint_values())
      if (n == name)
        return v;
    return 0.;
  };
  sim.advance(std::lround(t0 / sim.time_step()));
  const double u_start = mean_ux(face_top) - mean_ux(face_base);

  fdem::JointShearLaw law{
    std::tan(40 * M_PI / 180), std::tan(25 * M_PI / 180), up, pt, 0};
  const double targets[4] = {0.5 * up, up, 2 * up, 5 * up};
  const char  *names[4]   = {"peak plateau (u = u_p / 2)",
                             "u = u_p",
                             "u = 2 u_p",
                             "u = 5 u_p"};
  unsigned int next       = 0;
  double       sigma = 0, normal_force = 0;
  while (next < 4 && s.time < t0 + 0.02 + 10 * up / vs)
    {
      sim.advance(5);
      const double u = mean_ux(face_top) - mean_ux(face_base) - u_start;
      if (u >= targets[next])
        {
          sigma = probe("J normal stress");
          for (const auto &jp : sim.contact().joint_points())
            if (jp.in_contact)
              normal_force += jp.normal / 4;
          const double ratio = probe("J shear stress") / sigma;
          log.check_relative(std::string("tau / sigma_n at ") + names[next],
                             ratio,
                             law.monotonic_stress(sigma, u) / sigma,
                             0.02);
          ++next;
        }
    }
  log.check_relative("normal force of the joint against the weight [N/m]",
                     normal_force,
                     2700 * 9.81 * H * W,
                     0.02);
  // Joint points that come into contact later (the leading edge enters new
  // base cells) have slipped less; the largest slip is that of the points
  // under the block from the start.
  log.check_true("max slip probe within 2 % of the relative displacement",
                 std::abs(probe("J max slip") -
                          (mean_ux(face_top) - mean_ux(face_base) - u_start)) <
                   0.02 * 5 * up);
  log.check_below("energy balance error", sim.energy_balance_error(), 0.01);
}
