#ifndef fdem_boundary_absorbing_boundary_h
#define fdem_boundary_absorbing_boundary_h

#include <fdem/base/force_contributor.h>
#include <fdem/scene/mesh_reader.h>
#include <fdem/scene/time_history.h>

#include <memory>
#include <string>
#include <vector>

namespace fdem
{
  class Body;

  // Viscous (absorbing) boundaries of Lysmer & Kuhlemeyer (1969): on
  // boundary faces of any orientation the traction
  //   t = -rho c_p (v.n) n - rho c_s (v - (v.n) n)
  // (Lisjak & Grasselli 2011, eq. 2 and 3 as corrected), integrated over
  // each face with deal.II face quadrature and lumped to a symmetric 2x2
  // damping matrix C per node, which the integrator treats implicitly.
  // Optionally the boundary is a compliant base that lets an incident plane
  // wave of particle velocity v_in(t) into the model: the nodal force
  // 2 C v_in(t), i.e. the tractions 2 rho c_s v_in,t and 2 rho c_p v_in,n
  // (Mejia & Dawkins 1992; Itasca's quiet base in FLAC, UDEC and 3DEC). The
  // energy absorbed by the dashpots and the work of the incident wave enter
  // the energy balance.
  // With static reactions (Itasca's quiet boundaries) the boundary also
  // carries the static load of the model: its nodes are held along the
  // boundary normal while the initial state settles (held_nodes()), and
  // the reactions of those holds then act as constant nodal loads
  // (set_static_loads()), whose work enters the balance.
  class AbsorbingBoundary : public ForceContributor
  {
  public:
    // Adds the faces of the body that lie on the segments of a physical
    // line, with the body's density and wave speeds; vx_in and vy_in, if
    // not null, are the incident wave's velocity components [m/s] (global
    // x and y). Returns the number of faces added.
    unsigned int
    add_faces(const Body                        &body,
              const SceneMesh::Region           &line,
              std::shared_ptr<const TimeHistory> vx_in,
              std::shared_ptr<const TimeHistory> vy_in,
              bool                               static_reactions = false);

    // A node of a boundary with static reactions and that boundary's
    // outward unit normal there (a corner node of two such boundaries
    // appears twice).
    struct HeldNode
    {
      unsigned int node;
      double       nx, ny;
    };
    std::vector<HeldNode>
    held_nodes() const;

    // Constant loads (Fx, Fy) on nodes from now on; positions x, y are the
    // reference of their work.
    void
    set_static_loads(const std::vector<unsigned int> &nodes,
                     const std::vector<double>       &fx,
                     const std::vector<double>       &fy,
                     const NodalState                &s);

    std::string
    name() const override
    {
      return "absorbing boundaries";
    }

    void
    add_forces(NodalState &s, double dt) override;

    void
    end_step(const NodalState &s) override;

    void
    energy(const NodalState &s, std::vector<EnergyTerm> &terms) const override;

    void
    nodal_damping(std::vector<NodalDamping> &damping) const override;

    void
    add_damping_dissipation(double energy) override;

    // The absorbed energy, the incident wave's work so far and the static
    // loads.
    void
    transfer(const CheckpointGroup &g, bool loading) override;

    // Whether any face was added.
    bool
    empty() const
    {
      return damping_.empty();
    }

  private:
    // One entry per node and boundary (a corner node shared by two
    // boundaries has two).
    std::vector<NodalDamping> damping_;
    // Incident wave: per entry of damping_, the history indices (or -1).
    std::vector<int>                                hx, hy;
    std::vector<std::shared_ptr<const TimeHistory>> histories;
    bool                                            has_incident = false;

    // Incident forces of the current step and v(n-1/2), for the work.
    std::vector<double> v_in, fx_in, fy_in, vx_before, vy_before;
    double              step_dt = 0;

    double absorbed      = 0;
    double incident_work = 0;

    // Per entry of damping_: outward normal and whether it carries static
    // reactions.
    std::vector<double> normal_x, normal_y;
    std::vector<bool>   holds;
    // Static loads, their nodes and the positions where they started.
    std::vector<unsigned int> load_node;
    std::vector<double>       load_fx, load_fy, load_x0, load_y0;
  };
} // namespace fdem

#endif
