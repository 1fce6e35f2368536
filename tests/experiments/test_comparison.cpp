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

// Runs in run_replicates' order become curves per variant, and a run too many is refused.
TEST(Comparison, BestCurvesOfRunsInReplicateOrder) {
  const std::vector<int> runs = {1, 2, 3, 4, 5, 6};  // 2 variants x 3 replicates
  const BestCurves best = best_curves(runs, 2, 3, [](int r) { return std::vector<double>{double(r), 10.0 * r}; });
  ASSERT_EQ(best.size(), 2u);
  EXPECT_EQ(best[0], (std::vector<std::vector<double>>{{1, 10}, {2, 20}, {3, 30}}));
  EXPECT_EQ(best[1][2], (std::vector<double>{6, 60}));
  EXPECT_THROW(best_curves(runs, 2, 2, [](int r) { return std::vector<double>{double(r)}; }), InputError);
}

// The table and test lines of hand-made curves, character for character, in two layouts.
TEST(Comparison, TableAndTestLinesInTheReportsLayouts) {
  const BestCurves best = {{{0, 0}, {1, 1}, {2, 2}}, {{0, 3}, {1, 4}, {2, 5}}};
  const Comparison c = compare_variants({"ei-flat", "mlei"}, best, {2});
  const TableLayout wide{"%-8s", " %12d", " %5.2f (%4.2f-%4.2f)"}, narrow{"%-8s", "  step %-3d", "  %.1f (%.1f-%.1f)"};
  const auto upper = [](const std::string& v) { return v == "mlei" ? std::string("MLEI") : std::string("EI"); };
  EXPECT_EQ(
      quartile_table(c, {1, 2}, "v \\ step", wide, upper),
      (std::vector<std::string>{"v \\ step            1            2", "EI        1.00 (0.50-1.50)  1.00 (0.50-1.50)",
                                "MLEI      1.00 (0.50-1.50)  4.00 (3.50-4.50)"}));
  EXPECT_EQ(quartile_table(c, {2}, "variant", narrow, [](const std::string& v) { return v; }),
            (std::vector<std::string>{"variant   step 2  ", "ei-flat   1.0 (0.5-1.5)", "mlei      4.0 (3.5-4.5)"}));
  EXPECT_EQ(quartile_cell(c, 1, 2, "%.2f|%.2f|%.2f"), "4.00|3.50|4.50");
  EXPECT_EQ(format_tests(c, wide, upper, "step", "higher", "lower or equal"),
            "  vs EI       step  2: U =    9.0, p = 0.1       (MLEI higher)\n");
}
