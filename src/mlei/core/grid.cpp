#include "mlei/core/grid.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "mlei/core/error.hpp"

namespace mlei {

std::string to_string(Binning binning) { return binning == Binning::kFloor ? "floor" : "round"; }

Binning parse_binning(const std::string& name, const std::string& what) {
  if (name == "floor") return Binning::kFloor;
  if (name == "round") return Binning::kRound;
  throw InputError(what + ": binning '" + name + "' is unknown (expected floor or round)");
}

GridShape GridShape::uniform(int dims, int bins, Binning binning) {
  require(dims > 0, "grid: needs at least one dimension");
  return GridShape{std::vector<int>(dims, bins), Vector::Zero(dims), Vector::Ones(dims), binning};
}

std::size_t GridShape::cells() const {
  std::size_t n = 1;
  for (int b : bins) n *= static_cast<std::size_t>(b);
  return n;
}

void GridShape::validate() const {
  require(!bins.empty(), "grid: needs at least one dimension");
  require(lower.size() == dims() && upper.size() == dims(),
          "grid: descriptor range has " + std::to_string(lower.size()) + " dimensions, the grid " +
              std::to_string(dims()));
  double total = 1;
  for (int d = 0; d < dims(); ++d) {
    require(bins[d] >= 1, "grid: dimension " + std::to_string(d) + " needs at least one bin");
    require(std::isfinite(lower[d]) && std::isfinite(upper[d]) && lower[d] < upper[d],
            "grid: descriptor range of dimension " + std::to_string(d) + " is empty or not finite");
    total *= bins[d];
  }
  require(total <= 1e9, "grid: more than 1e9 cells");
}

std::size_t GridShape::cell_of(const Vector& descriptor) const {
  require(descriptor.size() == dims(), "grid: descriptor has " + std::to_string(descriptor.size()) +
                                           " dimensions, the grid " + std::to_string(dims()));
  std::size_t cell = 0;
  for (int d = 0; d < dims(); ++d) {
    require(std::isfinite(descriptor[d]), "grid: descriptor value " + std::to_string(d) + " is not finite");
    int n = bins[d];
    double v = (descriptor[d] - lower[d]) / (upper[d] - lower[d]);
    double raw = binning == Binning::kFloor ? std::floor(v * n) : std::round(v * (n - 1));
    int bin = static_cast<int>(std::clamp(raw, 0.0, static_cast<double>(n - 1)));
    cell = cell * static_cast<std::size_t>(n) + static_cast<std::size_t>(bin);
  }
  return cell;
}

std::vector<int> GridShape::bin_indices(std::size_t cell) const {
  require(cell < cells(), "grid: cell " + std::to_string(cell) + " is out of range");
  std::vector<int> out(dims());
  for (int d = dims() - 1; d >= 0; --d) {
    out[d] = static_cast<int>(cell % static_cast<std::size_t>(bins[d]));
    cell /= static_cast<std::size_t>(bins[d]);
  }
  return out;
}

std::size_t GridShape::cell_from_bins(const std::vector<int>& b) const {
  require(static_cast<int>(b.size()) == dims(), "grid: wrong number of bin indices");
  std::size_t cell = 0;
  for (int d = 0; d < dims(); ++d) {
    require(b[d] >= 0 && b[d] < bins[d], "grid: bin index out of range");
    cell = cell * static_cast<std::size_t>(bins[d]) + static_cast<std::size_t>(b[d]);
  }
  return cell;
}

Vector GridShape::cell_center(std::size_t cell) const {
  std::vector<int> b = bin_indices(cell);
  Vector c(dims());
  for (int d = 0; d < dims(); ++d) {
    int n = bins[d];
    double v = binning == Binning::kFloor ? (b[d] + 0.5) / n : (n == 1 ? 0.5 : double(b[d]) / (n - 1));
    c[d] = lower[d] + v * (upper[d] - lower[d]);
  }
  return c;
}

Matrix GridShape::cell_centers() const {
  Matrix out(dims(), static_cast<Eigen::Index>(cells()));
  for (std::size_t c = 0; c < cells(); ++c) out.col(static_cast<Eigen::Index>(c)) = cell_center(c);
  return out;
}

}  // namespace mlei
