#include "mlei/qd/grid_archive.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "mlei/core/error.hpp"

namespace mlei::qd {

GridArchive::GridArchive(CellLayout shape, int genome_size) : shape_(std::move(shape)), genome_size_(genome_size) {
  shape_.validate();
  require(genome_size > 0, "archive: genome size must be positive");
  cells_.resize(shape_.cells());
}

Insertion GridArchive::insert(const Vector& descriptor, double reward, const Vector& genome) {
  require(genome.size() == genome_size_, "archive: genome has " + std::to_string(genome.size()) +
                                             " values, expected " + std::to_string(genome_size_));
  require(std::isfinite(reward), "archive: reward is not finite");
  std::size_t cell = cell_of(descriptor);
  std::optional<Elite>& slot = cells_[cell];
  if (slot && !(reward > slot->reward)) return Insertion::kRejected;
  if (slot) {
    // In place: the vectors keep their storage (no allocation per improvement).
    slot->descriptor = descriptor;
    slot->reward = reward;
    slot->genome = genome;
    return Insertion::kImproved;
  }
  ++occupied_;
  slot = Elite{cell, descriptor, reward, genome};
  return Insertion::kNew;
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
  if (!(shape_ == o.shape_) || genome_size_ != o.genome_size_) return false;
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    const auto &a = cells_[c], &b = o.cells_[c];
    if (a.has_value() != b.has_value()) return false;
    if (a && (a->reward != b->reward || a->descriptor != b->descriptor || a->genome != b->genome)) return false;
  }
  return true;
}

}  // namespace mlei::qd
