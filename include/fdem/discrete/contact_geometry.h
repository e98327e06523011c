#ifndef fdem_discrete_contact_geometry_h
#define fdem_discrete_contact_geometry_h

#include <algorithm>
#include <cmath>
#include <utility>

namespace fdem
{
  // The narrow phase of the potential contact force of Munjiza & Andrews
  // (2000) (Munjiza 2004, ch. 2) for one pair of triangles: barycentric
  // coordinates, the exact integrals of the potential phi = 3 min(b_j)
  // along a contactor edge, the separating-axis test, the pair's nodal
  // forces, and the potential's integral over the overlap (its energy).
  // Inline: the contact kernel (PotentialContactForce::add_forces) calls
  // them once per candidate pair and must have them inlined; GCC inlines
  // a function called once without regard to its size only if it is
  // local to the translation unit, so the two large ones say so.
  namespace contact_geometry
  {
    inline double
    cross(const double *o, const double *a, const double *b)
    {
      return (a[0] - o[0]) * (b[1] - o[1]) - (b[0] - o[0]) * (a[1] - o[1]);
    }

    // Barycentric coordinates of P in the counter-clockwise triangle T of
    // twice the area area2, clipped to [0, 1] (P is in the overlap of two
    // triangles, so only round-off takes it outside).
    inline void
    barycentric(const double  T[3][2],
                const double  area2,
                const double *P,
                double        b[3])
    {
      double sum = 0;
      for (unsigned int j = 0; j < 3; ++j)
        {
          b[j] = std::max(0., cross(P, T[(j + 1) % 3], T[(j + 2) % 3]) / area2);
          sum += b[j];
        }
      for (unsigned int j = 0; j < 3; ++j)
        b[j] = sum > 0 ? b[j] / sum : 1. / 3;
    }

    // Twice the signed areas of the sub-triangles of T that the points
    // Q[0..2] make with its edges: c[i][j] for point i and the edge
    // (T[j+1], T[j+2]) opposite vertex j, positive inside. Over twice the
    // area of T they are the points' barycentric coordinates; a point with
    // c[i][j] <= 0 is on or behind that edge.
    [[gnu::always_inline]] inline void
    sub_areas(const double (*T)[2], const double (*Q)[2], double c[3][3])
    {
      for (unsigned int j = 0; j < 3; ++j)
        {
          const double *a = T[(j + 1) % 3], *b = T[(j + 2) % 3];
          const double  ex = b[0] - a[0], ey = b[1] - a[1];
          for (unsigned int i = 0; i < 3; ++i)
            c[i][j] = ex * (Q[i][1] - a[1]) - (Q[i][0] - a[0]) * ey;
        }
    }

    // Along the contactor edge from A to B, s in [0, 1], the potential of
    // the target triangle is phi = 3 min_j b_j, b_j the barycentric
    // coordinates (bA at A, bB at B), linear in s. Integrates phi (1 - s),
    // phi s and phi b_j over the part of the edge inside the triangle. phi
    // is linear between the points where two b_j are equal, so Simpson's
    // rule on those pieces is exact for the quadratic integrands. Without
    // branches on the data past the edge's clipping: the crossings outside
    // the clipped part are put at its end (a piece of length zero adds
    // nothing), the three sorted by a network, and the pieces' Simpson
    // weights summed per point (the breakpoints shared by two pieces are
    // evaluated once).
    [[gnu::always_inline]] inline bool
    edge_integrals(const double bA[3],
                   const double bB[3],
                   double      &I0,
                   double      &I1,
                   double       Ib[3])
    {
      double d[3];
      for (unsigned int j = 0; j < 3; ++j)
        d[j] = bB[j] - bA[j];
      double s0 = 0, s1 = 1;
      for (unsigned int j = 0; j < 3; ++j)
        if (d[j] == 0)
          {
            if (bA[j] < 0)
              return false;
          }
        else
          {
            const double sc = -bA[j] / d[j];
            if (d[j] > 0)
              s0 = std::max(s0, sc);
            else
              s1 = std::min(s1, sc);
          }
      if (!(s1 > s0))
        return false;
      double             m[3];
      const unsigned int pj[3] = {0, 0, 1}, pk[3] = {1, 2, 2};
      for (unsigned int q = 0; q < 3; ++q)
        {
          const unsigned int j = pj[q], k = pk[q];
          const double       den = d[j] - d[k];
          const double       sc  = (bA[k] - bA[j]) / (den != 0 ? den : 1.);
          m[q]                   = (den != 0) & (sc > s0) & (sc < s1) ? sc : s1;
        }
      const double lo0 = std::min(m[0], m[1]), hi0 = std::max(m[0], m[1]);
      const double lo = std::min(lo0, m[2]), t = std::max(lo0, m[2]);
      const double mid = std::min(hi0, t), hi = std::max(hi0, t);
      const double br[5] = {s0, lo, mid, hi, s1};
      // Simpson on each piece: h at its ends, 4 h at its middle.
      double sp[9], wp[9];
      for (unsigned int q = 0; q < 4; ++q)
        {
          const double h = (br[q + 1] - br[q]) / 6;
          sp[q]          = br[q];
          sp[5 + q]      = 0.5 * (br[q] + br[q + 1]);
          wp[5 + q]      = 4 * h;
          wp[q]          = (q > 0 ? wp[q] : 0) + h;
          wp[q + 1]      = h;
        }
      sp[4] = s1;
      I0 = I1 = Ib[0] = Ib[1] = Ib[2] = 0;
      for (unsigned int r = 0; r < 9; ++r)
        {
          const double s = sp[r];
          double       b[3];
          for (unsigned int j = 0; j < 3; ++j)
            b[j] = bA[j] + s * d[j];
          const double phi = 3 * std::max(0., std::min({b[0], b[1], b[2]}));
          const double w   = wp[r] * phi;
          I0 += w * (1 - s);
          I1 += w * s;
          for (unsigned int j = 0; j < 3; ++j)
            Ib[j] += w * b[j];
        }
      return I0 + I1 > 0;
    }

