// The experiments' skeleton: every (variant, replicate) pair, in order, on any number of
// threads, and the BO settings of one run.
#include <gtest/gtest.h>

#include <utility>

#include "mlei/experiments/replicates.hpp"

using namespace mlei;
using namespace mlei::experiments;

TEST(Replicates, RunReplicatesCoversEveryPairInOrderWhateverTheThreads) {
  for (int threads : {1, 3}) {
    std::size_t reported = 0;
    const ReplicateRuns<std::pair<std::size_t, int>> runs = run_replicates<std::pair<std::size_t, int>>(
        "t", 2, 3, 5, threads, [&](const ProgressEvent& e) { reported = e.done; },
        [](std::size_t v, int r, Progress& p) {
          p.advance(5);
          return std::make_pair(v, r);
        });
    ASSERT_EQ(runs.runs.size(), 6u);
    for (std::size_t job = 0; job < 6; ++job)
      EXPECT_EQ(runs.runs[job], std::make_pair(job / 3, static_cast<int>(job % 3)));
    EXPECT_EQ(reported, 30u);
    EXPECT_GE(runs.seconds, 0.0);
  }
}

TEST(Replicates, RunBoOptionsSetTheRunsOwnFieldsOnly) {
  bo::Options base;
  base.threads = 8;
  base.selection_options["fixed_prior"] = 3;
  base.initial_samples = 7;
  base.likelihood_weight = 0.5;
  const bo::Options run = run_bo_options(base, "random", 42);
  EXPECT_EQ(run.selection, "random");
  EXPECT_EQ(run.selection_options.at("fixed_prior"), 0);
  EXPECT_EQ(run.threads, 1);
  EXPECT_EQ(run.seed, 42u);
  EXPECT_EQ(run.initial_samples, 7);
  EXPECT_EQ(run.likelihood_weight, 0.5);
}

TEST(Replicates, FindVariantNamesTheKnownOnes) {
  struct V {
    std::string name;
  };
  const std::vector<V> table = {{"a"}, {"b"}};
  EXPECT_EQ(&find_variant(table, "b", "t"), &table[1]);
  try {
    find_variant(table, "c", "t");
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "t: unknown variant 'c' (known: a, b)");
  }
}
