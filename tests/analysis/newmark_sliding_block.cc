// Newmark's rigid sliding block: the classical rectangular pulse on a
// horizontal plane (Newmark 1965) and on an incline, the paper's sine input
// below the yield acceleration (Lisjak & Grasselli 2011, sec. 4.1), and the
// effect of the peak-to-residual joint law (their eq. 4-5) on a sine above
// it, with references computed here.

#include <fdem/analysis/newmark.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "tests.h"

namespace
{
  constexpr double pi = 3.14159265358979323846;
  constexpr double g  = 9.81;

  double
  rad(const double deg)
  {
    return deg * pi / 180.;
  }

  // A pulse of amplitude a for t < t0, zero after, sampled every dt to t_end;
  // the sample at the jump holds the mean a/2, so that the linear
  // interpolation keeps the impulse a t0 and centres the jump at t0.
  fdem::analysis::GroundMotion
  rectangular_pulse(const double a,
                    const double t0,
                    const double dt,
                    const double t_end)
  {
    fdem::analysis::GroundMotion m;
    m.time_step  = dt;
    const auto n = static_cast<std::size_t>(std::lround(t_end / dt)) + 1;
    for (std::size_t i = 0; i < n; ++i)
      {
        const double t = i * dt;
        m.horizontal.push_back(std::abs(t - t0) < 1e-9 * dt ? 0.5 * a :
                               t < t0                       ? a :
                                                              0.);
      }
    return m;
  }

  fdem::analysis::GroundMotion
  sine(const double amplitude,
       const double frequency,
       const double duration,
       const double dt)
  {
    fdem::analysis::GroundMotion m;
    m.time_step  = dt;
    const auto n = static_cast<std::size_t>(std::lround(duration / dt)) + 1;
    for (std::size_t i = 0; i < n; ++i)
      m.horizontal.push_back(amplitude *
                             std::sin(2. * pi * frequency * i * dt));
    return m;
  }
} // namespace

