#include "mlei/prior/map_prior.hpp"

#include <cmath>
#include <limits>

#include "mlei/core/error.hpp"

namespace mlei::prior {

MapPrior::MapPrior(std::string name, CellLayout grid, Vector values, EmptyCells empty)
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
    sum += values_[i];
    sum2 += values_[i] * values_[i];
  }
  require(!filled_.empty(), "map prior '" + name_ + "': the map has no filled cell");
  filled_coordinates_.resize(grid_.dims(), static_cast<Eigen::Index>(filled_.size()));
  for (std::size_t j = 0; j < filled_.size(); ++j)
    filled_coordinates_.col(static_cast<Eigen::Index>(j)) = grid_.cell_coordinates(filled_[j]);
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
  const Vector at = grid_.cell_coordinates(cell);
  double best = std::numeric_limits<double>::infinity(), sum = 0;
  int count = 0;
  for (std::size_t j = 0; j < filled_.size(); ++j) {
    // On a grid the coordinates are bin indices, so d2 is an exact integer and ties are exact.
    const double d2 = (filled_coordinates_.col(static_cast<Eigen::Index>(j)) - at).squaredNorm();
    if (d2 < best) {
      best = d2;
      sum = 0;
      count = 0;
    }
    if (d2 == best) {
      sum += values_[static_cast<Eigen::Index>(filled_[j])];
      ++count;
    }
  }
  return {sum / count, empty_.variance_scale * reward_variance_ * (1.0 - std::exp(-best)), false};
}

}  // namespace mlei::prior
