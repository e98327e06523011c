#ifndef fdem_base_parallel_h
#define fdem_base_parallel_h

#include <deal.II/base/multithread_info.h>
#include <deal.II/base/parallel.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace fdem
{
  // Loops of the time step over threads. The work [0, n) is cut into chunks
  // of a fixed size that does not depend on the number of threads; deal.II's
  // task scheduler (TBB) runs the chunks, so MultithreadInfo's thread limit
  // (fdem --threads N, FDEM_THREADS) is honoured. Kernels either write each
  // output from one work item only, or write per-item contributions to a
  // buffer that a second loop gathers per node in a fixed order: the
  // results are then the same, bit for bit, for every thread count.
  namespace parallel
  {
    // Number of work items per chunk.
    constexpr std::size_t chunk_size = 2048;

    inline unsigned int
    n_threads()
    {
      return dealii::MultithreadInfo::n_threads();
    }

    // Work items per chunk of the contact loop: a contact costs about a
    // thousand times a node update, and a scene with a few hundred
    // contacts must still spread them over the threads.
    constexpr std::size_t contact_chunk_size = 32;

    // f(begin, end) over [0, n): one call when one thread runs (or n is
    // one chunk), else one call per chunk of `chunk` items, chunks run by
    // the task scheduler.
    template <typename Function>
    void
    for_range(const std::size_t n,
              const Function   &f,
              const std::size_t chunk = chunk_size)
    {
      if (n == 0)
        return;
      if (n_threads() == 1 || n <= chunk)
        {
          f(std::size_t(0), n);
          return;
        }
      const std::size_t n_chunks = (n + chunk - 1) / chunk;
      dealii::parallel::apply_to_subranges(
        std::size_t(0),
        n_chunks,
        [&](const std::size_t c0, const std::size_t c1) {
          for (std::size_t c = c0; c < c1; ++c)
            f(c * chunk, std::min(n, (c + 1) * chunk));
        },
        1);
    }

    // The sum over [0, n) of f(begin, end), evaluated chunk by chunk and
    // added in the order of the chunks whatever the thread count.
    template <typename Function>
    double
    sum_over_chunks(const std::size_t n, const Function &f)
    {
      const std::size_t n_chunks = (n + chunk_size - 1) / chunk_size;
      if (n_chunks == 0)
        return 0.;
      std::vector<double> part(n_chunks, 0.);
      const auto run = [&](const std::size_t c0, const std::size_t c1) {
        for (std::size_t c = c0; c < c1; ++c)
          part[c] = f(c * chunk_size, std::min(n, (c + 1) * chunk_size));
      };
      if (n_threads() == 1 || n_chunks == 1)
        run(0, n_chunks);
      else
        dealii::parallel::apply_to_subranges(std::size_t(0), n_chunks, run, 1);
      double s = 0;
      for (const double p : part)
        s += p;
      return s;
    }

    // A scatter cut into runs, one per thread, straight to the nodes but
    // for the slots whose node a lower run touches first: those are
    // flagged in `deferred` (per slot) and listed per run in
    // `deferred_slots`, to be added after the runs, run by run, so that
    // each node sums its terms in the serial order. Items
    // [run_begin[r], run_begin[r + 1]) form run r; for_slots(item, visit)
    // calls visit(slot, node) for each slot of an item in the serial order,
    // nodes numbered from 0 to n_nodes.
    template <typename Index, typename ForSlots>
    void
    defer_slots_of_later_runs(
      const std::vector<Index>               &run_begin,
      const std::size_t                       n_slots,
      const std::size_t                       n_nodes,
      const ForSlots                         &for_slots,
      std::vector<unsigned char>             &deferred,
      std::vector<std::vector<unsigned int>> &deferred_slots)
    {
      const std::size_t         n_runs = run_begin.size() - 1;
      constexpr unsigned int    none   = static_cast<unsigned int>(-1);
      std::vector<unsigned int> first_run(n_nodes, none);
      deferred.assign(n_slots, 0);
      deferred_slots.assign(n_runs, {});
      for (unsigned int r = 0; r < n_runs; ++r)
        for (std::size_t e = run_begin[r]; e < run_begin[r + 1]; ++e)
          for_slots(e, [&](const unsigned int slot, const unsigned int node) {
            if (first_run[node] == none)
              first_run[node] = r;
            if (first_run[node] != r)
              {
                deferred[slot] = 1;
                deferred_slots[r].push_back(slot);
              }
          });
    }

    // Incidence of work-item slots on nodes, for the gather of a scatter:
    // for node i, slots[begin[i]] ... slots[begin[i + 1] - 1] in the order
    // in which a serial loop over the items adds to node i.
    struct NodeIncidence
    {
      std::vector<unsigned int> begin;
      std::vector<unsigned int> slots;

      // From the node of every slot (slot s writes to node_of_slot[s]);
      // slots are listed per node in increasing slot order.
      void
      build(const std::vector<unsigned int> &node_of_slot,
            const std::size_t                n_nodes)
      {
        begin.assign(n_nodes + 1, 0);
        for (const unsigned int i : node_of_slot)
          ++begin[i + 1];
        for (std::size_t i = 0; i < n_nodes; ++i)
          begin[i + 1] += begin[i];
        slots.resize(node_of_slot.size());
        std::vector<unsigned int> next(begin.begin(), begin.end() - 1);
        for (unsigned int s = 0; s < node_of_slot.size(); ++s)
          slots[next[node_of_slot[s]]++] = s;
      }

      std::size_t
      n_nodes() const
      {
        return begin.empty() ? 0 : begin.size() - 1;
      }
    };
  } // namespace parallel
} // namespace fdem

#endif