int
main()
{
  using namespace fdem::analysis;
  fdem_test::Log log;

  // (a) Newmark (1965): a block on a horizontal plane, a_y = g tan phi,
  // under a pulse A for t0. The relative velocity grows as (A - a_y) t up to
  // t0, then falls at a_y and vanishes at t_m = A t0 / a_y, so
  //   d = 1/2 (A - a_y) t0 t_m = (A t0)^2 / (2 a_y) (1 - a_y / A).
  {
    const double       a = 0.5 * g, t0 = 0.5;
    const SlidingBlock flat{0., JointFriction::constant(20.)};
    const double       a_y = g * std::tan(rad(20.));
    const auto         r =
      newmark_sliding_block(flat, rectangular_pulse(a, t0, 1e-4, 1.));
    log.check_relative("(a) pulse, horizontal plane: yield acceleration",
                       yield_acceleration(flat),
                       a_y,
                       1e-12);
    log.check_relative("(a) pulse, horizontal plane: slip [m]",
                       r.final_slip,
                       (a * t0) * (a * t0) / (2. * a_y) * (1. - a_y / a),
                       0.005);
    // A record that ends with the pulse: the ground is then at rest and the
    // block is followed until it stops.
    const auto r_short =
      newmark_sliding_block(flat, rectangular_pulse(a, t0, 1e-4, t0));
    log.check_relative("(a) pulse, record ending with it: slip [m]",
                       r_short.final_slip,
                       (a * t0) * (a * t0) / (2. * a_y) * (1. - a_y / a),
                       0.005);
    log.check_true("(a) pulse, record ending with it: stopped after it",
                   !r_short.sliding_at_end && r_short.time.back() > t0 &&
                     r_short.relative_velocity.back() == 0.);
    log.check_relative("(a) pulse, horizontal plane: max velocity [m/s]",
                       r.max_relative_velocity,
                       (a - a_y) * t0,
                       0.005);
  }

  // (b) The same on the paper's joint (psi = 25, phi = 40). Along the plane
  // the weight g sin psi and the inertial load a_h cos psi drive, the joint
  // resists (g cos psi - a_h sin psi) tan phi, so
  //   s'' = F (a_h - a_y),  F = cos psi + sin psi tan phi = cos(phi - psi)
  //   / cos phi, a_y = g tan(phi - psi); every acceleration of (a) is scaled
  // by F while t_m = A t0 / a_y is not:
  //   d = F (A t0)^2 / (2 a_y) (1 - a_y / A).
  {
    const double       a = 0.5 * g, t0 = 0.5;
    const SlidingBlock joint{25., JointFriction::constant(40.)};
    const double       a_y = g * std::tan(rad(15.));
    const double       f   = std::cos(rad(15.)) / std::cos(rad(40.));
    log.check_relative("(b) pulse, incline: yield acceleration",
                       yield_acceleration(joint),
                       a_y,
                       1e-12);
    const auto r =
      newmark_sliding_block(joint, rectangular_pulse(a, t0, 1e-4, 1.));
    log.check_relative("(b) pulse, incline: slip [m]",
                       r.final_slip,
                       f * (a * t0) * (a * t0) / (2. * a_y) * (1. - a_y / a),
                       0.005);

    // With a steady upward inertial load a_v = 0.1 g the weight is 0.9 m g:
    // a_y' = 0.9 g tan(phi - psi), F unchanged.
    // The block stops at t_m = 1.04 s: the record runs to 1.5 s.
    GroundMotion m = rectangular_pulse(a, t0, 1e-4, 1.5);
    m.vertical.assign(m.horizontal.size(), 0.1 * g);
    const double a_yv = 0.9 * a_y;
    log.check_relative("(b) pulse, incline, k_v = 0.1: yield acceleration",
                       yield_acceleration(joint, 0., 0.1 * g),
                       a_yv,
                       1e-12);
    log.check_relative("(b) pulse, incline, k_v = 0.1: slip [m]",
                       newmark_sliding_block(joint, m).final_slip,
                       f * (a * t0) * (a * t0) / (2. * a_yv) * (1. - a_yv / a),
                       0.005);
  }

  // (c) The paper's input: 0.2 g at 2 Hz for 10 s, phi = 40, psi = 25. The
  // yield acceleration tan(15 deg) g = 0.268 g is never reached: no slip.
  {
    const PlanarSlopeGeometry slope{30., 45., 25., 0., 26000.};
    const SlidingBlock        block =
      sliding_block(slope, JointFriction::constant(40.));
    log.check_relative("(c) paper slope: block yield acceleration [g]",
                       yield_acceleration(block) / g,
                       std::tan(rad(15.)),
                       1e-12);
    const GroundMotion m = sine(0.2 * g, 2., 10., 0.005);
    const auto         r = newmark_sliding_block(block, m);
    NewmarkSettings    reversed;
    reversed.polarity = -1.;
    const auto r_rev  = newmark_sliding_block(block, m, reversed);
    log.check_absolute("(c) paper input 0.2 g: slip [m]", r.final_slip, 0., 0.);
    log.check_absolute("(c) paper input 0.2 g, reversed: slip [m]",
                       r_rev.final_slip,
                       0.,
                       0.);
    log.check_true("(c) paper input 0.2 g: no failure",
                   !r.failed && !r_rev.failed);

    // The same with a cohesive joint: the yield acceleration of the block
    // equals the limit-equilibrium one.
    log.check_relative(
      "(c) cohesive joint: yield acceleration as limit equilibrium",
      yield_acceleration(
        sliding_block(slope, JointFriction::constant(30.), 50e3)),
      yield_acceleration(slope, {50e3, 30.}),
      1e-12);
  }

  // (d) 0.4 g at 2 Hz for 10 s, above the yield value. Peak-to-residual
  // degradation (u_p = 5 cm) slides further than constant peak friction;
  // with phi_r = 20 < psi the static yield acceleration turns negative at
  //   tan phi(u*) = tan psi  ->  u* = u_p (tan phi_p - tan phi_r)
  //                                   / (tan psi - tan phi_r),
  // where the block fails.
  {
    const double       u_p = 0.05;
    const GroundMotion m   = sine(0.4 * g, 2., 10., 0.005);
    const auto         r_peak =
      newmark_sliding_block({25., JointFriction::constant(40.)}, m);
    const auto r_30 =
      newmark_sliding_block({25., JointFriction::peak_residual(40., 30., u_p)},
                            m);
    const auto r_20 =
      newmark_sliding_block({25., JointFriction::peak_residual(40., 20., u_p)},
                            m);
    std::printf("(d) slip: constant 40: %.6g m, 40->30: %.6g m, 40->20: %.6g m "
                "(failed at %.6g s)\n",
                r_peak.final_slip,
                r_30.final_slip,
                r_20.final_slip,
                r_20.failure_time);

    log.check_true("(d) constant friction slides, does not fail",
                   r_peak.final_slip > 0. && !r_peak.failed);
    log.check_true("(d) degradation to 30 deg slides further, does not fail",
                   r_30.final_slip > r_peak.final_slip && !r_30.failed);
    log.check_true("(d) degradation to 20 deg fails within the record",
                   r_20.failed && r_20.failure_time < 10.);
    const double u_star = u_p * (std::tan(rad(40.)) - std::tan(rad(20.))) /
                          (std::tan(rad(25.)) - std::tan(rad(20.)));
    log.check_relative("(d) degradation to 20 deg: slip at failure [m]",
                       r_20.final_slip,
                       u_star,
                       1e-9);

    // Accuracy: ten times finer sub-steps change the slip by less than 1e-6.
    NewmarkSettings fine;
    fine.substeps = 200;
    log.check_relative(
      "(d) constant friction: slip converged in the sub-steps",
      r_peak.final_slip,
      newmark_sliding_block({25., JointFriction::constant(40.)}, m, fine)
        .final_slip,
      1e-6);

    std::ostringstream csv;
    write_csv(r_peak, csv);
    const std::string text  = csv.str();
    std::size_t       lines = 0;
    for (const char ch : text)
      lines += (ch == '\n');
    log.check_true("(d) CSV: header and one line per sample",
                   text.rfind("t,a_ground,v_rel,slip\n", 0) == 0 &&
                     lines == r_peak.time.size() + 1);
  }

  {
    // The zero-phase low-pass filter for probe records, forward and
    // backward 2nd-order Butterworth by the bilinear transform: the gain
    // of the pair is |H|^2 = 1 / (1 + (tan(pi f dt) / tan(pi fc dt))^4),
    // 1/2 at fc; checked at fc, fc / 5 and 4 fc, and no phase shift.
    const double dt = 0.01, fc = 10;
    auto         amplitude = [&](const double f, double &shift) {
      std::vector<double> x(4000);
      for (std::size_t i = 0; i < x.size(); ++i)
        x[i] = std::sin(2 * M_PI * f * i * dt);
      const auto y = low_pass(x, dt, fc);
      // Least-squares fit of a sin + b cos over the middle half.
      double ss = 0, cc = 0, sc = 0, ys = 0, yc = 0;
      for (std::size_t i = 1000; i < 3000; ++i)
        {
          const double sn = std::sin(2 * M_PI * f * i * dt);
          const double cs = std::cos(2 * M_PI * f * i * dt);
          ss += sn * sn;
          cc += cs * cs;
          sc += sn * cs;
          ys += y[i] * sn;
          yc += y[i] * cs;
        }
      const double det = ss * cc - sc * sc;
      const double a = (ys * cc - yc * sc) / det, b = (yc * ss - ys * sc) / det;
      shift = std::abs(std::atan2(b, a));
      return std::hypot(a, b);
    };
    auto gain = [&](const double f) {
      return 1 /
             (1 +
              std::pow(std::tan(M_PI * f * dt) / std::tan(M_PI * fc * dt), 4));
    };
    double shift = 0;
    for (const double f : {fc, fc / 5, 4 * fc})
      log.check_relative("low-pass: gain at " + std::to_string(f / fc) + " fc",
                         amplitude(f, shift),
                         gain(f),
                         1e-3);
    amplitude(fc / 5, shift);
    log.check_below("low-pass: phase shift at fc / 5 [rad]", shift, 1e-6);
  }
}
