#include <fdem/analysis/classical_methods.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>

namespace fdem
{
  ClassicalMethods::ClassicalMethods(const Parameters &prm)
      : prm(prm)
  {
    if (prm.contact.joints.empty())
      throw InputError(prm.file + ": the classical methods need a joint "
                                  "(subsection 'Joints')");
    joint();
  }

  const JointParameters &
  ClassicalMethods::joint() const
  {
    const auto &name = prm.classical.joint;
    if (name.empty())
      return prm.contact.joints.front();
    for (const auto &j : prm.contact.joints)
      if (j.name == name)
        return j;
    throw InputError(prm.file + ": entry 'Classical methods/Joint' = " + name +
                     " is not one of 'Joints/Names'");
  }

  analysis::PlanarSlopeGeometry
  ClassicalMethods::geometry() const
  {
    const auto                   &c = prm.classical;
    analysis::PlanarSlopeGeometry g;
    g.height              = c.slope_height;
    g.face_angle_deg      = c.face_angle;
    g.joint_angle_deg     = c.joint_angle;
    g.tension_crack_depth = c.tension_crack_depth;
    const auto *b         = prm.find_body(c.block);
    g.unit_weight         = (b ? b->material.density : 2700) *
                    std::hypot(prm.scene.gravity[0], prm.scene.gravity[1]);
    return g;
  }

  analysis::JointFriction
  ClassicalMethods::friction() const
  {
    const auto &j = joint();
    return analysis::JointFriction::peak_residual(j.peak_friction_angle,
                                                  j.residual_friction_angle,
                                                  j.peak_displacement);
  }

  namespace
  {
    // The scene's own x input (the seismic source's, else the first
    // boundary's) as an acceleration every 1 ms up to the end time: the
    // derivative of its velocity history over each sample interval.
    analysis::GroundMotion
    input_record(const Parameters &prm)
    {
      analysis::GroundMotion       m;
      const TimeHistoryParameters *gm = nullptr;
      if (prm.seismic_source.ground_motion[0].given)
        gm = &prm.seismic_source.ground_motion[0];
      for (const auto &b : prm.boundaries)
        if (!gm && b.ground_motion[0].given)
          gm = &b.ground_motion[0];
      if (!gm)
        throw InputError(prm.file + ": 'Classical methods/Newmark record' "
                                    "= input, but the scene has no x "
                                    "ground motion");
      const auto   v  = make_velocity_history(gm->spec, prm.base_dir);
      const double dt = 1e-3;
      const auto   n  = static_cast<unsigned int>(prm.time.end_time / dt);
      m.time_step     = dt;
      for (unsigned int i = 0; i <= n; ++i)
        {
          const double t = i * dt;
          m.horizontal.push_back(
            (v.value(t + 0.5 * dt) - v.value(std::max(0., t - 0.5 * dt))) /
            (t > 0 ? dt : 0.5 * dt));
        }
      return m;
    }

    // The times and the x velocity of a probe from a probes.csv.
    void
    read_probe_velocity(const std::string   &file,
                        const std::string   &name,
                        std::vector<double> &t,
                        std::vector<double> &v)
    {
      std::ifstream in(file);
      if (!in)
        throw InputError(file + ": cannot read the probes of an earlier run "
                                "(run the scene first)");
      std::string header;
      std::getline(in, header);
      std::istringstream hs(header);
      std::string        col;
      int                k = -1;
      for (int i = 0; std::getline(hs, col, ','); ++i)
        if (col == name + "_vx")
          k = i;
      if (k < 0)
        throw InputError(file + ": no column '" + name + "_vx'");
      std::string line;
      while (std::getline(in, line))
        {
          std::istringstream ls(line);
          for (int i = 0; std::getline(ls, col, ','); ++i)
            {
              if (i == 0)
                t.push_back(std::stod(col));
              if (i == k)
                v.push_back(std::stod(col));
            }
        }
    }
  } // namespace