    // The normal force of one pair of triangles: the first three points are
    // the contactor c, the last three the target t; each acts as contactor
    // with its free edges in turn. f: forces on the six points; F: their sum
    // on c; P: the force-weighted point of application; w: the total force
    // magnitude sum; area2: twice the areas of c and t.
    struct PairForce
    {
      double       f[6][2];
      double       F[2];
      double       P[2];
      double       w;
      unsigned int target;
      double       bc[3], bt[3];
      double       area2[2];
    };

    // Whether the closed half-plane behind one edge of a triangle holds
    // the other triangle whole: an edge normal of one of them separates
    // them (separating axis theorem; for two convex polygons the edge
    // normals suffice). Triangles that only touch are separated too: the
    // potential of a triangle vanishes on its boundary, so their contact
    // force is zero. From the sub_areas of each triangle's points in the
    // other (both counter-clockwise): c_in_t[i][j] <= 0 for every point i
    // of c puts c behind edge j of t.
    inline bool
    separated(const double c_in_t[3][3], const double t_in_c[3][3])
    {
      bool out = false;
      for (unsigned int j = 0; j < 3; ++j)
        {
          out |=
            (c_in_t[0][j] <= 0) & (c_in_t[1][j] <= 0) & (c_in_t[2][j] <= 0);
          out |=
            (t_in_c[0][j] <= 0) & (t_in_c[1][j] <= 0) & (t_in_c[2][j] <= 0);
        }
      return out;
    }
    // The pair's force (false: none, also when the triangles are
    // separated). The barycentric coordinates of each triangle's points in
    // the other are computed once for the separation test and all edges.
    [[gnu::always_inline]] inline bool
    pair_force(const double        X[6][2],
               const unsigned char free_c,
               const unsigned char free_t,
               const double        p,
               PairForce          &out)
    {
      // in[0]: c's points in t, in[1]: t's points in c.
      double in[2][3][3];
      sub_areas(X + 3, X, in[0]);
      sub_areas(X, X + 3, in[1]);
      if (separated(in[0], in[1]))
        return false;
      out.area2[0] = cross(X[0], X[1], X[2]);
      out.area2[1] = cross(X[3], X[4], X[5]);
      for (auto &f : out.f)
        f[0] = f[1] = 0;
      double wsum = 0, Px = 0, Py = 0;
      for (unsigned int dir = 0; dir < 2; ++dir)
        {
          const unsigned int  oc    = dir ? 3 : 0;
          const unsigned int  ot    = dir ? 0 : 3;
          const unsigned char mask  = dir ? free_t : free_c;
          const double        area2 = out.area2[dir ? 0 : 1];
          if (!mask || !(area2 > 0))
            continue;
          // Barycentric coordinates of the contactor's points in the
          // target.
          double b[3][3];
          for (unsigned int i = 0; i < 3; ++i)
            for (unsigned int j = 0; j < 3; ++j)
              b[i][j] = in[dir][i][j] / area2;
          for (unsigned int e = 0; e < 3; ++e)
            {
              if (!(mask & (1u << e)))
                continue;
              const unsigned int a = oc + e, bn = oc + (e + 1) % 3;
              double             I0, I1, Ib[3];
              if (!edge_integrals(b[e], b[(e + 1) % 3], I0, I1, Ib))
                continue;
              // L n, n the outward normal of the counter-clockwise edge.
              const double nx = X[bn][1] - X[a][1];
              const double ny = -(X[bn][0] - X[a][0]);
              out.f[a][0] -= p * I0 * nx;
              out.f[a][1] -= p * I0 * ny;
              out.f[bn][0] -= p * I1 * nx;
              out.f[bn][1] -= p * I1 * ny;
              for (unsigned int j = 0; j < 3; ++j)
                {
                  out.f[ot + j][0] += p * Ib[j] * nx;
                  out.f[ot + j][1] += p * Ib[j] * ny;
                }
              const double w  = p * std::sqrt(nx * nx + ny * ny) * (I0 + I1);
              const double sb = I1 / (I0 + I1);
              Px += w * (X[a][0] + sb * (X[bn][0] - X[a][0]));
              Py += w * (X[a][1] + sb * (X[bn][1] - X[a][1]));
              wsum += w;
            }
        }
      if (!(wsum > 0))
        return false;
      out.F[0] = out.f[0][0] + out.f[1][0] + out.f[2][0];
      out.F[1] = out.f[0][1] + out.f[1][1] + out.f[2][1];
      out.P[0] = Px / wsum;
      out.P[1] = Py / wsum;
      out.w    = wsum;
      return true;
    }

