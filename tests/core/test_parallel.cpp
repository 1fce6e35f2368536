// parallel_for: every index once, whatever the thread count asked for, and nothing on stderr.
#include <gtest/gtest.h>

#include <atomic>
#include <vector>

#include "mlei/core/parallel.hpp"

TEST(ParallelFor, EveryIndexOnceAndSilentWithMoreThreadsThanCores) {
  for (int threads : {0, 1, 2, 64}) {
    std::vector<std::atomic<int>> calls(100);
    testing::internal::CaptureStderr();
    mlei::parallel_for(calls.size(), threads, [&](std::size_t i) { ++calls[i]; });
    // 64 threads is more than TBB runs here: it used to warn on stderr that it runs fewer.
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "") << threads << " threads";
    for (const std::atomic<int>& c : calls) EXPECT_EQ(c.load(), 1);
  }
}
