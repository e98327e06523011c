#ifndef fdem_discrete_cohesive_interfaces_h
#define fdem_discrete_cohesive_interfaces_h

#include <fdem/base/force_contributor.h>
#include <fdem/base/paged_vector.h>
#include <fdem/base/parallel.h>

#include <string>
#include <utility>
#include <vector>

namespace fdem
{
  class Body;

  // Munjiza's softening curve z(D) of the combined single and smeared crack
  // model (Munjiza, Andrews & White 1999; Munjiza 2004, eq. 8.12), with
  // a = 0.63, b = 1.8, c = 6: z(0) = 1, z(1) = 0.
  double
  munjiza_softening(double D);

  // Its integral over [0, 1] (0.38631, not 1/3), computed once by Gauss
  // quadrature. The step loop uses z interpolated linearly on 1024
  // intervals and calibrates the softening lengths with the area of that
  // interpolant (which differs from this by about 1e-7).
  double
  munjiza_softening_integral();

  // The interior edges of fracturable bodies as cohesive interfaces:
  // Munjiza's combined single and smeared crack model (Munjiza, Andrews &
  // White 1999; Munjiza 2004, ch. 8), as in Y-Geo/Irazu. Each edge joins two
  // triangles with their own nodes; at each end (trapezoidal rule, weight
  // L/2 per end) the opening o and sliding s are the relative displacement of
  // the node pair in the edge's current frame. Per end point:
  //  - intact: sigma = p_n o, tau = p_t s, up to the strength: tension
  //    cut-off f_t, Mohr-Coulomb f_s = c + max(-sigma, 0) tan(phi);
  //  - softening with the irreversible damage D = max over the history of
  //    sqrt(<(o - o_p)/(o_r - o_p)>^2 + <(|s| - s_p)/(s_r - s_p)>^2),
  //    o_p = f_t/p_n, s_p = f_s/p_t: sigma = z(D) f_t o / o_D (o >= 0),
  //    sigma = p_n o (closing), tau = z(D) f_s s / s_D, with
  //    o_D = o_p + D (o_r - o_p), s_D = s_p + D (s_r - s_p): on the envelope
  //    when loading, along the secant to the origin when unloading;
  //  - o_r, s_r are set so that the area under each pure-mode curve is
  //    exactly G_f, G_II: f_t o_p / 2 + f_t (o_r - o_p) I = G_f, I the
  //    integral of z;
  //  - an interface is broken when both ends have D >= 1; it then carries
  //    no force, for good, and its two faces are free surfaces.
  // The damage grows only in steps of the integrator (dt > 0, committed in
  // end_step()); with dt = 0 (the linearisation for the stable step and
  // static solves) the law is evaluated with the damage frozen at its
  // history. The dissipated energy is the work of the tractions
  // (trapezoidal in time) minus the recoverable (secant) energy.
  class CohesiveInterfaces : public ForceContributor
  {
  public:
    // How an interface broke, from the fraction of its dissipated energy
    // that went into opening (mode I): tensile above 0.8, shear below 0.2.
    enum class Mode
    {
      tensile,
      shear,
      mixed
    };

    // Where an interface is: two cells of one body and their local face
    // numbers (deal.II active cell index and face number). Its nodes in
    // the nodal arrays are nodes(i): a0, a1 on cell_a's face, b0, b1 on
    // cell_b's face, a0 and b0 at the same reference point; the normal of
    // the frame points from cell a to cell b.
    struct Location
    {
      unsigned int body;
      unsigned int cell_a, face_a;
      unsigned int cell_b, face_b;
    };

    struct Crack
    {
      double time;                // of breaking [s]
      Mode   mode;                // by the mode-I share of the energy
      double mode_I_fraction;     // [-]
      double energy;              // dissipated by this interface [J/m]
      double length;              // reference length [m]
      double energy_I, energy_II; // the energy's two parts [J/m]
    };

    // Adds every interior edge of a fracturable body with its law (from
    // the body's 'Fracture' subsection); the normal penalty is
    // p_n = (Bond penalty factor) E / h with h = (A1 + A2) / L the mean
    // altitude of the two triangles on the edge of length L. Throws
    // InputError when G_f does not exceed the elastic energy at the peak.
    void
    add_body(const Body &body);

