#pragma once
// Statistics for comparing samples: quantiles, the two-sided Mann-Whitney U test, and Spearman's
// rank correlation (e.g. how well one simulator setting ranks policies like another). Generic:
// the experiments compare their variants with them, and so can any user of the library.
#include <vector>

namespace mlei::stats {

/// Quantile q in [0, 1] with linear interpolation between order statistics (numpy's default,
/// "linear"). Throws InputError on an empty sample or q outside [0, 1].
double quantile(std::vector<double> sample, double q);

struct MannWhitneyResult {
  double u;        ///< U statistic of the first sample
  double p_value;  ///< two-sided
  bool exact;      ///< exact distribution (small samples, no ties) or normal approximation
};

/// Two-sided Mann-Whitney U test of x against y, as SciPy's mannwhitneyu(x, y,
/// alternative="two-sided", method="auto"): the exact distribution when both samples have
/// fewer than 8 values and there are no ties; otherwise the normal approximation with tie
/// correction and continuity correction. Throws InputError on an empty sample or a NaN.
MannWhitneyResult mann_whitney_u(const std::vector<double>& x, const std::vector<double>& y);

/// Ranks 1..n of the values, ties sharing their mean rank (SciPy's rankdata, method="average").
/// Throws InputError on a NaN.
std::vector<double> mid_ranks(const std::vector<double>& x);

/// Spearman's rho: the Pearson correlation of the mid-ranks, as SciPy's spearmanr. Throws
/// InputError when the samples differ in size, have fewer than 2 values, contain a NaN, or one of
/// them is constant (rho is undefined).
double spearman_rho(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace mlei::stats
