#include <fdem/base/errors.h>
#include <fdem/base/nodal_state.h>
#include <fdem/driver/set_up_checks.h>
#include <fdem/fe/body.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace fdem
{
  namespace
  {
    using Point = std::array<double, 2>;

    // The reference corners of a cell, counter-clockwise.
    std::vector<Point>
    corners(const Body &b, const NodalState &s, const unsigned int c)
    {
      std::vector<Point> p;
      double             cx = 0, cy = 0;
      for (const unsigned int k : b.cell_nodes[c])
        {
          const unsigned int g = b.first_node + k;
          p.push_back({{s.X[g], s.Y[g]}});
          cx += s.X[g] / b.cell_nodes[c].size();
          cy += s.Y[g] / b.cell_nodes[c].size();
        }
      std::sort(p.begin(), p.end(), [&](const Point &a, const Point &q) {
        return std::atan2(a[1] - cy, a[0] - cx) <
               std::atan2(q[1] - cy, q[0] - cx);
      });
      return p;
    }

    double
    longest_edge(const std::vector<Point> &p)
    {
      double L = 0;
      for (std::size_t i = 0; i < p.size(); ++i)
        {
          const auto &a = p[i], &q = p[(i + 1) % p.size()];
          L = std::max(L, std::hypot(q[0] - a[0], q[1] - a[1]));
        }
      return L;
    }

    double
    area(const std::vector<Point> &p)
    {
      double A = 0;
      for (std::size_t i = 0; i < p.size(); ++i)
        {
          const auto &a = p[i], &q = p[(i + 1) % p.size()];
          A += a[0] * q[1] - q[0] * a[1];
        }
      return 0.5 * std::abs(A);
    }

    // Distance from (x, y) to a convex cell (0 inside).
    double
    distance_to_cell(const std::vector<Point> &p,
                     const double              x,
                     const double              y)
    {
      bool   inside = true;
      double d      = std::numeric_limits<double>::max();
      for (std::size_t i = 0; i < p.size(); ++i)
        {
          const auto  &a = p[i], &q = p[(i + 1) % p.size()];
          const double ex = q[0] - a[0], ey = q[1] - a[1];
          if ((x - a[0]) * ey - (y - a[1]) * ex > 0)
            inside = false;
          const double L2 = ex * ex + ey * ey;
          const double t =
            L2 > 0 ?
              std::clamp(((x - a[0]) * ex + (y - a[1]) * ey) / L2, 0., 1.) :
              0.;
          d = std::min(d, std::hypot(x - a[0] - t * ex, y - a[1] - t * ey));
        }
      return inside ? 0. : d;
    }

    std::string
    xy(const double x, const double y)
    {
      char buf[64];
      std::snprintf(buf, sizeof(buf), "(%.6g, %.6g)", x, y);
      return buf;
    }
  } // namespace

  std::string
  thinnest_element(const std::vector<std::unique_ptr<Body>> &bodies,
                   const NodalState                         &s)
  {
    double      best = std::numeric_limits<double>::max();
    std::string text = "no element";
    for (const auto &b : bodies)
      {
        const double c = b->parameters.material.p_wave_speed();
        for (unsigned int k = 0; k < b->cell_nodes.size(); ++k)
          {
            const auto   p = corners(*b, s, k);
            const double L = longest_edge(p);
            const double h = L > 0 ? (p.size() == 3 ? 2 : 1) * area(p) / L : 0.;
            const double t = c > 0 ? h / c : 0.;
            if (!(t >= best))
              {
                best      = t;
                double cx = 0, cy = 0;
                for (const auto &q : p)
                  {
                    cx += q[0] / p.size();
                    cy += q[1] / p.size();
                  }
                char buf[160];
                std::snprintf(buf,
                              sizeof(buf),
                              ", %.3g m thick across an edge of %.3g m "
                              "(wave transit time %.3g s)",
                              h,
                              L,
                              t);
                text = "element " + std::to_string(b->cell_element_tag[k]) +
                       " of body '" + b->parameters.name + "' at " +
                       xy(cx, cy) + buf;
              }
          }
      }
    return text;
  }

  void
  check_wall_against_bodies(
    const std::vector<std::unique_ptr<Body>>                &bodies,
    const NodalState                                        &s,
    const std::string                                       &wall,
    const std::vector<std::array<std::array<double, 2>, 2>> &segments,
    const std::string                                       &file)
  {
    for (const auto &b : bodies)
      for (unsigned int k = 0; k < b->cell_nodes.size(); ++k)
        {
          const auto   p      = corners(*b, s, k);
          const double tol    = 1e-6 * longest_edge(p);
          double       box[4] = {1e300, -1e300, 1e300, -1e300};
          for (const auto &q : p)
            {
              box[0] = std::min(box[0], q[0]);
              box[1] = std::max(box[1], q[0]);
              box[2] = std::min(box[2], q[1]);
              box[3] = std::max(box[3], q[1]);
            }
          for (const auto &seg : segments)
            {
              const auto &a = seg[0], &e = seg[1];
              if (std::max(a[0], e[0]) <= box[0] + tol ||
                  std::min(a[0], e[0]) >= box[1] - tol ||
                  std::max(a[1], e[1]) <= box[2] + tol ||
                  std::min(a[1], e[1]) >= box[3] - tol)
                continue;
              // Separating axes of a segment and a convex cell: the
              // segment's normal and the cell's edge normals; the two
              // overlap (beyond tol) only if no axis separates them.
              auto separated = [&](const double nx, const double ny) {
                const double len = std::hypot(nx, ny);
                if (len == 0)
                  return false;
                double cmin = 1e300, cmax = -1e300;
                for (const auto &q : p)
                  {
                    const double d = (q[0] * nx + q[1] * ny) / len;
                    cmin           = std::min(cmin, d);
                    cmax           = std::max(cmax, d);
                  }
                // The segment's projection may be a point (on its own
                // normal): separated if it lies outside the interior of
                // the cell's, up to tol.
                const double da = (a[0] * nx + a[1] * ny) / len;
                const double de = (e[0] * nx + e[1] * ny) / len;
                return std::max(da, de) <= cmin + tol ||
                       std::min(da, de) >= cmax - tol;
              };
              bool sep = separated(e[1] - a[1], a[0] - e[0]);
              for (std::size_t i = 0; i < p.size() && !sep; ++i)
                {
                  const auto &u = p[i], &v = p[(i + 1) % p.size()];
                  sep = separated(v[1] - u[1], u[0] - v[0]);
                }
              if (!sep)
                throw InputError(
                  file + ": rigid wall '" + wall + "' cuts through element " +
                  std::to_string(b->cell_element_tag[k]) + " of body '" +
                  b->parameters.name + "' at the start (its segment from " +
                  xy(a[0], a[1]) + " to " + xy(e[0], e[1]) +
                  "); a body may rest on a wall, not start inside it (check "
                  "the wall's 'Points' or the placement of the body)");
            }
        }
  }

  void
  check_point_in_mesh(const std::vector<std::unique_ptr<Body>> &bodies,
                      const NodalState                         &s,
                      const double                              x,
                      const double                              y,
                      const int                                 body,
                      const std::string                        &what,
                      const std::string                        &file)
  {
    double d_best = std::numeric_limits<double>::max(), size = 0;
    for (const auto &b : bodies)
      {
        if (body >= 0 && b->index != static_cast<unsigned int>(body))
          continue;
        for (unsigned int k = 0; k < b->cell_nodes.size(); ++k)
          {
            const auto   p = corners(*b, s, k);
            const double d = distance_to_cell(p, x, y);
            if (d < d_best)
              {
                d_best = d;
                size   = longest_edge(p);
              }
            if (d == 0)
              return;
          }
      }
    if (d_best <= 0.5 * size)
      return;
    char buf[96];
    std::snprintf(buf, sizeof(buf), "%.4g m", d_best);
    throw InputError(
      file + ": " + what + " " + xy(x, y) + " is " + buf + " outside the mesh" +
      (body >= 0 ? " of body '" + bodies[body]->parameters.name + "'" :
                   std::string()) +
      " (more than half a cell from it): expected a point in "
      "the mesh or on its boundary");
  }
} // namespace fdem
