// A member run and its design quantities (read from its CSV series and
// final state), the results table of the study and its fragility fit.
#include <fdem/analysis/classical_methods.h>
#include <fdem/analysis/fragility.h>
#include <fdem/analysis/newmark.h>
#include <fdem/base/checkpoint.h>
#include <fdem/base/errors.h>
#include <fdem/discrete/fragments.h>
#include <fdem/driver/simulation.h>
#include <fdem/study/study.h>

#include "study_text.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

namespace fdem::study
{
  namespace fs = std::filesystem;

  namespace
  {
    // A CSV file of numbers with a header line.
    struct Table
    {
      std::vector<std::string>         columns;
      std::vector<std::vector<double>> rows;

      int
      column(const std::string &name) const
      {
        for (unsigned int i = 0; i < columns.size(); ++i)
          if (columns[i] == name)
            return i;
        return -1;
      }
    };

    Table
    read_table(const std::string &file)
    {
      Table         t;
      std::ifstream in(file);
      std::string   line;
      if (!std::getline(in, line))
        return t;
      std::istringstream h(line);
      std::string        c;
      while (std::getline(h, c, ','))
        t.columns.push_back(trim(c));
      while (std::getline(in, line))
        {
          std::vector<double> row;
          std::istringstream  l(line);
          while (std::getline(l, c, ','))
            row.push_back(std::strtod(c.c_str(), nullptr));
          if (row.size() == t.columns.size())
            t.rows.push_back(std::move(row));
        }
      return t;
    }

    // The one data row of a result.csv as column name -> text.
    std::map<std::string, std::string>
    read_table_row(const std::string &file)
    {
      std::map<std::string, std::string> out;
      std::ifstream                      in(file);
      std::string                        header, row;
      if (!std::getline(in, header) || !std::getline(in, row))
        return out;
      // Split on commas outside quotes.
      const auto fields = [](const std::string &line) {
        std::vector<std::string> f(1);
        bool                     q = false;
        for (const char c : line)
          if (c == '"')
            q = !q;
          else if (c == ',' && !q)
            f.emplace_back();
          else
            f.back() += c;
        return f;
      };
      const auto h = fields(header), r = fields(row);
      for (unsigned int i = 0; i < h.size() && i < r.size(); ++i)
        out[h[i]] = r[i];
      return out;
    }

    bool
    ends_with(const std::string &s, const std::string &suffix)
    {
      return s.size() >= suffix.size() &&
             s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
    }
  } // namespace

  namespace
  {
    // Design quantities from the member's CSV series (also of a run that
    // stopped on a blow-up: what it wrote before).
    void
    read_series(const std::string     &dir,
                const StudyParameters &prm,
                MemberResult          &r)
    {
      const auto joints = read_table(dir + "/joints.csv");
      for (const auto &row : joints.rows)
        for (unsigned int c = 1; c < joints.columns.size(); ++c)
          if (ends_with(joints.columns[c], " max slip"))
            {
              r.max_joint_slip = std::max(r.max_joint_slip, row[c]);
              if (prm.failure_slip > 0 && row[c] > prm.failure_slip &&
                  r.failure_time < 0)
                r.failure_time = row[0];
            }
      const auto walls = read_table(dir + "/walls.csv");
      for (const auto &row : walls.rows)
        {
          double energy = 0;
          for (unsigned int c = 1; c + 4 < walls.columns.size() + 0; c += 5)
            {
              r.wall_peak_force =
                std::max(r.wall_peak_force, std::hypot(row[c], row[c + 1]));
              energy += row[c + 4];
            }
          r.wall_energy = std::max(r.wall_energy, energy);
        }
      if (!prm.crest_probe.empty())
        {
          const auto probes = read_table(dir + "/probes.csv");
          const int  ax     = probes.column(prm.crest_probe + "_ax");
          const int  ay     = probes.column(prm.crest_probe + "_ay");
          if (ax < 0 || ay < 0)
            throw InputError("entry 'Study/Crest probe' = " + prm.crest_probe +
                             ": probes.csv of the member has no such probe");
          for (const auto &row : probes.rows)
            r.peak_crest_acceleration =
              std::max(r.peak_crest_acceleration,
                       std::hypot(row[ax], row[ay]) / standard_gravity);
        }
    }

