// The subsections of a body and of a boundary: material, fracture,
// 'Body <name>', 'Boundary <name>'.
#include <fdem/scene/parameters.h>

#include "parameter_entries.h"

#include <cmath>
#include <string>

namespace fdem
{
  namespace
  {
    // The choices of the selection entries of this file (one table each:
    // parameter_entries.h, selection_of and get_choice).
    constexpr Choice<FractureParameters::Model> fracture_models[] = {
      {"unbreakable", FractureParameters::Model::unbreakable},
      {"munjiza", FractureParameters::Model::munjiza}};
    constexpr Choice<FractureParameters::Scatter> strength_scatters[] = {
      {"none", FractureParameters::Scatter::none},
      {"weibull", FractureParameters::Scatter::weibull},
      {"normal", FractureParameters::Scatter::normal}};
    constexpr Choice<BodyParameters::Kind> body_kinds[] = {
      {"elastic", BodyParameters::Kind::elastic},
      {"fracturable", BodyParameters::Kind::fracturable}};
    constexpr Choice<BoundaryParameters::Type> boundary_types[] = {
      {"free", BoundaryParameters::Type::free},
      {"fixed", BoundaryParameters::Type::fixed},
      {"roller", BoundaryParameters::Type::roller},
      {"velocity", BoundaryParameters::Type::velocity},
      {"absorbing", BoundaryParameters::Type::absorbing},
      {"tied", BoundaryParameters::Type::tied}};
  } // namespace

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
                      selection_of(fracture_models),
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
                      selection_of(strength_scatters),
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
    model                    = get_choice(prm, "Model", fracture_models);
    tensile_strength         = prm.get_double("Tensile strength");
    cohesion                 = prm.get_double("Cohesion");
    friction_angle           = prm.get_double("Friction angle");
    mode_I_energy            = prm.get_double("Mode I fracture energy");
    mode_II_energy           = prm.get_double("Mode II fracture energy");
    tangential_penalty_ratio = prm.get_double("Tangential penalty ratio");
    scatter         = get_choice(prm, "Strength scatter", strength_scatters);
    weibull_modulus = prm.get_double("Weibull modulus");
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
                      selection_of(body_kinds),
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
    name                    = body_name;
    kind                    = get_choice(prm, "Kind", body_kinds);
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
                      selection_of(boundary_types),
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
    name             = boundary_name;
    type             = get_choice(prm, "Type", boundary_types);
    velocity_x       = prm.get("Velocity x");
    velocity_y       = prm.get("Velocity y");
    constrain_x      = prm.get_bool("Constrain x");
    constrain_y      = prm.get_bool("Constrain y");
    static_reactions = prm.get_bool("Static reactions");
    parse_ground_motion(prm, ground_motion);
    const std::string where = "subsection 'Boundary " + boundary_name + "': ";
    for (unsigned int d = 0; d < 2; ++d)
      if (ground_motion[d].given && type != Type::velocity &&
          type != Type::absorbing)
        throw InputError(where + "a 'Ground motion' is given, but Type is " +
                         prm.get("Type") +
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
} // namespace fdem
