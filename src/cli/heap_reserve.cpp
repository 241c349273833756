#include "cli/heap_reserve.hpp"

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <vector>

namespace csmp::cli {

namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;
// Smaller heaps gain nothing: a huge page is zeroed whole when first touched.
constexpr std::size_t kSmallest = std::size_t{4} << 20;
// glibc refuses a larger mmap threshold (DEFAULT_MMAP_THRESHOLD_MAX on 64 bits).
constexpr int kMmapThreshold = 32 << 20;

}  // namespace

bool ReserveHeap(std::size_t bytes) {
  if (bytes < kSmallest) return false;
  // Large vectors would otherwise each get a mapping of their own, outside the
  // reserved heap, and be faulted in afresh at every reallocation; freed memory
  // stays in the heap for the next stage instead of going back to the kernel.
  if (!mallopt(M_MMAP_THRESHOLD, kMmapThreshold)) return false;
  mallopt(M_TRIM_THRESHOLD,
          static_cast<int>(bytes < (std::size_t{1} << 29) ? 2 * bytes : (std::size_t{1} << 30)));
  // The heap grows at its top by brk in pieces below the mmap threshold; freed
  // again, the pieces join the top of the heap, which then stays.
  constexpr std::size_t kPiece = std::size_t{8} << 20;
  std::vector<void*> pieces;
  pieces.reserve(bytes / kPiece + 1);
  for (std::size_t got = 0; got < bytes; got += kPiece) {
    void* p = std::malloc(kPiece);
    if (!p) break;
    pieces.push_back(p);
  }
  bool advised = false;
  auto top = reinterpret_cast<std::uintptr_t>(sbrk(0));
  // Only a heap grown by brk as a whole (not under a sanitizer's allocator, nor
  // where another thread's memory came between the pieces) is marked.
  bool contiguous = !pieces.empty() && reinterpret_cast<std::uintptr_t>(pieces.front()) < top &&
                    top - reinterpret_cast<std::uintptr_t>(pieces.front()) < bytes + 2 * kPiece;
  if (contiguous) {
    auto first =
        (reinterpret_cast<std::uintptr_t>(pieces.front()) + kHugePage - 1) & ~(kHugePage - 1);
    auto last = top & ~(kHugePage - 1);
    advised =
        last > first && madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE) == 0;
  }
  for (auto it = pieces.rbegin(); it != pieces.rend(); ++it) std::free(*it);
  return advised;
}

}  // namespace csmp::cli
