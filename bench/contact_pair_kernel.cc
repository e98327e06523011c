// The narrow phase of the contact alone (discrete/contact_geometry.h's
// pair_force on one pair of triangles), timed on a fixed set of pairs, so
// that a change of the kernel can be measured without the scene benches'
// noise (their contact states differ from one process to the next).
//
//   contact_pair_kernel [PAIRS] [REPEATS]
//
// PAIRS pairs of unit right triangles (default 4,096), each rotated at
// random, the target shifted so that about three in five overlap, with
// random free edges (1 to 7 as bits) on each side; the best of REPEATS
// passes (default 200) in ns per pair, and a checksum of the forces.
//
// Against an older kernel (before 2026-12-21's twelfth session, whose
// caller ran separated() before pair_force()): compile this file against
// that header with -DFDEM_SEPARATE_TEST, e.g.
//   mkdir -p /tmp/old/fdem/discrete && git show
//   6b12ef6:include/fdem/discrete/contact_geometry.h >
//   /tmp/old/fdem/discrete/contact_geometry.h g++ -O3 -march=native
//   -DFDEM_SEPARATE_TEST -I/tmp/old bench/contact_pair_kernel.cc -o
//   /tmp/old/kernel
#include <fdem/discrete/contact_geometry.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

int
main(int argc, char **argv)
{
  using namespace fdem::contact_geometry;
  const int       n       = argc > 1 ? std::atoi(argv[1]) : 4096;
  const int       repeats = argc > 2 ? std::atoi(argv[2]) : 200;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double>                    X(12 * std::size_t(n));
  std::vector<unsigned char>             free_c(n), free_t(n);
  for (int k = 0; k < n; ++k)
    {
      double *x = &X[12 * std::size_t(k)];
      for (int t = 0; t < 2; ++t)
        {
          const double a = u(rng) * M_PI, ca = std::cos(a), sa = std::sin(a);
          const double ox      = t ? 0.5 + 0.3 * u(rng) : 0,
                       oy      = t ? 0.3 * u(rng) : 0;
          const double P[3][2] = {{0, 0}, {1, 0}, {0, 1}};
          for (int i = 0; i < 3; ++i)
            {
              x[6 * t + 2 * i]     = ox + ca * P[i][0] - sa * P[i][1];
              x[6 * t + 2 * i + 1] = oy + sa * P[i][0] + ca * P[i][1];
            }
        }
      free_c[k] = 1 + rng() % 7;
      free_t[k] = 1 + rng() % 7;
    }
  double best = 1e300, checksum = 0;
  int    with_force = 0;
  for (int rep = 0; rep < repeats; ++rep)
    {
      const auto t0   = std::chrono::steady_clock::now();
      double     sum  = 0;
      int        hits = 0;
      for (int k = 0; k < n; ++k)
        {
          double Xk[6][2];
          for (int i = 0; i < 6; ++i)
            {
              Xk[i][0] = X[12 * std::size_t(k) + 2 * i];
              Xk[i][1] = X[12 * std::size_t(k) + 2 * i + 1];
            }
          PairForce r;
#ifdef FDEM_SEPARATE_TEST
          if (separated(Xk))
            continue;
#endif
          if (!pair_force(Xk, free_c[k], free_t[k], 1e10, r))
            continue;
          ++hits;
          sum += r.w + r.f[0][0] + r.P[0];
        }
      const double dt =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
          .count();
      best       = std::min(best, dt);
      checksum   = sum;
      with_force = hits;
    }
  std::printf("contact pair kernel: %.1f ns per pair, %d of %d pairs with a "
              "force, checksum %.15g\n",
              1e9 * best / n,
              with_force,
              n,
              checksum);
}
