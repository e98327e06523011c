#ifndef fdem_discrete_contact_search_h
#define fdem_discrete_contact_search_h

#include <fdem/core/nodal_state.h>

#include <array>
#include <cstdint>
#include <set>
#include <utility>
#include <vector>

namespace fdem
{
  class Body;
  class CheckpointGroup;

  // Broad phase of the contact search in linear time: the triangles on the
  // surfaces of bodies, fragments and rigid walls are binned on a uniform
  // grid whose cell is the largest triangle's bounding box (Munjiza's NBS
  // idea, Munjiza 2004 ch. 4): a triangle is mapped to the cell of its box
  // centre and only the neighbouring cells are searched, so the cost is
  // proportional to the number of triangles. Boxes are grown by half a
  // buffer (Verlet skin): the candidate list holds every pair closer than
  // the buffer and is rebuilt only when some node has moved more than half
  // of it since the last build.
  //
  // A contact triangle has three points, each a node of the nodal state or
  // a fixed point of a rigid wall (index n_nodes + k). Its free edges are
  // the ones on a surface: as contactor, only those are integrated (the
  // contributions of an interior edge of a body cancel between its two
  // cells). Triangles of the same group never contact: a group is a body,
  // a fragment of a fracturable body, a cell on a crack, or a wall.
  class ContactSearch
  {
  public:
    struct Triangle
    {
      std::array<unsigned int, 3> point; // counter-clockwise
      unsigned int                owner; // body index, or wall index
      unsigned int                cell;  // id within the owner (history key)
      std::uint64_t               group;
      unsigned char free_edges = 0; // bit e: edge (point[e], point[e+1])
      bool          rigid      = false;
    };

    // The group of fragment f of an owner: groups of different owners
    // never coincide. A body's triangles start in group_of(owner, 0).
    static std::uint64_t
    group_of(unsigned int owner, unsigned int fragment)
    {
      return (std::uint64_t(owner) << 33) | fragment;
    }
    // The group of a single cell c of an owner: a cell on a crack is a
    // group of its own, so the two faces of a crack that has not (yet)
    // cut its fragment in two still contact each other when the crack
    // closes; its bonded neighbours then touch it through contact as well
    // as through their cohesive interface (in Munjiza's scheme contact acts
    // between all pairs).
    static std::uint64_t
    cell_group_of(unsigned int owner, unsigned int c)
    {
      return (std::uint64_t(owner) << 33) | (std::uint64_t(1) << 32) | c;
    }

    void
    set_n_nodes(unsigned int n);

    unsigned int
    add_rigid_point(double x, double y);

    // The surface triangles of a body: every cell with a vertex on the
    // boundary (quadrilaterals split into two triangles), with its boundary
    // edges free. Interior cells cannot be reached by a surface that
    // penetrates less than one layer of cells.
    void
    add_body(const Body &body);

    // The surface triangles of a body: cells that touch its boundary or a
    // broken edge (vertex pairs of the body's triangulation, both sides of
    // a crack), in the group of their fragment (cell_fragment per active
    // cell; empty: all in fragment 0). Free edges are the boundary and
    // broken edges.
    std::vector<Triangle>
    body_triangles(
      const Body                                            &body,
      const std::set<std::pair<unsigned int, unsigned int>> &broken_edges,
      const std::vector<unsigned int> &cell_fragment) const;

    // Hook for fracture and fragmentation: replaces the contact triangles
    // of one owner, e.g. by the cells with a boundary edge or an edge on a
    // broken interface (those edges free), each in the group of its
    // fragment. Forces a rebuild of the candidate list at the next update.
    void
    set_triangles(unsigned int owner, const std::vector<Triangle> &triangles);

    void
    add_triangles(const std::vector<Triangle> &triangles);

    // Rebuilds the candidate list if needed (first call, new triangles,
    // or a node moved more than half the buffer). Returns whether it did.
    bool
    update(const NodalState &s);

    void
    set_buffer(double b)
    {
      buffer = b;
      dirty  = true;
    }
    double
    get_buffer() const
    {
      return buffer;
    }

    // Coordinates of point p of the contact triangles.
    double
    px(const NodalState &s, unsigned int p) const
    {
      return p < n_nodes ? s.x[p] : rigid_x[p - n_nodes];
    }
    double
    py(const NodalState &s, unsigned int p) const
    {
      return p < n_nodes ? s.y[p] : rigid_y[p - n_nodes];
    }

    // Reference coordinates of point p.
    double
    reference_px(const NodalState &s, unsigned int p) const
    {
      return p < n_nodes ? s.X[p] : rigid_x[p - n_nodes];
    }
    double
    reference_py(const NodalState &s, unsigned int p) const
    {
      return p < n_nodes ? s.Y[p] : rigid_y[p - n_nodes];
    }

    const std::vector<Triangle> &
    triangles() const
    {
      return triangles_;
    }
    // Candidate pairs (i, j) of triangle indices, the first of lower group,
    // sorted by (i, group of j).
    const std::vector<std::pair<unsigned int, unsigned int>> &
    candidates() const
    {
      return candidates_;
    }
    unsigned int
    n_nodes_total() const
    {
      return n_nodes;
    }
    unsigned long
    n_rebuilds() const
    {
      return rebuilds;
    }
    // Changes whenever the set of triangles changes.
    unsigned long
    version() const
    {
      return version_;
    }

    // Checkpoints: the triangles (their order depends on when cracks
    // opened), the candidate list and the positions it was built at, so
    // that a restarted run rebuilds it at the same steps.
    void
    save(const CheckpointGroup &g) const;
    void
    load(const CheckpointGroup &g);

  private:
    void
    rebuild(const NodalState &s);

    unsigned int                                       n_nodes = 0;
    std::vector<double>                                rigid_x, rigid_y;
    std::vector<Triangle>                              triangles_;
    std::vector<std::pair<unsigned int, unsigned int>> candidates_;
    std::vector<unsigned int> moving; // nodes of the contact triangles
    std::vector<double>       x_built, y_built;
    double                    buffer   = 0;
    bool                      dirty    = true;
    unsigned long             rebuilds = 0;
    unsigned long             version_ = 0;
    // Grid scratch (counting sort by cell).
    std::vector<unsigned int> head, next;
    std::vector<double>       box;
  };
} // namespace fdem

#endif
