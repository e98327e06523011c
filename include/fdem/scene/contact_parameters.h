#ifndef fdem_scene_contact_parameters_h
#define fdem_scene_contact_parameters_h

#include <array>
#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace fdem
{
  // The contact law between two bodies (or a body and a rigid wall):
  // normal penalty of the Munjiza-Andrews potential, Coulomb friction with a
  // tangential penalty, the restitution coefficient of the bodies' rebound
  // and the damping of their tangential motion on the contact (in their
  // rigid-body motion, RigidBodyContactDamping), and the unloading exponent
  // B of the dissipative impact law of Lisjak & Grasselli (2010) on the
  // contact spring.
  struct ContactLawParameters
  {
    double penalty_factor;
    double friction_angle; // [deg]
    double unloading_exponent;
    double tangential_ratio;
    double restitution;
    double tangential_damping_ratio;
    static void
    declare(dealii::ParameterHandler &prm);
    void
    parse(dealii::ParameterHandler &prm, const std::string &where);
  };

  // A rigid obstacle with no degrees of freedom: a polyline given by its
  // points, or a Gmsh physical line of the same name.
  struct RigidWallParameters
  {
    std::string                        name;
    std::vector<std::array<double, 2>> points;
    bool                               solid_on_right;
    double                             youngs_modulus;
    static void
    declare(dealii::ParameterHandler &prm);
    void
    parse(dealii::ParameterHandler &prm, const std::string &name);
  };

  // A rock joint (Lisjak & Grasselli 2011, section 3.3; Mahabadi &
  // Grasselli 2010): the line between two bodies along which the joint
  // shear law replaces Coulomb friction.
  struct JointParameters
  {
    std::string              name;
    std::string              line;
    std::vector<std::string> bodies;
    double                   peak_friction_angle;     // [deg]
    double                   residual_friction_angle; // [deg]
    double                   peak_displacement;       // [m]
    double                   tangential_penalty;      // [Pa/m]
    double                   cohesion;                // [Pa]
    double                   tensile_strength;        // [Pa]
    static void
    declare(dealii::ParameterHandler &prm);
    void
    parse(dealii::ParameterHandler &prm, const std::string &name);
  };

  // Subsections 'Contact', 'Contact pairs' with 'Contact pair <a>:<b>',
  // 'Rigid walls' with 'Rigid wall <name>', 'Joints' with 'Joint <name>'.
  struct ContactParameters
  {
    bool                 enabled;
    double               buffer;
    ContactLawParameters defaults;

    struct Pair
    {
      std::string          first, second;
      ContactLawParameters law;
    };
    std::vector<Pair>                pairs;
    std::vector<RigidWallParameters> walls;
    std::vector<JointParameters>     joints;

    // The lists of names that decide which subsections exist.
    struct Names
    {
      std::vector<std::string> pairs, walls, joints;
    };
    static void
    declare_lists(dealii::ParameterHandler &prm);
    static Names
    read_lists(dealii::ParameterHandler &prm);
    static void
    declare(dealii::ParameterHandler &prm, const Names &names);
    void
    parse(dealii::ParameterHandler &prm, const Names &names);

    // The law between two bodies or walls, by name: a 'Contact pair' in
    // either order, else the defaults.
    const ContactLawParameters &
    law(const std::string &a, const std::string &b) const;
  };
} // namespace fdem

#endif
