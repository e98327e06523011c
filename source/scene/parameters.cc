#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <fdem/scene/parameters.h>
#include <fdem/scene/plausibility.h>
#include <fdem/scene/scene_includes.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

namespace fdem
{
  using dealii::ParameterHandler;
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::List;
  using dealii::Patterns::Selection;

  namespace
  {
    std::array<double, 2>
    get_pair(ParameterHandler &prm, const std::string &entry)
    {
      const auto v = dealii::Utilities::string_to_double(
        dealii::Utilities::split_string_list(prm.get(entry)));
      return {{v[0], v[1]}};
    }

    std::vector<std::string>
    get_names(ParameterHandler &prm, const std::string &entry)
    {
      return split_names(prm.get(entry));
    }

    const dealii::Patterns::List two_doubles(Double(), 2, 2);

    // "x, y; x, y; ...": any number of points.
    const dealii::Patterns::List
      point_list(dealii::Patterns::List(Double(), 2, 2, ","),
                 0,
                 dealii::Patterns::List::max_int_value,
                 ";");

    std::vector<std::array<double, 2>>
    get_points(ParameterHandler &prm, const std::string &entry)
    {
      std::vector<std::array<double, 2>> points;
      for (const auto &p :
           dealii::Utilities::split_string_list(prm.get(entry), ';'))
        if (!p.empty())
          {
            const auto v = dealii::Utilities::string_to_double(
              dealii::Utilities::split_string_list(p, ','));
            points.push_back({{v[0], v[1]}});
          }
      return points;
    }

    // Subsections 'Ground motion x' and 'Ground motion y'.
    void
    declare_ground_motion(ParameterHandler &prm)
    {
      for (const char *c : {"x", "y"})
        {
          prm.enter_subsection(std::string("Ground motion ") + c);
          TimeHistoryParameters::declare(prm);
          prm.leave_subsection();
        }
    }

