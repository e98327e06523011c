#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <fdem/scene/contact_parameters.h>
#include <fdem/scene/parameters.h>

#include <cmath>

namespace fdem
{
  using dealii::ParameterHandler;
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;
  using dealii::Patterns::List;
  using dealii::Patterns::Selection;

  namespace
  {
    std::vector<std::string>
    names_of(ParameterHandler &prm, const std::string &entry)
    {
      return split_names(prm.get(entry));
    }

    void
    declare_names(ParameterHandler  &prm,
                  const std::string &section,
                  const std::string &help)
    {
      prm.enter_subsection(section);
      prm.declare_entry("Names", "", dealii::Patterns::Anything(), help);
      prm.leave_subsection();
    }
  } // namespace

  void
  ContactLawParameters::declare(ParameterHandler &prm)
  {
    prm.declare_entry("Penalty factor",
                      "1",
                      Double(1e-6, 1e4),
                      "Normal penalty p of the Munjiza-Andrews potential as "
                      "a multiple of the larger Young's modulus of the two "
                      "bodies [-]. The contact pressure is p times the "
                      "potential (3 times the smallest barycentric "
                      "coordinate), about 3 p d / h for an overlap d into "
                      "a triangle of altitude h.");
    prm.declare_entry("Friction angle",
                      "30",
                      Double(0, 89),
                      "Coulomb friction angle phi [deg]: the tangential "
                      "force is capped by tan(phi) times the normal force.");
    prm.declare_entry(
      "Restitution coefficient",
      "0.5",
      Double(0, 1),
      "Normal restitution e of an impact of the bodies: the rebound rate "
      "of two fragments (or a fragment and a supported body or wall), "
      "measured on their rigid-body motion at the contact, over their "
      "approach rate, in each approach and rebound; 1 is elastic. It holds "
      "whatever the penalty and the mesh (the part of the impact energy "
      "the bodies' elasticity gives back is braked in their rigid motion), "
      "and it damps the bounce of a body resting on a contact by e per "
      "cycle. Rock on rock 0.3-0.6 is usual in rock fall practice [-].");
    prm.declare_entry(
      "Tangential damping ratio",
      "1",
      Double(0, 1),
      "Fraction of critical damping of the tangential rigid-body motion of "
      "a fragment on its contact's stick springs (a dashpot within the "
      "Coulomb or joint cap: it damps stick vibration and adds nothing to "
      "sliding friction). Without it an elastic block shaken on a base "
      "slides farther than a rigid one and creeps afterwards [-].");
    prm.declare_entry("Unloading exponent",
                      "1",
                      Double(1, 100),
                      "Exponent B of the unloading branch sigma = A a^B, "
                      "A = p a_max^(1-B), of the impact law of Lisjak & "
                      "Grasselli (2010) on the contact spring alone (the "
                      "paper's law, for comparison); 1 is elastic. Its "
                      "restitution sqrt(2/(B+1)) holds only where the "
                      "contact is much softer than the bodies; it adds to "
                      "the dissipation of 'Restitution coefficient' [-].");
    prm.declare_entry("Tangential penalty ratio",
                      "1",
                      Double(1e-3, 1e3),
                      "Stiffness of the elastic tangential (stick) spring as "
                      "a multiple of the normal stiffness the contact "
                      "triangle gives, 3 p L / h [-].");
  }

  void
  ContactLawParameters::parse(ParameterHandler &prm, const std::string &)
  {
    penalty_factor           = prm.get_double("Penalty factor");
    friction_angle           = prm.get_double("Friction angle");
    unloading_exponent       = prm.get_double("Unloading exponent");
    tangential_ratio         = prm.get_double("Tangential penalty ratio");
    restitution              = prm.get_double("Restitution coefficient");
    tangential_damping_ratio = prm.get_double("Tangential damping ratio");
  }

