// What a Simulation holds, shared by the files of the driver: each stage of
// a run (scene building, initial state, run control, health checks, the
// crack hand-over, output, restart) is a file of source/driver/ that works
// on this. Private to the library: the public face is
// include/fdem/driver/simulation.h.
#ifndef fdem_driver_simulation_impl_h
#define fdem_driver_simulation_impl_h

#include <fdem/base/checkpoint.h>
#include <fdem/base/checkpoint_transfer.h>
#include <fdem/boundary/absorbing_boundary.h>
#include <fdem/boundary/kinematic_constraints.h>
#include <fdem/core/central_difference.h>
#include <fdem/discrete/cohesive_interfaces.h>
#include <fdem/discrete/fragment_vibration_damping.h>
#include <fdem/discrete/fragments.h>
#include <fdem/discrete/free_fragments.h>
#include <fdem/discrete/potential_contact_force.h>
#include <fdem/driver/simulation.h>
#include <fdem/fe/body.h>
#include <fdem/fe/continuum_forces.h>
#include <fdem/fe/gravity.h>
#include <fdem/scene/mesh_reader.h>

#include "run_control.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace fdem
{
  class RunOutputs;

  // The nodes of a body at each vertex of its triangulation (several at a
  // vertex of a fracturable body), in the order of the nodal arrays
  // (scene_boundaries.cc).
  std::vector<std::vector<unsigned int>>
  nodes_at_vertices(const Body &body);

  // Contact group of each cell of a body: its fragment named by the
  // fragment's first cell (scene_contact.cc).
  std::vector<unsigned int>
  contact_groups(const std::vector<unsigned int> &cell_fragment);

  // The hand-over of broken interfaces to the contact (crack_coupling.cc):
  // the topology version of the interfaces last seen and how many broken
  // interfaces' faces the contact search has.
  struct CrackHandOver
  {
    unsigned int topology = 0;
    std::size_t  n_handed = 0;
    // Fragments at the last hand-over to the contact's damping: fragments
    // only split, so the same count is the same partition.
    unsigned int n_fragments = 0;
  };

  struct Simulation::Impl
  {
    Parameters                         prm;
    SceneMesh                          mesh; // as read; freed after set-up
    std::vector<std::unique_ptr<Body>> bodies;
    NodalState                         s;
    ContinuumForces                    continuum;
    CohesiveInterfaces                 interfaces;
    Fragments                          fragments;
    Gravity                            gravity;
    PotentialContactForce              contact;
    FreeFragments                      free_fragments;
    FragmentVibrationDamping           vibration;
    KinematicConstraints               constraints;
    AbsorbingBoundary                  absorbing;
    CentralDifference                  integrator;
    // The nodes of the 'Probes' points (velocity and acceleration to
    // probes.csv).
    std::vector<unsigned int> probe_nodes;

    double dt        = 0;
    double dt_stable = 0;
    // What the selective mass scaling did ('Time/Mass scaling step'; its
    // masses are in the checkpoint).
    struct MassScaling
    {
      double              target          = 0;
      double              physical_stable = 0;
      unsigned long       nodes           = 0;
      std::vector<double> added, mass; // per body [kg/m]
    } scaling;
    double energy0      = 0;
    double energy_scale = 0;
    // Below this energy the balance error is round-off: the strain energy
    // of the scene at a uniform strain of about 1e-6, 1e-12 sum E A [J/m].
    double energy_floor = 0;
    // Energy terms (and kinetic energy, first) at the last health check,
    // to name what grew when the balance fails.
    std::vector<EnergyTerm> last_terms;
    unsigned long           last_check_step = 0;
    std::vector<double>     x_start, y_start;
    bool                    initialized = false;
    // The dynamic relaxation's convergence, every 100th step: step,
    // largest unbalanced force over the largest nodal weight, kinetic
    // energy on the fictitious masses, stage (1, 2: the far field lighter;
    // relaxation.csv).
    std::vector<std::array<double, 4>> relaxation_history;
    // The Simulation that owns this, whose check_health() the per-step
    // finiteness guard calls.
    Simulation *owner = nullptr;

    // Time, output times, step count and stop reasons of run(); in the
    // checkpoint, so that a restarted run continues them.
    RunControl control;
    // The output writers of run(), each owning its files; made at set-up so
    // that a checkpoint can restore their state before run() opens them.
    std::unique_ptr<RunOutputs> outputs;
    bool                        in_run = false;
    // Of the mesh file as read at set-up, for the restart check.
    std::string   mesh_hash;
    CrackHandOver cracks;

    explicit Impl(const Parameters &p);
    ~Impl();

    // Scene building (scene_bodies.cc, scene_boundaries.cc,
    // scene_contact.cc), in this order.
    void
    build_bodies();
    void
    build_contributors();
    void
    build_constraints();
    void
    build_absorbing(const BoundaryParameters          &bc,
                    const SceneMesh::Region           &line,
                    std::shared_ptr<const TimeHistory> hx,
                    std::shared_ptr<const TimeHistory> hy);
    void
    build_ties(const BoundaryParameters &bc, const SceneMesh::Region &line);
    void
    build_kinematic(const BoundaryParameters          &bc,
                    const SceneMesh::Region           &line,
                    std::shared_ptr<const TimeHistory> hx,
                    std::shared_ptr<const TimeHistory> hy);
    void
    build_seismic_source();
    void
    build_probes();
    std::shared_ptr<const TimeHistory>
    history(const TimeHistoryParameters &g, const std::string &where) const;
    unsigned int
    nearest_node(double X, double Y, int body) const;
    void
    build_contact();
    void
    build_rigid_walls(double                    piece,
                      std::vector<std::string> &names,
                      std::vector<double>      &E);
    void
    build_contact_laws(const std::vector<std::string> &names,
                       const std::vector<double>      &E);
    void
    build_joints(const std::vector<std::string> &names);

    // The initial state (initial_state.cc).
    // The contributors' nodal stiffness bounds, summed per node.
    std::vector<double>
    stiffness_bounds() const;
    // The stable step with the masses of now: the power iteration's
    // eigenvalue (also in *power) and the largest bound k_i / m_i.
    double
    stable_step(double *power = nullptr);
    void
    find_time_step();
    void
    relax();
    // Fictitious masses for the relaxation; returns its step.
    double
    scale_masses_for_relaxation();
    // The relaxation's second stage: the masses that give every node the
    // median's own step, from the masses it started from; returns their
    // step.
    double
    lighten_masses_for_relaxation(const std::vector<double> &start_mass,
                                  const std::vector<double> &start_inv_mass);
    // Per node 2 K_ii + k_i, the stiffness of its own step.
    std::vector<double>
    nodal_stiffness();
    // Selective mass scaling of the run to the stable step target.
    void
    scale_masses_to_step(double target);

    // One step of the integrator, then the free surfaces that broken
    // interfaces opened are handed to the contact search
    // (crack_coupling.cc).
    void
    step(double dt, bool keep_level);
    void
    update_crack_surfaces();
    // The fragments (a stable label per node, and which nodes carry a
    // boundary condition) for the contact's dissipation in the fragments'
    // rigid motion.
    void
    hand_fragments_to_contact();

    // The energy balance (energy_balance.cc).
    double
    total_energy(std::vector<EnergyTerm> &terms);
    // The energy balance error (and the terms behind it, as total_energy()
    // gives them); raises the running scale of the balance.
    double
    balance_error(std::vector<EnergyTerm> &terms);

    // Health checks (health_checks.cc); each throws RunError.
    void
    check_inverted_elements(const std::string &when) const;
    void
    check_finite(const std::string &when) const;
    void
    check_overlap(const std::string &when);
    void
    check_energy(const std::string &when);
    std::string
    body_name(unsigned int b) const;

    // Checkpoints (checkpoint.cc). The parts of the state that are the
    // driver's own, each saved and loaded by one function.
    void
    transfer_state(const CheckpointGroup &g, bool loading);
    void
    transfer_balance(const CheckpointGroup &g, bool loading);
    // Bodies (name, kind, nodes, cells, in order) and force contributors,
    // one per line, as a checkpoint stores and a restart compares them.
    std::string
    scene_identity() const;
    std::string
    output_directory() const
    {
      return prm.scene.output_directory + "/" + prm.scene.name;
    }
  };
} // namespace fdem

#endif