    std::string
    name() const override
    {
      return "cohesive interfaces";
    }

    void
    add_forces(NodalState &s, double dt) override;

    void
    end_step(const NodalState &s) override;

    // "cohesive elastic" (stored) and "fracture" (dissipated).
    void
    energy(const NodalState &s, std::vector<EnergyTerm> &terms) const override;

    // "crack_length" [m] and "broken_interfaces" [-].
    void
    series(std::vector<std::pair<std::string, double>> &values) const override;

    // Per interface: state, damage history, last committed point states,
    // dissipated energies, cracks; the lists (active, damaged, broken, in
    // their order) and the topology version.
    void
    transfer(const CheckpointGroup &g, bool loading) override;

    unsigned int
    n_interfaces() const
    {
      return length.size();
    }

    // ---- What the contact layer and the output use. ----

    bool
    broken(const unsigned int i) const
    {
      return state[i] == broken_state;
    }
    // Interfaces that have lost part of their strength (not broken).
    bool
    damaged(const unsigned int i) const
    {
      return state[i] == damaged_state;
    }
    const Location &
    location(const unsigned int i) const
    {
      return locations[i];
    }
    const unsigned int *
    nodes(const unsigned int i) const
    {
      return &node_list[4 * i];
    }
    double
    reference_length(const unsigned int i) const
    {
      return length[i];
    }
    // Valid for broken interfaces.
    const Crack &
    crack(const unsigned int i) const
    {
      return cracks[slot[i]];
    }
    // Broken interfaces in the order they broke. A client that has seen
    // the first k of them only needs to look at the rest; each gives two
    // new free surfaces, (body, cell_a, face_a) and (body, cell_b, face_b).
    const std::vector<unsigned int> &
    broken_interfaces() const
    {
      return broken_list;
    }
    // Counts the steps in which some interface broke: a changed value
    // means the free surfaces and fragments have changed.
    unsigned int
    topology_version() const
    {
      return version;
    }
    unsigned int
    n_broken() const
    {
      return broken_list.size();
    }
    double
    crack_length() const;
    double
    fracture_energy() const;

    // Strength of interface i (after the scatter) [Pa]; infinite for an
    // unbreakable body.
    double
    tensile_strength(const unsigned int i) const
    {
      return tensile[i];
    }
    double
    cohesion_of(const unsigned int i) const
    {
      return cohesion[i];
    }

    // Normal traction sigma and shear traction tau [Pa] at end e (0, 1) of
    // interface i at the current positions, with the damage frozen at its
    // history (for tests and probes).
    std::pair<double, double>
    traction(const NodalState &s, unsigned int i, unsigned int e) const;

  private:
    static constexpr unsigned char intact_state = 0, damaged_state = 1,
                                   broken_state = 2;

    // Per body: the constants of its law.
    struct Law
    {
      bool   breakable;
      double tan_phi;
      double tangential_ratio; // p_t / p_n
      double G_I, G_II;        // [J/m^2]
    };

    // What the law gives at one end point.
    struct PointState
    {
      double o, s, sigma, tau, D;
    };

    // The law at one end point of interface i, from the damage history
    // D_hist, letting the damage grow if grow.
    void
    evaluate(unsigned int i,
             double       o,
             double       s,
             double       D_hist,
             bool         grow,
             PointState  &p) const;

    // The damage history of end e of an interface that is not broken.
    double
    damage_history(const unsigned int i, const unsigned int e) const
    {
      return state[i] == damaged_state ?
               softening_states[slot[i]].previous[e].D :
               0.;
    }

    // Forces of the active interfaces [k0, k1) straight onto the nodes, but
    // for the slots flagged in `defer` (none if null), whose forces go to
    // the buffer. Each node then sums its terms in the order of the
    // interfaces (increasing index), on one thread as on several.
    void
    interface_forces(NodalState          &s,
                     bool                 grow,
                     std::size_t          k0,
                     std::size_t          k1,
                     const unsigned char *defer);
    // Cuts the active list into one run of whole chunks per thread and
    // flags the slots whose node a lower run touches first (`defer`).
    void
    split_runs(unsigned int n_runs);

