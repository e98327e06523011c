#ifndef fdem_discrete_free_fragments_h
#define fdem_discrete_free_fragments_h

#include <fdem/base/nodal_state.h>

#include <cstdint>
#include <vector>

namespace fdem
{
  // The free fragments of a scene (fragments without a boundary condition:
  // blocks, boulders, the pieces of a broken body) and their rigid-body
  // motion: the velocity field V + omega x (x - c) that has the fragment's
  // momentum and angular momentum (lumped masses). A fragment holding a
  // node with prescribed motion, a tie or an absorbing dashpot is a support.
  class FreeFragments
  {
  public:
    // Node to fragment label (a label that stays with a fragment while
    // others break off it) and whether each node carries a boundary
    // condition; the reference positions and the shear wave speed of each
    // node's body give each free fragment its size and its lowest elastic
    // frequency estimate.
    void
    set(const std::vector<std::uint32_t> &node_label,
        const std::vector<bool>          &node_supported,
        const std::vector<double>        &X,
        const std::vector<double>        &Y,
        const std::vector<double>        &shear_wave_speed);

    bool
    empty() const
    {
      return label_of_node.empty();
    }
    unsigned int
    n_free() const
    {
      return labels.size();
    }
    unsigned int
    n_nodes() const
    {
      return label_of_node.size();
    }
    // The free fragment of a node (-1: a support, or a wall point).
    int
    of_node(const unsigned int node) const
    {
      return node < fragment_of_node.size() ? fragment_of_node[node] : -1;
    }
    std::uint32_t
    label(const unsigned int node) const
    {
      return label_of_node[node];
    }
    // The nodes of free fragment f: nodes()[begin(f)] to nodes()[end(f)).
    const std::vector<unsigned int> &
    nodes() const
    {
      return nodes_;
    }
    unsigned int
    begin(const unsigned int f) const
    {
      return begin_[f];
    }
    unsigned int
    end(const unsigned int f) const
    {
      return begin_[f + 1];
    }
    // pi c_s / L: the lowest elastic frequency of a free fragment of size L
    // (the larger side of its reference bounding box) [rad/s], an estimate.
    double
    lowest_frequency(const unsigned int f) const
    {
      return omega1[f];
    }

    // Fragments per work item of the per-fragment loops (a fragment of
    // the rubble has 25 nodes).
    static constexpr std::size_t fragments_per_chunk = 64;

    struct Rigid
    {
      double M = 0, I = 0, x = 0, y = 0, vx = 0, vy = 0, omega = 0;
      // Rigid-body acceleration of the nodal forces s.fx, s.fy (filled by
      // accelerations()).
      double ax = 0, ay = 0, alpha = 0;
    };
    // The rigid-body motion of the free fragments with want[f] (all if
    // want is empty) at state s; others are left as they are. Within one
    // force evaluation (s.evaluation) a fragment's state is computed once
    // and handed to every caller: the contact's damping and the vibration
    // damping each took it, a pass over the planar slide's 4,000 block
    // nodes each.
    void
    rigid_states(const NodalState        &s,
                 const std::vector<char> &want,
                 std::vector<Rigid>      &out) const;

    // The rigid-body acceleration (force over mass, torque about the
    // centre over the moment of inertia) of the nodal forces at state s,
    // for the fragments with want[f], into out (after rigid_states()).
    void
    accelerations(const NodalState        &s,
                  const std::vector<char> &want,
                  std::vector<Rigid>      &out) const;

  private:
    // The rigid states of the evaluation shared_for[f] (0: none).
    mutable std::vector<Rigid>         shared;
    mutable std::vector<unsigned long> shared_for;
    std::vector<std::uint32_t>         label_of_node;
    std::vector<int>                   fragment_of_node;
    std::vector<std::uint32_t>         labels;
    std::vector<unsigned int>          nodes_, begin_;
    std::vector<double>                omega1;
  };
} // namespace fdem

#endif
