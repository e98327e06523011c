#include <fdem/study/study.h>

#include "study_text.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace fdem::study
{
  namespace fs = std::filesystem;

  namespace
  {
    // The base scene's relative paths, made absolute so that a member's
    // scene in its own folder reads the same files.
    std::vector<Entry>
    absolute_path_entries(const Parameters &base)
    {
      std::vector<Entry> path_entries;
      const auto         absolute = [&](const std::string &p) {
        return fs::absolute(base.resolve(p)).lexically_normal().string();
      };
      path_entries.emplace_back("Scene/Mesh file",
                                absolute(base.scene.mesh_file));
      for (const auto &b : base.boundaries)
        for (unsigned int d = 0; d < 2; ++d)
          if (b.ground_motion[d].given && !b.ground_motion[d].spec.file.empty())
            path_entries.emplace_back("Boundary " + b.name + "/Ground motion " +
                                        "xy"[d] + "/File",
                                      absolute(b.ground_motion[d].spec.file));
      for (unsigned int d = 0; d < 2; ++d)
        {
          const auto &g = base.seismic_source.ground_motion[d];
          if (g.given && !g.spec.file.empty())
            path_entries.emplace_back(std::string("Seismic source/Ground "
                                                  "motion ") +
                                        "xy"[d] + "/File",
                                      absolute(g.spec.file));
        }
      return path_entries;
    }

    // A record of the study and its intensity measures.
    RecordInfo
    read_record(const StudyParameters     &prm,
                const std::string         &r,
                const std::vector<double> &periods)
    {
      RecordInfo info;
      info.file = fs::absolute(prm.resolve(r)).lexically_normal().string();
      info.name = fs::path(r).stem().string();
      try
        {
          const auto units = units_from_string(prm.record_units);
          const auto a     = prm.record_format == "AT2" ?
                               TimeHistory::from_at2_file(info.file, 1, units) :
                               TimeHistory::from_csv_file(info.file, 1, units);
          info.im          = analysis::intensity_measures(a);
          info.sa =
            analysis::spectral_ordinate(a, prm.period, prm.damping_ratio).psa;
          info.spectrum =
            analysis::response_spectrum(a, periods, prm.damping_ratio);
        }
      catch (const std::exception &e)
        {
          throw InputError(prm.file + ": entry 'Study/Records': " + e.what());
        }
      const double im =
        prm.scale_by == StudyParameters::ScaleBy::pga ? info.im.pga :
        prm.scale_by == StudyParameters::ScaleBy::pgv ? info.im.pgv :
        prm.scale_by == StudyParameters::ScaleBy::sa  ? info.sa :
                                                        1.;
      if (!(im > 0))
        throw InputError(prm.file + ": record " + info.file + " has " +
                         prm.scale_name() + " = 0 and cannot be scaled");
      return info;
    }

    // Every combination of the sweeps' values, the first sweep outermost.
    std::vector<std::vector<std::string>>
    sweep_combinations(const std::vector<Sweep> &sweeps)
    {
      std::vector<std::vector<std::string>> combos(1);
      for (const auto &s : sweeps)
        {
          std::vector<std::vector<std::string>> next;
          for (const auto &c : combos)
            for (const auto &v : s.values)
              {
                next.push_back(c);
                next.back().push_back(v);
              }
          combos = next;
        }
      return combos;
    }

    // The scale factor of a member's record at its level, and the entries
    // that give the record as the scene's input.
    void
    set_record(const StudyParameters &prm, const RecordInfo &rec, Member &m)
    {
      const double g = standard_gravity;
      switch (prm.scale_by)
        {
          case StudyParameters::ScaleBy::pga:
            m.factor = m.level * g / rec.im.pga;
            break;
          case StudyParameters::ScaleBy::pgv:
            m.factor = m.level / rec.im.pgv;
            break;
          case StudyParameters::ScaleBy::sa:
            m.factor = m.level * g / rec.sa;
            break;
          default:
            m.factor = m.level;
        }
      const auto &in = prm.record_input;
      m.entries.emplace_back(in + "/Type", prm.record_format);
      m.entries.emplace_back(in + "/File", rec.file);
      m.entries.emplace_back(in + "/Units", prm.record_units);
      m.entries.emplace_back(in + "/Scale", exact(m.factor));
      m.entries.emplace_back(in + "/Quantity", "acceleration");
    }
  } // namespace

  Study::Study(const std::string &file)
      : prm(StudyParameters::from_file(file))
  {
    base_file    = prm.resolve(prm.base_scene);
    base         = Parameters::from_file(base_file);
    path_entries = absolute_path_entries(base);
    for (const auto *probe : {&prm.crest_probe, &prm.site_probe})
      if (!probe->empty() && std::find(base.probes.names.begin(),
                                       base.probes.names.end(),
                                       *probe) == base.probes.names.end())
        throw InputError(file + ": the probe '" + *probe + "' of 'Study/" +
                         (probe == &prm.crest_probe ? "Crest" : "Site") +
                         " probe' is not one of the base scene's "
                         "'Probes/Names'");

    // The records and their intensity measures.
    const auto periods = analysis::log_spaced_periods(0.02, 5, 50);
    for (const auto &r : prm.records)
      records_.push_back(read_record(prm, r, periods));

    // Members: records x levels x sweep values x realizations.
    const auto combos    = sweep_combinations(prm.sweeps);
    const int  n_records = std::max<int>(1, records_.size());
    const auto n_levels  = records_.empty() ? 1 : prm.levels.size();
    const auto n_total =
      n_records * n_levels * combos.size() * prm.realizations;
    const int width = std::max(3, int(std::to_string(n_total - 1).size()));
    for (int r = 0; r < n_records; ++r)
      for (unsigned int l = 0; l < n_levels; ++l)
        for (const auto &combo : combos)
          for (unsigned int k = 0; k < prm.realizations; ++k)
            {
              Member m;
              m.index = members_.size();
              std::ostringstream name;
              name << "m" << std::setw(width) << std::setfill('0') << m.index;
              m.name         = name.str();
              m.sweep_values = combo;
              m.realization  = k;
              m.entries      = path_entries;
              m.entries.insert(m.entries.end(),
                               prm.overrides.begin(),
                               prm.overrides.end());
              if (!records_.empty())
                {
                  m.record = r;
                  m.level  = prm.levels[l];
                  set_record(prm, records_[r], m);
                }
              for (unsigned int s = 0; s < prm.sweeps.size(); ++s)
                m.entries.emplace_back(prm.sweeps[s].entry, combo[s]);
              if (prm.realizations > 1)
                for (const auto &e : prm.seed_entries)
                  m.entries.emplace_back(e, std::to_string(prm.base_seed + k));
              if (prm.stop_at_failure && prm.failure_slip > 0)
                m.entries.emplace_back("Time/Stop above joint slip",
                                       exact(prm.failure_slip));
              m.entries.emplace_back("Scene/Name", m.name);
              m.entries.emplace_back("Scene/Output directory",
                                     directory() + "/members");
              m.entries.emplace_back("Output/Overwrite", "true");
              m.entries.emplace_back("Output/Progress", "false");
              members_.push_back(m);
            }
    check_member_scenes();
  }

  // Every member's scene must parse: a misspelt sweep entry or a bad value
  // stops the study here, before any run.
  void
  Study::check_member_scenes() const
  {
    for (const auto &m : members_)
      {
        try
          {
            Parameters::from_string(member_scene(m),
                                    member_directory(m),
                                    member_directory(m) + "/scene.prm");
          }
        catch (const InputError &e)
          {
            throw InputError(prm.file + ": member " + m.name +
                             " (the base scene " + base_file +
                             " with the study's entries): " + e.what());
          }
      }
  }

  const StudyParameters &
  Study::parameters() const
  {
    return prm;
  }

  const std::vector<RecordInfo> &
  Study::records() const
  {
    return records_;
  }

  const std::vector<Member> &
  Study::members() const
  {
    return members_;
  }

  std::string
  Study::directory() const
  {
    return fs::absolute(fs::path(prm.output_directory) / prm.name)
      .lexically_normal()
      .string();
  }

  std::string
  Study::member_directory(const Member &m) const
  {
    return directory() + "/members/" + m.name;
  }

  std::string
  Study::member_scene(const Member &m) const
  {
    std::string text = "# Member " + m.name + " of the study '" + prm.name +
                       "' (" + fs::absolute(prm.file).string() + ").\n";
    text += "# Rerun it alone with: fdem --overwrite " + member_directory(m) +
            "/scene.prm\n";
    text += "include " + base_file + "\n";
    return text + entries_to_prm(m.entries);
  }

  void
  Study::write_inputs() const
  {
    fs::create_directories(directory() + "/members");
    for (const auto &m : members_)
      {
        fs::create_directories(member_directory(m));
        const auto    file = member_directory(m) + "/scene.prm";
        std::ofstream out(file);
        out << member_scene(m);
        if (!out)
          throw InputError(file + ": cannot write the member's scene");
      }
    {
      std::ofstream out(directory() + "/records.csv");
      out << "record,file,pga_g,pgv_m_s,arias_m_s,t5_s,t95_s,d5_95_s,sa_g_T" +
               num(prm.period) + "\n";
      for (const auto &r : records_)
        out << quoted(r.name) << "," << quoted(r.file) << ","
            << num(r.im.pga / standard_gravity) << "," << num(r.im.pgv) << ","
            << num(r.im.arias) << "," << num(r.im.t5) << "," << num(r.im.t95)
            << "," << num(r.im.d5_95) << "," << num(r.sa / standard_gravity)
            << "\n";
    }
    if (!records_.empty())
      {
        std::ofstream out(directory() + "/spectra.csv");
        out << "period_s";
        for (const auto &r : records_)
          out << "," << quoted(r.name) << "_psa_g";
        out << "\n";
        for (unsigned int i = 0; i < records_[0].spectrum.size(); ++i)
          {
            out << num(records_[0].spectrum[i].period);
            for (const auto &r : records_)
              out << "," << num(r.spectrum[i].psa / standard_gravity);
            out << "\n";
          }
      }
  }

  bool
  Study::finished(const Member &m) const
  {
    return fs::exists(member_directory(m) + "/result.csv");
  }
} // namespace fdem::study
