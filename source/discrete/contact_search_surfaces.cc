// The contact surfaces: a body's surface triangles (one per cell on the
// boundary or on a broken interface), rigid points, and the faces that
// cracks open (ContactSearch::open_faces).
#include <fdem/base/errors.h>
#include <fdem/discrete/contact_search.h>
#include <fdem/fe/body.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace fdem
{
  void
  ContactSearch::set_n_nodes(const unsigned int n)
  {
    n_nodes = n;
    dirty   = true;
  }

  unsigned int
  ContactSearch::add_rigid_point(const double x, const double y)
  {
    rigid_x.push_back(x);
    rigid_y.push_back(y);
    dirty = true;
    return n_nodes + rigid_x.size() - 1;
  }

  ContactSearch::Surface
  ContactSearch::make_surface(const Body &body)
  {
    const auto &tria = body.triangulation;
    Surface     S;
    S.body                = &body;
    const unsigned int nc = tria.n_active_cells();
    const unsigned int nv = tria.n_vertices();
    S.tri.assign(nc, {{-1, -1}});
    S.flipped.assign(nc, 0);
    S.free_faces.assign(nc, 0);
    S.on_crack.assign(nc, 0);
    S.vertex_on_surface.assign(nv, 0);
    S.vertex_cells_start.assign(nv + 1, 0);
    const auto cell0 = tria.begin_active();
    S.n_faces        = cell0->n_faces();
    for (unsigned int f = 0; f < S.n_faces; ++f)
      for (unsigned int v = 0; v < 2; ++v)
        S.face_vertex[f][v] =
          cell0->reference_cell().face_to_cell_vertices(f, v, true);
    const auto &V = tria.get_vertices();
    for (const auto &cell : tria.active_cell_iterators())
      {
        const unsigned int c = cell->active_cell_index();
        for (const unsigned int v : cell->vertex_indices())
          ++S.vertex_cells_start[cell->vertex_index(v) + 1];
        for (const unsigned int f : cell->face_indices())
          if (cell->at_boundary(f))
            {
              S.free_faces[c] |= 1u << f;
              for (unsigned int v = 0; v < 2; ++v)
                S.vertex_on_surface[cell->face(f)->vertex_index(v)] = 1;
            }
        // Local vertex triples: the triangle itself, or the two halves of
        // a quadrilateral (deal.II numbers its vertices lexicographically),
        // made counter-clockwise.
        for (unsigned int h = 0; h < (body.simplex ? 1 : 2); ++h)
          {
            const auto   lv    = Surface::half(h, body.simplex);
            const auto   p0    = V[cell->vertex_index(lv[0])];
            const auto   p1    = V[cell->vertex_index(lv[1])];
            const auto   p2    = V[cell->vertex_index(lv[2])];
            const double area2 = (p1[0] - p0[0]) * (p2[1] - p0[1]) -
                                 (p2[0] - p0[0]) * (p1[1] - p0[1]);
            if (area2 < 0)
              S.flipped[c] |= 1u << h;
          }
      }
    for (unsigned int v = 0; v < nv; ++v)
      S.vertex_cells_start[v + 1] += S.vertex_cells_start[v];
    S.vertex_cells.resize(S.vertex_cells_start[nv]);
    std::vector<unsigned int> pos(S.vertex_cells_start.begin(),
                                  S.vertex_cells_start.end() - 1);
    for (const auto &cell : tria.active_cell_iterators())
      for (const unsigned int v : cell->vertex_indices())
        S.vertex_cells[pos[cell->vertex_index(v)]++] =
          cell->active_cell_index();
    return S;
  }

  int
  ContactSearch::Surface::face(const unsigned int a, const unsigned int b) const
  {
    for (unsigned int f = 0; f < n_faces; ++f)
      if ((face_vertex[f][0] == a && face_vertex[f][1] == b) ||
          (face_vertex[f][0] == b && face_vertex[f][1] == a))
        return f;
    return -1;
  }

  std::uint64_t
  ContactSearch::Surface::group(
    const unsigned int               c,
    const std::vector<unsigned int> &cell_group) const
  {
    const unsigned int owner = body->index;
    return on_crack[c] ?
             cell_group_of(owner, c) :
             group_of(owner, cell_group.empty() ? 0 : cell_group[c]);
  }

  ContactSearch::Triangle
  ContactSearch::make_triangle(const Surface     &S,
                               const unsigned int c,
                               const unsigned int h) const
  {
    const Body &body  = *S.body;
    const auto &nodes = body.cell_nodes[c];
    auto        lv    = Surface::half(h, body.simplex);
    if (S.flipped[c] & (1u << h))
      std::swap(lv[1], lv[2]);
    Triangle t;
    t.owner = body.index;
    t.cell  = 2 * c + h;
    t.group = 0;
    for (unsigned int e = 0; e < 3; ++e)
      {
        t.point[e] = body.first_node + nodes[lv[e]];
        // Edge (lv[e], lv[e + 1]) is free if it is a free face of the cell
        // (the diagonal of a quadrilateral is no face).
        const int f = S.face(lv[e], lv[(e + 1) % 3]);
        if (f >= 0 && (S.free_faces[c] & (1u << f)))
          t.free_edges |= (1u << e);
      }
    return t;
  }

  std::vector<ContactSearch::Triangle>
  ContactSearch::surface_triangles(
    const Surface                   &S,
    const std::vector<unsigned int> &cell_group) const
  {
    const Body           &body = *S.body;
    std::vector<Triangle> tris;
    for (unsigned int c = 0; c < S.tri.size(); ++c)
      {
        bool touches = false;
        for (const unsigned int n : body.cell_nodes[c])
          touches = touches || S.vertex_on_surface[body.node_vertex[n]];
        if (!touches)
          continue;
        for (unsigned int h = 0; h < (body.simplex ? 1 : 2); ++h)
          {
            Triangle t = make_triangle(S, c, h);
            t.group    = S.group(c, cell_group);
            tris.push_back(t);
          }
      }
    return tris;
  }

  void
  ContactSearch::add_body(const Body                      &body,
                          const std::vector<unsigned int> &cell_group,
                          const bool                       fracturable)
  {
    Surface    S     = make_surface(body);
    const auto tris  = surface_triangles(S, cell_group);
    const int  first = triangles_.size();
    add_triangles(tris);
    if (!fracturable)
      return;
    for (unsigned int k = 0; k < tris.size(); ++k)
      S.tri[tris[k].cell / 2][tris[k].cell % 2] = first + k;
    surfaces.push_back(std::move(S));
  }

  void
  ContactSearch::open_faces(
    const unsigned int                                        owner,
    const std::vector<std::pair<unsigned int, unsigned int>> &faces,
    const std::vector<unsigned int>                          &cell_group)
  {
    Surface *S = nullptr;
    for (auto &x : surfaces)
      if (x.body->index == owner)
        S = &x;
    if (!S)
      throw std::logic_error("ContactSearch::open_faces: body " +
                             std::to_string(owner) +
                             " was not added as fracturable");
    const Body               &body = *S->body;
    std::vector<unsigned int> touched;
    for (const auto &[c, f] : faces)
      {
        S->free_faces[c] |= 1u << f;
        S->on_crack[c] = 1;
        touched.push_back(c);
        const auto &nodes = body.cell_nodes[c];
        for (unsigned int v = 0; v < 2; ++v)
          {
            const unsigned int x =
              body.node_vertex[nodes[S->face_vertex[f][v]]];
            if (S->vertex_on_surface[x])
              continue;
            S->vertex_on_surface[x] = 1;
            touched.insert(touched.end(),
                           S->vertex_cells.begin() + S->vertex_cells_start[x],
                           S->vertex_cells.begin() +
                             S->vertex_cells_start[x + 1]);
          }
      }
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    for (const unsigned int c : touched)
      for (unsigned int h = 0; h < (body.simplex ? 1 : 2); ++h)
        {
          const Triangle t = make_triangle(*S, c, h);
          if (S->tri[c][h] >= 0)
            triangles_[S->tri[c][h]].free_edges = t.free_edges;
          else
            {
              S->tri[c][h] = triangles_.size();
              triangles_.push_back(t);
            }
        }
    for (unsigned int c = 0; c < S->tri.size(); ++c)
      for (const int i : S->tri[c])
        if (i >= 0)
          triangles_[i].group = S->group(c, cell_group);
    ++version_;
  }

  void
  ContactSearch::resync_surfaces()
  {
    for (auto &S : surfaces)
      {
        const Body        &body  = *S.body;
        const unsigned int owner = body.index;
        S.tri.assign(S.tri.size(), {{-1, -1}});
        std::fill(S.free_faces.begin(), S.free_faces.end(), 0);
        std::fill(S.on_crack.begin(), S.on_crack.end(), 0);
        std::fill(S.vertex_on_surface.begin(), S.vertex_on_surface.end(), 0);
        for (unsigned int i = 0; i < triangles_.size(); ++i)
          {
            const Triangle &t = triangles_[i];
            if (t.rigid || t.owner != owner)
              continue;
            const unsigned int c = t.cell / 2, h = t.cell % 2;
            S.tri[c][h]   = i;
            S.on_crack[c] = t.group == cell_group_of(owner, c);
            // The triangle's points as local vertices of the cell.
            const auto  &nodes = body.cell_nodes[c];
            unsigned int lv[3];
            for (unsigned int e = 0; e < 3; ++e)
              lv[e] = std::find(nodes.begin(),
                                nodes.end(),
                                t.point[e] - body.first_node) -
                      nodes.begin();
            for (unsigned int e = 0; e < 3; ++e)
              if (t.free_edges & (1u << e))
                {
                  const int f = S.face(lv[e], lv[(e + 1) % 3]);
                  S.free_faces[c] |= 1u << f;
                  for (const unsigned int v : {lv[e], lv[(e + 1) % 3]})
                    S.vertex_on_surface[body.node_vertex[nodes[v]]] = 1;
                }
          }
      }
  }

  void
  ContactSearch::add_triangles(const std::vector<Triangle> &tris)
  {
    triangles_.insert(triangles_.end(), tris.begin(), tris.end());
    dirty = true;
    ++version_;
  }
} // namespace fdem
