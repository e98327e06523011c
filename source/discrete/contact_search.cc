#include <fdem/base/checkpoint_transfer.h>
#include <fdem/base/errors.h>
#include <fdem/base/parallel.h>
#include <fdem/discrete/contact_search.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fdem
{
  bool
  ContactSearch::update(const NodalState &s)
  {
    if (!dirty && buffer > 0)
      {
        const double limit = 0.25 * buffer * buffer;
        bool         moved = false;
        for (std::size_t k = 0; k < moving.size() && !moved; ++k)
          {
            const unsigned int i  = moving[k];
            const double       dx = s.x[i] - x_built[k];
            const double       dy = s.y[i] - y_built[k];
            moved                 = dx * dx + dy * dy > limit;
          }
        if (!moved)
          {
            bool changed = false;
            if (insert_changes(s, changed))
              return changed;
          }
      }
    rebuild(s);
    return true;
  }

  namespace
  {
    // A box (x min, x max, y min, y max) extended to hold (x, y), and
    // grown by m on every side.
    inline void
    extend_box(double *b, const double x, const double y)
    {
      b[0] = std::min(b[0], x);
      b[1] = std::max(b[1], x);
      b[2] = std::min(b[2], y);
      b[3] = std::max(b[3], y);
    }
    inline void
    grow_box(double *b, const double m)
    {
      b[0] -= m;
      b[1] += m;
      b[2] -= m;
      b[3] += m;
    }

    // The nodes of the contact triangles, each once, in the order the
    // triangles first reach them (rigid points excluded).
    void
    watched_nodes(const std::vector<ContactSearch::Triangle> &triangles,
                  const unsigned int                          n_nodes,
                  std::vector<unsigned int>                  &moving,
                  std::vector<unsigned int>                  &watch_slot)
    {
      const unsigned int none = std::numeric_limits<unsigned int>::max();
      watch_slot.assign(n_nodes, none);
      moving.clear();
      for (const auto &t : triangles)
        for (const unsigned int p : t.point)
          if (p < n_nodes && watch_slot[p] == none)
            {
              watch_slot[p] = moving.size();
              moving.push_back(p);
            }
    }

    // The box of each triangle grown by m (xmin, xmax, ymin, ymax per
    // triangle), and the bounds and the largest side of them all.
    struct Extent
    {
      double xmin, xmax, ymin, ymax, D;
    };

    Extent
    grow_boxes(const ContactSearch &search,
               const NodalState    &s,
               const double         m,
               std::vector<double> &box)
    {
      const auto &triangles = search.triangles();
      double      xmin = std::numeric_limits<double>::max(), ymin = xmin;
      double      xmax = -xmin, ymax = -xmin, D = 0;
      for (std::size_t i = 0; i < triangles.size(); ++i)
        {
          const double big  = std::numeric_limits<double>::max();
          double       b[4] = {big, -big, big, -big};
          const auto  &t    = triangles[i];
          for (const unsigned int p : t.point)
            extend_box(b, search.px(s, p), search.py(s, p));
          grow_box(b, m);
          std::copy(b, b + 4, box.begin() + 4 * i);
          D    = std::max({D, b[1] - b[0], b[3] - b[2]});
          xmin = std::min(xmin, b[0]);
          xmax = std::max(xmax, b[1]);
          ymin = std::min(ymin, b[2]);
          ymax = std::max(ymax, b[3]);
        }
      return {xmin, xmax, ymin, ymax, D};
    }

    // Bins each box by its centre into the nx x ny cells of size h from
    // (xmin, ymin): a list per cell (head, next); returns the cell of each.
    std::vector<unsigned int>
    bin_boxes(const std::vector<double> &box,
              const double               xmin,
              const double               ymin,
              const double               h,
              const unsigned int         nx,
              const unsigned int         ny,
              std::vector<unsigned int> &head,
              std::vector<unsigned int> &next)
    {
      const std::size_t         nt = box.size() / 4;
      std::vector<unsigned int> cell_of(nt);
      for (std::size_t i = 0; i < nt; ++i)
        {
          const double       cx = 0.5 * (box[4 * i] + box[4 * i + 1]);
          const double       cy = 0.5 * (box[4 * i + 2] + box[4 * i + 3]);
          const unsigned int ix =
            std::min(nx - 1, static_cast<unsigned int>((cx - xmin) / h));
          const unsigned int iy =
            std::min(ny - 1, static_cast<unsigned int>((cy - ymin) / h));
          cell_of[i]       = iy * nx + ix;
          next[i]          = head[cell_of[i]];
          head[cell_of[i]] = i;
        }
      return cell_of;
    }

    // The grid indices of the search are casts of coordinates: a position
    // that is not finite, or a scene spread over more than 2^31 cells of
    // the largest box, would be undefined behaviour there. The driver's
    // per-step guard stops a NaN or Inf before it gets here; this is the
    // last line.
    void
    check_extent(const double xmin,
                 const double xmax,
                 const double ymin,
                 const double ymax,
                 const double D)
    {
      if (!std::isfinite(xmin + xmax + ymin + ymax + D) ||
          !(D > 0 && (xmax - xmin) <= 1e9 * D && (ymax - ymin) <= 1e9 * D))
        throw RunError("contact search: the surface triangles span (" +
                       std::to_string(xmin) + ", " + std::to_string(ymin) +
                       ") to (" + std::to_string(xmax) + ", " +
                       std::to_string(ymax) +
                       ") m, which is not finite or more than 1e9 times the "
                       "largest triangle: a position is NaN or Inf, or a "
                       "body has flown off");
    }

    // Grows the cell size h (from the largest box) while the grid over a
    // width x height region would have many more cells than the nt
    // triangles (which keeps the cost linear in nt).
    void
    grid_size(const double      width,
              const double      height,
              const std::size_t nt,
              double           &h,
              unsigned int     &nx,
              unsigned int     &ny)
    {
      for (;;)
        {
          nx = static_cast<unsigned int>(width / h) + 1;
          ny = static_cast<unsigned int>(height / h) + 1;
          if (double(nx) * ny <= 4. * nt + 64)
            break;
          h *= 1.5;
        }
    }

    // The pairs of the chunks' lists ordered by first triangle (a
    // counting sort); returns where the pairs of each first triangle
    // start.
    std::vector<unsigned int>
    sort_by_first(
      const std::vector<std::vector<std::pair<unsigned int, unsigned int>>>
                                                         &found,
      const std::size_t                                   nt,
      std::vector<std::pair<unsigned int, unsigned int>> &candidates)
    {
      std::vector<unsigned int> start(nt + 1, 0);
      for (const auto &list : found)
        for (const auto &p : list)
          ++start[p.first + 1];
      for (std::size_t i = 0; i < nt; ++i)
        start[i + 1] += start[i];
      candidates.resize(start[nt]);
      std::vector<unsigned int> pos(start.begin(), start.end() - 1);
      for (const auto &list : found)
        for (const auto &p : list)
          candidates[pos[p.first]++] = p;
      return start;
    }
    // Within the run of each first triangle, the pairs by the group of the
    // second triangle, then by its index (on the threads).
    void
    sort_runs_by_group(
      const std::vector<ContactSearch::Triangle>         &triangles,
      const std::vector<unsigned int>                    &start,
      std::vector<std::pair<unsigned int, unsigned int>> &candidates)
    {
      const std::size_t nt = start.size() - 1;
      parallel::for_range(nt, [&](const std::size_t i0, const std::size_t i1) {
        for (std::size_t i = i0; i < i1; ++i)
          std::sort(candidates.begin() + start[i],
                    candidates.begin() + start[i + 1],
                    [&triangles](const auto &a, const auto &b) {
                      const std::uint64_t ga = triangles[a.second].group;
                      const std::uint64_t gb = triangles[b.second].group;
                      return ga < gb || (ga == gb && a.second < b.second);
                    });
      });
    }
  } // namespace

  void
  ContactSearch::watch_from(const NodalState &s)
  {
    watched_nodes(triangles_, n_nodes, moving, watch_slot);
    x_built.resize(moving.size());
    y_built.resize(moving.size());
    for (std::size_t k = 0; k < moving.size(); ++k)
      {
        x_built[k] = s.x[moving[k]];
        y_built[k] = s.y[moving[k]];
      }
    n_binned       = triangles_.size();
    bins_valid     = false;
    listed_version = version_;
    listed_group.resize(n_binned);
    for (std::size_t i = 0; i < n_binned; ++i)
      listed_group[i] = triangles_[i].group;
  }

  void
  ContactSearch::rebuild(const NodalState &s)
  {
    ++rebuilds;
    dirty                = false;
    const std::size_t nt = triangles_.size();
    candidates_.clear();

    watch_from(s);
    box.resize(4 * nt);
    if (nt < 2)
      return;

    // Boxes grown by half the buffer.
    const double m    = 0.5 * buffer;
    const Extent e    = grow_boxes(*this, s, m, box);
    const double xmin = e.xmin, xmax = e.xmax, ymin = e.ymin, ymax = e.ymax,
                 D = e.D;
    check_extent(xmin, xmax, ymin, ymax, D);
    // Cell size: the largest box, grown if the grid would have many more
    // cells than triangles (which keeps the cost linear in nt).
    double       h  = D;
    unsigned int nx = 1, ny = 1;
    grid_size(xmax - xmin, ymax - ymin, nt, h, nx, ny);
    const unsigned int none = std::numeric_limits<unsigned int>::max();
    head.assign(std::size_t(nx) * ny, none);
    next.assign(nt, none);
    const std::vector<unsigned int> cell_of =
      bin_boxes(box, xmin, ymin, h, nx, ny, head, next);
    bin_of     = cell_of;
    bin_x0     = xmin;
    bin_y0     = ymin;
    bin_h      = h;
    bin_nx     = nx;
    bin_ny     = ny;
    bins_valid = true;
    // Centres of two overlapping boxes are less than h apart in x and in
    // y, so the partner is in one of the 3 x 3 cells around. Each chunk of
    // first triangles lists its pairs (on the threads); the order of the
    // lists does not matter, the sort below fixes the order of the result.
    const std::size_t n_chunks =
      (nt + parallel::chunk_size - 1) / parallel::chunk_size;
    std::vector<std::vector<std::pair<unsigned int, unsigned int>>> found(
      n_chunks);
    parallel::for_range(nt, [&](const std::size_t i0, const std::size_t i1) {
      for (std::size_t i = i0; i < i1; ++i)
        {
          auto              &out = found[i / parallel::chunk_size];
          const unsigned int ix = cell_of[i] % nx, iy = cell_of[i] / nx;
          const auto        &ti = triangles_[i];
          for (unsigned int jy = (iy > 0 ? iy - 1 : 0);
               jy <= std::min(ny - 1, iy + 1);
               ++jy)
            for (unsigned int jx = (ix > 0 ? ix - 1 : 0);
                 jx <= std::min(nx - 1, ix + 1);
                 ++jx)
              for (unsigned int j = head[jy * nx + jx]; j != none; j = next[j])
                {
                  if (j <= i)
                    continue;
                  const auto &tj = triangles_[j];
                  if (ti.group == tj.group || (ti.rigid && tj.rigid))
                    continue;
                  if (box[4 * i] > box[4 * j + 1] ||
                      box[4 * j] > box[4 * i + 1] ||
                      box[4 * i + 2] > box[4 * j + 3] ||
                      box[4 * j + 2] > box[4 * i + 3])
                    continue;
                  if (ti.group < tj.group)
                    out.emplace_back(i, j);
                  else
                    out.emplace_back(j, i);
                }
        }
    });
    // Order by first triangle (counting sort), then by the group of the
    // second within the short run of each first triangle.
    const std::vector<unsigned int> start =
      sort_by_first(found, nt, candidates_);
    sort_runs_by_group(triangles_, start, candidates_);
  }

  bool
  ContactSearch::bin_new_triangles(const NodalState &s)
  {
    const unsigned int none = std::numeric_limits<unsigned int>::max();
    const double       m    = 0.5 * buffer;
    // A new triangle's box around the positions its points are watched
    // from: the last rebuild's for a watched node, now for a node watched
    // from now on. Each point stays within half the buffer of it until the
    // next rebuild, so the box grown by that holds the triangle until
    // then, as the rebuild's boxes do. It must fit the bins (one bin, the
    // largest box, around each centre); else the list is rebuilt.
    for (std::size_t i = n_binned; i < triangles_.size(); ++i)
      {
        const double big  = std::numeric_limits<double>::max();
        double       b[4] = {big, -big, big, -big};
        for (const unsigned int p : triangles_[i].point)
          {
            double x, y;
            if (p >= n_nodes)
              {
                x = rigid_x[p - n_nodes];
                y = rigid_y[p - n_nodes];
              }
            else
              {
                if (watch_slot[p] == none)
                  {
                    watch_slot[p] = moving.size();
                    moving.push_back(p);
                    x_built.push_back(s.x[p]);
                    y_built.push_back(s.y[p]);
                  }
                x = x_built[watch_slot[p]];
                y = y_built[watch_slot[p]];
              }
            extend_box(b, x, y);
          }
        grow_box(b, m);
        const double fx = (0.5 * (b[0] + b[1]) - bin_x0) / bin_h;
        const double fy = (0.5 * (b[2] + b[3]) - bin_y0) / bin_h;
        if (!(b[1] - b[0] <= bin_h && b[3] - b[2] <= bin_h && fx >= 0 &&
              fy >= 0 && fx < bin_nx && fy < bin_ny))
          return false;
        const unsigned int bin =
          std::min(bin_ny - 1, static_cast<unsigned int>(fy)) * bin_nx +
          std::min(bin_nx - 1, static_cast<unsigned int>(fx));
        box.insert(box.end(), b, b + 4);
        bin_of.push_back(bin);
        next.push_back(head[bin]);
        head[bin] = i;
        listed_group.push_back(triangles_[i].group);
      }
    return true;
  }

  void
  ContactSearch::new_pairs(
    const std::vector<unsigned int>                    &C,
    const std::vector<char>                            &mark,
    const std::size_t                                   n_old,
    std::vector<std::pair<unsigned int, unsigned int>> &extra) const
  {
    const unsigned int none = std::numeric_limits<unsigned int>::max();
    // In the bins around each changed triangle, the partners of different
    // groups now whose boxes overlap and that were not listed (both binned
    // before, of different groups then). A pair of two changed triangles
    // is taken from the higher one.
    for (const unsigned int c : C)
      {
        const unsigned int ix = bin_of[c] % bin_nx, iy = bin_of[c] / bin_nx;
        const auto        &tc = triangles_[c];
        const double      *bc = &box[4 * c];
        for (unsigned int jy = (iy > 0 ? iy - 1 : 0);
             jy <= std::min(bin_ny - 1, iy + 1);
             ++jy)
          for (unsigned int jx = (ix > 0 ? ix - 1 : 0);
               jx <= std::min(bin_nx - 1, ix + 1);
               ++jx)
            for (unsigned int j = head[jy * bin_nx + jx]; j != none;
                 j              = next[j])
              {
                             if (j == c || (mark[j] && j < c))
                  continue;
                const auto &tj = triangles_[j];
                             if (tc.group == tj.group || (tc.rigid && tj.rigid))
                  continue;
                const double *bj = &box[4 * j];
                             if (bc[0] > bj[1] || bj[0] > bc[1] || bc[2] > bj[3] ||
                    bj[2] > bc[3])
                  continue;
                if (c < n_old && j < n_old &&
                    listed_group[c] != listed_group[j])
                  continue;
                extra.push_back(tc.group < tj.group ? std::make_pair(c, j) :
                                                      std::make_pair(j, c));
              }
      }
  }

  bool
  ContactSearch::insert_changes(const NodalState &s, bool &changed)
  {
    changed = false;
    // Triangles and groups change only through open_faces() (add_triangles
    // and set_n_nodes ask for a rebuild): without it, nothing to look at.
    if (version_ == listed_version)
      return true;
    listed_version       = version_;
    const std::size_t nt = triangles_.size();
    // The triangles whose pairs are not listed as they are now: regrouped
    // ones (a cell on a new crack, the part of a fragment that broke off),
    // then the new ones, in ascending order.
    std::vector<unsigned int> C;
    for (std::size_t i = 0; i < n_binned; ++i)
      if (triangles_[i].group != listed_group[i])
        C.push_back(i);
    if (C.empty() && nt == n_binned)
      return true;
    if (!bins_valid)
      return false;
    const std::size_t n_old = n_binned;
    if (!bin_new_triangles(s))
      return false;
    for (std::size_t i = n_old; i < nt; ++i)
      C.push_back(i);
    n_binned = nt;

    auto &mark = mark_;
    mark.assign(nt, 0);
    for (const unsigned int c : C)
      mark[c] = 1;
    // Listed pairs of a changed triangle, turned by the new groups; the
    // others keep their place (moved forward in the list itself: a copy of
    // the list was its largest array at the moment of the change).
    std::vector<std::pair<unsigned int, unsigned int>> extra;
    std::size_t                                        n_kept = 0;
    for (std::size_t q = 0; q < candidates_.size(); ++q)
      {
        const auto [a, b] = candidates_[q];
        if (!(mark[a] | mark[b]))
          candidates_[n_kept++] = {a, b};
        else if (triangles_[a].group < triangles_[b].group)
          extra.emplace_back(a, b);
        else if (triangles_[b].group < triangles_[a].group)
          extra.emplace_back(b, a);
      }
    new_pairs(C, mark, n_old, extra);
    for (const unsigned int c : C)
      listed_group[c] = triangles_[c].group;
    // The order of the list: by first triangle, then the group of the
    // second, then the second.
    const auto before = [this](const std::pair<unsigned int, unsigned int> &a,
                               const std::pair<unsigned int, unsigned int> &b) {
      if (a.first != b.first)
        return a.first < b.first;
      const std::uint64_t ga = triangles_[a.second].group;
      const std::uint64_t gb = triangles_[b.second].group;
      return ga < gb || (ga == gb && a.second < b.second);
    };
    std::sort(extra.begin(), extra.end(), before);
    // The merge of the kept pairs (the front of the list) and the new ones,
    // from the back, where nothing unread is overwritten; of equal pairs
    // the kept one comes first, as in std::merge.
    candidates_.resize(n_kept + extra.size());
    std::size_t i = n_kept, j = extra.size(), w = candidates_.size();
    while (j > 0)
      if (i > 0 && before(extra[j - 1], candidates_[i - 1]))
        candidates_[--w] = candidates_[--i];
      else
        candidates_[--w] = extra[--j];
    changed = true;
    return true;
  }

  void
  ContactSearch::rebin()
  {
    const unsigned int none = std::numeric_limits<unsigned int>::max();
    watch_slot.assign(n_nodes, none);
    for (std::size_t k = 0; k < moving.size(); ++k)
      watch_slot[moving[k]] = k;
    if (!bins_valid)
      return;
    head.assign(std::size_t(bin_nx) * bin_ny, none);
    next.assign(n_binned, none);
    bin_of = bin_boxes(box, bin_x0, bin_y0, bin_h, bin_nx, bin_ny, head, next);
  }

  void
  ContactSearch::transfer(const CheckpointGroup &g, const bool loading)
  {
    unsigned long n_rigid = rigid_x.size();
    fdem::transfer(g, loading, "n_rigid_points", n_rigid);
    if (loading && n_rigid != rigid_x.size())
      throw InputError(g.file() + ": the rigid walls of the checkpoint (" +
                       std::to_string(n_rigid) +
                       " points) differ from the scene's (" +
                       std::to_string(rigid_x.size()) + ")");
    auto &t = triangles_;
    transfer_member(g, loading, "triangle_owner", t, &Triangle::owner);
    transfer_member(g, loading, "triangle_cell", t, &Triangle::cell);
    transfer_member(g, loading, "triangle_group", t, &Triangle::group);
    transfer_member(
      g, loading, "triangle_free_edges", t, &Triangle::free_edges);
    transfer_member(g, loading, "triangle_rigid", t, &Triangle::rigid);
    // Three per triangle, after the members that sized the list.
    transfer_member(g, loading, "triangle_points", t, &Triangle::point);
    fdem::transfer(g, loading, "candidates", candidates_);
    fdem::transfer(g, loading, "moving", moving);
    fdem::transfer(g, loading, "x_built", x_built);
    fdem::transfer(g, loading, "y_built", y_built);
    fdem::transfer(g, loading, "dirty", dirty);
    fdem::transfer(g, loading, "rebuilds", rebuilds);
    fdem::transfer(g, loading, "version", version_);
    // The bins of the last rebuild (checkpoints of 2026-12-20 on; an older
    // one rebuilds the list at its first crack).
    if (!loading || g.exists("bin_box"))
      {
        fdem::transfer(g, loading, "bin_box", box);
        fdem::transfer(g, loading, "bin_listed_group", listed_group);
        fdem::transfer(g, loading, "bin_n_binned", n_binned);
        fdem::transfer(g, loading, "bin_valid", bins_valid);
        fdem::transfer(g, loading, "bin_x0", bin_x0);
        fdem::transfer(g, loading, "bin_y0", bin_y0);
        fdem::transfer(g, loading, "bin_h", bin_h);
        fdem::transfer(g, loading, "bin_nx", bin_nx);
        fdem::transfer(g, loading, "bin_ny", bin_ny);
      }
    else
      {
        bins_valid = false;
        n_binned   = triangles_.size();
        box.assign(4 * std::size_t(n_binned), 0.);
        listed_group.resize(n_binned);
        for (std::size_t i = 0; i < n_binned; ++i)
          listed_group[i] = triangles_[i].group;
      }
    if (!loading)
      return;
    if (box.size() != 4 * std::size_t(n_binned) ||
        listed_group.size() != n_binned || n_binned > t.size())
      throw InputError(g.file() +
                       ": the contact search's bins of the checkpoint do not "
                       "match its triangles");
    rebin();
    for (const auto &tri : t)
      for (const unsigned int p : tri.point)
        if (p >= n_nodes + rigid_x.size())
          throw InputError(g.file() +
                           ": a contact triangle of the checkpoint names a "
                           "node that the scene does not have");
    resync_surfaces();
  }
} // namespace fdem
