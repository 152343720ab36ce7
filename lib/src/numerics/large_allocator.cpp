#include "terramech/numerics/large_allocator.hpp"

#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace terramech::detail {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;  // x86-64's and arm64's 2 MiB

}  // namespace

void* large_allocate(std::size_t bytes) {
#if defined(__linux__)
  if (bytes >= kHugePage) {
    if (bytes > static_cast<std::size_t>(-1) - kHugePage) throw std::bad_alloc();
    const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void* p = std::aligned_alloc(kHugePage, rounded);
    if (p == nullptr) throw std::bad_alloc();
#if defined(MADV_HUGEPAGE)
    // Advice only: without transparent huge pages the kernel keeps 4 KiB pages.
    static_cast<void>(madvise(p, rounded, MADV_HUGEPAGE));
#endif
    return p;
  }
#endif
  return ::operator new(bytes);
}

void large_free(void* p, std::size_t bytes) noexcept {
#if defined(__linux__)
  if (bytes >= kHugePage) {
    std::free(p);
    return;
  }
#endif
  ::operator delete(p);
}

}  // namespace terramech::detail
