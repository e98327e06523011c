// The subsections of the run beside the bodies and boundaries: the seismic
// source, probes, initial state, output, checkpoints, classical methods.
#include <fdem/scene/parameters.h>

#include "parameter_entries.h"

#include <string>

namespace fdem
{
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
                      "(local non-viscous damping) before time zero; its "
                      "unbalanced-force history goes to relaxation.csv.");
    prm.declare_entry(
      "Relaxation method",
      "kinetic",
      Selection("kinetic|local"),
      "kinetic: kinetic damping (all velocities set to zero at each peak "
      "of the total kinetic energy) with local damping of coefficient "
      "'Relaxation damping' beside it; local: local non-viscous damping "
      "alone (use 'Relaxation damping' = 0.8 then). On the planar slide "
      "kinetic settles to 1e-5 in about 53,000 steps, local took more than "
      "800,000 (doc/performance.md).");
    prm.declare_entry(
      "Relaxation mass scaling",
      "true",
      Bool(),
      "Relax on fictitious masses: each node whose own stable step is "
      "below the median node's gets the mass that brings it there (at "
      "most 8 times its own); once the unbalanced force is below 1e-2 of "
      "the largest weight every node gets the median's step (the far "
      "field lighter too). The relaxation takes the stable step of those "
      "masses. The static state does not depend on the masses; the planar "
      "slide, whose toe's tip is meshed finer, settles in 53,000 steps "
      "instead of 340,000 (doc/performance.md).");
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
    mass_scaling         = prm.get_bool("Relaxation mass scaling");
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
} // namespace fdem
