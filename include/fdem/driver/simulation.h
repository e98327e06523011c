#ifndef fdem_driver_simulation_h
#define fdem_driver_simulation_h

#include <fdem/base/errors.h>
#include <fdem/base/force_contributor.h>
#include <fdem/base/nodal_state.h>
#include <fdem/scene/parameters.h>

#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace fdem
{
  class CohesiveInterfaces;
  class Fragments;
  class PotentialContactForce;

  // What a run reports at its end.
  struct RunSummary
  {
    unsigned long steps            = 0;
    double        time             = 0;
    double        time_step        = 0;
    double        stable_time_step = 0;
    double        wall_seconds     = 0;
    double        ns_per_cell_step = 0;
    double        energy_error     = 0; // relative, see energy_balance_error()
    unsigned int  n_cells          = 0;
    unsigned int  n_nodes          = 0;
    // Why the run ended before its end time, if it did: on this signal
    // (SIGINT, SIGTERM) after writing a checkpoint (0 otherwise), at
    // 'Time/Maximum number of steps' (a checkpoint to continue from), or
    // because the motion died down ('Time/Stop below kinetic energy').
    int  stop_signal           = 0;
    bool stopped_by_step_limit = false;
    bool settled               = false;
    bool slipped = false; // stopped by 'Time/Stop above joint slip'
    // The last checkpoint the run wrote (empty: none).
    std::string checkpoint;
  };

  // A scene set up from its parameters and run: bodies (deal.II meshes and
  // DoFs), the force contributors, the prescribed motion, the explicit
  // integrator and the output. This header is kept free of deal.II so that
  // tests and tools compile fast.
  class Simulation
  {
  public:
    // Reads the mesh and sets up everything; throws InputError on bad
    // input, before any work is done.
    explicit Simulation(const Parameters &parameters);
    ~Simulation();

    // Initial state (static solve, dynamic relaxation) and time step.
    void
    initialize();

    // Runs to the end time with output; returns the summary.
    RunSummary
    run();

    // The blow-up checks of the run loop, on the current state: throws
    // RunError with what, where, when and the likely cause.
    void
    check_health();

    // Advances n steps without output (for tests and tools).
    void
    advance(unsigned long n_steps);

    // Checkpoint and restart (doc/robustness.md, "Restarts"). The whole
    // state (nodal arrays, time and step, time step, energy balance,
    // every contributor's history, the run's output counters) goes to an
    // HDF5 file, written under a temporary name and renamed.
    void
    save_checkpoint(const std::string &file);
    // Takes the state of a checkpoint in place of initialize(), in a
    // Simulation set up from the checkpoint's scene; throws InputError if
    // the mesh file changed or the scene does not match. run() then
    // continues the checkpoint's output files.
    void
    load_checkpoint(const std::string &file);
    // <Output directory>/<Name>/checkpoint.h5, where run() writes them.
    std::string
    checkpoint_file() const;

    const Parameters &
    parameters() const;
    NodalState &
    state();
    double
    time_step() const;
    double
    stable_time_step() const;
    // One line on what 'Time/Mass scaling step' did (the stable step
    // before and after, the nodes made heavier, the inertia added to each
    // body); empty when it is off.
    std::string
    mass_scaling_summary() const;

    // Energy balance: the terms, the kinetic energy (product form at the
    // last step) and the relative error |E(t) - E(0)| / scale, where E is
    // kinetic + stored + dissipated - work and scale the largest, seen so
    // far, of the kinetic energy, the sum of the magnitudes of the stored
    // terms, the dissipation and the work.
    std::vector<EnergyTerm>
    energy_terms() const;
    double
    kinetic_energy() const;
    double
    energy_balance_error();
    // Takes the current state as the reference E(0) of the balance (after a
    // tool or test has set up a state by hand).
    void
    reset_energy_balance();

    // The contributors' named values of their joints (slip and stresses
    // of each joint, ForceContributor::joint_values()), as written to
    // joints.csv.
    // Not the 'Probes' points (their velocities go to probes.csv) nor the
    // contributors' series() (columns of energy.csv).
    std::vector<std::pair<std::string, double>>
    joint_values() const;
    // The largest of the joints' "<joint> max slip" values (0 without
    // joints) [m].
    double
    largest_joint_slip() const;
    // The contact contributor (search, joint points), for tests and tools.
    const PotentialContactForce &
    contact() const;

    // Sizes and lookups of the scene.
    unsigned int
    n_cells() const;
    unsigned int
    n_bodies() const;
    unsigned int
    n_interfaces() const;
    // Mass of body b from the lumped nodal masses, and from rho * area.
    double
    lumped_mass(unsigned int b) const;
    double
    body_mass(unsigned int b) const;
    unsigned int
    body_index(const std::string &name) const;
    // Nearest node to a reference point, optionally within a body.
    unsigned int
    nearest_node(double X, double Y, int body = -1) const;
    // Cauchy stress (xx, yy, xy, zz) of the cell of body b whose reference
    // centre is nearest to (X, Y).
    std::array<double, 4>
    stress_near(double X, double Y, unsigned int b) const;
    // The nodes (in the nodal arrays) of the cell of body b whose
    // reference centre is nearest to (X, Y).
    std::vector<unsigned int>
    cell_nodes_near(double X, double Y, unsigned int b) const;
    // Smallest det F over the mesh.
    double
    min_jacobian() const;

    // The cohesive interfaces of the fracturable bodies (broken or not,
    // where, cracks, topology version): see cohesive_interfaces.h.
    const CohesiveInterfaces &
    cohesive_interfaces() const;
    // The fragments (connected parts through unbroken interfaces), rebuilt
    // here if an interface broke since the last call.
    const Fragments &
    fragments();

    struct Impl;

  private:
    std::unique_ptr<Impl> impl;
  };

  // The scene of a checkpoint: its stored parameters (every entry, as the
  // run parsed them, include files resolved) read back against the stored
  // folder of the scene file.
  Parameters
  checkpoint_parameters(const std::string &file);

  // Owns what a process needs around the library: MPI (for Trilinos) and
  // the thread count. Construct one in main().
  class Session
  {
  public:
    Session(int &argc, char **&argv, unsigned int threads = 1);
    ~Session();

  private:
    struct Impl;
    std::unique_ptr<Impl> impl;
  };
} // namespace fdem

#endif
