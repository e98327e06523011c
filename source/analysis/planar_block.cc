#include <fdem/analysis/planar_block.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace fdem::analysis
{
  namespace
  {
    constexpr double pi = 3.14159265358979323846;

    double
    radians(const double degrees)
    {
      return degrees * pi / 180.;
    }

    void
    check_vertical_coefficient(const double k_v)
    {
      if (!(k_v < 1.))
        throw std::invalid_argument(
          "fdem::analysis: the vertical seismic coefficient k_v must be < 1 "
          "(the block would weigh nothing)");
    }
  } // namespace



  PlanarBlock
  planar_block(const PlanarSlopeGeometry &geometry)
  {
    const double h     = geometry.height;
    const double z     = geometry.tension_crack_depth;
    const double psi_f = radians(geometry.face_angle_deg);
    const double psi_p = radians(geometry.joint_angle_deg);

    if (!(h > 0.))
      throw std::invalid_argument("planar_block: the height must be > 0");
    if (!(geometry.unit_weight > 0.))
      throw std::invalid_argument("planar_block: the unit weight must be > 0");
    if (!(geometry.joint_angle_deg > 0. &&
          geometry.joint_angle_deg < geometry.face_angle_deg &&
          geometry.face_angle_deg <= 90.))
      throw std::invalid_argument(
        "planar_block: need 0 < joint angle < face angle <= 90 deg so that "
        "the joint daylights in the face");
    if (!(z >= 0. && z < h))
      throw std::invalid_argument(
        "planar_block: the tension crack depth must be in [0, H)");

    const double cot_f = 1. / std::tan(psi_f);
    const double cot_p = 1. / std::tan(psi_p);

    // The crack meets the joint at x = (H - z) cot psi_p from the toe; it
    // lies in the crest if that is behind the crest edge at x = H cot psi_f.
    const double offset = (h - z) * cot_p - h * cot_f;
    if (offset < 0.)
      throw std::invalid_argument(
        "planar_block: the tension crack is too deep to lie in the crest "
        "(needs z/H <= 1 - tan(joint angle)/tan(face angle))");

    PlanarBlock block;
    block.area   = 0.5 * h * h * ((1. - (z / h) * (z / h)) * cot_p - cot_f);
    block.weight = geometry.unit_weight * block.area;
    block.joint_length         = (h - z) / std::sin(psi_p);
    block.tension_crack_offset = (z > 0.) ? offset : 0.;
    return block;
  }



  double
  factor_of_safety(const PlanarSlopeGeometry &geometry,
                   const JointStrength       &strength,
                   const double               k_h,
                   const double               k_v)
  {
    check_vertical_coefficient(k_v);
    const PlanarBlock block = planar_block(geometry);
    const double      psi   = radians(geometry.joint_angle_deg);
    const double      w     = block.weight;

    const double driving =
      w * ((1. - k_v) * std::sin(psi) + k_h * std::cos(psi));
    if (!(driving > 0.))
      return std::numeric_limits<double>::infinity();

    const double normal =
      std::max(w * ((1. - k_v) * std::cos(psi) - k_h * std::sin(psi)), 0.);
    const double resisting =
      strength.cohesion * block.joint_length +
      normal * std::tan(radians(strength.friction_angle_deg));
    return resisting / driving;
  }



  double
  critical_friction_angle_deg(const PlanarSlopeGeometry &geometry,
                              const double               cohesion,
                              const double               k_h,
                              const double               k_v)
  {
    const auto excess = [&](const double phi_deg) {
      return factor_of_safety(geometry, {cohesion, phi_deg}, k_h, k_v) - 1.;
    };

    double lo = 0.;
    double hi = 90. - 1e-9;
    if (excess(lo) >= 0.)
      return 0.;
    if (excess(hi) < 0.)
      return std::numeric_limits<double>::quiet_NaN();

    // FS grows monotonically with phi: halve the bracket to round-off.
    for (unsigned int i = 0; i < 200 && hi - lo > 1e-13; ++i)
      {
        const double mid = 0.5 * (lo + hi);
        if (excess(mid) < 0.)
          lo = mid;
        else
          hi = mid;
      }
    return 0.5 * (lo + hi);
  }



  double
  critical_seismic_coefficient(const PlanarSlopeGeometry &geometry,
                               const JointStrength       &strength,
                               const double               k_v)
  {
    check_vertical_coefficient(k_v);
    const PlanarBlock block   = planar_block(geometry);
    const double      psi     = radians(geometry.joint_angle_deg);
    const double      tan_phi = std::tan(radians(strength.friction_angle_deg));
    const double      c_ratio =
      strength.cohesion * block.joint_length / block.weight;

    // FS = 1 with the normal force in compression.
    const double k_c =
      (c_ratio + (1. - k_v) * (std::cos(psi) * tan_phi - std::sin(psi))) /
      (std::cos(psi) + std::sin(psi) * tan_phi);
    if ((1. - k_v) * std::cos(psi) - k_c * std::sin(psi) >= 0.)
      return k_c;

    // The joint opens first: cohesion alone equals the driving force.
    return (c_ratio - (1. - k_v) * std::sin(psi)) / std::cos(psi);
  }



  double
  yield_acceleration(const PlanarSlopeGeometry &geometry,
                     const JointStrength       &strength,
                     const double               k_v,
                     const double               gravity)
  {
    return critical_seismic_coefficient(geometry, strength, k_v) * gravity;
  }
} // namespace fdem::analysis
