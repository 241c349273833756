// cli::ReserveHeap: the heap of a large deck's front end is grown once, marked for
// transparent huge pages (the kernel's VmFlags "hg") and kept, and the front end's
// small allocations are then served from it.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/heap_reserve.hpp"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define CSMP_TEST_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define CSMP_TEST_SANITIZED 1
#endif
#endif

namespace csmp::testing {
namespace {

struct Mapping {
  std::uintptr_t begin = 0, end = 0;
  bool huge = false;  // VmFlags has "hg" (madvise MADV_HUGEPAGE)
};

[[maybe_unused]] std::vector<Mapping> Mappings() {
  std::vector<Mapping> maps;
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  while (std::getline(smaps, line)) {
    std::uintptr_t b = 0, e = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> b >> dash >> e && dash == '-') {
      maps.push_back({b, e, false});
    } else if (line.rfind("VmFlags:", 0) == 0 && !maps.empty()) {
      maps.back().huge = (line + " ").find(" hg ") != std::string::npos;
    }
  }
  return maps;
}

TEST(HeapReserve, DoesNothingForASmallDeck) {
  EXPECT_FALSE(cli::ReserveHeap(std::size_t{1} << 20));
}

TEST(HeapReserve, DoesNothingUnderALimitOfAddressSpace) {
  // In a child process, whose limit and heap are its own.
  pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    rlimit as{};
    getrlimit(RLIMIT_AS, &as);
    as.rlim_cur = std::size_t{8} << 30;
    if (setrlimit(RLIMIT_AS, &as) != 0) _exit(2);
    _exit(cli::ReserveHeap(std::size_t{64} << 20) ? 1 : 0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: reserved under the limit; 2: no limit could be set";
}

TEST(HeapReserve, MarksTheHeapForHugePagesAndServesSmallAllocationsFromIt) {
#ifdef CSMP_TEST_SANITIZED
  GTEST_SKIP() << "a sanitizer's allocator keeps its own heap; ReserveHeap leaves it alone";
#else
  std::ifstream thp("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string mode;
  std::getline(thp, mode);
  if (mode.empty() || mode.find("[never]") != std::string::npos)
    GTEST_SKIP() << "the kernel offers no transparent huge pages here";
  const std::size_t bytes = std::size_t{64} << 20;
  ASSERT_TRUE(cli::ReserveHeap(bytes));
  std::uintptr_t huge = 0;
  std::vector<Mapping> maps = Mappings();
  for (const Mapping& m : maps)
    if (m.huge) huge += m.end - m.begin;
  // The whole reservation less at most a huge page at either end.
  EXPECT_GE(huge, bytes - (std::size_t{4} << 20));
  // A front end's allocations (a card's string, an AST node) land in it, but for
  // those the heap's free lists held already and the ends of the reservation that
  // are not whole huge pages (at most 2 MiB each): 32 MiB in pieces of 1-2 KiB.
  std::vector<void*> small;
  std::size_t all = 0, inside = 0;
  for (int i = 0; all < (std::size_t{32} << 20); ++i) {
    std::size_t size = 1024 + i % 1024;
    small.push_back(std::malloc(size));
    all += size;
    auto p = reinterpret_cast<std::uintptr_t>(small.back());
    for (const Mapping& m : maps)
      if (m.huge && p >= m.begin && p < m.end) inside += size;
  }
  for (void* p : small) std::free(p);
  EXPECT_LE(all - inside, std::size_t{4} << 20) << inside << " of " << all;
#endif
}

}  // namespace
}  // namespace csmp::testing