  void
  RigidWallParameters::declare(ParameterHandler &prm)
  {
    prm.declare_entry("Points",
                      "",
                      List(List(Double(), 2, 2, ","),
                           0,
                           dealii::Patterns::List::max_int_value,
                           ";"),
                      "Polyline x0, y0; x1, y1; ... of the wall's surface "
                      "[m]. Empty: the Gmsh physical line of the wall's "
                      "name.");
    prm.declare_entry("Solid side",
                      "right",
                      Selection("right|left"),
                      "Side of the polyline (walking from its first point "
                      "to its last, or along the Gmsh line's direction) "
                      "where the rigid solid is; bodies stay on the other "
                      "side.");
    prm.declare_entry("Young modulus",
                      "0",
                      Double(0),
                      "Young's modulus of the wall for the contact penalty "
                      "[Pa]; 0 takes the body's.");
  }

  void
  RigidWallParameters::parse(ParameterHandler &prm, const std::string &n)
  {
    name = n;
    points.clear();
    for (const auto &p :
         dealii::Utilities::split_string_list(prm.get("Points"), ';'))
      {
        const auto v = dealii::Utilities::string_to_double(
          dealii::Utilities::split_string_list(p, ','));
        points.push_back({{v[0], v[1]}});
      }
    if (points.size() == 1)
      throw InputError("subsection 'Rigid wall " + n +
                       "': entry 'Points' has one point; expected at least "
                       "two (x0, y0; x1, y1; ...) or none");
    solid_on_right = prm.get("Solid side") == "right";
    youngs_modulus = prm.get_double("Young modulus");
  }

  void
  JointParameters::declare(ParameterHandler &prm)
  {
    prm.declare_entry("Line",
                      "",
                      dealii::Patterns::Anything(),
                      "Gmsh physical line along the joint; the bodies on "
                      "its two sides must be separate physical surfaces "
                      "(split a body along the joint). Empty: the joint is "
                      "the whole interface between the two 'Bodies'.");
    prm.declare_entry("Bodies",
                      "",
                      List(dealii::Patterns::Anything(), 0, 2),
                      "The two bodies on the joint's sides; empty: those "
                      "with edges on the 'Line'.");
    prm.declare_entry("Peak friction angle",
                      "35",
                      Double(0, 89),
                      "phi_p [deg]: peak strength tau_p = c + sigma_n "
                      "tan(phi_p).");
    prm.declare_entry("Residual friction angle",
                      "25",
                      Double(0, 89),
                      "phi_r [deg]: residual strength tau_r = sigma_n "
                      "tan(phi_r).");
    prm.declare_entry("Peak displacement",
                      "1e-3",
                      Double(1e-12),
                      "u_p [m]: the strength stays tau_p up to this shear "
                      "displacement, then decays as tau_r + (tau_p - "
                      "tau_r) u_p / u.");
    prm.declare_entry("Tangential penalty",
                      "1e12",
                      Double(0),
                      "p_t [Pa/m]: slope of the elastic branch tau = p_t u.");
    prm.declare_entry("Cohesion",
                      "0",
                      Double(0),
                      "c [Pa] added to the peak strength; lost on the "
                      "decaying branch.");
    prm.declare_entry("Tensile strength",
                      "0",
                      Double(0),
                      "f_t [Pa]: a joint given by a 'Line' whose two sides "
                      "share their vertices is bonded at every vertex "
                      "against opening, with the stiffness p_t, until the "
                      "tensile stress of a bond reaches f_t; the bond then "
                      "breaks for good. 0: no bonds.");
  }

  void
  JointParameters::parse(ParameterHandler &prm, const std::string &n)
  {
    name                    = n;
    line                    = prm.get("Line");
    bodies                  = names_of(prm, "Bodies");
    peak_friction_angle     = prm.get_double("Peak friction angle");
    residual_friction_angle = prm.get_double("Residual friction angle");
    peak_displacement       = prm.get_double("Peak displacement");
    tangential_penalty      = prm.get_double("Tangential penalty");
    cohesion                = prm.get_double("Cohesion");
    tensile_strength        = prm.get_double("Tensile strength");
    const std::string where = "subsection 'Joint " + n + "': ";
    if (line.empty() && bodies.size() != 2)
      throw InputError(where + "give a 'Line' (Gmsh physical line) or two "
                               "'Bodies'");
    if (residual_friction_angle > peak_friction_angle)
      throw InputError(where + "'Residual friction angle' is above the "
                               "'Peak friction angle'");
    if (!(tangential_penalty > 0))
      throw InputError(where + "'Tangential penalty' must be > 0 Pa/m");
  }

