// Limit equilibrium of the planar slide of Lisjak & Grasselli (2011), sec.
// 4.1 (H = 30 m, face 45 deg, joint 25 deg, c = 0), and a cohesive case with
// a tension crack, against references computed here: the block's polygon
// and a vector resolution of the forces on the joint, closed forms, and a
// worked Hoek & Bray (1981) calculation.

#include <fdem/analysis/planar_block.h>

#include <cmath>

#include "tests.h"

namespace
{
  constexpr double pi = 3.14159265358979323846;

  double
  rad(const double deg)
  {
    return deg * pi / 180.;
  }

  struct Point
  {
    double x;
    double y;
  };

  // Block polygon with x horizontal into the slope from the toe, y up: toe,
  // crest edge, top and bottom of the (possibly zero-depth) tension crack.
  struct Polygon
  {
    Point  p[4];
    double area;
    double joint_length;
  };

  Polygon
  block_polygon(const double h,
                const double face_deg,
                const double joint_deg,
                const double z)
  {
    Polygon      b;
    const double x_crack = (h - z) / std::tan(rad(joint_deg));
    b.p[0]               = {0., 0.};
    b.p[1]               = {h / std::tan(rad(face_deg)), h};
    b.p[2]               = {x_crack, h};
    b.p[3]               = {x_crack, h - z};
    double twice         = 0.;
    for (int i = 0; i < 4; ++i)
      {
        const Point &a = b.p[i];
        const Point &c = b.p[(i + 1) % 4];
        twice += a.x * c.y - c.x * a.y;
      }
    b.area         = 0.5 * std::abs(twice);
    b.joint_length = std::hypot(b.p[3].x, b.p[3].y);
    return b;
  }

  // FS from the resultant of weight (0, -W) and inertial loads (-k_h W,
  // +k_v W), the inertial load pointing out of the face (-x), resolved on
  // the joint direction down the slope d = (-cos psi, -sin psi) and the
  // normal into the block n = (-sin psi, cos psi).
  double
  fs_by_vectors(const double w,
                const double joint_length,
                const double psi_deg,
                const double c,
                const double phi_deg,
                const double k_h,
                const double k_v)
  {
    const double fx      = -k_h * w;
    const double fy      = -w + k_v * w;
    const double dx      = -std::cos(rad(psi_deg));
    const double dy      = -std::sin(rad(psi_deg));
    const double nx      = -std::sin(rad(psi_deg));
    const double ny      = std::cos(rad(psi_deg));
    const double driving = fx * dx + fy * dy;
    const double normal  = -(fx * nx + fy * ny);
    return (c * joint_length + normal * std::tan(rad(phi_deg))) / driving;
  }
} // namespace

