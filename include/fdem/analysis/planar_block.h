#ifndef fdem_analysis_planar_block_h
#define fdem_analysis_planar_block_h

namespace fdem::analysis
{
  // A rock slope of height H with a planar face dipping face_angle_deg, a
  // horizontal crest, and a planar joint dipping joint_angle_deg that
  // daylights at the toe. An optional dry vertical tension crack of depth z
  // cuts the crest (Hoek & Bray 1981; Wyllie & Mah 2004, plane failure).
  struct PlanarSlopeGeometry
  {
    double height;                   // H [m]
    double face_angle_deg;           // psi_f [deg]
    double joint_angle_deg;          // psi_p [deg], 0 < psi_p < psi_f
    double tension_crack_depth = 0.; // z [m], 0 <= z, crack in the crest
    double unit_weight;              // gamma [N/m^3]
  };

  // Mohr-Coulomb strength of the sliding joint: tau = c + sigma_n tan(phi).
  struct JointStrength
  {
    double cohesion;           // c [Pa]
    double friction_angle_deg; // phi [deg]
  };

  // The sliding block per unit width of slope (Hoek & Bray 1981, plane failure
  // with a dry tension crack in the upper surface):
  //   W = 1/2 gamma H^2 [(1 - (z/H)^2) cot psi_p - cot psi_f],
  //   A = (H - z) / sin psi_p,
  // the crack lying a distance b = (H - z) cot psi_p - H cot psi_f behind the
  // crest.
  struct PlanarBlock
  {
    double area;                 // [m^2]
    double weight;               // W [N/m]
    double joint_length;         // A [m]
    double tension_crack_offset; // b [m], 0 without a crack
  };

  // Block area, weight, joint length and crack position. Throws
  // std::invalid_argument if the joint does not daylight in the face
  // (psi_p >= psi_f), or the crack would not reach the joint inside the crest.
  PlanarBlock
  planar_block(const PlanarSlopeGeometry &geometry);

  // Limit-equilibrium factor of safety of the planar slide, static for
  // k_h = k_v = 0 and pseudo-static otherwise (Hoek & Bray 1981 dry slope with
  // a seismic load; Wyllie & Mah 2004):
  //   FS = (c A + W((1 - k_v) cos psi - k_h sin psi) tan phi)
  //        / (W((1 - k_v) sin psi + k_h cos psi)),
  // k_h > 0: horizontal inertial load k_h W out of the face;
  // k_v > 0: vertical inertial load k_v W upward (reduces the weight).
  // A tensile normal force (joint opening) is taken as zero; if the driving
  // force is not positive the block cannot slide down and FS = +infinity.
  double
  factor_of_safety(const PlanarSlopeGeometry &geometry,
                   const JointStrength       &strength,
                   const double               k_h = 0.,
                   const double               k_v = 0.);

  // The friction angle [deg] at which FS = 1 for the given cohesion and
  // seismic coefficients, by bisection on [0, 90). Returns 0 if the block is
  // stable on cohesion alone, and NaN if no friction angle below 90 deg
  // stabilises it (the joint opens).
  double
  critical_friction_angle_deg(const PlanarSlopeGeometry &geometry,
                              const double               cohesion,
                              const double               k_h = 0.,
                              const double               k_v = 0.);

  // The horizontal seismic coefficient k_c at which FS = 1 (Wyllie & Mah
  // 2004; Jibson 1993, the yield coefficient of a Newmark analysis):
  //   k_c = [c A / W + (1 - k_v)(cos psi tan phi - sin psi)]
  //         / (cos psi + sin psi tan phi),
  // for c = 0 and k_v = 0 this is tan(phi - psi). Negative if the block is
  // statically unstable. If the joint would open before FS = 1 is reached
  // (normal force zero), k_c is the value at which cohesion alone carries
  // the driving force.
  double
  critical_seismic_coefficient(const PlanarSlopeGeometry &geometry,
                               const JointStrength       &strength,
                               const double               k_v = 0.);

  // Yield acceleration a_y = k_c g [m/s^2]: the horizontal acceleration whose
  // inertial load, pointing out of the face, makes the block start sliding
  // down the joint (Newmark 1965; Jibson 2007).
  double
  yield_acceleration(const PlanarSlopeGeometry &geometry,
                     const JointStrength       &strength,
                     const double               k_v     = 0.,
                     const double               gravity = 9.81);
} // namespace fdem::analysis

#endif
