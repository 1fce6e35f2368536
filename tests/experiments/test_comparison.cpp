#include <gtest/gtest.h>

#include <sstream>

#include "mlei/core/error.hpp"
#include "mlei/experiments/comparison.hpp"

using namespace mlei;
using namespace mlei::experiments;

// Two variants, three replicates, two steps. MLEI's values at step 2 all exceed the baseline's:
// U = 9, and the exact two-sided p = 2 / C(6, 3) = 0.1 (SciPy's mannwhitneyu gives the same).
TEST(Comparison, QuartilesAndTestsOfHandMadeCurves) {
  const BestCurves best = {{{0, 0}, {1, 1}, {2, 2}}, {{0, 3}, {1, 4}, {2, 5}}};
  const Comparison c = compare_variants({"ei-flat", "mlei"}, best, {2});
  EXPECT_EQ(c.median[0], (std::vector<double>{1, 1}));
  EXPECT_EQ(c.median[1], (std::vector<double>{1, 4}));
  EXPECT_EQ(c.q25[1][1], 3.5);
  EXPECT_EQ(c.q75[1][1], 4.5);
  ASSERT_EQ(c.tests.size(), 1u);
  EXPECT_EQ(c.tests[0].baseline, "ei-flat");
  EXPECT_EQ(c.tests[0].step, 2);
  EXPECT_EQ(c.tests[0].u, 9.0);
  EXPECT_NEAR(c.tests[0].p_value, 0.1, 1e-12);
  EXPECT_TRUE(c.tests[0].reference_larger);
  // Without the reference, quartiles only.
  EXPECT_TRUE(compare_variants({"a", "b"}, best, {2}).tests.empty());

  std::ostringstream csv;
  write_curves_csv(csv, c, "trial", "best_distance");
  EXPECT_EQ(csv.str().substr(0, csv.str().find('\n')),
            "variant,trial,median_best_distance,q25_best_distance,q75_best_distance");
  EXPECT_NE(csv.str().find("mlei,2,4,3.5,4.5"), std::string::npos) << csv.str();
}

TEST(Comparison, BadCurvesAreNamed) {
  const BestCurves best = {{{0, 0}, {1, 1}}};
  EXPECT_THROW(compare_variants({"a", "b"}, best, {}), InputError);        // one set of curves per variant
  EXPECT_THROW(compare_variants({"a"}, best, {3}), InputError);            // step outside 1..2
  EXPECT_THROW(compare_variants({"a"}, {{{0, 0}, {1}}}, {}), InputError);  // ragged curves
  EXPECT_THROW(compare_variants({"a"}, {{}}, {}), InputError);             // no replicate
}

TEST(Comparison, RunReplicatesCoversEveryPairInOrderWhateverTheThreads) {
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