    // A convex polygon of at most 8 vertices, on the stack: a triangle
    // clipped by three half-planes has at most 6.
    struct SmallPolygon
    {
      double       p[8][2];
      unsigned int n = 0;
      void
      add(const double x, const double y)
      {
        p[n][0] = x;
        p[n][1] = y;
        ++n;
      }
    };

    // Sutherland-Hodgman: the part of the convex polygon `poly` inside the
    // counter-clockwise triangle S (each clip adds at most one vertex).
    inline SmallPolygon
    clip(SmallPolygon poly, const double S[3][2])
    {
      for (unsigned int e = 0; e < 3 && poly.n > 0; ++e)
        {
          const double *a = S[e], *b = S[(e + 1) % 3];
          SmallPolygon  out;
          for (unsigned int i = 0; i < poly.n && out.n + 2 <= 8; ++i)
            {
              const double *P  = poly.p[i];
              const double *Q  = poly.p[(i + 1) % poly.n];
              const double  dp = cross(a, b, P);
              const double  dq = cross(a, b, Q);
              if (dp >= 0)
                out.add(P[0], P[1]);
              if ((dp >= 0) != (dq >= 0))
                {
                  const double r = dp / (dp - dq);
                  out.add(P[0] + r * (Q[0] - P[0]), P[1] + r * (Q[1] - P[1]));
                }
            }
          poly = out;
        }
      return poly;
    }

    // Integral of the potential of T over the overlap of C and T: on the
    // sub-triangle of T made of edge (T[i+1], T[i+2]) and the centroid,
    // phi = 3 b_i is linear, so the integral is the clipped area times
    // phi at the centroid of the clipped polygon.
    inline double
    overlap_potential(const double C[3][2], const double T[3][2])
    {
      const double G[2] = {(T[0][0] + T[1][0] + T[2][0]) / 3,
                           (T[0][1] + T[1][1] + T[2][1]) / 3};
      double       sum  = 0;
      for (unsigned int i = 0; i < 3; ++i)
        {
          const unsigned int k = (i + 1) % 3, l = (i + 2) % 3;
          const double       S[3][2] = {{T[k][0], T[k][1]},
                                        {T[l][0], T[l][1]},
                                        {G[0], G[1]}};
          SmallPolygon       tri;
          for (unsigned int j = 0; j < 3; ++j)
            tri.add(C[j][0], C[j][1]);
          const SmallPolygon poly = clip(tri, S);
          if (poly.n < 3)
            continue;
          const auto &q = poly.p;
          double      a = 0, cx = 0, cy = 0;
          for (unsigned int j = 1; j + 1 < poly.n; ++j)
            {
              const double t = 0.5 * cross(q[0], q[j], q[j + 1]);
              a += t;
              cx += t * (q[0][0] + q[j][0] + q[j + 1][0]) / 3;
              cy += t * (q[0][1] + q[j][1] + q[j + 1][1]) / 3;
            }
          if (!(a > 0))
            continue;
          const double P[2] = {cx / a, cy / a};
          sum += a * 3 *
                 std::max(0., cross(P, T[k], T[l]) / cross(T[0], T[1], T[2]));
        }
      return sum;
    }
  } // namespace contact_geometry
} // namespace fdem

#endif
