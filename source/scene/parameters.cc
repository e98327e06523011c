#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <fdem/scene/plausibility.h>
#include <fdem/scene/scene_includes.h>

#include "parameter_entries.h"

#include <cctype>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

namespace fdem
{
  void
  TimeHistoryParameters::declare(ParameterHandler &prm)
  {
    prm.declare_entry("Type",
                      "none",
                      Selection("none|expression|AT2|CSV"),
                      "Where the history comes from: none (no history), an "
                      "expression of t, a PEER AT2 record or a two-column "
                      "CSV file (t [s], value). Records are zero before "
                      "their first and after their last sample.");
    prm.declare_entry("Expression",
                      "0",
                      dealii::Patterns::Anything(),
                      "Type expression: the value as a muparser expression "
                      "of t [s] with the constants pi and g = 9.81 m/s^2, in "
                      "the given Units.");
    prm.declare_entry("File",
                      "",
                      dealii::Patterns::Anything(),
                      "Types AT2 and CSV: the record file, relative to the "
                      "scene file.");
    prm.declare_entry("Units",
                      "default",
                      Selection("default|g|m/s^2|cm/s^2|m/s|cm/s"),
                      "Units of the values; default: g for AT2 files, m/s^2 "
                      "or m/s (after Quantity) otherwise.");
    prm.declare_entry("Scale",
                      "1",
                      Double(-1e6, 1e6),
                      "Multiplies the values, before the unit conversion "
                      "[-].");
    prm.declare_entry("Quantity",
                      "velocity",
                      Selection("velocity|acceleration"),
                      "What the values are. An acceleration is integrated to "
                      "a velocity that ends at rest (least-squares quadratic "
                      "baseline correction, Berg & Housner 1961).");
    prm.declare_entry("Sample interval",
                      "0.001",
                      Double(1e-6, 1),
                      "Only for an acceleration expression: it is sampled "
                      "with this interval [s] from 0 to the end time before "
                      "it is integrated.");
  }

  void
  TimeHistoryParameters::parse(ParameterHandler &prm)
  {
    const std::string type = prm.get("Type");
    given                  = type != "none";
    spec.type              = given ? type : "expression";
    spec.expression        = prm.get("Expression");
    spec.file              = prm.get("File");
    spec.units     = prm.get("Units") == "default" ? "" : prm.get("Units");
    spec.scale     = prm.get_double("Scale");
    spec.quantity  = prm.get("Quantity");
    spec.sample_dt = prm.get_double("Sample interval");
    if (given && type != "expression" && spec.file.empty())
      throw InputError("entry 'File' is empty: a history of Type " + type +
                       " needs the record file");
  }

  std::vector<std::string>
  split_names(const std::string &list)
  {
    std::vector<std::string> names;
    for (const auto &n : dealii::Utilities::split_string_list(list, ','))
      if (!n.empty())
        names.push_back(n);
    return names;
  }

