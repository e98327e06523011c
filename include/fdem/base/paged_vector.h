#ifndef fdem_base_paged_vector_h
#define fdem_base_paged_vector_h

#include <cstddef>
#include <memory>
#include <vector>

namespace fdem
{
  // A growing array in pages of 2^page_bits elements that never move: it
  // grows by one page at a time, where a std::vector that doubles holds its
  // old and its new storage at once (three times what it needs, at the
  // moment of growing) and keeps up to twice what it needs after. For the
  // per-event records of a long run (softening interfaces, cracks), whose
  // number is not known in advance and can reach the number of interfaces.
  template <typename T, unsigned int page_bits = 10>
  class PagedVector
  {
  public:
    static constexpr std::size_t page_size = std::size_t(1) << page_bits;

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
    T &
    operator[](const std::size_t i)
    {
      return pages[i >> page_bits][i & (page_size - 1)];
    }
    const T &
    operator[](const std::size_t i) const
    {
      return pages[i >> page_bits][i & (page_size - 1)];
    }
    T &
    back()
    {
      return (*this)[n - 1];
    }
    // Appends a value-initialised element.
    T &
    emplace_back()
    {
      if (n == pages.size() * page_size)
        pages.emplace_back(new T[page_size]());
      T &t = (*this)[n++];
      t    = T();
      return t;
    }
    T &
    push_back(const T &v)
    {
      return emplace_back() = v;
    }
    // Frees the pages.
    void
    clear()
    {
      pages.clear();
      n = 0;
    }

  private:
    std::vector<std::unique_ptr<T[]>> pages;
    std::size_t                       n = 0;
  };
} // namespace fdem

#endif
