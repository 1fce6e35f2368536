#include "mlei/core/cell_layout.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "mlei/core/enum_names.hpp"
#include "mlei/core/error.hpp"

namespace mlei {

constexpr NameTable<Binning, 2> kBinnings{{{Binning::kFloor, "floor"}, {Binning::kRound, "round"}}};

std::string to_string(Binning binning) { return name_of(kBinnings, binning); }
Binning parse_binning(const std::string& name, const std::string& what) {
  return parse_name(kBinnings, name, "binning", what);
}

CellLayout CellLayout::uniform(int dims, int bins, Binning binning) {
  require(dims > 0, "grid: needs at least one dimension");
  return CellLayout{std::vector<int>(dims, bins), Vector::Zero(dims), Vector::Ones(dims), binning, {}};
}

CellLayout CellLayout::cvt(Matrix centroids, Vector lower, Vector upper) {
  CellLayout shape;
  shape.centroids = std::move(centroids);
  shape.lower = std::move(lower);
  shape.upper = std::move(upper);
  shape.validate();
  return shape;
}

bool CellLayout::operator==(const CellLayout& o) const {
  const bool same_centroids =
      centroids.rows() == o.centroids.rows() && centroids.cols() == o.centroids.cols() && centroids == o.centroids;
  return bins == o.bins && binning == o.binning && lower.size() == o.lower.size() && lower == o.lower &&
         upper.size() == o.upper.size() && upper == o.upper && same_centroids;
}

std::size_t CellLayout::cells() const {
  if (is_cvt()) return static_cast<std::size_t>(centroids.cols());
  std::size_t n = 1;
  for (int b : bins) n *= static_cast<std::size_t>(b);
  return n;
}

void CellLayout::validate() const {
  require(dims() > 0, "grid: needs at least one dimension");
  require(
      lower.size() == dims() && upper.size() == dims(),
      "grid: descriptor range has " + std::to_string(lower.size()) + " dimensions, the grid " + std::to_string(dims()));
  for (int d = 0; d < dims(); ++d)
    require(std::isfinite(lower[d]) && std::isfinite(upper[d]) && lower[d] < upper[d],
            "grid: descriptor range of dimension " + std::to_string(d) + " is empty or not finite");
  if (is_cvt()) {
    require(bins.empty(), "grid: a CVT has centroids, not bins");
    require(static_cast<double>(centroids.cols()) <= 1e9, "grid: more than 1e9 centroids");
    for (Eigen::Index k = 0; k < centroids.cols(); ++k)
      for (int d = 0; d < dims(); ++d)
        require(std::isfinite(centroids(d, k)) && centroids(d, k) >= lower[d] && centroids(d, k) <= upper[d],
                "grid: centroid " + std::to_string(k) + " is not finite or outside the descriptor range in dimension " +
                    std::to_string(d));
    return;
  }
  double total = 1;
  for (int d = 0; d < dims(); ++d) {
    require(bins[d] >= 1, "grid: dimension " + std::to_string(d) + " needs at least one bin");
    total *= bins[d];
  }
  require(total <= 1e9, "grid: more than 1e9 cells");
}

std::size_t CellLayout::cell_of(const Vector& descriptor) const {
  require(descriptor.size() == dims(), "grid: descriptor has " + std::to_string(descriptor.size()) +
                                           " dimensions, the grid " + std::to_string(dims()));
  for (int d = 0; d < dims(); ++d)
    require(std::isfinite(descriptor[d]), "grid: descriptor value " + std::to_string(d) + " is not finite");
  if (is_cvt()) return nearest_centroid(descriptor);
  std::size_t cell = 0;
  for (int d = 0; d < dims(); ++d) {
    int n = bins[d];
    double v = (descriptor[d] - lower[d]) / (upper[d] - lower[d]);
    double raw = binning == Binning::kFloor ? std::floor(v * n) : std::round(v * (n - 1));
    int bin = static_cast<int>(std::clamp(raw, 0.0, static_cast<double>(n - 1)));
    cell = cell * static_cast<std::size_t>(n) + static_cast<std::size_t>(bin);
  }
  return cell;
}

// A plain scan in a fixed order: the same cell on every machine. Linear in K (about 2 us at
// K = 1000, docs/map-elites.md), small beside a hexapod episode.
std::size_t CellLayout::nearest_centroid(const Vector& descriptor) const {
  const Eigen::Index dims = centroids.rows();
  Vector scale(dims), x(dims);
  for (Eigen::Index d = 0; d < dims; ++d) {
    scale[d] = 1.0 / (upper[d] - lower[d]);
    x[d] = std::clamp(descriptor[d], lower[d], upper[d]);
  }
  std::size_t best = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 0; k < centroids.cols(); ++k) {
    double d2 = 0;
    for (Eigen::Index d = 0; d < dims; ++d) {
      const double diff = (centroids(d, k) - x[d]) * scale[d];
      d2 += diff * diff;
    }
    if (d2 < best_d2) {
      best_d2 = d2;
      best = static_cast<std::size_t>(k);
    }
  }
  return best;
}

std::vector<int> CellLayout::bin_indices(std::size_t cell) const {
  require(!is_cvt(), "grid: a CVT map has no bins (its cells are centroids)");
  require(cell < cells(), "grid: cell " + std::to_string(cell) + " is out of range");
  std::vector<int> out(dims());
  for (int d = dims() - 1; d >= 0; --d) {
    out[d] = static_cast<int>(cell % static_cast<std::size_t>(bins[d]));
    cell /= static_cast<std::size_t>(bins[d]);
  }
  return out;
}

std::size_t CellLayout::cell_from_bins(const std::vector<int>& b) const {
  require(!is_cvt(), "grid: a CVT map has no bins (its cells are centroids)");
  require(static_cast<int>(b.size()) == dims(), "grid: wrong number of bin indices");
  std::size_t cell = 0;
  for (int d = 0; d < dims(); ++d) {
    require(b[d] >= 0 && b[d] < bins[d], "grid: bin index out of range");
    cell = cell * static_cast<std::size_t>(bins[d]) + static_cast<std::size_t>(b[d]);
  }
  return cell;
}

Vector CellLayout::cell_center(std::size_t cell) const {
  if (is_cvt()) {
    require(cell < cells(), "grid: cell " + std::to_string(cell) + " is out of range");
    return centroids.col(static_cast<Eigen::Index>(cell));
  }
  std::vector<int> b = bin_indices(cell);
  Vector c(dims());
  for (int d = 0; d < dims(); ++d) {
    int n = bins[d];
    double v = binning == Binning::kFloor ? (b[d] + 0.5) / n : (n == 1 ? 0.5 : double(b[d]) / (n - 1));
    c[d] = lower[d] + v * (upper[d] - lower[d]);
  }
  return c;
}

Vector CellLayout::cell_coordinates(std::size_t cell) const {
  if (!is_cvt()) {
    const std::vector<int> b = bin_indices(cell);
    Vector out(dims());
    for (int d = 0; d < dims(); ++d) out[d] = b[static_cast<std::size_t>(d)];
    return out;
  }
  const double cells_per_side = std::pow(static_cast<double>(cells()), 1.0 / dims());
  return ((cell_center(cell) - lower).array() / (upper - lower).array() * cells_per_side).matrix();
}

Matrix CellLayout::cell_centers() const {
  Matrix out(dims(), static_cast<Eigen::Index>(cells()));
  for (std::size_t c = 0; c < cells(); ++c) out.col(static_cast<Eigen::Index>(c)) = cell_center(c);
  return out;
}

}  // namespace mlei
