#ifndef fdem_analysis_newmark_h
#define fdem_analysis_newmark_h

#include <fdem/analysis/planar_block.h>

#include <ostream>
#include <string>
#include <vector>

namespace fdem::analysis
{
  // Friction of a sliding joint as a function of the accumulated slip u:
  // constant, or the peak-to-residual degradation of Lisjak & Grasselli
  // (2011), eq. 4-5, written as an effective friction coefficient
  //   tan phi(u) = tan phi_p                                  for u <= u_p,
  //   tan phi(u) = tan phi_r + (tan phi_p - tan phi_r) u_p / u for u > u_p,
  // i.e. tau = sigma_n tan phi(u). The elastic branch (penalty p_t) of the
  // paper's law is absent: the block is rigid.
  class JointFriction
  {
  public:
    // phi(u) = phi for all slips.
    static JointFriction
    constant(const double friction_angle_deg);

    // Peak phi_p up to the slip u_p [m], then the hyperbolic decay to phi_r.
    static JointFriction
    peak_residual(const double peak_friction_angle_deg,
                  const double residual_friction_angle_deg,
                  const double peak_displacement);

    double
    tan_friction(const double slip) const;

    double
    friction_angle_deg(const double slip) const;

  private:
    JointFriction(const double tan_peak,
                  const double tan_residual,
                  const double peak_displacement);

    double tan_peak;
    double tan_residual;
    double peak_displacement;
  };



  // A rigid block on a plane dipping psi (Newmark 1965), held by friction
  // and optionally by a cohesive force c A, given relative to the block
  // weight as cohesion_ratio = c A / W. Only downslope sliding is modelled.
  struct SlidingBlock
  {
    double        joint_angle_deg; // psi [deg], 0 <= psi < 90
    JointFriction friction;
    double        cohesion_ratio = 0.; // c A / W [-]
  };

  // The block of a planar slope (geometry of planar_block()) on a joint of
  // cohesion c [Pa] and the given friction law.
  SlidingBlock
  sliding_block(const PlanarSlopeGeometry &geometry,
                const JointFriction       &friction,
                const double               cohesion = 0.);

  // Yield acceleration [m/s^2] of the block after a slip u, under a vertical
  // acceleration a_v (positive: inertial load upward):
  //   a_y(u) = [g c A/W + (g - a_v)(cos psi tan phi(u) - sin psi)]
  //            / (cos psi + sin psi tan phi(u)),
  // which is tan(phi - psi) g for c = 0, a_v = 0 (Newmark 1965; Jibson 1993).
  double
  yield_acceleration(const SlidingBlock &block,
                     const double        slip                  = 0.,
                     const double        vertical_acceleration = 0.,
                     const double        gravity               = 9.81);

  // An acceleration record sampled every time_step from start_time. The
  // horizontal component a_h is positive when its inertial load on the block
  // points out of the face (down the slope), i.e. when the ground accelerates
  // into the slope; a_h = k_h g with k_h of factor_of_safety(). The vertical
  // component, if given, is positive when its inertial load points upward
  // (it reduces the weight); a_v = k_v g. Linear between samples.
  struct GroundMotion
  {
    double              start_time = 0.;
    double              time_step  = 0.;
    std::vector<double> horizontal; // a_h [m/s^2]
    std::vector<double> vertical;   // a_v [m/s^2]: empty, or one per sample
  };

  // Zero-phase low-pass filter of a uniformly sampled signal (interval dt):
  // a 2nd-order Butterworth of corner frequency fc (bilinear transform),
  // run forward and then backward, so the gain is that of a 4th-order
  // filter, 1/2 at fc, with no phase shift. The signal is taken constant
  // before its first and after its last sample.
  std::vector<double>
  low_pass(const std::vector<double> &x, double dt, double fc);

  struct NewmarkSettings
  {
    // Integration steps per record interval (classical Runge-Kutta on the
    // linearly interpolated record; starts and stops located exactly).
    unsigned int substeps = 20;
    double       gravity  = 9.81;
    // Multiplies the horizontal record: -1 runs the reversed polarity.
    double polarity = 1.;
    // After the record the ground is at rest; a block still sliding is
    // followed for at most this long [s] until it stops.
    double max_time_after_record = 60.;
  };

  // Time series sampled at the record's times (and after it, while the
  // block still slides), plus the figures of the run.
  struct NewmarkResult
  {
    std::vector<double> time;                // [s]
    std::vector<double> ground_acceleration; // a_h as used [m/s^2]
    std::vector<double> relative_velocity;   // down the joint [m/s]
    std::vector<double> slip;                // down the joint [m]

    double final_slip            = 0.; // [m]
    double max_relative_velocity = 0.; // [m/s]

    // The static yield acceleration a_y(u) (a_h = a_v = 0) became negative:
    // the block is statically unstable and slides without bound.
    // Integration stops there; the last sample is the failure time.
    bool   failed       = false;
    double failure_time = 0.; // [s], meaningful if failed

    // Still sliding after max_time_after_record.
    bool sliding_at_end = false;
  };

  // Newmark's rigid sliding block, one-directional (downslope only): the
  // block sticks while a_h <= a_y(u); once it exceeds the yield value the
  // relative motion s down the plane follows, until the relative velocity
  // returns to zero,
  //   s'' = (cos psi + sin psi tan phi(u)) (a_h - a_y(u)),   u = s,
  // which is the equilibrium along the plane of weight (g - a_v) m, the
  // inertial load a_h m and the joint resistance c A + N tan phi(u)
  // (Newmark 1965; Jibson 1993, 2007; Wyllie & Mah 2004).
  NewmarkResult
  newmark_sliding_block(const SlidingBlock    &block,
                        const GroundMotion    &motion,
                        const NewmarkSettings &settings = NewmarkSettings());

  // CSV with the header "t,a_ground,v_rel,slip", one line per sample.
  void
  write_csv(const NewmarkResult &result, std::ostream &out);

  void
  write_csv(const NewmarkResult &result, const std::string &filename);
} // namespace fdem::analysis

#endif
