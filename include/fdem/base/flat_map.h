#ifndef fdem_base_flat_map_h
#define fdem_base_flat_map_h

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fdem
{
  // A hash map from 64-bit keys to values in one flat array (open
  // addressing, linear probing), for the look-ups of a step's hot loops:
  // std::unordered_map allocates a node per entry, and its clear() frees
  // them one by one (the rigid-body contact damping's map of the step's
  // fragment pairs spent more in clear(), find() and operator new than in
  // its own sums: perf of a cracking body). clear() is O(1) here: a slot is
  // in use when it carries the map's current stamp. There is no erase: to
  // drop entries, build a new map of those that stay.
  //
  // References to values stay valid until an insertion grows the map.
  template <typename V>
  class FlatMap
  {
  public:
    std::size_t
    size() const
    {
      return n;
    }
    bool
    empty() const
    {
      return n == 0;
    }

    void
    clear()
    {
      n = 0;
      if (++stamp == 0)
        {
          // The stamp wrapped: every slot is marked free again.
          for (auto &s : slots)
            s.stamp = 0;
          stamp = 1;
        }
    }


    V *
    find(const std::uint64_t key)
    {
      if (slots.empty())
        return nullptr;
      for (std::size_t i = home(key);; i = (i + 1) & mask)
        {
          Slot &s = slots[i];
          if (s.stamp != stamp)
            return nullptr;
          if (s.key == key)
            return &s.value;
        }
    }
    // The value of key, value-initialised if it was not there; `inserted`
    // says which.
    V &
    insert(const std::uint64_t key, bool &inserted)
    {
      if (2 * (n + 1) > slots.size())
        grow();
      for (std::size_t i = home(key);; i = (i + 1) & mask)
        {
          Slot &s = slots[i];
          if (s.stamp != stamp)
            {
              s.stamp = stamp;
              s.key   = key;
              s.value = V();
              ++n;
              inserted = true;
              return s.value;
            }
          if (s.key == key)
            {
              inserted = false;
              return s.value;
            }
        }
    }
    V &
    operator[](const std::uint64_t key)
    {
      bool inserted;
      return insert(key, inserted);
    }

    // Calls f(key, value) for every entry, in the order of the slots (not
    // of the keys).
    template <typename F>
    void
    for_each(F &&f) const
    {
      for (const auto &s : slots)
        if (s.stamp == stamp)
          f(s.key, s.value);
    }

  private:
    struct Slot
    {
      std::uint64_t key   = 0;
      std::uint32_t stamp = 0;
      V             value = V();
    };

    std::size_t
    home(const std::uint64_t key) const
    {
      // Fibonacci hashing: the keys are packed pairs of small labels.
      return std::size_t((key * 0x9E3779B97F4A7C15ull) >> shift);
    }

    void
    grow()
    {
      std::vector<Slot>   old = std::move(slots);
      const std::uint32_t s0  = stamp;
      const std::size_t   m   = old.empty() ? 16 : 2 * old.size();
      slots.assign(m, Slot());
      mask  = m - 1;
      shift = 64;
      for (std::size_t b = m; b > 1; b >>= 1)
        --shift;
      stamp = 1;
      n     = 0;
      for (const auto &s : old)
        if (s.stamp == s0)
          {
            bool inserted;
            insert(s.key, inserted) = s.value;
          }
    }

    std::vector<Slot> slots;
    std::size_t       n     = 0;
    std::size_t       mask  = 0;
    unsigned int      shift = 64;
    std::uint32_t     stamp = 1;
  };
} // namespace fdem

#endif
