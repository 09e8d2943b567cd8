// parallel_for: every item run once whatever the thread count, and the failure a serial run meets first
// rethrown.
#include <basinmesh/parallel.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

namespace basinmesh {
namespace {

TEST(ParallelFor, RunsEveryItemOnceForAnyThreadCount) {
  for (const int threads : {0, 1, 2, 3, 8, 200}) {
    std::vector<int> runs(100, 0);
    parallel_for(runs.size(), threads, [&](std::size_t i) { ++runs[i]; });
    EXPECT_EQ(std::count(runs.begin(), runs.end(), 1), 100) << threads << " threads";
  }
  std::atomic<int> calls = 0;
  parallel_for(0, 4, [&](std::size_t) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(ParallelFor, RethrowsTheLowestItemsFailure) {
  for (const int threads : {1, 2, 4}) {
    try {
      parallel_for(40, threads, [](std::size_t i) {
        if (i == 13 || i == 6 || i == 31) throw std::invalid_argument("item " + std::to_string(i));
      });
      FAIL() << "nothing thrown";
    } catch (const std::invalid_argument& e) {
      EXPECT_STREQ(e.what(), "item 6") << threads << " threads";
    }
  }
}

}  // namespace
}  // namespace basinmesh