  void
  SceneParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Scene");
    prm.declare_entry("Name",
                      "scene",
                      dealii::Patterns::Anything(),
                      "Name of the scene; output goes to "
                      "<Output directory>/<Name>/.");
    prm.declare_entry("Mesh file",
                      "",
                      dealii::Patterns::Anything(),
                      "Gmsh mesh (.msh) or geometry (.geo, meshed in 2D "
                      "through the Gmsh API), relative to the scene file. "
                      "Physical surfaces name the bodies, physical lines the "
                      "boundaries.");
    prm.declare_entry("Output directory",
                      "output",
                      dealii::Patterns::Anything(),
                      "Folder (relative to the working directory) under "
                      "which the scene's output folder is made.");
    prm.declare_entry("Maximum number of elements",
                      "2000000",
                      Integer(1),
                      "A .geo file is meshed only if the number of triangles "
                      "estimated from its meshed boundary is at most this "
                      "(a mesh size far too small for the geometry would "
                      "otherwise exhaust the memory inside Gmsh) [-].");
    prm.declare_entry("Gravity",
                      "0, -9.81",
                      two_doubles,
                      "Gravitational acceleration gx, gy [m/s^2].");
    prm.leave_subsection();
  }

  void
  SceneParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Scene");
    name             = prm.get("Name");
    mesh_file        = prm.get("Mesh file");
    output_directory = prm.get("Output directory");
    max_elements     = prm.get_integer("Maximum number of elements");
    gravity          = get_pair(prm, "Gravity");
    prm.leave_subsection();
    // The name is the run's folder inside the output directory: a plain
    // name, so that an absolute or nested one cannot write elsewhere.
    bool plain = !name.empty() && name != "." && name != "..";
    for (const char c : name)
      plain = plain && (std::isalnum(static_cast<unsigned char>(c)) ||
                        c == '_' || c == '-' || c == '.');
    if (!plain)
      throw InputError("entry 'Scene/Name' = '" + name +
                       "': expected a plain name (letters, digits, '_', '-', "
                       "'.'), the folder of the run inside 'Scene/Output "
                       "directory'; put a path in 'Output directory', not in "
                       "the name");
    if (mesh_file.empty())
      throw InputError("entry 'Scene/Mesh file' is empty: expected the name "
                       "of a Gmsh .geo or .msh file");
  }

  void
  TimeParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Time");
    prm.declare_entry("End time",
                      "1",
                      Double(0),
                      "Simulated time at which the run stops [s].");
    prm.declare_entry("Time step",
                      "0",
                      Double(0),
                      "Time step [s]; 0 chooses the safety factor times the "
                      "stable limit. A step above the stable limit is "
                      "refused.");
    prm.declare_entry("Safety factor",
                      "0.5",
                      Double(1e-6, 1),
                      "Automatic step as a fraction of the stable limit [-].");
    prm.declare_entry(
      "Mass scaling step",
      "0",
      Double(0),
      "Selective mass scaling, as in explicit codes: the stable step the "
      "run should reach [s]; 0 is off. The nodes whose own stable step "
      "2 sqrt(m / (2 K_ii)) is below it (a refined toe, a sliver, the "
      "stiff cohesive bonds of small elements) get the inertia that brings "
      "them to it. The added mass has no weight: the static state and the "
      "loads do not change, only the inertia of those nodes, whose own "
      "frequencies lie far above those of the scene's motion. The added "
      "inertia of each body is printed; see 'Mass scaling limit'.");
    prm.declare_entry(
      "Mass scaling limit",
      "0.01",
      Double(0, 1),
      "Largest inertia that 'Mass scaling step' may add to a body, as a "
      "fraction of the body's mass [-]; a scene that needs more is "
      "refused (a smaller step, or a mesh without the small elements).");
    prm.declare_entry("Maximum number of steps",
                      "1000000000",
                      Integer(1),
                      "The run stops after this many steps [-].");
    prm.declare_entry("Check interval",
                      "100",
                      Integer(1),
                      "Steps between the blow-up checks of the run (NaN or "
                      "Inf in the state, inverted elements, energy growth, "
                      "deep contact overlap); they also run before every "
                      "output [-].");
    prm.declare_entry("Energy tolerance",
                      "0.5",
                      Double(0),
                      "The run stops if the energy balance error (kinetic + "
                      "stored + dissipated - work, relative to the largest "
                      "energy seen) exceeds this; 0 turns the check off [-].");
    prm.declare_entry("Overlap limit",
                      "0.5",
                      Double(0),
                      "The run stops if a contact's normalised overlap (mean "
                      "penetration over the contact edge length) exceeds "
                      "this; 0 turns the check off [-].");
    prm.declare_entry("Stop below kinetic energy",
                      "0",
                      Double(0, 1),
                      "The run stops (before the end time) once the kinetic "
                      "energy at a CSV output is below this fraction of the "
                      "largest kinetic energy so far, but not before "
                      "'Earliest stop'; 0 turns it off. The kinetic energy "
                      "is that of the fracturable bodies (the falling mass "
                      "of a rock fall) if the scene has any, else of all "
                      "bodies [-].");
    prm.declare_entry("Earliest stop",
                      "0",
                      Double(0),
                      "Simulated time before which 'Stop below kinetic "
                      "energy' does not stop the run (e.g. the end of the "
                      "shaking) [s].");
    prm.declare_entry("Stop above joint slip",
                      "0",
                      Double(0),
                      "The run stops (before the end time) at the first CSV "
                      "output at which the largest slip of any joint "
                      "(joints.csv, '<joint> max slip') exceeds this: the "
                      "slope has failed, and a design study need not follow "
                      "the run-out ('Study/Stop at failure'); 0 turns it "
                      "off [m].");
    prm.leave_subsection();
  }

  void
  TimeParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Time");
    end_time           = prm.get_double("End time");
    time_step          = prm.get_double("Time step");
    safety_factor      = prm.get_double("Safety factor");
    mass_scaling_step  = prm.get_double("Mass scaling step");
    mass_scaling_limit = prm.get_double("Mass scaling limit");
    max_steps          = prm.get_integer("Maximum number of steps");
    check_interval     = prm.get_integer("Check interval");
    energy_tolerance   = prm.get_double("Energy tolerance");
    overlap_limit      = prm.get_double("Overlap limit");

    stop_kinetic_fraction = prm.get_double("Stop below kinetic energy");
    earliest_stop         = prm.get_double("Earliest stop");
    stop_joint_slip       = prm.get_double("Stop above joint slip");
    prm.leave_subsection();
  }

  namespace
  {
    void
    declare_lists(ParameterHandler &prm)
    {
      prm.enter_subsection("Bodies");
      prm.declare_entry("Names",
                        "",
                        dealii::Patterns::Anything(),
                        "Comma-separated names of the bodies: Gmsh physical "
                        "surfaces. Each has a subsection 'Body <name>'.");
      prm.leave_subsection();
      prm.enter_subsection("Boundaries");
      prm.declare_entry("Names",
                        "",
                        dealii::Patterns::Anything(),
                        "Comma-separated names of boundaries with a "
                        "condition: Gmsh physical lines. Each has a "
                        "subsection 'Boundary <name>'.");
      prm.leave_subsection();
      ContactParameters::declare_lists(prm);
    }

    // The names of the bodies, boundaries and contact subsections, read
    // from the scene with everything else skipped.
    struct NameLists
    {
      std::vector<std::string> bodies, boundaries;
      ContactParameters::Names contact;
    };

    NameLists
    read_name_lists(const std::string &text, const std::string &name)
    {
      ParameterHandler lists;
      declare_lists(lists);
      {
        std::istringstream in(text);
        lists.parse_input(in, name, "", true);
      }
      NameLists n;
      lists.enter_subsection("Bodies");
      n.bodies = get_names(lists, "Names");
      lists.leave_subsection();
      lists.enter_subsection("Boundaries");
      n.boundaries = get_names(lists, "Names");
      lists.leave_subsection();
      n.contact = ContactParameters::read_lists(lists);
      if (n.bodies.empty())
        throw InputError("entry 'Bodies/Names' is empty: expected the "
                         "comma-separated names of the bodies (Gmsh "
                         "physical surfaces)");
      return n;
    }

    void
    declare_all(ParameterHandler               &prm,
                const std::vector<std::string> &bodies,
                const std::vector<std::string> &boundaries,
                const ContactParameters::Names &contact)
    {
      SceneParameters::declare(prm);
      TimeParameters::declare(prm);
      declare_lists(prm);
      for (const auto &b : bodies)
        {
          prm.enter_subsection("Body " + b);
          BodyParameters::declare(prm);
          prm.leave_subsection();
        }
      for (const auto &b : boundaries)
        {
          prm.enter_subsection("Boundary " + b);
          BoundaryParameters::declare(prm);
          prm.leave_subsection();
        }
      SeismicSourceParameters::declare(prm);
      ProbeParameters::declare(prm);
      InitialStateParameters::declare(prm);
      OutputParameters::declare(prm);
      CheckpointParameters::declare(prm);
      ContactParameters::declare(prm, contact);
      ClassicalMethodsParameters::declare(prm);
    }

    // deal.II's messages carry a banner and a stack trace; keep the line
    // that says what is wrong.
    std::string
    short_message(const std::exception &e)
    {
      std::string        msg = e.what();
      std::istringstream in(msg);
      std::string        line, kept;
      bool               in_info = false;
      while (std::getline(in, line))
        {
          if (line.find("Additional information:") != std::string::npos)
            {
              in_info = true;
              continue;
            }
          if (in_info)
            {
              if (line.find("Stacktrace") != std::string::npos ||
                  line.find("------") != std::string::npos)
                break;
              const auto p = line.find_first_not_of(' ');
              if (p != std::string::npos)
                kept += (kept.empty() ? "" : " ") + line.substr(p);
            }
        }
      return kept.empty() ? msg : kept;
    }
  } // namespace

  Parameters
  Parameters::from_string(const std::string &scene_text,
                          const std::string &base_dir,
                          const std::string &name)
  {
    Parameters p;
    p.file     = name;
    p.base_dir = base_dir.empty() ? "." : base_dir;
    try
      {
        const std::string text = expand_includes(scene_text, p.base_dir, name);
        // First pass: only the lists of names, to know which subsections
        // to declare.
        const NameLists lists          = read_name_lists(text, name);
        const auto     &body_names     = lists.bodies;
        const auto     &boundary_names = lists.boundaries;
        const auto     &contact_names  = lists.contact;

        // Second pass: everything, strictly.
        ParameterHandler prm;
        declare_all(prm, body_names, boundary_names, contact_names);
        {
          std::istringstream in(text);
          prm.parse_input(in, name, "", false);
        }
        p.scene.parse(prm);
        p.time.parse(prm);
        for (const auto &b : body_names)
          {
            prm.enter_subsection("Body " + b);
            p.bodies.emplace_back();
            p.bodies.back().parse(prm, b);
            prm.leave_subsection();
          }
        for (const auto &b : boundary_names)
          {
            prm.enter_subsection("Boundary " + b);
            p.boundaries.emplace_back();
            p.boundaries.back().parse(prm, b);
            prm.leave_subsection();
          }
        p.seismic_source.parse(prm);
        p.probes.parse(prm);
        p.initial_state.parse(prm);
        p.output.parse(prm);
        p.checkpoint.parse(prm);
        p.classical.parse(prm);
        // An acceleration expression is sampled up to the end time.
        for (auto &b : p.boundaries)
          for (auto &g : b.ground_motion)
            g.spec.end_time = p.time.end_time;
        for (auto &g : p.seismic_source.ground_motion)
          g.spec.end_time = p.time.end_time;
        p.contact.parse(prm, contact_names);
        check_plausible(p);
        std::ostringstream all;
        prm.print_parameters(all, ParameterHandler::ShortPRM);
        p.text = all.str();
      }
    catch (const InputError &e)
      {
        throw InputError(name + ": " + e.what());
      }
    catch (const std::exception &e)
      {
        throw InputError(name + ": " + short_message(e));
      }
    return p;
  }

  Parameters
  Parameters::from_file(const std::string &file)
  {
    std::ifstream in(file);
    if (!in)
      throw InputError(file + ": cannot open the scene file");
    std::stringstream buffer;
    buffer << in.rdbuf();
    const auto slash = file.find_last_of('/');
    return from_string(buffer.str(),
                       slash == std::string::npos ? "." : file.substr(0, slash),
                       file);
  }

  void
  Parameters::print_all(std::ostream &out, const bool with_patterns)
  {
    ParameterHandler prm;
    declare_all(prm,
                {"<name>"},
                {"<name>"},
                {{"<a>:<b>"}, {"<name>"}, {"<name>"}});
    prm.print_parameters(out,
                         with_patterns ? ParameterHandler::Description :
                                         ParameterHandler::PRM);
  }

  std::string
  Parameters::resolve(const std::string &path) const
  {
    if (path.empty() || path[0] == '/')
      return path;
    return base_dir + "/" + path;
  }

  const BodyParameters *
  Parameters::find_body(const std::string &name) const
  {
    for (const auto &b : bodies)
      if (b.name == name)
        return &b;
    return nullptr;
  }
} // namespace fdem
