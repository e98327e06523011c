#ifndef fdem_discrete_fragments_h
#define fdem_discrete_fragments_h

#include <fdem/base/nodal_state.h>

#include <vector>

namespace fdem
{
  class Body;
  class CohesiveInterfaces;

  // Block splitting: the fragments of the scene are the connected parts of
  // the bodies through unbroken cohesive interfaces (Munjiza 2004, ch. 8:
  // a crack that runs through separates discrete elements). An elastic body
  // is one fragment. Found by union-find over the cells, rebuilt when the
  // interfaces' topology version changes. Fragments are numbered in the
  // order of their first cell (bodies in order, cells in active order), so
  // the numbering is deterministic.
  class Fragments
  {
  public:
    // Adds the cells of a body (in the scene's body order).
    void
    add_body(const Body &body);

    // Rebuilds the fragments if the interfaces have changed since the last
    // call; returns whether they were rebuilt.
    bool
    update(const CohesiveInterfaces &interfaces);

    unsigned int
    n_fragments() const
    {
      return n_fragments_;
    }

    // Fragment of each active cell of body b.
    const std::vector<unsigned int> &
    cell_fragments(const unsigned int b) const
    {
      return cell_fragment[b];
    }

    // Fragment of a node of the nodal arrays.
    unsigned int
    node_fragment(const unsigned int node) const
    {
      return node_fragment_[node];
    }

    struct Fragment
    {
      unsigned int body;
      unsigned int n_cells;
      double       mass;   // per unit thickness [kg/m]
      double       x, y;   // centroid [m]
      double       vx, vy; // velocity of the centroid [m/s]
      // Angular velocity about the centroid [rad/s], counter-clockwise:
      // angular momentum over moment of inertia of the lumped masses.
      double omega;
      // Kinetic energy of its nodes [J/m] (translation, rotation and
      // vibration).
      double kinetic;
      // The fragment at the first build (a block of a body drawn as
      // separate blocks) that holds this fragment's first cell.
      unsigned int parent;
    };

    // Mass, centroid and velocity of every fragment at state s (from the
    // lumped nodal masses).
    std::vector<Fragment>
    compute(const NodalState &s) const;

  private:
    // Per body: its first global cell and its cells' nodes.
    std::vector<unsigned int>                           first_cell;
    std::vector<std::vector<std::vector<unsigned int>>> body_cell_nodes;
    std::vector<unsigned int>                           body_first_node;
    std::vector<bool>                                   body_fracturable;
    unsigned int                                        n_nodes = 0;

    std::vector<std::vector<unsigned int>> cell_fragment;
    std::vector<unsigned int>              node_fragment_;
    std::vector<unsigned int>              fragment_body, fragment_cells;
    std::vector<unsigned int>              fragment_parent;
    std::vector<std::vector<unsigned int>> initial_fragment;
    unsigned int                           n_fragments_ = 0;
    unsigned int                           version      = 0;
    bool                                   built        = false;
  };
} // namespace fdem

#endif