  void
  ContactParameters::declare_lists(ParameterHandler &prm)
  {
    declare_names(prm,
                  "Contact pairs",
                  "Comma-separated pairs <a>:<b> of bodies or rigid walls "
                  "whose contact law differs from 'Contact'; each has a "
                  "subsection 'Contact pair <a>:<b>'.");
    declare_names(prm,
                  "Rigid walls",
                  "Comma-separated names of rigid obstacles (no degrees "
                  "of freedom); each has a subsection 'Rigid wall "
                  "<name>'.");
    declare_names(prm,
                  "Joints",
                  "Comma-separated names of rock joints; each has a "
                  "subsection 'Joint <name>'.");
  }

  ContactParameters::Names
  ContactParameters::read_lists(ParameterHandler &prm)
  {
    Names n;
    prm.enter_subsection("Contact pairs");
    n.pairs = names_of(prm, "Names");
    prm.leave_subsection();
    prm.enter_subsection("Rigid walls");
    n.walls = names_of(prm, "Names");
    prm.leave_subsection();
    prm.enter_subsection("Joints");
    n.joints = names_of(prm, "Names");
    prm.leave_subsection();
    return n;
  }

  void
  ContactParameters::declare(ParameterHandler &prm, const Names &names)
  {
    prm.enter_subsection("Contact");
    prm.declare_entry("Enabled",
                      "true",
                      Bool(),
                      "Contact between bodies and with rigid walls "
                      "(Munjiza-Andrews potential, friction, impact law).");
    prm.declare_entry("Buffer",
                      "0",
                      Double(0),
                      "Verlet skin of the contact search [m]: pairs closer "
                      "than this are candidates, and the list is rebuilt "
                      "when a node has moved more than half of it. 0: a "
                      "quarter of the mean surface edge.");
    ContactLawParameters::declare(prm);
    prm.leave_subsection();
    for (const auto &p : names.pairs)
      {
        prm.enter_subsection("Contact pair " + p);
        ContactLawParameters::declare(prm);
        prm.leave_subsection();
      }
    for (const auto &w : names.walls)
      {
        prm.enter_subsection("Rigid wall " + w);
        RigidWallParameters::declare(prm);
        prm.leave_subsection();
      }
    for (const auto &j : names.joints)
      {
        prm.enter_subsection("Joint " + j);
        JointParameters::declare(prm);
        prm.leave_subsection();
      }
  }

  void
  ContactParameters::parse(ParameterHandler &prm, const Names &names)
  {
    prm.enter_subsection("Contact");
    enabled = prm.get_bool("Enabled");
    buffer  = prm.get_double("Buffer");
    defaults.parse(prm, "Contact");
    prm.leave_subsection();
    pairs.clear();
    for (const auto &p : names.pairs)
      {
        const auto colon = p.find(':');
        if (colon == std::string::npos || colon == 0 || colon + 1 == p.size())
          throw InputError("entry 'Contact pairs/Names': '" + p +
                           "' is not of the form <a>:<b>");
        prm.enter_subsection("Contact pair " + p);
        Pair pair;
        pair.first  = p.substr(0, colon);
        pair.second = p.substr(colon + 1);
        pair.law.parse(prm, "Contact pair " + p);
        pairs.push_back(pair);
        prm.leave_subsection();
      }
    walls.clear();
    for (const auto &w : names.walls)
      {
        prm.enter_subsection("Rigid wall " + w);
        walls.emplace_back();
        walls.back().parse(prm, w);
        prm.leave_subsection();
      }
    joints.clear();
    for (const auto &j : names.joints)
      {
        prm.enter_subsection("Joint " + j);
        joints.emplace_back();
        joints.back().parse(prm, j);
        prm.leave_subsection();
      }
  }

  const ContactLawParameters &
  ContactParameters::law(const std::string &a, const std::string &b) const
  {
    for (const auto &p : pairs)
      if ((p.first == a && p.second == b) || (p.first == b && p.second == a))
        return p.law;
    return defaults;
  }
} // namespace fdem
