#include "mlei/qd/grid_archive.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "mlei/core/error.hpp"

namespace mlei::qd {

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

GridArchive::GridArchive(GridShape shape, int genome_size) : shape_(std::move(shape)), genome_size_(genome_size) {
  shape_.validate();
  require(genome_size > 0, "archive: genome size must be positive");
  cells_.resize(shape_.cells());
}

std::size_t GridArchive::cell_of(const Vector& descriptor) const {
  require(descriptor.size() == dims(), "archive: descriptor has " + std::to_string(descriptor.size()) +
                                           " dimensions, the grid " + std::to_string(dims()));
  std::size_t cell = 0;
  for (int d = 0; d < dims(); ++d) {
    require(std::isfinite(descriptor[d]), "archive: descriptor value " + std::to_string(d) + " is not finite");
    int n = shape_.bins[d];
    double v = (descriptor[d] - shape_.lower[d]) / (shape_.upper[d] - shape_.lower[d]);
    double raw = shape_.binning == Binning::Floor ? std::floor(v * n) : std::round(v * (n - 1));
    int bin = static_cast<int>(std::clamp(raw, 0.0, static_cast<double>(n - 1)));
    cell = cell * static_cast<std::size_t>(n) + static_cast<std::size_t>(bin);
  }
  return cell;
}

std::vector<int> GridArchive::bin_indices(std::size_t cell) const {
  require(cell < cells(), "archive: cell " + std::to_string(cell) + " is out of range");
  std::vector<int> bins(dims());
  for (int d = dims() - 1; d >= 0; --d) {
    bins[d] = static_cast<int>(cell % static_cast<std::size_t>(shape_.bins[d]));
    cell /= static_cast<std::size_t>(shape_.bins[d]);
  }
  return bins;
}

std::size_t GridArchive::cell_from_bins(const std::vector<int>& bins) const {
  require(static_cast<int>(bins.size()) == dims(), "archive: wrong number of bin indices");
  std::size_t cell = 0;
  for (int d = 0; d < dims(); ++d) {
    require(bins[d] >= 0 && bins[d] < shape_.bins[d], "archive: bin index out of range");
    cell = cell * static_cast<std::size_t>(shape_.bins[d]) + static_cast<std::size_t>(bins[d]);
  }
  return cell;
}

Vector GridArchive::cell_center(std::size_t cell) const {
  std::vector<int> bins = bin_indices(cell);
  Vector c(dims());
  for (int d = 0; d < dims(); ++d) {
    int n = shape_.bins[d];
    double v = shape_.binning == Binning::Floor ? (bins[d] + 0.5) / n : (n == 1 ? 0.5 : double(bins[d]) / (n - 1));
    c[d] = shape_.lower[d] + v * (shape_.upper[d] - shape_.lower[d]);
  }
  return c;
}

Insertion GridArchive::insert(const Vector& descriptor, double reward, const Vector& genome) {
  require(genome.size() == genome_size_, "archive: genome has " + std::to_string(genome.size()) +
                                             " values, expected " + std::to_string(genome_size_));
  require(std::isfinite(reward), "archive: reward is not finite");
  std::size_t cell = cell_of(descriptor);
  std::optional<Elite>& slot = cells_[cell];
  if (slot && !(reward > slot->reward)) return Insertion::Rejected;
  Insertion result = slot ? Insertion::Improved : Insertion::New;
  if (!slot) ++occupied_;
  slot = Elite{cell, descriptor, reward, genome};
  return result;
}

const Elite* GridArchive::at(std::size_t cell) const {
  require(cell < cells(), "archive: cell " + std::to_string(cell) + " is out of range");
  return cells_[cell] ? &*cells_[cell] : nullptr;
}

const Elite* GridArchive::nearest(const Vector& descriptor) const {
  std::size_t own = cell_of(descriptor);
  if (cells_[own]) return &*cells_[own];
  Vector range = shape_.upper - shape_.lower;
  const Elite* best = nullptr;
  double best_d = std::numeric_limits<double>::infinity();
  for (const auto& slot : cells_) {
    if (!slot) continue;
    double d = ((cell_center(slot->cell) - descriptor).array() / range.array()).matrix().squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = &*slot;
    }
  }
  return best;
}

std::vector<const Elite*> GridArchive::elites() const {
  std::vector<const Elite*> out;
  out.reserve(occupied_);
  for (const auto& slot : cells_)
    if (slot) out.push_back(&*slot);
  return out;
}

const Elite* GridArchive::best() const {
  const Elite* best = nullptr;
  for (const auto& slot : cells_)
    if (slot && (!best || slot->reward > best->reward)) best = &*slot;
  return best;
}

double GridArchive::qd_score(double offset) const {
  double s = 0;
  for (const auto& slot : cells_)
    if (slot) s += slot->reward - offset;
  return s;
}

bool GridArchive::operator==(const GridArchive& o) const {
  if (shape_.bins != o.shape_.bins || shape_.binning != o.shape_.binning || shape_.lower != o.shape_.lower ||
      shape_.upper != o.shape_.upper || genome_size_ != o.genome_size_)
    return false;
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    const auto &a = cells_[c], &b = o.cells_[c];
    if (a.has_value() != b.has_value()) return false;
    if (a && (a->reward != b->reward || a->descriptor != b->descriptor || a->genome != b->genome)) return false;
  }
  return true;
}

}  // namespace mlei::qd
