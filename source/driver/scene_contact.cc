#include <fdem/driver/set_up_checks.h>

#include "simulation_impl.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace fdem
{
  // Contact group of each cell of a body: its fragment named by the
  // fragment's first cell. Fragment ids shift when a fragment splits;
  // this name stays with the part that keeps the first cell, so the
  // contact histories (friction springs, impact law) of that part survive.
  std::vector<unsigned int>
  contact_groups(const std::vector<unsigned int> &cell_fragment)
  {
    const unsigned int        none = std::numeric_limits<unsigned int>::max();
    std::vector<unsigned int> first;
    std::vector<unsigned int> group(cell_fragment.size());
    for (unsigned int c = 0; c < cell_fragment.size(); ++c)
      {
        const unsigned int f = cell_fragment[c];
        if (f >= first.size())
          first.resize(f + 1, none);
        if (first[f] == none)
          first[f] = c;
        group[c] = first[f];
      }
    return group;
  }

  // Contact triangles of the bodies, rigid walls as triangles without
  // degrees of freedom behind their polylines, the law of every pair of
  // owners (bodies, then walls) and the joints.
  void
  Simulation::Impl::build_contact()
  {
    const auto &cp = prm.contact;
    auto       &cs = contact.search();
    cs.set_n_nodes(s.n_nodes());
    // A fracturable body drawn as separate blocks starts as one fragment
    // per block, and the blocks touch each other through contact.
    for (const auto &b : bodies)
      cs.add_body(*b,
                  b->fracturable ?
                    contact_groups(fragments.cell_fragments(b->index)) :
                    std::vector<unsigned int>(),
                  b->fracturable);

    // Mean and largest free edge of the bodies' surfaces.
    double       sum = 0, longest = 0;
    unsigned int n = 0;
    for (const auto &t : cs.triangles())
      for (unsigned int e = 0; e < 3; ++e)
        if (t.free_edges & (1u << e))
          {
            const unsigned int a = t.point[e], b = t.point[(e + 1) % 3];
            const double       L = std::hypot(s.X[b] - s.X[a], s.Y[b] - s.Y[a]);
            sum += L;
            longest = std::max(longest, L);
            ++n;
          }
    cs.set_buffer(cp.buffer > 0 ? cp.buffer : n > 0 ? 0.25 * sum / n : 0.);

    std::vector<std::string> names;
    std::vector<double>      E;
    for (const auto &b : bodies)
      {
        names.push_back(b->parameters.name);
        E.push_back(b->parameters.material.youngs_modulus);
      }
    build_rigid_walls(longest > 0 ? longest : 1., names, E);
    build_contact_laws(names, E);
    build_joints(names);
  }

  // Rigid walls as triangles without degrees of freedom behind their
  // polylines, in pieces no longer than the largest surface edge (piece),
  // which keeps the grid of the search fine; each piece is the free edge of
  // a triangle reaching into the solid.
  void
  Simulation::Impl::build_rigid_walls(const double              piece,
                                      std::vector<std::string> &names,
                                      std::vector<double>      &E)
  {
    const auto        &cp = prm.contact;
    auto              &cs = contact.search();
    const unsigned int nb = bodies.size();
    for (unsigned int w = 0; w < cp.walls.size(); ++w)
      {
        const auto &wp = cp.walls[w];
        names.push_back(wp.name);
        E.push_back(wp.youngs_modulus);
        std::vector<std::array<std::array<double, 2>, 2>> segments;
        if (!wp.points.empty())
          for (std::size_t k = 0; k + 1 < wp.points.size(); ++k)
            segments.push_back({{wp.points[k], wp.points[k + 1]}});
        else
          {
            const auto *line = mesh.find_line(wp.name);
            if (!line)
              throw InputError(prm.file + ": rigid wall '" + wp.name +
                               "' has no 'Points' and is not a physical "
                               "line of the mesh " +
                               prm.resolve(prm.scene.mesh_file));
            for (const auto &seg : line->cells)
              segments.push_back({{mesh.points[seg[0]], mesh.points[seg[1]]}});
          }
        check_wall_against_bodies(bodies, s, wp.name, segments, prm.file);
        // Pieces no longer than the largest surface edge keep the grid
        // of the search fine; each piece is the free edge of a triangle
        // reaching into the solid.
        std::vector<ContactSearch::Triangle> tris;
        for (const auto &seg : segments)
          {
            const double dx = seg[1][0] - seg[0][0], dy = seg[1][1] - seg[0][1];
            const double L = std::hypot(dx, dy);
            if (L == 0)
              continue;
            const unsigned int m    = std::ceil(L / piece);
            const double       side = wp.solid_on_right ? 1. : -1.;
            const double       nx = side * dy / L, ny = -side * dx / L;
            const double       depth = 0.5 * std::sqrt(3.) * L / m;
            for (unsigned int k = 0; k < m; ++k)
              {
                const double x0 = seg[0][0] + dx * k / m;
                const double y0 = seg[0][1] + dy * k / m;
                const double x1 = seg[0][0] + dx * (k + 1) / m;
                const double y1 = seg[0][1] + dy * (k + 1) / m;
                const double x2 = 0.5 * (x0 + x1) + depth * nx;
                const double y2 = 0.5 * (y0 + y1) + depth * ny;
                const bool   ccw =
                  (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0) > 0;
                ContactSearch::Triangle t;
                t.owner               = nb + w;
                t.cell                = tris.size();
                t.group               = ContactSearch::group_of(nb + w, 0);
                t.rigid               = true;
                t.free_edges          = 1;
                const unsigned int p0 = cs.add_rigid_point(x0, y0);
                const unsigned int p1 = cs.add_rigid_point(x1, y1);
                t.point               = {
                                {ccw ? p0 : p1, ccw ? p1 : p0, cs.add_rigid_point(x2, y2)}};
                tris.push_back(t);
              }
          }
        cs.add_triangles(tris);
      }
  }

  // The law of every pair of owners (bodies, then walls).
  void
  Simulation::Impl::build_contact_laws(const std::vector<std::string> &names,
                                       const std::vector<double>      &E)
  {
    const auto        &cp       = prm.contact;
    const unsigned int n_owners = names.size();
    contact.set_n_owners(n_owners);
    for (unsigned int a = 0; a < n_owners; ++a)
      for (unsigned int b = a; b < n_owners; ++b)
        {
          contact.set_law(
            a, b, ContactLaw::from(cp.law(names[a], names[b]), E[a], E[b]));
        }
    for (const auto &p : cp.pairs)
      for (const auto &nm : {p.first, p.second})
        if (std::find(names.begin(), names.end(), nm) == names.end())
          throw InputError(prm.file + ": contact pair '" + p.first + ":" +
                           p.second + "' names '" + nm +
                           "', which is neither a body nor a rigid wall");
  }

  void
  Simulation::Impl::build_joints(const std::vector<std::string> &names)
  {
    const auto        &cp = prm.contact;
    const unsigned int nb = bodies.size();
    for (const auto &jp : cp.joints)
      {
        std::set<std::pair<unsigned int, unsigned int>> edges;
        std::vector<unsigned int>                       owners;
        for (const auto &bn : jp.bodies)
          {
            const auto it = std::find(names.begin(), names.begin() + nb, bn);
            if (it == names.begin() + nb)
              throw InputError(prm.file + ": joint '" + jp.name +
                               "' names the body '" + bn +
                               "', which is not in 'Bodies/Names'");
            owners.push_back(it - names.begin());
          }
        if (!jp.line.empty())
          {
            const auto *line = mesh.find_line(jp.line);
            if (!line)
              throw InputError(prm.file + ": joint '" + jp.name +
                               "': 'Line' = " + jp.line +
                               " is not a physical line of the mesh " +
                               prm.resolve(prm.scene.mesh_file));
            std::vector<unsigned int> on_line;
            for (const auto &b : bodies)
              {
                const auto at_vertex = nodes_at_vertices(*b);
                bool       found     = false;
                for (const auto &seg : line->cells)
                  {
                    const unsigned int v0 = b->point_vertex[seg[0]];
                    const unsigned int v1 = b->point_vertex[seg[1]];
                    if (v0 == dealii::numbers::invalid_unsigned_int ||
                        v1 == dealii::numbers::invalid_unsigned_int)
                      continue;
                    found = true;
                    for (const unsigned int a : at_vertex[v0])
                      for (const unsigned int c : at_vertex[v1])
                        edges.insert({a, c});
                  }
                if (found)
                  on_line.push_back(b->index);
              }
            if (owners.empty())
              owners = on_line;
          }
        if (owners.size() != 2 || owners[0] == owners[1])
          throw InputError(
            prm.file + ": joint '" + jp.name +
            "' must lie between two bodies; its line touches " +
            std::to_string(owners.size()) +
            " (a joint inside one body: split the body into two physical "
            "surfaces along the joint line)");
        JointShearLaw law;
        law.tan_peak     = std::tan(jp.peak_friction_angle * M_PI / 180);
        law.tan_residual = std::tan(jp.residual_friction_angle * M_PI / 180);
        law.peak_displacement  = jp.peak_displacement;
        law.tangential_penalty = jp.tangential_penalty;
        law.cohesion           = jp.cohesion;
        law.tensile_strength   = jp.tensile_strength;
        contact.add_joint(jp.name, law, owners[0], owners[1], edges);
      }
  }

} // namespace fdem
