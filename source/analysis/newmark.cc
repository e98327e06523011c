#include <fdem/analysis/newmark.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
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

    // The record as seen by the integrator: linear between samples, zero
    // (ground at rest) after the last one.
    class Record
    {
    public:
      Record(const GroundMotion &motion, const double polarity)
          : motion(motion)
          , polarity(polarity)
      {
      }

      double
      horizontal(const std::size_t i) const
      {
        return i < motion.horizontal.size() ? polarity * motion.horizontal[i] :
                                              0.;
      }

      double
      vertical(const std::size_t i) const
      {
        return i < motion.vertical.size() ? motion.vertical[i] : 0.;
      }

      double
      time(const std::size_t i) const
      {
        return motion.start_time + static_cast<double>(i) * motion.time_step;
      }

    private:
      const GroundMotion &motion;
      const double        polarity;
    };

    // The equation of motion of the block along the plane.
    class BlockOnPlane
    {
    public:
      BlockOnPlane(const SlidingBlock &block, const double gravity)
          : block(block)
          , sin_psi(std::sin(radians(block.joint_angle_deg)))
          , cos_psi(std::cos(radians(block.joint_angle_deg)))
          , gravity(gravity)
      {
      }

      // Relative acceleration down the plane while sliding: driving force
      // (g - a_v) sin psi + a_h cos psi minus the resistance
      // g cA/W + N tan phi(u), with N = (g - a_v) cos psi - a_h sin psi per
      // unit mass (no tension across the joint).
      double
      acceleration(const double slip, const double a_h, const double a_v) const
      {
        const double g_eff   = gravity - a_v;
        const double driving = g_eff * sin_psi + a_h * cos_psi;
        const double normal  = std::max(g_eff * cos_psi - a_h * sin_psi, 0.);
        return driving - gravity * block.cohesion_ratio -
               normal * block.friction.tan_friction(slip);
      }

      // a_h - a_y(u): positive when a block at rest starts to slide. Linear
      // in a_h and a_v for a fixed slip.
      double
      excess(const double slip, const double a_h, const double a_v) const
      {
        return a_h - yield_acceleration(block, slip, a_v, gravity);
      }

      // Static yield acceleration scaled by its positive denominator: its
      // sign tells whether the block stands without seismic load.
      double
      static_margin(const double slip) const
      {
        return block.cohesion_ratio +
               cos_psi * block.friction.tan_friction(slip) - sin_psi;
      }

    private:
      const SlidingBlock &block;
      const double        sin_psi;
      const double        cos_psi;
      const double        gravity;
    };

    struct State
    {
      double slip;
      double velocity;
    };

    // The ground motion between two samples (linear from t_i over dt) and
    // the block's classical Runge-Kutta step over it.
    struct Interval
    {
      const BlockOnPlane &plane;
      const double        t_i, ah_0, ah_1, av_0, av_1, dt;

      double
      a_h(const double t) const
      {
        return ah_0 + (ah_1 - ah_0) * (t - t_i) / dt;
      }

      double
      a_v(const double t) const
      {
        return av_0 + (av_1 - av_0) * (t - t_i) / dt;
      }

      double
      rhs(const double t, const double slip) const
      {
        return plane.acceleration(slip, a_h(t), a_v(t));
      }

      // Classical Runge-Kutta step of (u, v) over h from t.
      State
      rk4(const double t, const State &s, const double h) const
      {
        const double k1v = rhs(t, s.slip);
        const double k1u = s.velocity;
        const double k2v = rhs(t + 0.5 * h, s.slip + 0.5 * h * k1u);
        const double k2u = s.velocity + 0.5 * h * k1v;
        const double k3v = rhs(t + 0.5 * h, s.slip + 0.5 * h * k2u);
        const double k3u = s.velocity + 0.5 * h * k2v;
        const double k4v = rhs(t + h, s.slip + h * k3u);
        const double k4u = s.velocity + h * k3v;
        return State{s.slip + h / 6. * (k1u + 2. * k2u + 2. * k3u + k4u),
                     s.velocity + h / 6. * (k1v + 2. * k2v + 2. * k3v + k4v)};
      }
    };

    // The first instant within h_max of t at which the block stops or
    // loses static stability, by bisection.
    double
    time_to_event(const Interval &in,
                  const double    t,
                  const State    &state,
                  const double    h_max,
                  const double    h_sub)
    {
      const auto event = [&](const State &s) {
        return s.velocity <= 0. || in.plane.static_margin(s.slip) < 0.;
      };
      double lo = 0.;
      double hi = h_max;
      for (unsigned int k = 0; k < 100 && hi - lo > 1e-15 * h_sub; ++k)
        {
          const double mid = 0.5 * (lo + hi);
          if (event(in.rk4(t, state, mid)))
            hi = mid;
          else
            lo = mid;
        }
      return hi;
    }

    // Follows the block from t to the end t_b of a substep: a block at rest
    // starts sliding where the excess turns positive, a sliding one is
    // stepped by Runge-Kutta up to where it stops or fails.
    void
    follow_substep(const Interval     &in,
                   const BlockOnPlane &plane,
                   double              t,
                   const double        t_b,
                   const double        start_tolerance,
                   const double        h_sub,
                   State              &state,
                   bool               &sliding,
                   NewmarkResult      &result)
    {
      while (t < t_b && !result.failed)
        {
          if (!sliding)
            {
              // At rest the excess is linear in t: find where it turns
              // positive, if it does in [t, t_b].
              const double e_0 = plane.excess(state.slip, in.a_h(t), in.a_v(t));
              const double e_1 =
                plane.excess(state.slip, in.a_h(t_b), in.a_v(t_b));
              if (e_0 > start_tolerance)
                sliding = true;
              else if (e_1 > start_tolerance)
                {
                  t       = std::min(t + (t_b - t) * (-e_0) / (e_1 - e_0), t_b);
                  sliding = true;
                }
              else
                {
                  t = t_b;
                  break;
                }
              state.velocity = 0.;
              if (t >= t_b)
                break;
            }

          const State end = in.rk4(t, state, t_b - t);
          if (end.velocity > 0. && plane.static_margin(end.slip) >= 0.)
            {
              state = end;
              t     = t_b;
              result.max_relative_velocity =
                std::max(result.max_relative_velocity, state.velocity);
              continue;
            }

          // The block stops or loses static stability inside the step.
          const double hi       = time_to_event(in, t, state, t_b - t, h_sub);
          const State  at_event = in.rk4(t, state, hi);
          t += hi;
          if (plane.static_margin(at_event.slip) < 0.)
            {
              state               = at_event;
              result.failed       = true;
              result.failure_time = t;
              result.max_relative_velocity =
                std::max(result.max_relative_velocity, state.velocity);
            }
          else
            {
              state   = State{at_event.slip, 0.};
              sliding = false;
            }
        }
    }

    void
    check_inputs(const SlidingBlock    &block,
                 const GroundMotion    &motion,
                 const NewmarkSettings &settings)
    {
      if (!(block.joint_angle_deg >= 0. && block.joint_angle_deg < 90.))
        throw std::invalid_argument(
          "newmark_sliding_block: the joint angle must be in [0, 90) deg");
      if (!(motion.time_step > 0.) || motion.horizontal.empty())
        throw std::invalid_argument(
          "newmark_sliding_block: need a positive time step and samples");
      if (!motion.vertical.empty() &&
          motion.vertical.size() != motion.horizontal.size())
        throw std::invalid_argument(
          "newmark_sliding_block: the vertical record must be empty or as "
          "long as the horizontal one");
      if (settings.substeps == 0 || !(settings.gravity > 0.))
        throw std::invalid_argument(
          "newmark_sliding_block: need substeps > 0 and gravity > 0");
    }
  } // namespace



  JointFriction::JointFriction(const double tan_peak,
                               const double tan_residual,
                               const double peak_displacement)
      : tan_peak(tan_peak)
      , tan_residual(tan_residual)
      , peak_displacement(peak_displacement)
  {
  }



  JointFriction
  JointFriction::constant(const double friction_angle_deg)
  {
    if (!(friction_angle_deg >= 0. && friction_angle_deg < 90.))
      throw std::invalid_argument(
        "JointFriction: the friction angle must be in [0, 90) deg");
    const double t = std::tan(radians(friction_angle_deg));
    return JointFriction(t, t, 0.);
  }



  JointFriction
  JointFriction::peak_residual(const double peak_friction_angle_deg,
                               const double residual_friction_angle_deg,
                               const double peak_displacement)
  {
    if (!(peak_friction_angle_deg >= 0. && peak_friction_angle_deg < 90. &&
          residual_friction_angle_deg >= 0. &&
          residual_friction_angle_deg <= peak_friction_angle_deg))
      throw std::invalid_argument(
        "JointFriction: need 0 <= residual <= peak < 90 deg");
    if (!(peak_displacement >= 0.))
      throw std::invalid_argument(
        "JointFriction: the peak displacement must be >= 0");
    return JointFriction(std::tan(radians(peak_friction_angle_deg)),
                         std::tan(radians(residual_friction_angle_deg)),
                         peak_displacement);
  }



  double
  JointFriction::tan_friction(const double slip) const
  {
    if (slip <= peak_displacement)
      return tan_peak;
    return tan_residual + (tan_peak - tan_residual) * peak_displacement / slip;
  }



  double
  JointFriction::friction_angle_deg(const double slip) const
  {
    return std::atan(tan_friction(slip)) * 180. / pi;
  }



  SlidingBlock
  sliding_block(const PlanarSlopeGeometry &geometry,
                const JointFriction       &friction,
                const double               cohesion)
  {
    const PlanarBlock b = planar_block(geometry);
    return SlidingBlock{geometry.joint_angle_deg,
                        friction,
                        cohesion * b.joint_length / b.weight};
  }



  double
  yield_acceleration(const SlidingBlock &block,
                     const double        slip,
                     const double        vertical_acceleration,
                     const double        gravity)
  {
    const double psi     = radians(block.joint_angle_deg);
    const double tan_phi = block.friction.tan_friction(slip);
    return (gravity * block.cohesion_ratio +
            (gravity - vertical_acceleration) *
              (std::cos(psi) * tan_phi - std::sin(psi))) /
           (std::cos(psi) + std::sin(psi) * tan_phi);
  }



  NewmarkResult
  newmark_sliding_block(const SlidingBlock    &block,
                        const GroundMotion    &motion,
                        const NewmarkSettings &settings)
  {
    check_inputs(block, motion, settings);

    const Record       record(motion, settings.polarity);
    const BlockOnPlane plane(block, settings.gravity);
    const std::size_t  n_samples = motion.horizontal.size();
    const double       h_sub     = motion.time_step / settings.substeps;
    // A block at rest starts sliding when a_h - a_y exceeds this (guards
    // against a restart by round-off right after it stopped).
    const double start_tolerance = 1e-12 * settings.gravity;

    NewmarkResult result;
    State         state{0., 0.};
    bool          sliding = false;

    const auto store = [&](const double t, const double a_h) {
      result.time.push_back(t);
      result.ground_acceleration.push_back(a_h);
      result.relative_velocity.push_back(state.velocity);
      result.slip.push_back(state.slip);
    };

    store(record.time(0), record.horizontal(0));
    if (plane.static_margin(0.) < 0.)
      {
        result.failed       = true;
        result.failure_time = record.time(0);
        return result;
      }

    const double end_of_record = record.time(n_samples - 1);
    for (std::size_t i = 0;; ++i)
      {
        // Past the record only a still sliding block is followed.
        if (i + 1 >= n_samples &&
            (!sliding || record.time(i) - end_of_record >=
                           settings.max_time_after_record - 1e-9 * h_sub))
          {
            result.sliding_at_end = sliding;
            break;
          }

        const double   t_i  = record.time(i);
        const double   ah_1 = record.horizontal(i + 1);
        const Interval in{plane,
                          t_i,
                          record.horizontal(i),
                          ah_1,
                          record.vertical(i),
                          record.vertical(i + 1),
                          motion.time_step};

        for (unsigned int j = 0; j < settings.substeps && !result.failed; ++j)
          {
            const double t_b = t_i + (j + 1) * h_sub;
            const double t   = t_i + j * h_sub;
            follow_substep(in,
                           plane,
                           t,
                           t_b,
                           start_tolerance,
                           h_sub,
                           state,
                           sliding,
                           result);
            if (result.failed)
              store(result.failure_time, in.a_h(result.failure_time));
          }
        if (result.failed)
          break;
        store(record.time(i + 1), ah_1);
      }

    result.final_slip = state.slip;
    return result;
  }



  std::vector<double>
  low_pass(const std::vector<double> &x, const double dt, const double fc)
  {
    if (x.empty())
      return x;
    const double K    = std::tan(M_PI * fc * dt);
    const double r2   = std::sqrt(2.);
    const double norm = 1. / (1. + r2 * K + K * K);
    const double b0 = K * K * norm, b1 = 2 * b0, b2 = b0;
    const double a1 = 2 * (K * K - 1) * norm, a2 = (1 - r2 * K + K * K) * norm;
    auto         pass = [&](std::vector<double> &y) {
      // Start from the steady state of a constant input y[0].
      double x1 = y[0], x2 = y[0], y1 = y[0], y2 = y[0];
      for (double &v : y)
        {
          const double out = b0 * v + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
          x2               = x1;
          x1               = v;
          y2               = y1;
          y1               = out;
          v                = out;
        }
    };
    std::vector<double> y = x;
    pass(y);
    std::reverse(y.begin(), y.end());
    pass(y);
    std::reverse(y.begin(), y.end());
    return y;
  }

  void
  write_csv(const NewmarkResult &result, std::ostream &out)
  {
    out << "t,a_ground,v_rel,slip\n" << std::setprecision(10);
    for (std::size_t i = 0; i < result.time.size(); ++i)
      out << result.time[i] << ',' << result.ground_acceleration[i] << ','
          << result.relative_velocity[i] << ',' << result.slip[i] << '\n';
  }



  void
  write_csv(const NewmarkResult &result, const std::string &filename)
  {
    std::ofstream out(filename);
    if (!out)
      throw std::runtime_error("write_csv: cannot open " + filename);
    write_csv(result, out);
  }
} // namespace fdem::analysis
