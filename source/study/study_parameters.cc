// The study file: its entries declared and read into StudyParameters, the
// sweeps, and the entries of a member as .prm text.
#include <fdem/study/study.h>

#include <deal.II/base/parameter_handler.h>

#include "study_text.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fdem::study
{
  namespace fs = std::filesystem;
  using dealii::ParameterHandler;
  namespace Patterns = dealii::Patterns;

  namespace
  {
    // What the members start from: the base scene, the output folder, the
    // records and how they are scaled.
    void
    declare_inputs(ParameterHandler &prm)
    {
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
    }

    // What makes the members: the levels, sweeps, overrides and
    // realizations.
    void
    declare_members(ParameterHandler &prm)
    {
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
    }

    // What the table reports: the failure criteria, the run-out, the crest
    // probe.
    void
    declare_results(ParameterHandler &prm)
    {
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
      prm.declare_entry("Stop at failure",
                        "false",
                        Patterns::Bool(),
                        "A member stops once its joint slip exceeds 'Failure "
                        "slip' (the scene's 'Time/Stop above joint slip'): "
                        "the failure flag and time are what an IDA or a "
                        "fragility needs, and the run-out after the failure "
                        "is then not followed (the slip and run-out in the "
                        "table are those at the stop).");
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
      prm.declare_entry("Site probe",
                        "",
                        Patterns::Anything(),
                        "A probe of the scene (Probes/Names) whose x motion "
                        "in the member's probes.csv drives a second rigid "
                        "Newmark block (the site motion, e.g. at the base "
                        "of the sliding block, beside the input motion); "
                        "empty: none.");
    }

    void
    declare(ParameterHandler &prm)
    {
      prm.enter_subsection("Study");
      declare_inputs(prm);
      declare_members(prm);
      declare_results(prm);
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

  namespace
  {
    // Parses the study file strictly; deal.II's message without its stack
    // trace.
    void
    parse_file(ParameterHandler &prm, const std::string &file)
    {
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
          throw InputError(file + ": " + parse_message(e));
        }
    }

    // 'Subsection/.../Entry = value; ...'.
    std::vector<Entry>
    parse_overrides(const std::string &text)
    {
      std::vector<Entry> overrides;
      for (const auto &item : split(text, ';'))
        {
          const auto eq = item.find('=');
          if (eq == std::string::npos)
            throw InputError("override '" + item +
                             "': expected 'Subsection/.../Entry = value'");
          overrides.emplace_back(trim(item.substr(0, eq)),
                                 trim(item.substr(eq + 1)));
        }
      return overrides;
    }

    // The entries that only make sense together.
    void
    check_consistent(const StudyParameters &p, const std::string &scale)
    {
      const auto where = [&](const std::string &entry) {
        return p.file + ": entry 'Study/" + entry + "'";
      };
      if (p.realizations > 1 && p.seed_entries.empty())
        throw InputError(where("Realizations") +
                         " > 1 needs 'Seed entries': otherwise every "
                         "realization is the same run");
      if (!p.records.empty() && p.record_input.empty())
        throw InputError(where("Record input") + " is empty");
      if (p.records.empty() && p.scale_by != StudyParameters::ScaleBy::factor)
        throw InputError(where("Scale by") + " = " + scale +
                         " needs 'Records' to scale");
    }
  } // namespace

  StudyParameters
  StudyParameters::from_file(const std::string &file)
  {
    StudyParameters p;
    p.file     = file;
    p.base_dir = fs::absolute(file).parent_path().string();
    ParameterHandler prm;
    declare(prm);
    parse_file(prm, file);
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
        p.sweeps    = parse_sweeps(prm.get("Sweeps"));
        p.overrides = parse_overrides(prm.get("Overrides"));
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
    p.stop_at_failure = prm.get_bool("Stop at failure");
    p.runout_fraction = prm.get_double("Run-out mass fraction");
    p.runout_bodies   = split(prm.get("Run-out bodies"), ',');
    p.crest_probe     = trim(prm.get("Crest probe"));
    p.site_probe      = trim(prm.get("Site probe"));
    prm.leave_subsection();
    check_consistent(p, scale);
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
} // namespace fdem::study
