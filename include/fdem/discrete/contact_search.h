#ifndef fdem_discrete_contact_search_h
#define fdem_discrete_contact_search_h

#include <fdem/base/nodal_state.h>

#include <array>
#include <cstdint>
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

    // The surface triangles of a body: every cell with a vertex on its
    // boundary (quadrilaterals split into two triangles), with its boundary
    // edges free. Interior cells cannot be reached by a surface that
    // penetrates less than one layer of cells. cell_group: per active cell,
    // its group within the owner (group_of(owner, cell_group[c])); empty:
    // all in group 0. A fracturable body keeps its surface, so that crack
    // faces can be opened on it later (open_faces()).
    void
    add_body(const Body                      &body,
             const std::vector<unsigned int> &cell_group  = {},
             bool                             fracturable = false);

    // Hook for fracture and fragmentation: opens faces (cell, face) of the
    // fracturable body `owner` (both sides of a broken interface). They
    // become free edges; their cells become groups of their own; the cells
    // around their vertices that had no contact triangle get one
    // (appended: the indices of the other triangles do not change). Every
    // other cell of the body takes the group of cell_group. The cost is
    // proportional to the cells touched plus one flat pass over the body's
    // triangles; the next update adds the pairs that the new triangles and
    // groups make to the candidate list (update()).
    void
    open_faces(unsigned int                                              owner,
               const std::vector<std::pair<unsigned int, unsigned int>> &faces,
               const std::vector<unsigned int> &cell_group);

    void
    add_triangles(const std::vector<Triangle> &triangles);

    // Rebuilds the candidate list if needed (first call, triangles added
    // by add_triangles, or a node moved more than half the buffer), or
    // adds to it the pairs that faces opened since the last update make:
    // the pairs of the new triangles and of the triangles whose group
    // changed, found in the bins of the last rebuild with the boxes of
    // that rebuild (a new triangle's box from the positions its points
    // were watched from), so that the list is the one a rebuild at the
    // last rebuild's positions would have made. Returns whether the list
    // changed.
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
    transfer(const CheckpointGroup &g, bool loading);

  private:
    void
    rebuild(const NodalState &s);
    // The nodes of the contact triangles watched from their positions now,
    // every triangle listed with its group now (a rebuild's start).
    void
    watch_from(const NodalState &s);
    // The pairs of new and regrouped triangles into the list (update());
    // false if the bins of the last rebuild cannot hold a new triangle
    // (then the list is rebuilt).
    bool
    insert_changes(const NodalState &s, bool &changed);
    // The boxes and bins of the triangles added since the last rebuild or
    // insertion; false if one does not fit the bins.
    bool
    bin_new_triangles(const NodalState &s);
    // The pairs that the changed triangles C (marked in mark; those from
    // n_old on are new) make and the list does not hold, into extra.
    void
    new_pairs(const std::vector<unsigned int>                    &C,
              const std::vector<char>                            &mark,
              std::size_t                                         n_old,
              std::vector<std::pair<unsigned int, unsigned int>> &extra) const;
    // The bins from the boxes of the binned triangles (after a restart),
    // and the watched node of each node.
    void
    rebin();

    // What a body's surface needs to open faces: per cell its contact
    // triangles (-1: none), the orientation of its halves, its free faces
    // (bit f) and whether it is on a crack; per triangulation vertex
    // whether it is on the surface, and its cells.
    struct Surface
    {
      const Body                     *body;
      std::vector<std::array<int, 2>> tri;
      std::vector<unsigned char>      flipped, free_faces, on_crack;
      std::vector<unsigned char>      vertex_on_surface;
      std::vector<unsigned int>       vertex_cells_start, vertex_cells;
      unsigned int                    face_vertex[4][2]; // local vertices
      unsigned int                    n_faces;
      // The face of a cell between local vertices a and b (-1: none, the
      // diagonal of a quadrilateral).
      int
      face(unsigned int a, unsigned int b) const;
      // The contact group of cell c: its own on a crack, else that of
      // cell_group[c] (empty: group 0).
      std::uint64_t
      group(unsigned int c, const std::vector<unsigned int> &cell_group) const;
      // Local vertices of half h of a cell: the triangle itself, or the
      // two halves of a quadrilateral (deal.II numbers its vertices
      // lexicographically).
      static std::array<unsigned int, 3>
      half(const unsigned int h, const bool simplex)
      {
        if (simplex)
          return {{0, 1, 2}};
        return h == 0 ? std::array<unsigned int, 3>{{0, 1, 3}} :
                        std::array<unsigned int, 3>{{0, 3, 2}};
      }
    };
    static Surface
    make_surface(const Body &body);
    // Contact triangle of half h of cell c (its group is left 0).
    Triangle
    make_triangle(const Surface &S, unsigned int c, unsigned int h) const;
    // The triangles of a body's surface (cells with a vertex on it).
    std::vector<Triangle>
    surface_triangles(const Surface                   &S,
                      const std::vector<unsigned int> &cell_group) const;
    // Derives the surfaces' state from the triangles (after a restart).
    void
    resync_surfaces();

    std::vector<Surface> surfaces;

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
    // The bins of the last rebuild, kept for the pairs of faces opened
    // since (insert_changes()): per binned triangle its grown box (at the
    // positions its points are watched from), its bin and the group it had
    // when its pairs were listed; a list per bin (head, next).
    std::vector<unsigned int>  head, next, bin_of;
    std::vector<double>        box;
    std::vector<std::uint64_t> listed_group;
    unsigned int               n_binned   = 0;
    bool                       bins_valid = false;
    double                     bin_x0 = 0, bin_y0 = 0, bin_h = 0;
    unsigned int               bin_nx = 0, bin_ny = 0;
    // Per node its index in `moving` (none: not watched).
    std::vector<unsigned int> watch_slot;
    // The version of the triangles that the list holds (insert_changes()
    // looks again only after open_faces() changed them), and its scratch
    // kept from one call to the next: the changed triangles' marks.
    unsigned long     listed_version = -1;
    std::vector<char> mark_;
  };
} // namespace fdem

#endif