  analysis::GroundMotion
  ClassicalMethods::record() const
  {
    analysis::GroundMotion m;
    const auto            &name = prm.classical.record;
    if (name == "input")
      return input_record(prm);
    // A probe's x velocity from probes.csv of an earlier run: its
    // derivative between samples (the mean acceleration over each CSV
    // interval, which already averages out chatter faster than it),
    // resampled uniformly, then low-pass filtered.
    const std::string file =
      prm.scene.output_directory + "/" + prm.scene.name + "/probes.csv";
    std::vector<double> t, v;
    read_probe_velocity(file, name, t, v);
    if (t.size() < 3)
      throw InputError(file + ": fewer than three rows");
    // Resample uniformly (the CSV interval is nearly uniform).
    const double        dt = (t.back() - t.front()) / (t.size() - 1);
    std::vector<double> a(t.size());
    for (std::size_t i = 0; i < t.size(); ++i)
      {
        const std::size_t i0 = i > 0 ? i - 1 : 0;
        const std::size_t i1 = i + 1 < t.size() ? i + 1 : i;
        a[i]                 = (v[i1] - v[i0]) / (t[i1] - t[i0]);
      }
    m.start_time  = t.front();
    m.time_step   = dt;
    std::size_t j = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
      {
        const double ti = t.front() + i * dt;
        while (j + 2 < t.size() && t[j + 1] < ti)
          ++j;
        const double w = std::clamp((ti - t[j]) / (t[j + 1] - t[j]), 0., 1.);
        m.horizontal.push_back((1 - w) * a[j] + w * a[j + 1]);
      }
    const double fc = prm.classical.record_cutoff;
    if (fc > 0)
      {
        if (!(fc < 0.5 / dt))
          throw InputError(prm.file +
                           ": 'Classical methods/Newmark record cutoff' = " +
                           std::to_string(fc) +
                           " Hz is not below the Nyquist frequency of the "
                           "probe record, " +
                           std::to_string(0.5 / dt) + " Hz");
        m.horizontal = analysis::low_pass(m.horizontal, dt, fc);
      }
    return m;
  }

  void
  ClassicalMethods::run(const std::string &method, std::ostream &out) const
  {
    const auto  g = geometry();
    const auto &j = joint();
    const auto  b = analysis::planar_block(g);
    out << "fdem: classical method '" << method << "' on scene '"
        << prm.scene.name << "': H = " << g.height
        << " m, face = " << g.face_angle_deg
        << " deg, joint = " << g.joint_angle_deg << " deg, block area "
        << b.area << " m^2, weight " << b.weight << " N/m\n";
    if (method == "lem")
      {
        const analysis::JointStrength s{j.cohesion, j.peak_friction_angle};
        out << "lem: FS (phi_p = " << j.peak_friction_angle
            << " deg) = " << analysis::factor_of_safety(g, s) << "\n"
            << "lem: FS (phi_r = " << j.residual_friction_angle << " deg) = "
            << analysis::factor_of_safety(g,
                                          {j.cohesion,
                                           j.residual_friction_angle})
            << "\n"
            << "lem: critical friction angle = "
            << analysis::critical_friction_angle_deg(g, j.cohesion) << " deg\n";
      }
    else if (method == "pseudo-static")
      {
        const double                  k = prm.classical.seismic_coefficient;
        const analysis::JointStrength s{j.cohesion, j.peak_friction_angle};
        out << "pseudo-static: k_h = " << k
            << ", FS (phi_p = " << j.peak_friction_angle
            << " deg) = " << analysis::factor_of_safety(g, s, k) << "\n"
            << "pseudo-static: critical seismic coefficient k_c = "
            << analysis::critical_seismic_coefficient(g, s)
            << ", yield acceleration "
            << analysis::yield_acceleration(g, s) / 9.81 << " g\n";
      }
    else if (method == "newmark")
      {
        const auto block = analysis::sliding_block(g, friction(), j.cohesion);
        const auto m     = record();
        const auto r     = analysis::newmark_sliding_block(block, m);
        double     peak  = 0;
        for (const double a : m.horizontal)
          peak = std::max(peak, std::abs(a));
        out << "newmark: record '" << prm.classical.record << "', "
            << m.horizontal.size() << " samples every " << m.time_step
            << " s, peak " << peak / 9.81 << " g; yield acceleration "
            << analysis::yield_acceleration(block) / 9.81 << " g\n"
            << "newmark: final slip " << r.final_slip << " m, failed "
            << (r.failed ? "yes" : "no");
        if (r.failed)
          out << " at t = " << r.failure_time << " s";
        out << "\n";
        const auto dir = prm.scene.output_directory + "/" + prm.scene.name;
        std::filesystem::create_directories(dir);
        analysis::write_csv(r,
                            dir + "/newmark_" + prm.classical.record + ".csv");
        out << "newmark: series in " << dir << "/newmark_"
            << prm.classical.record << ".csv\n";
      }
    else
      throw InputError("unknown method '" + method +
                       "': expected lem, pseudo-static, newmark or fdem");
  }
} // namespace fdem
