#include "mlei/prior/map_prior.hpp"

#include <cmath>

#include "mlei/core/error.hpp"

namespace mlei::prior {

MapPrior::MapPrior(std::string name, GridShape grid, Vector values, double empty_value)
    : name_(std::move(name)), grid_(std::move(grid)), values_(std::move(values)), empty_value_(empty_value) {
  grid_.validate();
  require(static_cast<std::size_t>(values_.size()) == grid_.cells(),
          "map prior '" + name_ + "': " + std::to_string(values_.size()) + " values for " +
              std::to_string(grid_.cells()) + " cells");
  require(std::isfinite(empty_value_), "map prior '" + name_ + "': the value of empty cells must be finite");
  for (Eigen::Index i = 0; i < values_.size(); ++i)
    require(!std::isinf(values_[i]), "map prior '" + name_ + "': cell " + std::to_string(i) + " is infinite");
}

double MapPrior::operator()(const Vector& x) const {
  double v = values_[static_cast<Eigen::Index>(grid_.cell_of(x))];
  return std::isnan(v) ? empty_value_ : v;
}

}  // namespace mlei::prior
