// UsableCpus: the processors the process may run on, as its affinity mask gives them
// (taskset, a cpuset, a batch scheduler's allotment), not the machine's count.
#include <gtest/gtest.h>
#include <sched.h>

#include <thread>

#include "base/cpus.hpp"

namespace csmp {
namespace {

TEST(UsableCpus, AtLeastOneAndNoMoreThanTheMachineHas) {
  EXPECT_GE(UsableCpus(), 1);
  unsigned all = std::thread::hardware_concurrency();
  if (all > 0) {
    EXPECT_LE(UsableCpus(), static_cast<int>(all));
  }
}

TEST(UsableCpus, FollowsTheAffinityMask) {
  cpu_set_t set;
  CPU_ZERO(&set);
  ASSERT_EQ(sched_getaffinity(0, sizeof set, &set), 0);
  EXPECT_EQ(UsableCpus(), CPU_COUNT(&set));
  // On a thread of its own (whose mask is its own), allotted one processor.
  int seen = 0;
  std::thread([&] {
    cpu_set_t one;
    CPU_ZERO(&one);
    for (int c = 0; c < CPU_SETSIZE; ++c)
      if (CPU_ISSET(c, &set)) {
        CPU_SET(c, &one);
        break;
      }
    if (sched_setaffinity(0, sizeof one, &one) == 0) seen = UsableCpus();
  }).join();
  EXPECT_EQ(seen, 1);
}

}  // namespace
}  // namespace csmp