int
main()
{
  using namespace fdem::analysis;
  fdem_test::Log log;

  const double              gamma = 26000.;
  const PlanarSlopeGeometry paper{30., 45., 25., 0., gamma};

  // Geometry of the paper's block against its polygon.
  {
    const PlanarBlock block = planar_block(paper);
    const Polygon     poly  = block_polygon(30., 45., 25., 0.);
    log.check_relative("paper slope: block area [m^2]",
                       block.area,
                       poly.area,
                       1e-12);
    log.check_relative("paper slope: weight [N/m]",
                       block.weight,
                       gamma * poly.area,
                       1e-12);
    log.check_relative("paper slope: joint length [m]",
                       block.joint_length,
                       poly.joint_length,
                       1e-12);
  }

  // Static critical friction angle with c = 0: FS = tan phi / tan psi, so
  // phi_c = psi = 25 deg (the paper's LEM value).
  log.check_absolute("paper slope: critical friction angle, static [deg]",
                     critical_friction_angle_deg(paper, 0.),
                     25.,
                     0.01);

  // Pseudo-static, c = 0: FS = 1 when tan phi = tan(psi + atan k_h).
  log.check_absolute("paper slope: critical friction angle, k_h = 0.2 [deg]",
                     critical_friction_angle_deg(paper, 0., 0.2),
                     25. + std::atan(0.2) * 180. / pi,
                     0.01);

  // Pseudo-static FS at k_h = 0.2, phi = 40 deg from the force vectors on
  // the polygon's block; about 1.14.
  {
    const Polygon poly      = block_polygon(30., 45., 25., 0.);
    const double  reference = fs_by_vectors(
      gamma * poly.area, poly.joint_length, 25., 0., 40., 0.2, 0.);
    const double fs = factor_of_safety(paper, {0., 40.}, 0.2);
    log.check_relative("paper slope: FS, phi = 40, k_h = 0.2",
                       fs,
                       reference,
                       1e-10);
    log.check_absolute("paper slope: FS, phi = 40, k_h = 0.2, about 1.14",
                       fs,
                       1.14,
                       0.005);
    log.check_relative(
      "paper slope: FS, phi = 40, k_h = 0.2, k_v = 0.1",
      factor_of_safety(paper, {0., 40.}, 0.2, 0.1),
      fs_by_vectors(
        gamma * poly.area, poly.joint_length, 25., 0., 40., 0.2, 0.1),
      1e-10);
  }

  // Cohesive joint with a dry tension crack, by hand (Hoek & Bray 1981):
  // H = 30 m, psi_f = 45, psi_p = 25, z = 10 m, gamma = 25 kN/m^3,
  // c = 50 kPa, phi = 30 deg.
  //   cot 25 = 2.144507, 1 - (z/H)^2 = 0.888889
  //   W = 0.5 * 25000 * 900 * (0.888889 * 2.144507 - 1)
  //     = 11 250 000 * 0.906228          = 10 195 069 N/m
  //   A = (30 - 10) / sin 25 = 20 / 0.422618 = 47.32403 m
  //   c A             = 50 000 * 47.32403           = 2 366 202 N/m
  //   W cos 25 tan 30 = 10 195 069 * 0.906308 * 0.577350 = 5 334 642 N/m
  //   W sin 25        = 10 195 069 * 0.422618           = 4 308 622 N/m
  //   FS = (2 366 202 + 5 334 642) / 4 308 622 = 1.78731
  //   crack behind the crest: b = 20 * 2.144507 - 30 = 12.89014 m
  {
    const PlanarSlopeGeometry cracked{30., 45., 25., 10., 25000.};
    const JointStrength       joint{50e3, 30.};
    const PlanarBlock         block = planar_block(cracked);
    log.check_relative("cohesive case: weight [N/m]",
                       block.weight,
                       10195069.,
                       1e-6);
    log.check_relative("cohesive case: joint length [m]",
                       block.joint_length,
                       47.32403,
                       1e-6);
    log.check_relative("cohesive case: crack offset [m]",
                       block.tension_crack_offset,
                       12.89014,
                       1e-6);
    log.check_relative("cohesive case: FS static",
                       factor_of_safety(cracked, joint),
                       1.78731,
                       1e-5);

    const Polygon poly = block_polygon(30., 45., 25., 10.);
    log.check_relative(
      "cohesive case: FS, k_h = 0.15",
      factor_of_safety(cracked, joint, 0.15),
      fs_by_vectors(
        25000. * poly.area, poly.joint_length, 25., 50e3, 30., 0.15, 0.),
      1e-10);

    const double k_c = critical_seismic_coefficient(cracked, joint);
    log.check_relative("cohesive case: FS at the critical coefficient",
                       factor_of_safety(cracked, joint, k_c),
                       1.,
                       1e-12);
    // With c = 5 MPa the joint opens before FS = 1: cohesion alone holds.
    const JointStrength strong{5e6, 30.};
    log.check_relative("cohesive case: FS at the critical coefficient, open",
                       factor_of_safety(cracked,
                                        strong,
                                        critical_seismic_coefficient(cracked,
                                                                     strong)),
                       1.,
                       1e-12);
    const double phi_c = critical_friction_angle_deg(cracked, 50e3);
    log.check_relative("cohesive case: FS at the critical friction angle",
                       factor_of_safety(cracked, {50e3, phi_c}),
                       1.,
                       1e-10);
  }

  // Yield acceleration, c = 0, phi = 40, psi = 25: k_c = tan(15 deg), so
  // a_y = 0.268 g.
  {
    const double g   = 9.81;
    const double a_y = yield_acceleration(paper, {0., 40.});
    log.check_relative("paper slope: yield acceleration [m/s^2]",
                       a_y,
                       std::tan(rad(15.)) * g,
                       1e-6);
    log.check_absolute("paper slope: yield acceleration [g]",
                       a_y / g,
                       0.268,
                       0.0005);
    log.check_relative("paper slope: yield acceleration, g = 10",
                       yield_acceleration(paper, {0., 40.}, 0., 10.),
                       std::tan(rad(15.)) * 10.,
                       1e-6);
    // k_v = 0.1 scales the frictional yield coefficient by (1 - k_v).
    log.check_relative("paper slope: critical coefficient, k_v = 0.1",
                       critical_seismic_coefficient(paper, {0., 40.}, 0.1),
                       0.9 * std::tan(rad(15.)),
                       1e-12);
    // Statically unstable joint (phi < psi): negative yield acceleration.
    log.check_true("paper slope: phi = 20 gives a negative yield acceleration",
                   yield_acceleration(paper, {0., 20.}) < 0.);
  }
}