    void
    parse_ground_motion(ParameterHandler                     &prm,
                        std::array<TimeHistoryParameters, 2> &motion)
    {
      for (unsigned int d = 0; d < 2; ++d)
        {
          prm.enter_subsection(std::string("Ground motion ") + "xy"[d]);
          motion[d].parse(prm);
          prm.leave_subsection();
        }
    }
  } // namespace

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
    prm.leave_subsection();
  }

  void
  TimeParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Time");
    end_time         = prm.get_double("End time");
    time_step        = prm.get_double("Time step");
    safety_factor    = prm.get_double("Safety factor");
    max_steps        = prm.get_integer("Maximum number of steps");
    check_interval   = prm.get_integer("Check interval");
    energy_tolerance = prm.get_double("Energy tolerance");
    overlap_limit    = prm.get_double("Overlap limit");

    stop_kinetic_fraction = prm.get_double("Stop below kinetic energy");
    earliest_stop         = prm.get_double("Earliest stop");
    prm.leave_subsection();
  }

  double
  MaterialParameters::lame_lambda() const
  {
    return youngs_modulus * poisson_ratio /
           ((1 + poisson_ratio) * (1 - 2 * poisson_ratio));
  }

  double
  MaterialParameters::lame_mu() const
  {
    return youngs_modulus / (2 * (1 + poisson_ratio));
  }

  double
  MaterialParameters::p_wave_speed() const
  {
    return std::sqrt((lame_lambda() + 2 * lame_mu()) / density);
  }

  double
  MaterialParameters::s_wave_speed() const
  {
    return std::sqrt(lame_mu() / density);
  }

  void
  FractureParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Fracture");
    prm.declare_entry("Model",
                      "unbreakable",
                      Selection("unbreakable|munjiza"),
                      "Fracturable bodies: law of the cohesive interfaces on "
                      "the interior edges. unbreakable: intact penalty bonds "
                      "that never break; munjiza: combined single and "
                      "smeared crack model (Munjiza, Andrews & White 1999): "
                      "penalty up to a Mohr-Coulomb strength with tension "
                      "cut-off, then softening to zero with the fracture "
                      "energies below, elliptical mixed-mode coupling.");
    prm.declare_entry("Tensile strength",
                      "5e6",
                      Double(1e-3, 1e12),
                      "Tensile strength f_t of the interfaces [Pa].");
    prm.declare_entry("Cohesion",
                      "15e6",
                      Double(1e-3, 1e12),
                      "Cohesion c of the interfaces: shear strength "
                      "f_s = c + sigma_n tan(phi), sigma_n the normal "
                      "compression [Pa].");
    prm.declare_entry("Friction angle",
                      "30",
                      Double(0, 89),
                      "Internal friction angle phi of the intact interfaces "
                      "[deg].");
    prm.declare_entry("Mode I fracture energy",
                      "50",
                      Double(1e-9, 1e9),
                      "Energy dissipated per unit crack area in pure opening, "
                      "G_f [J/m^2]; it must exceed the elastic energy at the "
                      "peak, f_t^2 / (2 p_n).");
    prm.declare_entry("Mode II fracture energy",
                      "0",
                      Double(0, 1e9),
                      "Energy dissipated per unit crack area in pure sliding, "
                      "G_II [J/m^2]; 0 takes G_II = G_f.");
    prm.declare_entry("Tangential penalty ratio",
                      "1",
                      Double(0.01, 100),
                      "Tangential penalty p_t as a multiple of the normal "
                      "penalty p_n = (Bond penalty factor) E / h [-].");
    prm.declare_entry("Strength scatter",
                      "none",
                      Selection("none|weibull|normal"),
                      "Heterogeneity: each interface's f_t and c are "
                      "multiplied by one random factor of mean 1, drawn "
                      "from a Weibull distribution of the modulus below or a "
                      "normal distribution of the coefficient of variation "
                      "below (truncated at 0.05), reproducibly from the seed.");
    prm.declare_entry("Weibull modulus",
                      "10",
                      Double(1, 100),
                      "Strength scatter weibull: Weibull modulus m [-] "
                      "(larger is more uniform).");
    prm.declare_entry("Coefficient of variation",
                      "0.1",
                      Double(0, 0.5),
                      "Strength scatter normal: standard deviation of the "
                      "factor [-].");
    prm.declare_entry("Random seed",
                      "1",
                      Integer(0, 2147483647),
                      "Seed of the strength scatter [-]; the same seed gives "
                      "the same field.");
    prm.leave_subsection();
  }

  void
  FractureParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Fracture");
    model = prm.get("Model") == "munjiza" ? Model::munjiza : Model::unbreakable;
    tensile_strength         = prm.get_double("Tensile strength");
    cohesion                 = prm.get_double("Cohesion");
    friction_angle           = prm.get_double("Friction angle");
    mode_I_energy            = prm.get_double("Mode I fracture energy");
    mode_II_energy           = prm.get_double("Mode II fracture energy");
    tangential_penalty_ratio = prm.get_double("Tangential penalty ratio");
    const std::string sc     = prm.get("Strength scatter");
    scatter                  = sc == "weibull" ? Scatter::weibull :
                               sc == "normal"  ? Scatter::normal :
                                                 Scatter::none;
    weibull_modulus          = prm.get_double("Weibull modulus");
    coefficient_of_variation = prm.get_double("Coefficient of variation");
    seed                     = prm.get_integer("Random seed");
    prm.leave_subsection();
    if (mode_II_energy == 0)
      mode_II_energy = mode_I_energy;
  }

  void
  BodyParameters::declare(ParameterHandler &prm)
  {
    prm.declare_entry("Kind",
                      "elastic",
                      Selection("elastic|fracturable"),
                      "elastic: shared nodes (triangles or quads), cannot "
                      "break; fracturable: every triangle has its own nodes "
                      "and every interior edge is a cohesive interface.");
    prm.declare_entry("Density", "2700", Double(0), "Mass density [kg/m^3].");
    prm.declare_entry("Young modulus",
                      "1e9",
                      Double(0),
                      "Young's modulus E [Pa].");
    prm.declare_entry("Poisson ratio",
                      "0.25",
                      Double(-0.999, 0.4999),
                      "Poisson's ratio nu [-], plane strain.");
    prm.declare_entry("Viscosity",
                      "0",
                      Double(0),
                      "Viscous damping on the rate of deformation: viscous "
                      "Cauchy stress 2 eta D [Pa s].");
    prm.declare_entry("Gravity factor",
                      "1",
                      Double(0, 1),
                      "Gravity acting on this body, as a fraction of the "
                      "scene's gravity [-].");
    prm.declare_entry(
      "Base region factor",
      "1",
      Double(1, 1e6),
      "Makes the body a base region (Lisjak & Grasselli 2011, sec. 3.2) "
      "when > 1: density, Young's modulus and viscosity are multiplied by "
      "this factor, so the wave speeds stay and the impedance rho c grows "
      "by it, and gravity is zero in the body whatever its Gravity factor "
      "[-].");
    prm.declare_entry("Bond penalty factor",
                      "50",
                      Double(1),
                      "Fracturable bodies: penalty of the intact interfaces "
                      "as a multiple of E/h, h the size of the two elements "
                      "[-]. Larger is closer to the continuum and needs a "
                      "smaller step.");
    prm.declare_entry(
      "Vibration damping ratio",
      "0.5",
      Double(0, 1),
      "Free fragments of this body (pieces without a boundary condition: "
      "blocks, boulders): fraction of critical damping of their lowest "
      "elastic mode, estimated as pi c_s / L for a fragment of size L, by a "
      "mass-proportional dashpot on the velocity relative to the "
      "fragment's rigid-body motion (free flight, sliding and rolling are "
      "not damped; higher modes less). It stands for the dissipation of "
      "rock blocks in contact and keeps Coulomb friction on stiff penalty "
      "contacts from exciting a flutter that ratchets a block down a "
      "slope. Supported bodies are not damped [-].");
    prm.declare_entry("Initial velocity",
                      "0, 0",
                      two_doubles,
                      "Initial velocity vx, vy of the whole body [m/s].");
    FractureParameters::declare(prm);
  }

  void
  BodyParameters::parse(ParameterHandler &prm, const std::string &body_name)
  {
    name = body_name;
    kind = prm.get("Kind") == "fracturable" ? Kind::fracturable : Kind::elastic;
    material.density        = prm.get_double("Density");
    material.youngs_modulus = prm.get_double("Young modulus");
    material.poisson_ratio  = prm.get_double("Poisson ratio");
    material.viscosity      = prm.get_double("Viscosity");
    gravity_factor          = prm.get_double("Gravity factor");
    bond_penalty_factor     = prm.get_double("Bond penalty factor");
    vibration_damping_ratio = prm.get_double("Vibration damping ratio");
    base_region_factor      = prm.get_double("Base region factor");
    initial_velocity        = get_pair(prm, "Initial velocity");
    const std::string where = "subsection 'Body " + body_name + "': ";
    fracture.parse(prm);
    if (fracture.model == FractureParameters::Model::munjiza &&
        kind != Kind::fracturable)
      throw InputError(where +
                       "'Fracture/Model' = munjiza needs 'Kind' = "
                       "fracturable: only fracturable bodies have cohesive "
                       "interfaces");
    if (!(material.density > 0))
      throw InputError(where + "'Density' must be > 0 kg/m^3, got " +
                       prm.get("Density"));
    if (!(material.youngs_modulus > 0))
      throw InputError(where + "'Young modulus' must be > 0 Pa, got " +
                       prm.get("Young modulus"));
    if (base_region_factor > 1)
      {
        // The equations of motion of the base are multiplied by the
        // factor: the same waves, a larger impedance.
        material.density *= base_region_factor;
        material.youngs_modulus *= base_region_factor;
        material.viscosity *= base_region_factor;
        gravity_factor = 0;
      }
  }

  void
  BoundaryParameters::declare(ParameterHandler &prm)
  {
    prm.declare_entry("Type",
                      "free",
                      Selection("free|fixed|roller|velocity|absorbing|tied"),
                      "free: no condition; fixed: both displacement "
                      "components held; roller: the normal component held; "
                      "velocity: the components chosen below follow the "
                      "given velocity (a seismic source on a line, or a "
                      "rigid base motion); absorbing: Lysmer-Kuhlemeyer "
                      "dashpots, and with a ground motion the incident wave "
                      "of a compliant base; tied: the nodes of all bodies at "
                      "a point of this line move as one (bodies glued "
                      "along the line, e.g. a slope on its base region).");
    prm.declare_entry("Velocity x",
                      "0",
                      dealii::Patterns::Anything(),
                      "Type velocity: vx as an expression of t, x, y "
                      "(muparser syntax, constants pi) [m/s].");
    prm.declare_entry("Velocity y",
                      "0",
                      dealii::Patterns::Anything(),
                      "Type velocity: vy as an expression of t, x, y [m/s].");
    prm.declare_entry("Constrain x",
                      "true",
                      Bool(),
                      "Type velocity: whether vx is prescribed.");
    prm.declare_entry("Constrain y",
                      "true",
                      Bool(),
                      "Type velocity: whether vy is prescribed.");
    prm.declare_entry("Static reactions",
                      "true",
                      Bool(),
                      "Type absorbing: the boundary carries the static load "
                      "of the model (Itasca's quiet boundaries): while the "
                      "initial state settles (static solve, dynamic "
                      "relaxation) its nodes are held along the boundary "
                      "normal; then the holds are released and their "
                      "reaction forces stay on as constant loads, beside "
                      "the dashpots. false: dashpots only (a gravity-loaded "
                      "model then sinks through its absorbing bottom "
                      "unless a base region or a constraint holds it).");
    // Ground motion x, y: for Type velocity the prescribed velocity
    // component (in place of Velocity x, y); for Type absorbing the
    // particle velocity of the incident wave.
    declare_ground_motion(prm);
  }

  void
  BoundaryParameters::parse(ParameterHandler  &prm,
                            const std::string &boundary_name)
  {
    name                = boundary_name;
    const std::string t = prm.get("Type");
    type                = t == "fixed"     ? Type::fixed :
                          t == "roller"    ? Type::roller :
                          t == "velocity"  ? Type::velocity :
                          t == "absorbing" ? Type::absorbing :
                          t == "tied"      ? Type::tied :
                                             Type::free;
    velocity_x          = prm.get("Velocity x");
    velocity_y          = prm.get("Velocity y");
    constrain_x         = prm.get_bool("Constrain x");
    constrain_y         = prm.get_bool("Constrain y");
    static_reactions    = prm.get_bool("Static reactions");
    parse_ground_motion(prm, ground_motion);
    const std::string where = "subsection 'Boundary " + boundary_name + "': ";
    for (unsigned int d = 0; d < 2; ++d)
      if (ground_motion[d].given && type != Type::velocity &&
          type != Type::absorbing)
        throw InputError(where + "a 'Ground motion' is given, but Type is " +
                         t +
                         ": expected Type velocity (prescribed motion) "
                         "or absorbing (incident wave)");
    if (type == Type::velocity)
      for (unsigned int d = 0; d < 2; ++d)
        if (ground_motion[d].given && !(d == 0 ? constrain_x : constrain_y))
          throw InputError(where + "'Ground motion " + "xy"[d] +
                           "' is given but 'Constrain " + "xy"[d] +
                           "' is false: expected it true to prescribe that "
                           "component");
  }

  void
  SeismicSourceParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Seismic source");
    prm.declare_entry("Points",
                      "",
                      point_list,
                      "Reference points x, y [m], separated by ';', whose "
                      "nearest nodes get the velocity of the ground motion "
                      "below (empty: no source).");
    prm.declare_entry("Body",
                      "",
                      dealii::Patterns::Anything(),
                      "If not empty, the nearest node is sought in this body "
                      "only.");
    declare_ground_motion(prm);
    prm.leave_subsection();
  }

  void
  SeismicSourceParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Seismic source");
    points = get_points(prm, "Points");
    body   = prm.get("Body");
    parse_ground_motion(prm, ground_motion);
    prm.leave_subsection();
    if (!points.empty() && !ground_motion[0].given && !ground_motion[1].given)
      throw InputError("subsection 'Seismic source': 'Points' are given but "
                       "neither 'Ground motion x' nor 'Ground motion y' has "
                       "a Type other than none");
  }

  void
  ProbeParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Probes");
    prm.declare_entry("Names",
                      "",
                      dealii::Patterns::Anything(),
                      "Comma-separated probe names (CSV column prefixes).");
    prm.declare_entry("Points",
                      "",
                      point_list,
                      "Reference points x, y [m] of the probes, separated by "
                      "';', one per name; each probe follows the nearest "
                      "node. Velocity [m/s] and acceleration [m/s^2] go to "
                      "probes.csv at the CSV interval.");
    prm.leave_subsection();
  }

  void
  ProbeParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Probes");
    names  = get_names(prm, "Names");
    points = get_points(prm, "Points");
    prm.leave_subsection();
    if (names.size() != points.size())
      throw InputError("subsection 'Probes': " + std::to_string(names.size()) +
                       " names but " + std::to_string(points.size()) +
                       " points: expected one point 'x, y' per name");
  }

  void
  InitialStateParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Initial state");
    prm.declare_entry("Static solve",
                      "true",
                      Bool(),
                      "Start elastic bodies from the static equilibrium "
                      "under gravity (implicit solve, AMG-preconditioned "
                      "CG, Newton on the finite-strain residual).");
    prm.declare_entry("Dynamic relaxation",
                      "false",
                      Bool(),
                      "Then settle all bodies by damped dynamic relaxation "
                      "(local non-viscous damping) before time zero.");
    prm.declare_entry(
      "Relaxation method",
      "kinetic",
      Selection("kinetic|local"),
      "kinetic: kinetic damping (all velocities set to zero at each peak "
      "of the total kinetic energy) with local damping of coefficient "
      "'Relaxation damping' beside it; local: local non-viscous damping "
      "alone (use 'Relaxation damping' = 0.8 then). On the planar slide "
      "kinetic settles to 1e-5 in about 90,000 steps, local took more than "
      "800,000 (doc/performance.md).");
    prm.declare_entry("Relaxation damping",
                      "0.3",
                      Double(0, 0.99),
                      "Local damping coefficient of dynamic relaxation "
                      "(Cundall: each node's unbalanced force reduced by "
                      "this fraction of itself against its velocity) [-].");
    prm.declare_entry("Relaxation tolerance",
                      "1e-5",
                      Double(0),
                      "Relaxation stops when the largest unbalanced nodal "
                      "force is below this fraction of the largest nodal "
                      "weight [-].");
    prm.declare_entry("Maximum relaxation steps",
                      "200000",
                      Integer(0),
                      "Upper bound on relaxation steps [-].");
    prm.declare_entry(
      "Solver tolerance",
      "1e-8",
      Double(0),
      "Newton iterations of the static solve stop when the unbalanced "
      "nodal forces sum to this fraction of the body's weight [-].");
    prm.leave_subsection();
  }

  void
  InitialStateParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Initial state");
    static_solve         = prm.get_bool("Static solve");
    dynamic_relaxation   = prm.get_bool("Dynamic relaxation");
    relaxation_method    = prm.get("Relaxation method");
    relaxation_damping   = prm.get_double("Relaxation damping");
    relaxation_tolerance = prm.get_double("Relaxation tolerance");
    max_relaxation_steps = prm.get_integer("Maximum relaxation steps");
    solver_tolerance     = prm.get_double("Solver tolerance");
    prm.leave_subsection();
  }

  void
  OutputParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Output");
    prm.declare_entry("Write VTU",
                      "true",
                      Bool(),
                      "Write VTU/PVTU/PVD snapshots for ParaView.");
    prm.declare_entry("VTU interval",
                      "0.1",
                      Double(0),
                      "Simulated time between snapshots [s]; 0 writes only "
                      "the first and the last.");
    prm.declare_entry("CSV interval",
                      "0.01",
                      Double(0),
                      "Simulated time between rows of the energy CSV [s]; "
                      "0 writes every step.");
    prm.declare_entry("Progress",
                      "true",
                      Bool(),
                      "Print a progress line (simulated time, steps/s, ETA).");
    prm.declare_entry("Overwrite",
                      "false",
                      Bool(),
                      "Write into <Output directory>/<Name>/ even if it "
                      "holds files of an earlier run; if false, such a run "
                      "refuses to start (fdem --overwrite sets this).");
    prm.declare_entry("Test output",
                      "",
                      dealii::Patterns::Anything(),
                      "If not empty, the run writes deterministic summary "
                      "scalars (no timings) to this file, for the test "
                      "suite.");
    prm.leave_subsection();
  }

  void
  OutputParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Output");
    write_vtu    = prm.get_bool("Write VTU");
    vtu_interval = prm.get_double("VTU interval");
    csv_interval = prm.get_double("CSV interval");
    progress     = prm.get_bool("Progress");
    overwrite    = prm.get_bool("Overwrite");
    test_output  = prm.get("Test output");
    prm.leave_subsection();
  }

  void
  CheckpointParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Checkpoint");
    prm.declare_entry("Wall time interval",
                      "10",
                      Double(0),
                      "Wall-clock time between checkpoints [min]: the whole "
                      "state goes to <Output directory>/<Name>/checkpoint.h5 "
                      "(HDF5, replaced atomically), from which "
                      "'fdem --restart' continues the run; 0: off.");
    prm.declare_entry("Step interval",
                      "0",
                      Integer(0),
                      "Time steps between checkpoints [-]; 0: off. A run "
                      "stopped by 'Time/Maximum number of steps' before its "
                      "end time always writes one.");
    prm.declare_entry("On signal",
                      "true",
                      Bool(),
                      "On SIGINT (Ctrl-C) or SIGTERM, finish the step, write "
                      "a checkpoint and stop with exit code 4; a second "
                      "signal stops at once. If false, a signal stops the "
                      "run at once without a checkpoint.");
    prm.leave_subsection();
  }

  void
  CheckpointParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Checkpoint");
    wall_time_interval = prm.get_double("Wall time interval");
    step_interval      = prm.get_integer("Step interval");
    on_signal          = prm.get_bool("On signal");
    prm.leave_subsection();
  }

  void
  ClassicalMethodsParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Classical methods");
    prm.declare_entry("Slope height",
                      "30",
                      Double(0),
                      "Height H of the cut for the limit equilibrium, "
                      "pseudo-static and Newmark analyses [m].");
    prm.declare_entry("Face angle",
                      "45",
                      Double(0, 90),
                      "Dip of the slope face psi_f [deg].");
    prm.declare_entry("Joint angle",
                      "25",
                      Double(0, 90),
                      "Dip of the sliding joint psi_p, daylighting at the "
                      "toe [deg].");
    prm.declare_entry("Tension crack depth",
                      "0",
                      Double(0),
                      "Depth z of a dry tension crack in the crest [m].");
    prm.declare_entry("Seismic coefficient",
                      "0.2",
                      Double(-10, 10),
                      "Horizontal seismic coefficient k_h of the "
                      "pseudo-static analysis, load out of the face [-].");
    prm.declare_entry("Joint",
                      "",
                      dealii::Patterns::Anything(),
                      "Joint whose friction angles, peak displacement and "
                      "cohesion the classical methods use; empty: the first "
                      "joint.");
    prm.declare_entry("Block",
                      "block",
                      dealii::Patterns::Anything(),
                      "Body of the sliding block: its mesh area must match "
                      "the limit-equilibrium block within 1 %; empty: no "
                      "check.");
    prm.declare_entry("Newmark record",
                      "input",
                      dealii::Patterns::Anything(),
                      "Horizontal acceleration of the Newmark analysis: "
                      "'input' (the derivative of the x ground motion of the "
                      "seismic source or of the velocity boundary that has "
                      "one) or the name of a probe, whose x acceleration is "
                      "the derivative of its velocity in the probes.csv of "
                      "an earlier run of the scene.");
    prm.declare_entry("Newmark record cutoff",
                      "10",
                      Double(0),
                      "For a probe record: corner frequency of the "
                      "zero-phase low-pass filter (2nd-order Butterworth, "
                      "run forward and backward) applied to its "
                      "acceleration, which carries the contact chatter of "
                      "the FEM/DEM run; 0: no filter [Hz].");
    prm.leave_subsection();
  }

  void
  ClassicalMethodsParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Classical methods");
    slope_height        = prm.get_double("Slope height");
    face_angle          = prm.get_double("Face angle");
    joint_angle         = prm.get_double("Joint angle");
    tension_crack_depth = prm.get_double("Tension crack depth");
    seismic_coefficient = prm.get_double("Seismic coefficient");
    joint               = prm.get("Joint");
    block               = prm.get("Block");
    record              = prm.get("Newmark record");
    record_cutoff       = prm.get_double("Newmark record cutoff");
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
        ParameterHandler lists;
        declare_lists(lists);
        {
          std::istringstream in(text);
          lists.parse_input(in, name, "", true);
        }
        lists.enter_subsection("Bodies");
        const auto body_names = get_names(lists, "Names");
        lists.leave_subsection();
        lists.enter_subsection("Boundaries");
        const auto boundary_names = get_names(lists, "Names");
        lists.leave_subsection();
        const auto contact_names = ContactParameters::read_lists(lists);
        if (body_names.empty())
          throw InputError("entry 'Bodies/Names' is empty: expected the "
                           "comma-separated names of the bodies (Gmsh "
                           "physical surfaces)");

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
