// A stiff elastic block on an elastic base slab whose bottom is shaken
// horizontally, at the scene defaults of contact and damping: the block's
// permanent slip against the rigid-block (Newmark 1965) integral of the same
// prescribed base velocity, computed here. Cases: one-sided sliding (the
// base tilted by gravity) and two-sided sliding (horizontal), sine pulses
// of 1 to 5 Hz with yield/peak ratios 0.1 to 0.8, and a stretch of the El
// Centro 1940 record (NS), each followed by 2 s at rest, in which the block
// must not creep. The energy balance closes.
#include <fdem/driver/simulation.h>
#include <fdem/scene/time_history.h>

#include "../tests.h"
#include "contact_scenes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace
{
  const double g = 9.81;

  struct Case
  {
    std::string name;
    double      theta_deg;        // tilt of gravity: one-sided sliding if > 0
    double      phi_deg;          // friction angle of the contact
    double      frequency;        // of the sine pulse [Hz]; 0: the record
    double      peak;             // peak base acceleration [m/s^2] (sine)
    double      cycles;           // of the sine pulse
    double      scale    = 1;     // of the record
    bool        released = false; // from rest, no relaxation, no shaking
  };

  // The base velocity: sine pulses v = A/w (1 - cos w t) (acceleration
  // A sin w t, at rest after n cycles), or the record's samples.
  struct BaseMotion
  {
    std::function<double(double)> v;
    double                        duration;
    std::string                   expression; // for the scene, or empty
  };

  // Rigid block on a rigid base with Coulomb friction mu, along the base
  // (x), gravity g_t along it and g_n against it: relative velocity w of
  // block to base. Sliding: dv/dt = g_t - mu g_n sign(w); stuck while
  // |a_base - g_t| <= mu g_n. Integrated with a small step, once; returns
  // the relative displacement at each of the times `at` (ascending).
  std::vector<double>
  rigid_slip(const BaseMotion          &m,
             const double               g_t,
             const double               g_n,
             const double               mu,
             const std::vector<double> &at)
  {
    const double        h  = 2e-6;
    double              vb = m.v(0), vblk = vb, u = 0;
    bool                stuck = true;
    double              dir   = 0; // sign of the sliding velocity w
    std::vector<double> out;
    const double        t_end = at.empty() ? 0 : at.back();
    double              t     = 0;
    for (; t < t_end; t += h)
      {
        while (out.size() < at.size() && !(t < at[out.size()]))
          out.push_back(u);
        const double vb1 = m.v(t + h);
        const double ab  = (vb1 - vb) / h;
        if (stuck && std::abs(ab - g_t) > mu * g_n)
          {
            stuck = false;
            dir   = g_t > ab ? 1 : -1;
          }
        if (stuck)
          vblk = vb1;
        else
          {
            vblk += h * (g_t - mu * g_n * dir);
            if ((vblk - vb1) * dir <= 0)
              {
                // w reached zero: stuck, or sliding the other way at once.
                vblk  = vb1;
                stuck = std::abs(ab - g_t) <= mu * g_n;
                dir   = g_t > ab ? 1 : -1;
              }
          }
        u += h * (vblk - vb1);
        vb = vb1;
      }
    out.resize(at.size(), u);
    return out;
  }

  // The same at the one time t_end.
  double
  rigid_slip(const BaseMotion &m,
             const double      g_t,
             const double      g_n,
             const double      mu,
             const double      t_end)
  {
    return rigid_slip(m, g_t, g_n, mu, std::vector<double>{t_end})[0];
  }

  BaseMotion
  motion(const Case &c, const std::string &csv)
  {
    BaseMotion m;
    if (c.released)
      {
        m.duration   = 0;
        m.v          = [](double) { return 0.; };
        m.expression = "0";
        return m;
      }
    if (c.frequency > 0)
      {
        // For development: FDEM_MIRROR=1 turns the sine pulses round (the
        // El Centro stretch is not turned); the slip and its reference
        // change sign, and a difference in size is the mesh's bias.
        const char  *mirror = std::getenv("FDEM_MIRROR");
        const double w      = 2 * M_PI * c.frequency,
                     A      = (mirror && std::atoi(mirror) ? -1 : 1) * c.peak;
        const double T      = c.cycles / c.frequency;
        // After the pulse the base goes on at its last velocity (zero after
        // whole cycles).
        const double v_end = A / w * (1 - std::cos(w * T));
        m.duration         = T;
        m.v                = [=](double t) {
          return t < 0 ? 0 : t < T ? A / w * (1 - std::cos(w * t)) : v_end;
        };
        char buf[256];
        std::snprintf(buf,
                      sizeof(buf),
                      "t < %.17g ? %.17g * (1 - cos(%.17g * t)) : %.17g",
                      T,
                      A / w,
                      w,
                      v_end);
        m.expression = buf;
        return m;
      }
    // A stretch of El Centro 1940 NS (PEER RSN6), 2 s to 6 s of the record,
    // integrated with the baseline correction, as a CSV of velocities.
    const auto a =
      fdem::TimeHistory::from_at2_file(std::string(FDEM_SOURCE_DIR) +
                                         "/prm/records/"
                                         "RSN6_IMPVALL.I_I-ELC180-hor1.AT2",
                                       c.scale);
    std::vector<double> t, acc;
    for (unsigned int i = 0; i < a.n_samples(); ++i)
      if (a.sample_time(i) >= 2 && a.sample_time(i) <= 6)
        {
          t.push_back(a.sample_time(i) - 2);
          acc.push_back(a.value(a.sample_time(i)));
        }
    const auto v = fdem::TimeHistory::from_samples(t, acc)
                     .baseline_corrected_velocity_from_acceleration();
    std::FILE *f = std::fopen(csv.c_str(), "w");
    for (unsigned int i = 0; i < v.n_samples(); ++i)
      std::fprintf(f,
                   "%.17g, %.17g\n",
                   v.sample_time(i),
                   v.value(v.sample_time(i)));
    std::fclose(f);
    m.duration = t.back();
    m.v        = [v](double tt) { return v.value(tt); };
    return m;
  }

  std::string
  scene(const Case &c, const BaseMotion &m, const std::string &csv)
  {
    const double th = c.theta_deg * M_PI / 180;
    char         grav[128];
    std::snprintf(
      grav, sizeof(grav), "%.17g, %.17g", g * std::sin(th), -g * std::cos(th));
    std::string gm =
      m.expression.empty() ?
        " subsection Ground motion x\n  set Type = CSV\n  set File = " + csv +
          "\n  set Quantity = velocity\n end\n" :
        " subsection Ground motion x\n  set Type = expression\n"
        "  set Expression = " +
          m.expression + "\n end\n";
    if (c.released)
      // On a rigid floor: the block alone, released at rest.
      return std::string("subsection Scene\n set Mesh file = released.geo\n"
                         " set Gravity = ") +
             grav +
             "\nend\n"
             "subsection Bodies\n set Names = block\nend\n" +
             fdem_test::body_prm("block", 1e9, 2700) +
             "subsection Rigid walls\n set Names = floor\nend\n"
             "subsection Rigid wall floor\n set Points = -100, 0.5; 100, 0.5\n"
             "end\n"
             "subsection Initial state\n set Static solve = false\nend\n"
             "subsection Contact\n set Friction angle = " +
             std::to_string(c.phi_deg) + "\nend\n";
    return std::string("subsection Scene\n set Mesh file = newmark.geo\n"
                       " set Gravity = ") +
           grav +
           "\nend\n"
           "subsection Time\n set End time = " +
           std::to_string(m.duration + 3) +
           "\nend\n"
           "subsection Bodies\n set Names = block, base\nend\n" +
           fdem_test::body_prm("block", 1e9, 2700) +
           fdem_test::body_prm("base", 1e9, 2700) +
           "subsection Boundaries\n set Names = base_bottom\nend\n"
           "subsection Boundary base_bottom\n set Type = velocity\n" +
           gm +
           " subsection Ground motion y\n  set Type = expression\n"
           "  set Expression = 0\n end\n"
           "end\n"
           "subsection Initial state\n set Static solve = false\n"
           " set Dynamic relaxation = true\nend\n"
           "subsection Contact\n set Friction angle = " +
           std::to_string(c.phi_deg) + "\nend\n";
  }

  // Centre-of-mass position along x of body b.
  double
  com_x(fdem::Simulation &sim, const unsigned int b)
  {
    return fdem_test::body_mean(sim, b, sim.state().x);
  }

  void
  run(const Case &c, fdem_test::Log &log, const bool verbose)
  {
    const std::string csv = "base_velocity.csv";
    const BaseMotion  m   = motion(c, csv);
    // For development: FDEM_EXTRA is appended to the scene ('|' for a new
    // line), e.g. "subsection Time|set Safety factor = 0.25|end".
    std::string prm = scene(c, m, csv);
    if (const char *extra = std::getenv("FDEM_EXTRA"))
      for (const char *p = extra; *p; ++p)
        prm += *p == '|' ? '\n' : *p;
    fdem::Simulation sim(fdem::Parameters::from_string(prm, "."));
    sim.initialize();
    const unsigned int blk  = sim.body_index("block");
    const unsigned int base = c.released ? blk : sim.body_index("base");
    const double       dt   = sim.time_step();
    const double       d0   = com_x(sim, blk) - com_x(sim, base);
    if (c.released)
      {
        const double x0 = com_x(sim, blk);
        sim.advance(std::lround(2 / dt));
        const double u = com_x(sim, blk) - x0;
        if (verbose)
          std::printf("%s: slip %.3g\n", c.name.c_str(), u);
        log.check_below(c.name + ": slip in 2 s [m]", std::abs(u), 1e-3);
        log.check_below(c.name + ": energy balance error",
                        sim.energy_balance_error(),
                        0.005);
        return;
      }
    const double th = c.theta_deg * M_PI / 180;
    const double mu = std::tan(c.phi_deg * M_PI / 180);
    const double ref =
      rigid_slip(m, g * std::sin(th), g * std::cos(th), mu, m.duration + 0.5);
    // For development: FDEM_HIST=file writes the slip every 2 ms of the
    // pulse (time, slip; and the rigid block's, for comparison).
    const long n_pulse = std::lround(m.duration / dt);
    if (const char *hist = std::getenv("FDEM_HIST"))
      {
        std::vector<double> t, u;
        const long          every = std::max(1L, std::lround(0.002 / dt));
        for (long i = 0; i < n_pulse; i += every)
          {
            sim.advance(std::min(every, n_pulse - i));
            t.push_back(sim.state().time);
            u.push_back(com_x(sim, blk) - com_x(sim, base) - d0);
          }
        const auto rigid =
          rigid_slip(m, g * std::sin(th), g * std::cos(th), mu, t);
        std::FILE *f = std::fopen(hist, "w");
        std::fprintf(f, "t, slip, rigid_block_slip\n");
        for (std::size_t i = 0; i < t.size(); ++i)
          std::fprintf(f, "%.6f, %.9g, %.9g\n", t[i], u[i], rigid[i]);
        std::fclose(f);
      }
    else
      sim.advance(n_pulse);
    double slip = com_x(sim, blk) - com_x(sim, base) - d0;
    // After the pulse the rigid block comes to rest on the base within
    // half a second; creep is the slip in the 2 s after that.
    sim.advance(std::lround(0.5 / dt));
    const double s1 = com_x(sim, blk) - com_x(sim, base) - d0;
    sim.advance(std::lround(2 / dt));
    const double s2 = com_x(sim, blk) - com_x(sim, base) - d0;
    if (verbose)
      std::printf("%s: slip %.6g (end of pulse %.6g), ref %.6g, creep %.3g, "
                  "balance %.3g, dt %.3g\n",
                  c.name.c_str(),
                  s1,
                  slip,
                  ref,
                  s2 - s1,
                  sim.energy_balance_error(),
                  dt);
    log.check_relative(c.name + ": permanent slip against rigid-block Newmark",
                       s1,
                       ref,
                       0.05);
    log.check_below(c.name + ": creep in the 2 s after [m]",
                    std::abs(s2 - s1),
                    1e-3);
    log.check_below(c.name + ": energy balance error",
                    sim.energy_balance_error(),
                    0.005);
  }
} // namespace

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  // Block 2 m x 1 m (8 x 4 cells) on a base slab 12 m x 0.5 m (24 x 2).
  // For development (tools/sliding_ensemble.py): FDEM_REFINE=k makes the
  // cells k times smaller, FDEM_MESH the triangles' arrangement (Gmsh's
  // Left, the default; Right, Alternate; or free, an unstructured mesh of
  // the same size).
  const char        *refine = std::getenv("FDEM_REFINE");
  const char        *mesh   = std::getenv("FDEM_MESH");
  const unsigned int k      = refine ? std::max(1, std::atoi(refine)) : 1;
  auto               geo    = [&](const bool with_base) {
    std::string g =
      fdem_test::block_geo("block", 1, 5, 0.5, 2, 1, 8 * k, 4 * k);
    if (with_base)
      g += fdem_test::block_geo("base", 2, 0, 0, 12, 0.5, 24 * k, 2 * k);
    if (!mesh || std::string(mesh) == "Left")
      return g;
    std::string out, line;
    for (std::istringstream in(g); std::getline(in, line);)
      {
        if (line.rfind("Transfinite", 0) == 0 && std::string(mesh) == "free")
          continue;
        if (line.rfind("Transfinite Surface", 0) == 0)
          line.insert(line.find(';'), std::string(" ") + mesh);
        out += line + "\n";
      }
    if (std::string(mesh) == "free")
      out += "Mesh.MeshSizeMax = " + std::to_string(0.25 / k) + ";\n";
    return out;
  };
  fdem_test::write_text("newmark.geo", geo(true));
  fdem_test::write_text("released.geo", geo(false));
  std::vector<Case> cases;
  auto              add = [&](const std::string &n,
                 double             th,
                 double             phi,
                 double             f,
                 double             ratio,
                 double             cyc) {
    const double thr = th * M_PI / 180, mu = std::tan(phi * M_PI / 180);
    const double ay = g * (std::cos(thr) * mu - std::sin(thr));
    cases.push_back({n, th, phi, f, ay / ratio, cyc});
  };
  add("horizontal, 2 Hz x 1.5, ay/amax 0.5", 0, 30, 2, 0.5, 1.5);
  add("horizontal, 5 Hz, ay/amax 0.2", 0, 30, 5, 0.2, 5);
  add("inclined 20 deg, 1 Hz, ay/amax 0.8", 20, 30, 1, 0.8, 2);
  add("inclined 20 deg, 2 Hz, ay/amax 0.3", 20, 30, 2, 0.3, 3);
  add("inclined 10 deg, 5 Hz, ay/amax 0.1", 10, 30, 5, 0.1, 3);
  cases.push_back({"inclined 20 deg, El Centro 2-6 s x 2", 20, 30, 0, 0, 0, 2});
  // Statics: 0.1 deg short of the friction angle, released from rest on
  // the base without a relaxation (the penalty's first bounce).
  cases.push_back({"inclined 29.9 deg, phi 30, released from rest",
                   29.9,
                   30,
                   0,
                   0,
                   0,
                   1,
                   true});
  // FDEM_CASE=<i> runs one case and prints it (for development).
  const char *only = std::getenv("FDEM_CASE");
  for (unsigned int i = 0; i < cases.size(); ++i)
    if (!only || std::atoi(only) == int(i))
      run(cases[i], log, only != nullptr);
}
