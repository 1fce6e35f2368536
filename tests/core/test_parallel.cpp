// parallel_for: every index once, whatever the thread count asked for, and nothing on stderr; a
// stop request and a body's exception come through it. respell (core/error.hpp).
#include <gtest/gtest.h>
#include <tbb/task_group.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "mlei/core/error.hpp"
#include "mlei/core/interrupt.hpp"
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

// A stop request holds in the workers parallel_for hands the work to, and an exception of a body
// comes out of it as it was.
TEST(Parallel, AStopRequestReachesTheWorkersAndExceptionsComeOut) {
  std::atomic<bool> stop{false};
  mlei::StopScope scope(&stop);
  for (int threads : {1, 2}) {
    stop = false;
    std::atomic<int> ran{0};
    EXPECT_THROW(mlei::parallel_for(64, threads,
                                    [&](std::size_t i) {
                                      ++ran;
                                      if (i == 3) stop = true;
                                      std::this_thread::sleep_for(std::chrono::milliseconds(1));
                                      mlei::check_stop();  // what a body's own loop does
                                    }),
                 mlei::Interrupted);
    EXPECT_LT(ran, 64);
    stop = false;
    struct Mine {};
    EXPECT_THROW(mlei::parallel_for(8, threads,
                                    [&](std::size_t i) {
                                      if (i == 5) throw Mine{};
                                    }),
                 Mine);
  }
  {
    mlei::StopScope none(nullptr);  // an inner scope without a flag hides the outer one
    stop = true;
    EXPECT_NO_THROW(mlei::check_stop());
  }
  EXPECT_THROW(mlei::check_stop(), mlei::Interrupted);
}

// A body's own failure wins over a stop request raised at the same time, whichever TBB caught
// first: with Ctrl-C in Python, the failure is the KeyboardInterrupt, and dropping it made the
// interrupted call start over and run to its end.
TEST(Parallel, AFailureComesOutRatherThanAStopRaisedMeanwhile) {
  std::atomic<bool> stop{false};
  mlei::StopScope scope(&stop);
  for (int round = 0; round < 20; ++round) {
    stop = false;
    std::atomic<bool> stopped{false}, zero_ran{false};
    try {
      mlei::parallel_for(2, 2, [&](std::size_t i) {
        if (i == 1) {
          stop = true;
          stopped = true;
          mlei::check_stop();
        }
        zero_ran = true;
        // Index 0 fails only after index 1's stop has cancelled the loop, so TBB catches the stop
        // first: the order that used to lose the failure. Bounded, for a TBB that runs index 0
        // before index 1 has started.
        const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(5);
        while (!(stopped && tbb::is_current_task_group_canceling()) && std::chrono::steady_clock::now() < give_up)
          std::this_thread::yield();
        throw mlei::InputError("index 0 failed");
      });
      ADD_FAILURE() << "nothing came out";
    } catch (const mlei::InputError& e) {
      EXPECT_STREQ(e.what(), "index 0 failed");
    } catch (const mlei::Interrupted&) {
      // Right when index 1's exception cancelled the loop before index 0 began.
      if (zero_ran) ADD_FAILURE() << "round " << round << ": the stop came out and the failure was lost";
    }
  }
}

TEST(Errors, RespellReplacesWholeNamesOnly) {
  const std::vector<std::pair<std::string, std::string>> flags = {{"Opts::bins", "--bins"},
                                                                  {"Opts::binning", "--binning"}};
  EXPECT_EQ(mlei::respell("give Opts::bins and Opts::binning (Opts::bins_extra)", flags),
            "give --bins and --binning (Opts::bins_extra)");
  EXPECT_EQ(mlei::respell("Opts::bins", flags), "--bins");
}
