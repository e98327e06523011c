#ifndef fdem_scene_parameters_h
#define fdem_scene_parameters_h

#include <fdem/scene/contact_parameters.h>

#include <array>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace fdem
{
  // An error in what the user gave us (scene file, mesh, record): the run
  // stops before any work with this message.
  class InputError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  // Each struct below is one subsection of a scene file, declared and parsed
  // in one place (deal.II step-44's pattern).

  struct SceneParameters
  {
    std::string           name;
    std::string           mesh_file;
    std::string           output_directory;
    std::array<double, 2> gravity;
    static void
    declare(dealii::ParameterHandler &prm);
    void
    parse(dealii::ParameterHandler &prm);
  };

  struct TimeParameters
  {
    double        end_time;
    double        time_step;
    double        safety_factor;
    unsigned long max_steps;
    static void
    declare(dealii::ParameterHandler &prm);
    void
    parse(dealii::ParameterHandler &prm);
  };

  // Isotropic (hyper)elastic rock with optional viscosity.
  struct MaterialParameters
  {
    double density;
    double youngs_modulus;
    double poisson_ratio;
    double viscosity;
    double
    lame_lambda() const;
    double
    lame_mu() const;
    // P-wave speed of the plane-strain continuum sqrt((lambda+2mu)/rho).
    double
    p_wave_speed() const;
    double
    s_wave_speed() const;
  };

  struct BodyParameters
  {
    enum class Kind
    {
      elastic,
      fracturable
    };
    std::string           name;
    Kind                  kind;
    MaterialParameters    material;
    double                gravity_factor;
    double                bond_penalty_factor;
    std::array<double, 2> initial_velocity;
    static void
    declare(dealii::ParameterHandler &prm);
    void
    parse(dealii::ParameterHandler &prm, const std::string &name);
  };

  struct BoundaryParameters
  {
    enum class Type
    {
      free,
      fixed,
      roller,
      velocity
    };
    std::string name;
    Type        type;
    std::string velocity_x;
    std::string velocity_y;
    bool        constrain_x;
    bool        constrain_y;
    static void
    declare(dealii::ParameterHandler &prm);
    void
    parse(dealii::ParameterHandler &prm, const std::string &name);
  };

  struct InitialStateParameters
  {
    bool          static_solve;
    bool          dynamic_relaxation;
    double        relaxation_damping;
    double        relaxation_tolerance;
    unsigned long max_relaxation_steps;
    double        solver_tolerance;
    static void
    declare(dealii::ParameterHandler &prm);
    void
    parse(dealii::ParameterHandler &prm);
  };

  struct OutputParameters
  {
    bool        write_vtu;
    double      vtu_interval;
    double      csv_interval;
    bool        progress;
    std::string test_output;
    static void
    declare(dealii::ParameterHandler &prm);
    void
    parse(dealii::ParameterHandler &prm);
  };

  // Everything a scene file says.
  struct Parameters
  {
    std::string file;     // the scene file, or "<string>"
    std::string base_dir; // relative paths in the scene are resolved here

    SceneParameters                 scene;
    TimeParameters                  time;
    std::vector<BodyParameters>     bodies;
    std::vector<BoundaryParameters> boundaries;
    InitialStateParameters          initial_state;
    OutputParameters                output;
    ContactParameters               contact;

    // Reads a scene file; throws InputError naming the file, the entry and
    // what was expected.
    static Parameters
    from_file(const std::string &file);
    static Parameters
    from_string(const std::string &text,
                const std::string &base_dir,
                const std::string &name = "<string>");

    // Prints every entry with its unit and help text.
    static void
    print_all(std::ostream &out);

    // A path from the scene file, resolved against base_dir.
    std::string
    resolve(const std::string &path) const;

    const BodyParameters *
    find_body(const std::string &name) const;
  };
} // namespace fdem

#endif
