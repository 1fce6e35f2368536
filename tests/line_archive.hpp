#pragma once
// A test archive: a 1-D grid of 4 cells (floor binning: centres 0.125, 0.375, 0.625, 0.875) holding
// the given (descriptor, reward) elites, each with the genome (0.5).
#include <initializer_list>
#include <utility>

#include "mlei/qd/grid_archive.hpp"

namespace mlei::test {

inline qd::GridArchive line_archive(std::initializer_list<std::pair<double, double>> elites) {
  qd::GridArchive a(CellLayout::uniform(1, 4), 1);
  for (auto [x, reward] : elites) a.insert(Vector::Constant(1, x), reward, Vector::Constant(1, 0.5));
  return a;
}

}  // namespace mlei::test
