#ifndef fdem_scene_parameters_h
#define fdem_scene_parameters_h

#include <fdem/base/errors.h>
#include <fdem/scene/contact_parameters.h>
#include <fdem/scene/time_history.h>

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
  // The non-empty names of a comma-separated list entry ("a, b, c").
  std::vector<std::string>
  split_names(const std::string &list);

  // Each struct below is one subsection of a scene file, declared and parsed
  // in one place (deal.II step-44's pattern).

  struct SceneParameters
  {
    std::string           name;
    std::string           mesh_file;
    std::string           output_directory;
    unsigned long         max_elements;
    std::array<double, 2> gravity;
    static void
    declare(dealii::ParameterHandler &prm);
    void
    parse(dealii::ParameterHandler &prm);
  };

  struct TimeParameters
  {
    double end_time;
    double time_step;
    double safety_factor;
    // Selective mass scaling of the run: the stable step to reach [s]
    // (0: off), and the largest inertia it may add to a body, as a
    // fraction of the body's mass.
    double        mass_scaling_step;
    double        mass_scaling_limit;
    unsigned long max_steps;
    // Blow-up checks of the run loop (see doc/robustness.md).
    unsigned int check_interval;
    double       energy_tolerance;
    double       overlap_limit;
    // Run-out end: stop once the kinetic energy is below this fraction of
    // its peak, after the earliest stop time (0: off).
    double stop_kinetic_fraction;
    double earliest_stop;
    double stop_joint_slip; // [m], 0: off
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

  // Cohesive fracture of a fracturable body's interior edges (Munjiza's
  // combined single and smeared crack model, Munjiza, Andrews & White
  // 1999): subsection 'Fracture' of 'Body <name>'. See doc/fracture.md.
  struct FractureParameters
  {
    enum class Model
    {
      unbreakable, // intact penalty bonds of infinite strength
      munjiza      // Mohr-Coulomb with tension cut-off, softening to zero
    };
    enum class Scatter
    {
      none,
      weibull,
      normal
    };
    Model        model;
    double       tensile_strength;         // f_t [Pa]
    double       cohesion;                 // c [Pa]
    double       friction_angle;           // phi [deg]
    double       mode_I_energy;            // G_f [J/m^2]
    double       mode_II_energy;           // G_II [J/m^2]
    double       tangential_penalty_ratio; // p_t / p_n [-]
    Scatter      scatter;
    double       weibull_modulus;          // m [-]
    double       coefficient_of_variation; // [-]
    unsigned int seed;
    static void
    declare(dealii::ParameterHandler &prm);
    void
    parse(dealii::ParameterHandler &prm);
  };

  struct BodyParameters
  {
    enum class Kind
    {
      elastic,
      fracturable
    };
    std::string        name;
    Kind               kind;
    MaterialParameters material;
    double             gravity_factor;
    // Base region (Lisjak & Grasselli 2011, sec. 3.2): density, E and
    // viscosity are multiplied by this factor (material holds the scaled
    // values, so wave speeds stay and the impedance rho c grows by it) and
    // gravity is zero (gravity_factor is set to 0).
    double base_region_factor;
    double bond_penalty_factor;
    // Fraction of critical damping of the lowest elastic mode of a free
    // fragment of this body (FragmentVibrationDamping).
    double                vibration_damping_ratio;
    std::array<double, 2> initial_velocity;
    FractureParameters    fracture;
    static void
    declare(dealii::ParameterHandler &prm);
    void
    parse(dealii::ParameterHandler &prm, const std::string &name);
  };

  // A seismic time history as the user writes it (one subsection): the
  // fields of TimeHistorySpec, or Type none for no history.
  struct TimeHistoryParameters
  {
    bool            given = false;
    TimeHistorySpec spec;
    static void
    declare(dealii::ParameterHandler &prm);
    void
    parse(dealii::ParameterHandler &prm);
  };

  struct BoundaryParameters
  {
    enum class Type
    {
      free,
      fixed,
      roller,
      velocity,
      absorbing,
      tied
    };
    std::string name;
    Type        type;
    std::string velocity_x;
    std::string velocity_y;
    bool        constrain_x;
    bool        constrain_y;
    // Type absorbing: held during the initial state, then its reactions
    // applied as constant loads.
    bool static_reactions = true;
    // Subsections 'Ground motion x' and 'Ground motion y': for Type
    // velocity the prescribed velocity (in place of the expressions), for
    // Type absorbing the velocity of the incident wave (compliant base).
    std::array<TimeHistoryParameters, 2> ground_motion;
    static void
    declare(dealii::ParameterHandler &prm);
    void
    parse(dealii::ParameterHandler &prm, const std::string &name);
  };

  // Subsection 'Seismic source': velocity histories prescribed at the
  // nodes nearest to given points inside the model (Lisjak & Grasselli
  // 2011, sec. 3.2).
  struct SeismicSourceParameters
  {
    std::vector<std::array<double, 2>>   points;
    std::string                          body; // empty: any body
    std::array<TimeHistoryParameters, 2> ground_motion;
    static void
    declare(dealii::ParameterHandler &prm);
    void
    parse(dealii::ParameterHandler &prm);
  };

  // Subsection 'Probes': named points whose nearest node's velocity and
  // acceleration go to probes.csv at the CSV interval.
  struct ProbeParameters
  {
    std::vector<std::string>           names;
    std::vector<std::array<double, 2>> points;
    static void
    declare(dealii::ParameterHandler &prm);
    void
    parse(dealii::ParameterHandler &prm);
  };

  struct InitialStateParameters
  {
    bool          static_solve;
    bool          dynamic_relaxation;
    std::string   relaxation_method;
    bool          mass_scaling;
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
    bool        overwrite;
    std::string test_output;
    static void
    declare(dealii::ParameterHandler &prm);
    void
    parse(dealii::ParameterHandler &prm);
  };

  // Subsection 'Checkpoint': when the run writes its whole state to
  // <Output directory>/<Name>/checkpoint.h5 (doc/robustness.md, "Restarts").
  struct CheckpointParameters
  {
    double        wall_time_interval; // [min], 0: off
    unsigned long step_interval;      // 0: off
    bool          on_signal;
    static void
    declare(dealii::ParameterHandler &prm);
    void
    parse(dealii::ParameterHandler &prm);
  };

  // Subsection 'Classical methods': the planar slide as the limit
  // equilibrium, pseudo-static and Newmark analyses see it (doc/
  // classical_methods.md); the joint strength comes from the named joint.
  struct ClassicalMethodsParameters
  {
    double      slope_height;        // H [m]
    double      face_angle;          // psi_f [deg]
    double      joint_angle;         // psi_p [deg]
    double      tension_crack_depth; // z [m]
    double      seismic_coefficient; // k_h [-]
    std::string joint;               // empty: the first joint
    std::string block;               // body whose area is checked
    std::string record;              // "input" or a probe name
    double      record_cutoff = 10;  // low-pass of a probe record [Hz]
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
    // Every entry as parsed (deal.II's ShortPRM format, include files
    // resolved): what a checkpoint stores to rebuild the scene.
    std::string text;

    SceneParameters                 scene;
    TimeParameters                  time;
    std::vector<BodyParameters>     bodies;
    std::vector<BoundaryParameters> boundaries;
    SeismicSourceParameters         seismic_source;
    ProbeParameters                 probes;
    InitialStateParameters          initial_state;
    OutputParameters                output;
    CheckpointParameters            checkpoint;
    ContactParameters               contact;
    ClassicalMethodsParameters      classical;

    // Reads a scene file; throws InputError naming the file, the entry and
    // what was expected.
    static Parameters
    from_file(const std::string &file);
    static Parameters
    from_string(const std::string &text,
                const std::string &base_dir,
                const std::string &name = "<string>");

    // Prints every entry with its default, unit and help text, as a scene
    // file template; with_patterns adds the allowed values of each entry.
    static void
    print_all(std::ostream &out, bool with_patterns = false);

    // A path from the scene file, resolved against base_dir.
    std::string
    resolve(const std::string &path) const;

    const BodyParameters *
    find_body(const std::string &name) const;
  };
} // namespace fdem

#endif
