// FlatMap (base/flat_map.h) against std::map over a long random sequence of
// insertions, look-ups and clears, with keys made as the rigid-body
// contact damping makes them (packed pairs of small labels, and wall
// labels near the top of the 32-bit range), so that the map grows many
// times and its probe runs wrap around the end of the table. Any entry
// that one holds and the other does not, or with a different value, is
// counted; the output lists the counts.
#include <fdem/base/flat_map.h>

#include "../tests.h"

#include <cstdint>
#include <map>
#include <random>

int
main()
{
  std::ofstream                 out("output");
  std::mt19937_64               rng(7);
  fdem::FlatMap<long>           flat;
  std::map<std::uint64_t, long> ref;
  unsigned long                 mismatches = 0, n_ops = 0;
  const auto                    key = [&]() {
    std::uniform_int_distribution<std::uint32_t> label(0, 3000);
    std::uint32_t                                a = label(rng), b = label(rng);
    if (rng() % 10 == 0)
      b = 0xF0000000u + rng() % 4; // a wall
    return a < b ? (std::uint64_t(a) << 32) | b : (std::uint64_t(b) << 32) | a;
  };
  const auto check_all = [&]() {
    if (flat.size() != ref.size())
      ++mismatches;
    for (const auto &[k, v] : ref)
      {
        const long *p = flat.find(k);
        if (p == nullptr || *p != v)
          ++mismatches;
      }
    unsigned long n = 0;
    flat.for_each([&](const std::uint64_t k, const long v) {
      ++n;
      const auto it = ref.find(k);
      if (it == ref.end() || it->second != v)
        ++mismatches;
    });
    if (n != ref.size())
      ++mismatches;
  };
  std::size_t largest = 0;
  for (unsigned int round = 0; round < 40; ++round)
    {
      for (unsigned int i = 0; i < 20000; ++i, ++n_ops)
        {
          const std::uint64_t k  = key();
          const unsigned int  op = rng() % 10;
          if (op < 5)
            {
              bool       inserted;
              long      &v   = flat.insert(k, inserted);
              const bool had = ref.count(k) != 0;
              if (inserted == had || (!inserted && v != ref[k]))
                ++mismatches;
              v = ref[k] = long(rng() % 1000000);
            }
          else
            {
              const long *p  = flat.find(k);
              const auto  it = ref.find(k);
              if ((p == nullptr) != (it == ref.end()) ||
                  (p != nullptr && *p != it->second))
                ++mismatches;
            }
          largest = std::max(largest, ref.size());
        }
      check_all();
      if (round % 13 == 12)
        {
          flat.clear();
          ref.clear();
          check_all();
        }
    }
  out << "operations " << n_ops << "\n";
  out << "largest size " << (largest > 10000 ? "above 10000" : "small") << "\n";
  out << "mismatches " << mismatches << "\n";
}
