#include "mlei/stats/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "mlei/core/error.hpp"

namespace mlei::stats {

double quantile(std::vector<double> sample, double q) {
  require(!sample.empty(), "quantile of an empty sample");
  require(q >= 0 && q <= 1, "quantile: q must be in [0, 1]");
  std::sort(sample.begin(), sample.end());
  double pos = q * static_cast<double>(sample.size() - 1);
  auto lo = static_cast<std::size_t>(std::floor(pos));
  std::size_t hi = std::min(lo + 1, sample.size() - 1);
  double frac = pos - static_cast<double>(lo);
  return sample[lo] + frac * (sample[hi] - sample[lo]);
}

namespace {

// Number of ways to reach each U value with m values of x among n values of y (no ties):
// the classic recurrence f(m, n, u) = f(m-1, n, u-n) + f(m, n-1, u).
double exact_two_sided_p(int m, int n, double u) {
  int umax = m * n;
  // counts[j][k] over n' = 0..n for the current m'
  std::vector<std::vector<double>> prev(n + 1, std::vector<double>(umax + 1, 0.0)), cur = prev;
  for (int j = 0; j <= n; ++j) prev[j][0] = 1;  // m' = 0: only U = 0
  for (int i = 1; i <= m; ++i) {
    for (auto& row : cur) std::fill(row.begin(), row.end(), 0.0);
    cur[0][0] = 1;  // n' = 0: only U = 0
    for (int j = 1; j <= n; ++j)
      for (int k = 0; k <= umax; ++k) cur[j][k] = cur[j - 1][k] + (k >= j ? prev[j][k - j] : 0.0);
    std::swap(prev, cur);
  }
  const std::vector<double>& counts = prev[n];
  double total = std::accumulate(counts.begin(), counts.end(), 0.0);
  // SciPy: p = 2 * P(U >= max(u, mn - u)), capped at 1.
  double ubig = std::max(u, umax - u);
  double tail = 0;
  for (int k = 0; k <= umax; ++k)
    if (k >= ubig - 1e-9) tail += counts[k];
  return std::min(1.0, 2.0 * tail / total);
}

}  // namespace

MannWhitneyResult mann_whitney_u(const std::vector<double>& x, const std::vector<double>& y) {
  require(!x.empty() && !y.empty(), "Mann-Whitney U: both samples need at least one value");
  std::size_t m = x.size(), n = y.size(), N = m + n;
  std::vector<std::pair<double, int>> all;
  all.reserve(N);
  for (double v : x) all.emplace_back(v, 0);
  for (double v : y) all.emplace_back(v, 1);
  for (auto& [v, g] : all) require(!std::isnan(v), "Mann-Whitney U: sample contains NaN");
  std::sort(all.begin(), all.end(), [](auto& a, auto& b) { return a.first < b.first; });

  // Mid-ranks and the tie term sum(t^3 - t).
  double rank_sum_x = 0, tie_term = 0;
  bool ties = false;
  for (std::size_t i = 0; i < N;) {
    std::size_t j = i;
    while (j < N && all[j].first == all[i].first) ++j;
    double t = static_cast<double>(j - i);
    double mid_rank = (static_cast<double>(i + 1) + static_cast<double>(j)) / 2.0;
    for (std::size_t k = i; k < j; ++k)
      if (all[k].second == 0) rank_sum_x += mid_rank;
    if (t > 1) {
      ties = true;
      tie_term += t * t * t - t;
    }
    i = j;
  }
  double dm = static_cast<double>(m), dn = static_cast<double>(n), dN = static_cast<double>(N);
  double u = rank_sum_x - dm * (dm + 1) / 2.0;

  if (m < 8 && n < 8 && !ties) return {u, exact_two_sided_p(static_cast<int>(m), static_cast<int>(n), u), true};

  double mean = dm * dn / 2.0;
  double var = dm * dn / 12.0 * ((dN + 1) - tie_term / (dN * (dN - 1)));
  if (var <= 0) return {u, 1.0, false};  // every value equal: no evidence of a difference
  double ubig = std::max(u, dm * dn - u);
  double z = (ubig - mean - 0.5) / std::sqrt(var);
  double p = std::min(1.0, std::erfc(z / std::sqrt(2.0)));  // 2 * (1 - Phi(z))
  return {u, p, false};
}

std::vector<double> mid_ranks(const std::vector<double>& x) {
  for (double v : x) require(!std::isnan(v), "ranks: sample contains NaN");
  std::vector<std::size_t> order(x.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  std::vector<double> rank(x.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j < order.size() && x[order[j]] == x[order[i]]) ++j;
    const double mid = (static_cast<double>(i + 1) + static_cast<double>(j)) / 2.0;
    for (std::size_t k = i; k < j; ++k) rank[order[k]] = mid;
    i = j;
  }
  return rank;
}

double spearman_rho(const std::vector<double>& x, const std::vector<double>& y) {
  require(x.size() == y.size(), "Spearman's rho: the samples have " + std::to_string(x.size()) + " and " +
                                    std::to_string(y.size()) + " values");
  require(x.size() >= 2, "Spearman's rho needs at least 2 pairs");
  const std::vector<double> rx = mid_ranks(x), ry = mid_ranks(y);
  const double mean = (static_cast<double>(x.size()) + 1) / 2.0;  // of the ranks 1..n, with or without ties
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (rx[i] - mean) * (ry[i] - mean);
    sxx += (rx[i] - mean) * (rx[i] - mean);
    syy += (ry[i] - mean) * (ry[i] - mean);
  }
  require(sxx > 0 && syy > 0, "Spearman's rho is undefined for a constant sample");
  return sxy / std::sqrt(sxx * syy);
}

}  // namespace mlei::stats
