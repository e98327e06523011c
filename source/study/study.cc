#include <fdem/analysis/classical_methods.h>
#include <fdem/analysis/fragility.h>
#include <fdem/analysis/newmark.h>
#include <fdem/base/checkpoint.h>
#include <fdem/discrete/fragments.h>
#include <fdem/driver/simulation.h>
#include <fdem/study/study.h>

#include <deal.II/base/parameter_handler.h>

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
  using dealii::ParameterHandler;
  namespace Patterns = dealii::Patterns;

  namespace
  {
    std::string
    trim(const std::string &s)
    {
      const auto b = s.find_first_not_of(" \t\r\n");
      if (b == std::string::npos)
        return "";
      const auto e = s.find_last_not_of(" \t\r\n");
      return s.substr(b, e - b + 1);
    }

    std::vector<std::string>
    split(const std::string &s, const char sep)
    {
      std::vector<std::string> out;
      std::string              item;
      std::istringstream       in(s);
      while (std::getline(in, item, sep))
        if (!trim(item).empty())
          out.push_back(trim(item));
      return out;
    }

    // A number as text that reads back to the same double.
    std::string
    exact(const double x)
    {
      char buf[32];
      std::snprintf(buf, sizeof(buf), "%.17g", x);
      return buf;
    }

    std::string
    num(const double x)
    {
      char buf[32];
      std::snprintf(buf, sizeof(buf), "%.9g", x);
      return buf;
    }

    std::string
    quoted(const std::string &s)
    {
      if (s.find_first_of(",\"\n") == std::string::npos)
        return s;
      std::string q = "\"";
      for (const char c : s)
        {
          if (c == '"')
            q += '"';
          q += c == '\n' ? ' ' : c;
        }
      return q + "\"";
    }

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

    void
    declare(ParameterHandler &prm)
    {
      prm.enter_subsection("Study");
      prm.declare_entry("Name",
                        "",
                        Patterns::Anything(),
                        "Name of the study: its results go to <Output "
                        "directory>/<Name>/. Empty: the study file's name "
                        "without its suffix.");
      prm.declare_entry("Base scene",
                        "",
                        Patterns::Anything(),
                        "The scene file every member starts from (relative "
                        "to the study file).");
      prm.declare_entry("Output directory",
                        "output",
                        Patterns::Anything(),
                        "Folder of the study's folder (relative to the "
                        "working directory).");
      prm.declare_entry("Records",
                        "",
                        Patterns::Anything(),
                        "Comma-separated acceleration records (relative to "
                        "the study file); empty: every member keeps the "
                        "base scene's input.");
      prm.declare_entry("Record format",
                        "AT2",
                        Patterns::Selection("AT2|CSV"),
                        "PEER AT2 files, or two-column CSV of t [s] and a.");
      prm.declare_entry("Record units",
                        "",
                        Patterns::Anything(),
                        "Units of the record values: g, m/s^2, cm/s^2. "
                        "Empty: g for AT2, m/s^2 for CSV.");
      prm.declare_entry("Record input",
                        "Boundary bottom/Ground motion x",
                        Patterns::Anything(),
                        "The subsection of the base scene that takes the "
                        "record (its Type, File, Units, Scale and Quantity "
                        "are set per member).");
      prm.declare_entry("Scale by",
                        "factor",
                        Patterns::Selection("factor|PGA|PGV|Sa"),
                        "How 'Levels' scale each record: factor (the "
                        "levels multiply the record), PGA [g], PGV [m/s] "
                        "or Sa, the 5 %-damped (see 'Damping ratio') "
                        "pseudo-spectral acceleration at 'Spectral period' "
                        "[g]: each record is scaled to reach the level.");
      prm.declare_entry("Spectral period",
                        "1",
                        Patterns::Double(1e-3, 100),
                        "Period T [s] of Sa(T), for 'Scale by = Sa' and the "
                        "Sa column of the tables.");
      prm.declare_entry("Damping ratio",
                        "0.05",
                        Patterns::Double(0, 0.99),
                        "Damping ratio [-] of the response spectra.");
      prm.declare_entry("Levels",
                        "1",
                        Patterns::List(Patterns::Double(0), 1),
                        "Comma-separated scale levels (units after 'Scale "
                        "by'): each record is run at each level.");
      prm.declare_entry("Sweeps",
                        "",
                        Patterns::Anything(),
                        "Parameter sweeps over scene entries, "
                        "'Subsection/.../Entry = v1, v2; Other/Entry = v3, "
                        "v4': every combination of the values is a member "
                        "(values may not contain ',' or ';').");
      prm.declare_entry("Overrides",
                        "",
                        Patterns::Anything(),
                        "Entries set in every member, 'Time/End time = 2; "
                        "Output/Write VTU = false'.");
      prm.declare_entry("Realizations",
                        "1",
                        Patterns::Integer(1, 1000000),
                        "Seeded random realizations per member: "
                        "realization k sets each of 'Seed entries' to "
                        "'Base seed' + k.");
      prm.declare_entry("Seed entries",
                        "",
                        Patterns::Anything(),
                        "Comma-separated scene entries that take the seed, "
                        "e.g. 'Body block/Fracture/Seed'.");
      prm.declare_entry("Base seed",
                        "1",
                        Patterns::Integer(0),
                        "Seed of realization 0.");
      prm.declare_entry("Failure slip",
                        "0.1",
                        Patterns::Double(0),
                        "A member fails once the largest joint slip "
                        "(joints.csv, '<joint> max slip') exceeds this [m]; "
                        "0: not a criterion. The failure time is when it "
                        "does.");
      prm.declare_entry("Failure run-out",
                        "0",
                        Patterns::Double(0),
                        "A member also fails if the run-out at the end "
                        "exceeds this [m]; 0: not a criterion.");
      prm.declare_entry("Run-out mass fraction",
                        "0.1",
                        Patterns::Double(0, 1),
                        "The run-out of a mass fraction f is the horizontal "
                        "displacement that a fraction f of the mass of the "
                        "'Run-out bodies' exceeds [-].");
      prm.declare_entry("Run-out bodies",
                        "",
                        Patterns::Anything(),
                        "Comma-separated bodies whose nodes count for the "
                        "run-out; empty: all bodies.");
      prm.declare_entry("Crest probe",
                        "",
                        Patterns::Anything(),
                        "A probe of the scene (Probes/Names) whose peak "
                        "acceleration goes into the table; empty: none.");
      prm.leave_subsection();
    }
  } // namespace

  std::string
  entries_to_prm(const std::vector<Entry> &entries)
  {
    std::string text;
    for (const auto &[path, value] : entries)
      {
        const auto parts = split(path, '/');
        if (parts.empty() || path.back() == '/')
          throw InputError("'" + path +
                           "' is not a scene entry: expected "
                           "'Subsection/.../Entry'");
        std::string indent;
        for (unsigned int i = 0; i + 1 < parts.size(); ++i)
          {
            text += indent + "subsection " + parts[i] + "\n";
            indent += "  ";
          }
        text += indent + "set " + parts.back() + " = " + value + "\n";
        for (unsigned int i = 0; i + 1 < parts.size(); ++i)
          {
            indent.resize(indent.size() - 2);
            text += indent + "end\n";
          }
      }
    return text;
  }

  std::vector<Sweep>
  parse_sweeps(const std::string &text)
  {
    std::vector<Sweep> sweeps;
    for (const auto &item : split(text, ';'))
      {
        const auto eq = item.find('=');
        if (eq == std::string::npos)
          throw InputError("sweep '" + item +
                           "': expected 'Subsection/.../Entry = v1, v2'");
        Sweep s;
        s.entry  = trim(item.substr(0, eq));
        s.values = split(item.substr(eq + 1), ',');
        if (s.entry.empty() || s.values.empty())
          throw InputError("sweep '" + item +
                           "': expected 'Subsection/.../Entry = v1, v2'");
        sweeps.push_back(s);
      }
    return sweeps;
  }

  StudyParameters
  StudyParameters::from_file(const std::string &file)
  {
    StudyParameters p;
    p.file     = file;
    p.base_dir = fs::absolute(file).parent_path().string();
    ParameterHandler prm;
    declare(prm);
    try
      {
        std::ifstream in(file);
        if (!in)
          throw InputError("cannot open the study file");
        prm.parse_input(in, file, "", false);
      }
    catch (const InputError &e)
      {
        throw InputError(file + ": " + e.what());
      }
    catch (const std::exception &e)
      {
        std::string msg = e.what();
        // deal.II's message without its stack trace.
        const auto info = msg.find("Additional information:");
        if (info != std::string::npos)
          msg = msg.substr(info + 23);
        const auto stack = msg.find("Stacktrace");
        if (stack != std::string::npos)
          msg = msg.substr(0, stack);
        msg.erase(std::remove(msg.begin(), msg.end(), '\n'), msg.end());
        throw InputError(file + ": " + trim(msg));
      }
    prm.enter_subsection("Study");
    const auto where = [&](const std::string &entry) {
      return file + ": entry 'Study/" + entry + "'";
    };
    p.name = prm.get("Name");
    if (p.name.empty())
      p.name = fs::path(file).stem().string();
    p.base_scene = prm.get("Base scene");
    if (p.base_scene.empty())
      throw InputError(where("Base scene") + " is empty: expected the scene "
                                             "file the members start from");
    p.output_directory = prm.get("Output directory");
    p.records          = split(prm.get("Records"), ',');
    p.record_format    = prm.get("Record format");
    p.record_units     = prm.get("Record units");
    if (p.record_units.empty())
      p.record_units = p.record_format == "AT2" ? "g" : "m/s^2";
    try
      {
        if (!is_acceleration(units_from_string(p.record_units)))
          throw InputError("expected units of acceleration");
      }
    catch (const std::exception &e)
      {
        throw InputError(where("Record units") + " = " + p.record_units + ": " +
                         e.what());
      }
    p.record_input   = trim(prm.get("Record input"));
    const auto scale = prm.get("Scale by");
    p.scale_by       = scale == "PGA" ? ScaleBy::pga :
                       scale == "PGV" ? ScaleBy::pgv :
                       scale == "Sa"  ? ScaleBy::sa :
                                        ScaleBy::factor;
    p.period         = prm.get_double("Spectral period");
    p.damping_ratio  = prm.get_double("Damping ratio");
    for (const auto &l : split(prm.get("Levels"), ','))
      p.levels.push_back(std::stod(l));
    try
      {
        p.sweeps = parse_sweeps(prm.get("Sweeps"));
        for (const auto &item : split(prm.get("Overrides"), ';'))
          {
            const auto eq = item.find('=');
            if (eq == std::string::npos)
              throw InputError("override '" + item +
                               "': expected 'Subsection/.../Entry = value'");
            p.overrides.emplace_back(trim(item.substr(0, eq)),
                                     trim(item.substr(eq + 1)));
          }
      }
    catch (const InputError &e)
      {
        throw InputError(file + ": " + e.what());
      }
    p.realizations    = prm.get_integer("Realizations");
    p.seed_entries    = split(prm.get("Seed entries"), ',');
    p.base_seed       = prm.get_integer("Base seed");
    p.failure_slip    = prm.get_double("Failure slip");
    p.failure_runout  = prm.get_double("Failure run-out");
    p.runout_fraction = prm.get_double("Run-out mass fraction");
    p.runout_bodies   = split(prm.get("Run-out bodies"), ',');
    p.crest_probe     = trim(prm.get("Crest probe"));
    prm.leave_subsection();
    if (p.realizations > 1 && p.seed_entries.empty())
      throw InputError(where("Realizations") +
                       " > 1 needs 'Seed entries': otherwise every "
                       "realization is the same run");
    if (!p.records.empty() && p.record_input.empty())
      throw InputError(where("Record input") + " is empty");
    if (p.records.empty() && p.scale_by != ScaleBy::factor)
      throw InputError(where("Scale by") + " = " + scale +
                       " needs 'Records' to scale");
    return p;
  }

  std::string
  StudyParameters::resolve(const std::string &path) const
  {
    if (path.empty() || path[0] == '/')
      return path;
    return (fs::path(base_dir) / path).lexically_normal().string();
  }

  std::string
  StudyParameters::scale_name() const
  {
    switch (scale_by)
      {
        case ScaleBy::pga:
          return "PGA";
        case ScaleBy::pgv:
          return "PGV";
        case ScaleBy::sa:
          return "Sa";
        default:
          return "factor";
      }
  }

  Study::Study(const std::string &file)
      : prm(StudyParameters::from_file(file))
  {
    base_file = prm.resolve(prm.base_scene);
    base      = Parameters::from_file(base_file);
    // The base scene's relative paths, made absolute so that a member's
    // scene in its own folder reads the same files.
    const auto absolute = [&](const std::string &p) {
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

    // The records and their intensity measures.
    const auto periods = analysis::log_spaced_periods(0.02, 5, 50);
    for (const auto &r : prm.records)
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
        records_.push_back(info);
      }

    // Members: records x levels x sweep values x realizations.
    std::vector<std::vector<std::string>> combos(1);
    for (const auto &s : prm.sweeps)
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
                  const auto &rec = records_[r];
                  m.record        = r;
                  m.level         = prm.levels[l];
                  const double g  = standard_gravity;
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
              for (unsigned int s = 0; s < prm.sweeps.size(); ++s)
                m.entries.emplace_back(prm.sweeps[s].entry, combo[s]);
              if (prm.realizations > 1)
                for (const auto &e : prm.seed_entries)
                  m.entries.emplace_back(e, std::to_string(prm.base_seed + k));
              m.entries.emplace_back("Scene/Name", m.name);
              m.entries.emplace_back("Scene/Output directory",
                                     directory() + "/members");
              m.entries.emplace_back("Output/Overwrite", "true");
              m.entries.emplace_back("Output/Progress", "false");
              members_.push_back(m);
            }

    // Every member's scene must parse: a misspelt sweep entry or a bad
    // value stops the study here, before any run.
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
      const auto             block = analysis::sliding_block(cm.geometry(),
                                                 cm.friction(),
                                                 cm.joint().cohesion);
      const auto res   = analysis::newmark_sliding_block(block, cm.record());
      r.newmark_slip   = res.final_slip;
      r.newmark_failed = res.failed || (prm.failure_slip > 0 &&
                                        res.final_slip > prm.failure_slip);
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
         "newmark_failed,steps,end_time_s,wall_seconds,message";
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
    row += "," + std::to_string(m.realization) + "," + r.status + "," +
           num(r.max_joint_slip) + "," + (r.failed ? "1" : "0") + "," +
           (r.failure_time >= 0 ? num(r.failure_time) : "") + "," +
           num(r.runout_max) + "," + num(r.runout_fraction) + "," +
           num(r.wall_energy) + "," + num(r.wall_peak_force) + "," +
           num(r.peak_crest_acceleration) + "," + std::to_string(r.fragments) +
           "," + (r.newmark_slip >= 0 ? num(r.newmark_slip) : "") + "," +
           (r.newmark_slip >= 0 ? (r.newmark_failed ? "1" : "0") : "") + "," +
           std::to_string(r.steps) + "," + num(r.end_time) + "," +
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
