// The arrays that the stepping threads sweep, each on pages of its own.
//
// Why: the hardware prefetchers run ahead of a sweep to the edge of its
// 4 KiB page, so they fetch lines past the end (or before the start) of the
// array being swept. glibc puts arrays of a few tens of kB one after the
// other, and those lines were then the first or last rows of the next
// array: rows of the other thread's run. Thread 0, sweeping down to row 0
// of one array, pulled the last rows of the array before it out of the
// other core's cache, and each such line crosses between the cores, a long
// wait (bench/core_handoff.cpp measures it). On pages of their own, the
// arrays' neighbours are guard pages (docs/PERFORMANCE.md, "Two threads on
// the settled bed").
//
// The cost is at most three pages per array (a guard page before it, the
// rest of its last page and one after), nothing per element. A start on a
// page boundary also puts the threads' cuts, multiples of 64 rows, on
// cache-line boundaries.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace finepack {

inline constexpr std::size_t kPageBytes = 4096;
inline constexpr std::size_t kHugePageBytes = 2 * 1024 * 1024;

// Asks the kernel to back the whole 2 MiB pages inside [block, block +
// bytes) with huge pages. A sweep over a million spheres' state runs a
// dozen arrays of tens of MB at once, and its partners' gathers jump
// between them: on 4 KiB pages that needs more translations than the TLB
// holds. Only pages wholly inside the block change, so no memory is added.
inline void advise_huge_pages(void* block, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const auto begin = reinterpret_cast<std::uintptr_t>(block);
  const std::uintptr_t first = (begin + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
  const std::uintptr_t last = (begin + bytes) / kHugePageBytes * kHugePageBytes;
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);  // a hint
#else
  (void)block;
  (void)bytes;
#endif
}

template <class T>
struct PageGuardedAllocator {
  using value_type = T;

  PageGuardedAllocator() = default;
  // Implicit, as std::allocator's: the vector converts it to its own types.
  template <class U>
  // NOLINTNEXTLINE(google-explicit-constructor)
  PageGuardedAllocator(const PageGuardedAllocator<U>& /*other*/) noexcept {}

  T* allocate(std::size_t n) {
    // (At most PTRDIFF_MAX bytes in all, the largest object there can be.)
    if (n > (static_cast<std::size_t>(PTRDIFF_MAX) - 3 * kPageBytes) / sizeof(T))
      throw std::bad_array_new_length();
    // A guard page, then the elements from a page boundary, then at least a
    // page more; aligned_alloc wants a multiple of the alignment.
    const std::size_t bytes =
        (n * sizeof(T) + kPageBytes - 1) / kPageBytes * kPageBytes + 2 * kPageBytes;
    void* const block = std::aligned_alloc(kPageBytes, bytes);
    if (block == nullptr) throw std::bad_alloc();
    if (bytes >= 2 * kHugePageBytes) advise_huge_pages(block, bytes);
    return reinterpret_cast<T*>(static_cast<char*>(block) + kPageBytes);
  }
  void deallocate(T* p, std::size_t /*n*/) noexcept {
    std::free(reinterpret_cast<char*>(p) - kPageBytes);
  }

  template <class U>
  bool operator==(const PageGuardedAllocator<U>& /*other*/) const noexcept {
    return true;  // stateless: memory from one is freed by any
  }
};

template <class T>
using HotArray = std::vector<T, PageGuardedAllocator<T>>;

}  // namespace finepack
