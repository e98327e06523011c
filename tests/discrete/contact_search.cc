// The broad phase of the contact search (cell binning after Munjiza's NBS
// with a Verlet buffer) finds exactly the pairs of triangles of different
// groups whose bounding boxes, grown by half the buffer, overlap: compared
// with the all-pairs check on random triangles of very different sizes, at
// two scene sizes. The candidate list is kept while no point has moved more
// than half the buffer, and rebuilt when one has.
#include <fdem/discrete/contact_search.h>

#include "../tests.h"

#include <algorithm>
#include <random>
#include <set>

namespace
{
  bool
  same_as_all_pairs(const unsigned int n, const double buffer)
  {
    std::mt19937                           gen(n);
    std::uniform_real_distribution<double> pos(0, std::sqrt(double(n)));
    std::uniform_real_distribution<double> size(0.01, 0.5);
    fdem::NodalState                       s;
    s.resize(3 * n);
    fdem::ContactSearch cs;
    cs.set_n_nodes(3 * n);
    cs.set_buffer(buffer);
    std::vector<fdem::ContactSearch::Triangle> tris;
    for (unsigned int i = 0; i < n; ++i)
      {
        const double x = pos(gen), y = pos(gen), h = size(gen);
        s.x[3 * i]     = x;
        s.y[3 * i]     = y;
        s.x[3 * i + 1] = x + h;
        s.y[3 * i + 1] = y;
        s.x[3 * i + 2] = x;
        s.y[3 * i + 2] = y + h;
        fdem::ContactSearch::Triangle t;
        t.point = {{3 * i, 3 * i + 1, 3 * i + 2}};
        t.owner = i % 7;
        t.cell  = i;
        t.group = fdem::ContactSearch::group_of(i % 7, 0);
        tris.push_back(t);
      }
    cs.add_triangles(tris);
    cs.update(s);
    std::set<std::pair<unsigned int, unsigned int>> grid, all;
    for (const auto &p : cs.candidates())
      grid.insert({std::min(p.first, p.second), std::max(p.first, p.second)});
    const double m = 0.5 * buffer;
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int j = i + 1; j < n; ++j)
        {
          if (tris[i].group == tris[j].group)
            continue;
          auto lo = [&](unsigned int k, const std::vector<double> &c) {
            return std::min({c[3 * k], c[3 * k + 1], c[3 * k + 2]}) - m;
          };
          auto hi = [&](unsigned int k, const std::vector<double> &c) {
            return std::max({c[3 * k], c[3 * k + 1], c[3 * k + 2]}) + m;
          };
          if (lo(i, s.x) <= hi(j, s.x) && lo(j, s.x) <= hi(i, s.x) &&
              lo(i, s.y) <= hi(j, s.y) && lo(j, s.y) <= hi(i, s.y))
            all.insert({i, j});
        }
    return grid == all && !grid.empty();
  }
} // namespace

int
main()
{
  fdem_test::Log log;
  for (const unsigned int n : {300u, 3000u})
    log.check_true("candidates of " + std::to_string(n) +
                     " random triangles equal the all-pairs check",
                   same_as_all_pairs(n, 0.05));

  // Verlet buffer: moving a point by less than half the buffer keeps the
  // list, by more rebuilds it.
  fdem::NodalState s;
  s.resize(6);
  const double X[6] = {0, 1, 0, 1.2, 2.2, 1.2};
  const double Y[6] = {0, 0, 1, 0, 0, 1};
  for (unsigned int i = 0; i < 6; ++i)
    {
      s.x[i] = X[i];
      s.y[i] = Y[i];
    }
  fdem::ContactSearch cs;
  cs.set_n_nodes(6);
  cs.set_buffer(0.1);
  fdem::ContactSearch::Triangle a, b;
  a.point = {{0, 1, 2}};
  a.owner = 0;
  a.cell  = 0;
  a.group = 0;
  b.point = {{3, 4, 5}};
  b.owner = 1;
  b.cell  = 0;
  b.group = fdem::ContactSearch::group_of(1, 0);
  cs.add_triangles({a, b});
  cs.update(s);
  log.check_true("two triangles 0.2 m apart are no candidates (buffer 0.1 m)",
                 cs.candidates().empty());
  s.x[3] -= 0.04;
  log.check_true("a move of 0.04 m keeps the list", !cs.update(s));
  s.x[3] -= 0.02;
  log.check_true("a move of 0.06 m rebuilds it", cs.update(s));
  s.x[3] -= 0.08;
  cs.update(s);
  log.check_true("at 0.06 m apart they are candidates",
                 cs.candidates().size() == 1);
}
