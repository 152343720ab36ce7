#pragma once
/// @file large_allocator.hpp
/// An allocator for the large arrays of a grid search: on Linux, an allocation of 2 MiB or more
/// is aligned to 2 MiB and advised for transparent huge pages (madvise MADV_HUGEPAGE), so that
/// first touching it costs one page fault per 2 MiB instead of one per 4 KiB (on this project's
/// virtual machine, 72 ms against 2 ms for 32 MiB) and the search's scattered reads miss the
/// TLB less. Elsewhere, or for small arrays, plain operator new.

#include <cstddef>
#include <new>

namespace terramech::detail {

/// Allocates as described above (large_allocator.cpp).
void* large_allocate(std::size_t bytes);
/// Frees what large_allocate gave.
void large_free(void* p, std::size_t bytes) noexcept;

/// A std::allocator for large arrays (see the file's comment).
template <class T>
struct LargeAllocator {
  using value_type = T;
  LargeAllocator() = default;
  template <class U>
  explicit LargeAllocator(const LargeAllocator<U>& /*other*/) noexcept {}
  static_assert(alignof(T) <= __STDCPP_DEFAULT_NEW_ALIGNMENT__,
                "large_allocate aligns as operator new does, or to 2 MiB");
  [[nodiscard]] T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(large_allocate(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept { large_free(p, n * sizeof(T)); }
  friend bool operator==(const LargeAllocator& /*a*/, const LargeAllocator& /*b*/) noexcept {
    return true;
  }
};

}  // namespace terramech::detail
