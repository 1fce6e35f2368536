#pragma once
// log sum_i exp(v_i) without overflow or underflow: how mixtures of log-weights are added.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace mlei {

/// -inf for an empty or all -inf input; v_0 itself, bit for bit, for a single value.
inline double log_sum_exp(const std::vector<double>& v) {
  if (v.empty()) return -std::numeric_limits<double>::infinity();
  if (v.size() == 1) return v.front();
  const double top = *std::max_element(v.begin(), v.end());
  if (!std::isfinite(top)) return top;  // all -inf, or some +inf
  double sum = 0;
  for (double x : v) sum += std::exp(x - top);
  return top + std::log(sum);
}

}  // namespace mlei