    // Run-out from the final state: horizontal displacement of the nodes
    // of the run-out bodies, its largest value and the value a mass
    // fraction exceeds.
    void
    read_state(Simulation &sim, const StudyParameters &prm, MemberResult &r)
    {
      std::vector<bool> counted(sim.n_bodies(), prm.runout_bodies.empty());
      for (const auto &b : prm.runout_bodies)
        counted[sim.body_index(b)] = true;
      const auto                            &s = sim.state();
      std::vector<std::pair<double, double>> d; // displacement, mass
      double                                 total = 0;
      for (unsigned int i = 0; i < s.n_nodes(); ++i)
        if (counted[s.body[i]])
          {
            d.emplace_back(std::abs(s.x[i] - s.X[i]), s.mass[i]);
            total += s.mass[i];
          }
      std::sort(d.begin(), d.end(), std::greater<>());
      if (!d.empty())
        r.runout_max = d.front().first;
      double m = 0;
      for (const auto &[u, mass] : d)
        {
          m += mass;
          if (m >= prm.runout_fraction * total)
            {
              r.runout_fraction = u;
              break;
            }
        }
      r.fragments = sim.fragments().n_fragments();
    }

    // The rigid Newmark block of the member's scene, if its 'Classical
    // methods' block is a body of the scene on a joint.
    void
    newmark(const Parameters &p, const StudyParameters &prm, MemberResult &r)
    {
      if (p.contact.joints.empty() || !p.find_body(p.classical.block))
        return;
      const ClassicalMethods cm(p);
      const auto             block  = analysis::sliding_block(cm.geometry(),
                                                 cm.friction(),
                                                 cm.joint().cohesion);
      const auto             failed = [&](const analysis::NewmarkResult &res) {
        return res.failed ||
               (prm.failure_slip > 0 && res.final_slip > prm.failure_slip);
      };
      const auto res   = analysis::newmark_sliding_block(block, cm.record());
      r.newmark_slip   = res.final_slip;
      r.newmark_failed = failed(res);
      if (prm.site_probe.empty())
        return;
      // The same block on the motion the member computed at the site probe
      // (its probes.csv, just written), low-pass filtered as
      // 'Classical methods/Newmark record cutoff' says.
      Parameters site       = p;
      site.classical.record = prm.site_probe;
      const auto on_site =
        analysis::newmark_sliding_block(block, ClassicalMethods(site).record());
      r.newmark_site_slip   = on_site.final_slip;
      r.newmark_site_failed = failed(on_site);
    }
  } // namespace

  MemberResult
  Study::run_member(const Member &m, bool &stopped) const
  {
    stopped          = false;
    const auto   t0  = std::chrono::steady_clock::now();
    const auto   dir = member_directory(m);
    MemberResult r;
    try
      {
        const auto p = Parameters::from_file(dir + "/scene.prm");
        Simulation sim(p);
        const auto checkpoint = sim.checkpoint_file();
        if (fs::exists(checkpoint))
          sim.load_checkpoint(checkpoint);
        else
          sim.initialize();
        const auto s = sim.run();
        if (s.stop_signal != 0)
          {
            stopped = true;
            return r;
          }
        r.steps    = s.steps;
        r.end_time = s.time;
        read_state(sim, prm, r);
        read_series(dir, prm, r);
        try
          {
            newmark(p, prm, r);
          }
        catch (const std::exception &e)
          {
            r.message = std::string("newmark: ") + e.what();
          }
      }
    catch (const Interrupted &)
      {
        // A signal during the member's set-up (its relaxation): the study
        // stops here, and the member has no result, so that a rerun runs
        // it again. (Booked as an error it counted as finished, and every
        // member after it, started with the signal still pending, stopped
        // at once as an error too.)
        stopped = true;
        return r;
      }
    catch (const RunError &e)
      {
        r.status  = "failed";
        r.message = e.what();
        try
          {
            read_series(dir, prm, r);
          }
        catch (const std::exception &)
          {
          }
      }
    catch (const std::exception &e)
      {
        r.status  = "error";
        r.message = e.what();
      }
    r.failed = r.status == "ok" &&
               ((prm.failure_slip > 0 && r.max_joint_slip > prm.failure_slip) ||
                (prm.failure_runout > 0 && r.runout_max > prm.failure_runout));
    r.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
        .count();
    // The result under a temporary name, renamed: a result.csv is always
    // whole.
    const auto file = dir + "/result.csv";
    {
      std::ofstream out(file + ".tmp");
      out << csv_header() << "\n" << csv_row(m, r) << "\n";
    }
    fs::rename(file + ".tmp", file);
    return r;
  }

  std::string
  Study::csv_header() const
  {
    std::string h = "member,record,scale_by,level,scale_factor,input_pga_g,"
                    "input_pgv_m_s,input_sa_g,input_arias_m_s";
    for (const auto &s : prm.sweeps)
      h += "," + quoted(s.entry);
    h += ",realization,status,max_joint_slip_m,failed,failure_time_s,"
         "runout_max_m,runout_fraction_m,wall_energy_J_m,"
         "wall_peak_force_N_m,peak_crest_acc_g,fragments,newmark_slip_m,"
         "newmark_failed,newmark_site_slip_m,newmark_site_failed,steps,"
         "end_time_s,wall_seconds,message";
    return h;
  }

