#include "mlei/prior/map_prior.hpp"

#include <cmath>
#include <limits>

#include "mlei/core/error.hpp"

namespace mlei::prior {

MapPrior::MapPrior(std::string name, GridShape grid, Vector values, EmptyCells empty)
    : name_(std::move(name)), grid_(std::move(grid)), values_(std::move(values)), empty_(empty) {
  require(std::isfinite(empty_.value), "map prior '" + name_ + "': the value of empty cells must be finite");
  require(std::isfinite(empty_.variance_scale) && empty_.variance_scale >= 0,
          "map prior '" + name_ + "': the imputation's variance scale must be finite and >= 0");
  check();
}

void MapPrior::check() {
  grid_.validate();
  require(static_cast<std::size_t>(values_.size()) == grid_.cells(),
          "map prior '" + name_ + "': " + std::to_string(values_.size()) + " values for " +
              std::to_string(grid_.cells()) + " cells");
  double sum = 0, sum2 = 0;
  for (Eigen::Index i = 0; i < values_.size(); ++i) {
    require(!std::isinf(values_[i]), "map prior '" + name_ + "': cell " + std::to_string(i) + " is infinite");
    if (std::isnan(values_[i])) continue;
    filled_.push_back(static_cast<std::size_t>(i));
    for (int b : grid_.bin_indices(static_cast<std::size_t>(i))) filled_bins_.push_back(b);
    sum += values_[i];
    sum2 += values_[i] * values_[i];
  }
  require(!filled_.empty(), "map prior '" + name_ + "': the map has no filled cell");
  const double n = static_cast<double>(filled_.size());
  reward_variance_ = std::max(0.0, sum2 / n - (sum / n) * (sum / n));
}

PriorValue MapPrior::value_at(const Vector& x) const { return cell_value(grid_.cell_of(x)); }

PriorValue MapPrior::cell_value(std::size_t cell) const {
  require(cell < grid_.cells(), "map prior '" + name_ + "': cell " + std::to_string(cell) + " is outside the grid");
  const double v = values_[static_cast<Eigen::Index>(cell)];
  if (!std::isnan(v)) return {v, 0.0, true};
  if (empty_.rule == EmptyCells::Rule::kConstant) return {empty_.value, 0.0, false};
  return nearest(cell);
}

PriorValue MapPrior::nearest(std::size_t cell) const {
  const std::vector<int> at = grid_.bin_indices(cell);
  long best = std::numeric_limits<long>::max();
  double sum = 0;
  int count = 0;
  const std::size_t dims = at.size();
  for (std::size_t j = 0; j < filled_.size(); ++j) {
    const int* b = filled_bins_.data() + j * dims;
    long d2 = 0;
    for (std::size_t k = 0; k < dims; ++k) d2 += static_cast<long>(b[k] - at[k]) * (b[k] - at[k]);
    const std::size_t f = filled_[j];
    if (d2 < best) {
      best = d2;
      sum = 0;
      count = 0;
    }
    if (d2 == best) {
      sum += values_[static_cast<Eigen::Index>(f)];
      ++count;
    }
  }
  return {sum / count, empty_.variance_scale * reward_variance_ * (1.0 - std::exp(-static_cast<double>(best))), false};
}

}  // namespace mlei::prior
