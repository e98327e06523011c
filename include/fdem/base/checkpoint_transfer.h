// Saving and loading a checkpoint by one function per part of the state
// (doc/architecture.md, "A run").
#ifndef fdem_base_checkpoint_transfer_h
#define fdem_base_checkpoint_transfer_h

#include <fdem/base/checkpoint.h>

#include <array>
#include <cstddef>
#include <iterator>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace fdem
{
  // One name, one place: a value goes to the checkpoint group or comes back
  // from it by the same line, so that what is saved and what is loaded
  // cannot drift apart. A bool or unsigned int scalar is stored as an
  // unsigned long, as CheckpointGroup::read expects it.
  template <typename T>
  void
  transfer(const CheckpointGroup &g,
           const bool             loading,
           const std::string     &name,
           T                     &value)
  {
    if (loading)
      g.read(name, value);
    else if constexpr (std::is_same_v<T, bool> ||
                       std::is_same_v<T, unsigned int>)
      g.write(name, static_cast<unsigned long>(value));
    else
      g.write(name, value);
  }

  // A list of pairs as one dataset (first, second, first, ...).
  template <typename T>
  void
  transfer(const CheckpointGroup        &g,
           const bool                    loading,
           const std::string            &name,
           std::vector<std::pair<T, T>> &pairs)
  {
    std::vector<T> flat;
    if (!loading)
      for (const auto &[a, b] : pairs)
        flat.insert(flat.end(), {a, b});
    transfer(g, loading, name, flat);
    if (!loading)
      return;
    if (flat.size() % 2 != 0)
      throw InputError(g.file() + ": " + name +
                       " of the checkpoint is not a list of pairs");
    pairs.clear();
    for (std::size_t q = 0; q < flat.size(); q += 2)
      pairs.emplace_back(flat[q], flat[q + 1]);
  }

  namespace internal
  {
    // How a member of type F is stored: bool as unsigned char, an enum
    // as int, a number as itself.
    template <typename F>
    using StoredAs =
      std::conditional_t<std::is_same_v<F, bool>,
                         unsigned char,
                         std::conditional_t<std::is_enum_v<F>, int, F>>;

    // The number of values of a fixed-size array member (T[N] or
    // std::array<T, N>); 0 for a scalar.
    template <typename F, typename = void>
    struct ArrayExtent : std::integral_constant<std::size_t, 0>
    {
    };
    template <typename T, std::size_t N>
    struct ArrayExtent<T[N]> : std::integral_constant<std::size_t, N>
    {
    };
    template <typename F>
    struct ArrayExtent<F, std::void_t<decltype(std::tuple_size<F>::value)>>
        : std::integral_constant<std::size_t, std::tuple_size<F>::value>
    {
    };
  } // namespace internal

  // One member of a vector of structs as one dataset, by the same line
  // both ways. A scalar member: loading resizes the vector to the
  // dataset's length. A fixed-size array member (T[N], std::array<T, N>)
  // is N values per element, in element order; it does not resize, so it
  // goes after a scalar member of the same vector, and loading throws
  // InputError if the dataset's length is not N times the vector's.
  template <typename S, typename F>
  void
  transfer_member(const CheckpointGroup &g,
                  const bool             loading,
                  const std::string     &name,
                  std::vector<S>        &v,
                  F S::*m)
  {
    constexpr std::size_t N = internal::ArrayExtent<F>::value;
    if constexpr (N == 0)
      {
        using T = internal::StoredAs<F>;
        std::vector<T> a;
        if (!loading)
          for (const auto &e : v)
            a.push_back(static_cast<T>(e.*m));
        transfer(g, loading, name, a);
        if (!loading)
          return;
        v.resize(a.size());
        for (std::size_t i = 0; i < v.size(); ++i)
          v[i].*m = static_cast<F>(a[i]);
      }
    else
      {
        using T = std::remove_cv_t<
          std::remove_reference_t<decltype((std::declval<S &>().*m)[0])>>;
        std::vector<T> a;
        if (!loading)
          for (const auto &e : v)
            a.insert(a.end(), std::begin(e.*m), std::end(e.*m));
        transfer(g, loading, name, a);
        if (!loading)
          return;
        if (a.size() != N * v.size())
          throw InputError(g.file() + ": " + name + " of the checkpoint has " +
                           std::to_string(a.size()) + " values for " +
                           std::to_string(v.size()) + " entries");
        for (std::size_t i = 0; i < v.size(); ++i)
          for (std::size_t k = 0; k < N; ++k)
            (v[i].*m)[k] = a[N * i + k];
      }
  }

  // A PVD record list (time, file name) as the datasets "times" and
  // "names" (one per line) of g.
  void
  transfer_records(const CheckpointGroup                       &g,
                   bool                                         loading,
                   std::vector<std::pair<double, std::string>> &records);
} // namespace fdem

#endif