  std::string
  Study::csv_row(const Member &m, const MemberResult &r) const
  {
    std::string row = m.name + ",";
    if (m.record >= 0)
      {
        const auto  &rec = records_[m.record];
        const double f   = m.factor;
        row += quoted(rec.name) + "," + prm.scale_name() + "," + num(m.level) +
               "," + num(f) + "," + num(f * rec.im.pga / standard_gravity) +
               "," + num(f * rec.im.pgv) + "," +
               num(f * rec.sa / standard_gravity) + "," +
               num(f * f * rec.im.arias);
      }
    else
      row += ",,,,,,,";
    for (const auto &v : m.sweep_values)
      row += "," + quoted(v);
    row +=
      "," + std::to_string(m.realization) + "," + r.status + "," +
      num(r.max_joint_slip) + "," + (r.failed ? "1" : "0") + "," +
      (r.failure_time >= 0 ? num(r.failure_time) : "") + "," +
      num(r.runout_max) + "," + num(r.runout_fraction) + "," +
      num(r.wall_energy) + "," + num(r.wall_peak_force) + "," +
      num(r.peak_crest_acceleration) + "," + std::to_string(r.fragments) + "," +
      (r.newmark_slip >= 0 ? num(r.newmark_slip) : "") + "," +
      (r.newmark_slip >= 0 ? (r.newmark_failed ? "1" : "0") : "") + "," +
      (r.newmark_site_slip >= 0 ? num(r.newmark_site_slip) : "") + "," +
      (r.newmark_site_slip >= 0 ? (r.newmark_site_failed ? "1" : "0") : "") +
      "," + std::to_string(r.steps) + "," + num(r.end_time) + "," +
      num(r.wall_seconds) + "," + quoted(r.message);
    return row;
  }

  unsigned int
  Study::write_table() const
  {
    unsigned int  missing = 0;
    const auto    file    = directory() + "/study.csv";
    std::ofstream out(file + ".tmp");
    out << csv_header() << "\n";
    for (const auto &m : members_)
      {
        std::ifstream in(member_directory(m) + "/result.csv");
        std::string   header, row;
        if (in && std::getline(in, header) && std::getline(in, row))
          out << row << "\n";
        else
          {
            MemberResult pending;
            pending.status = "pending";
            out << csv_row(m, pending) << "\n";
            ++missing;
          }
      }
    out.close();
    fs::rename(file + ".tmp", file);
    write_fragility();
    return missing;
  }

  void
  Study::write_fragility() const
  {
    // The intensity of a member is its record's measure after scaling (the
    // PGA for records scaled by a factor); failed members (blow-ups) and
    // members without a record do not count.
    std::vector<double> x;
    std::vector<bool>   fdem_failed, newmark_failed;
    bool                with_newmark = true;
    for (const auto &m : members_)
      {
        if (m.record < 0)
          continue;
        const auto t = read_table_row(member_directory(m) + "/result.csv");
        if (t.size() < 2 || t.at("status") != "ok")
          continue;
        const auto  &rec = records_[m.record];
        const double im  = prm.scale_by == StudyParameters::ScaleBy::pgv ?
                             m.factor * rec.im.pgv :
                           prm.scale_by == StudyParameters::ScaleBy::sa ?
                             m.factor * rec.sa / standard_gravity :
                             m.factor * rec.im.pga / standard_gravity;
        x.push_back(im);
        fdem_failed.push_back(t.at("failed") == "1");
        newmark_failed.push_back(t.at("newmark_failed") == "1");
        with_newmark = with_newmark && !t.at("newmark_failed").empty();
      }
    std::ofstream     out(directory() + "/fragility.csv");
    const std::string unit = prm.scale_by == StudyParameters::ScaleBy::pgv ?
                               "PGV_m_s" :
                             prm.scale_by == StudyParameters::ScaleBy::sa ?
                               "Sa_g_T" + num(prm.period) :
                               "PGA_g";
    out << "method,intensity,median,dispersion,runs,failures,converged\n";
    const auto line = [&](const std::string       &method,
                          const std::vector<bool> &failed) {
      unsigned int n_failed = std::count(failed.begin(), failed.end(), true);
      analysis::Fragility f;
      if (x.size() >= 2)
        f = analysis::fit_fragility(x, failed);
      out << method << "," << unit << "," << (f.converged ? num(f.median) : "")
          << "," << (f.converged ? num(f.dispersion) : "") << "," << x.size()
          << "," << n_failed << "," << (f.converged ? "1" : "0") << "\n";
    };
    line("fdem", fdem_failed);
    if (with_newmark && !x.empty())
      line("newmark", newmark_failed);
  }
} // namespace fdem::study