    std::vector<Law> laws;

    // Per interface, read every step.
    std::vector<unsigned int>  node_list; // 4 per interface
    std::vector<double>        length;    // reference length [m]
    std::vector<double>        penalty;   // p_n [Pa/m]
    std::vector<double>        tensile;   // f_t [Pa]
    std::vector<double>        cohesion;  // c [Pa]
    std::vector<unsigned int>  law;       // index into laws
    std::vector<unsigned char> state;
    // Per interface, what the intact branch needs: k_n = p_n L/2 and
    // r2 = min(o_p, s_p0)^2 in the stream every step reads (within that
    // relative displacement of both node pairs an intact interface is inside
    // its strength); k_t = p_t L/2 and the strength test
    // o > o_p or |s| > s_p0 + max(-o, 0) q with o_p = f_t/p_n,
    // s_p0 = c/p_t, q = p_n tan(phi)/p_t (infinite strength: never) in one
    // read only beyond that radius or with unequal penalties.
    struct IntactReach
    {
      double k_n, r2;
    };
    struct IntactBond
    {
      double k_t, o_p, s_p0, q;
    };
    std::vector<IntactReach> reach;
    // k_t == k_n at every interface (a tangential penalty ratio of 1, the
    // default): the intact force is k_n d, no frame needed.
    bool                    equal_penalties = true;
    std::vector<IntactBond> bonds;
    // Interfaces that are not broken: the loop of add_forces().
    std::vector<unsigned int> active;

    // Per interface, its place in `softening_states` while it is damaged
    // and in `cracks` once it is broken (none while intact): most
    // interfaces of a body are intact or broken, and the 176 bytes of a
    // softening state (two end points' trial and committed states, the
    // energies) per interface were a third of a cracked body's memory.
    static constexpr unsigned int no_slot = static_cast<unsigned int>(-1);
    std::vector<unsigned int>     slot;
    std::vector<Location>         locations;
    struct Softening
    {
      PointState trial[2]    = {}; // at the last forces
      PointState previous[2] = {}; // last committed (its D: the damage history)
      double     energy_I = 0, energy_II = 0; // dissipated so far [J/m]
    };
    PagedVector<Softening>    softening_states;
    std::vector<unsigned int> free_softening; // slots given back on breaking
    PagedVector<Crack>        cracks;         // in the order of breaking

    // The scatter on several threads: one run of the active list per
    // thread, straight to the nodes that run touches first among the
    // runs. What interface i adds to its node j (slot 4 i + j) in a later
    // run is deferred: the buffer holds the force of each end e on cell
    // a's node, (x, y) at 4 i + 2 e (cell b's node takes its opposite),
    // and the deferred slots of each run are added after the runs, run by
    // run. Nodes are numbered from first_node in the flags.
    unsigned int                           first_node = 0, n_local_nodes = 0;
    std::vector<double>                    buffer;
    std::vector<unsigned char>             defer;
    std::vector<std::size_t>               run_begin;
    std::vector<std::vector<unsigned int>> deferred_slots;
    // What the runs were cut for: the thread count, the breaking version
    // and the active list's size (0: not cut).
    unsigned int split_for = 0, split_version = 0;
    std::size_t  split_size = 0;
    // Interfaces that started to soften in the last add_forces with
    // dt > 0, with their trial states (they have no softening slot yet),
    // per chunk of the active list; end_step takes them in chunk order.
    struct Newly
    {
      unsigned int i;
      PointState   trial[2];
    };
    std::vector<std::vector<Newly>> newly_damaged_per_chunk;

    std::vector<unsigned int> damaged_list;          // damaged, not broken
    std::vector<unsigned int> broken_list;           // in order of breaking
    bool                      have_trial    = false; // add_forces with dt > 0
    double                    trial_time    = 0;
    unsigned int              version       = 0;
    double                    broken_energy = 0; // of broken interfaces
    double                    broken_length = 0;
  };
} // namespace fdem

#endif
