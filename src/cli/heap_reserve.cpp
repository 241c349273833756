#include "cli/heap_reserve.hpp"

#include <malloc.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstdlib>

namespace csmp::cli {

namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;
// Smaller heaps gain nothing: a huge page is zeroed whole when first touched.
constexpr std::size_t kSmallest = std::size_t{4} << 20;
// No more is reserved (M_TOP_PAD and M_TRIM_THRESHOLD are ints).
constexpr std::size_t kLargest = std::size_t{1} << 30;
// glibc refuses a larger mmap threshold (DEFAULT_MMAP_THRESHOLD_MAX on 64 bits).
constexpr int kMmapThreshold = 32 << 20;
// glibc's own M_TOP_PAD (DEFAULT_TOP_PAD), restored once the heap has grown.
constexpr int kDefaultTopPad = 128 << 10;
// What the request asks beyond the free top of the heap.
constexpr std::size_t kStep = std::size_t{64} << 10;

}  // namespace

bool ReserveHeap(std::size_t bytes) {
  if (bytes < kSmallest) return false;
  // Under a limit of address space (ulimit -v) the reservation's unused part would count
  // against it and could make a later allocation fail that would otherwise fit.
  rlimit as{};
  if (getrlimit(RLIMIT_AS, &as) != 0 || as.rlim_cur != RLIM_INFINITY) return false;
  bytes = std::min(bytes, kLargest);
  // Large vectors would otherwise each get a mapping of their own, outside the
  // reserved heap, and be faulted in afresh at every reallocation; freed memory
  // stays in the heap for the next stage instead of going back to the kernel.
  if (!mallopt(M_MMAP_THRESHOLD, kMmapThreshold)) return false;
  mallopt(M_TRIM_THRESHOLD, static_cast<int>(std::min<std::size_t>(2 * bytes, INT_MAX)));
  // One request larger than the free top of the heap, with M_TOP_PAD at `bytes`: glibc
  // grows the heap by brk once, by the request and the pad, and writes only the pages
  // where the block and the new top begin. A 2 MiB range the kernel has already given
  // a small page can no longer get a huge one, so the pages are marked before anything
  // else touches them.
  const std::size_t request = mallinfo2().keepcost + kStep;
  const auto before = reinterpret_cast<std::uintptr_t>(sbrk(0));
  mallopt(M_TOP_PAD, static_cast<int>(bytes));
  void* block = std::malloc(request);
  mallopt(M_TOP_PAD, kDefaultTopPad);
  if (block == nullptr) return false;
  const auto at = reinterpret_cast<std::uintptr_t>(block);
  const auto top = reinterpret_cast<std::uintptr_t>(sbrk(0));
  // Only a heap grown by brk here (not a sanitizer's allocator's, nor a mapping of its
  // own) is marked.
  bool advised = false;
  if (at < top && top >= before + bytes) {
    const std::uintptr_t first = (std::max(at, before) + kHugePage - 1) & ~(kHugePage - 1);
    const std::uintptr_t last = top & ~(kHugePage - 1);
    advised =
        last > first && madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE) == 0;
  }
  std::free(block);
  return advised;
}

}  // namespace csmp::cli
