#include "mlei/qd/map_priors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "mlei/core/error.hpp"

namespace mlei::qd {

prior::PriorPtr archive_prior(const GridArchive& archive, std::string name, prior::EmptyCells empty) {
  require(!archive.empty(), "map prior '" + name + "': the archive has no elite");
  Vector values =
      Vector::Constant(static_cast<Eigen::Index>(archive.cells()), std::numeric_limits<double>::quiet_NaN());
  for (const Elite* e : archive.elites()) values[static_cast<Eigen::Index>(e->cell)] = e->reward;
  return std::make_shared<prior::MapPrior>(std::move(name), archive.shape(), values, empty);
}

std::vector<std::size_t> filled_cells(const std::vector<const GridArchive*>& archives, CellsFilled which) {
  require(!archives.empty(), "filled cells: no archive given");
  const CellLayout& grid = archives.front()->shape();
  for (const GridArchive* a : archives)
    require(a->shape() == grid, "filled cells: the archives' grids differ (bins, range or binning)");
  std::vector<std::size_t> cells;
  for (std::size_t c = 0; c < grid.cells(); ++c) {
    auto filled = [c](const GridArchive* a) { return a->at(c) != nullptr; };
    if (which == CellsFilled::kInAll ? std::all_of(archives.begin(), archives.end(), filled)
                                     : std::any_of(archives.begin(), archives.end(), filled))
      cells.push_back(c);
  }
  return cells;
}

double within_cell_spread(const std::vector<const GridArchive*>& archives) {
  double sum = 0;
  std::size_t pairs = 0;
  for (std::size_t a = 0; a < archives.size(); ++a)
    for (std::size_t b = a + 1; b < archives.size(); ++b) {
      require(archives[a]->shape() == archives[b]->shape(),
              "within-cell spread: the archives' grids differ (bins, range or binning)");
      for (const Elite* e : archives[a]->elites())
        if (const Elite* f = archives[b]->at(e->cell)) {
          sum += (e->reward - f->reward) * (e->reward - f->reward);
          ++pairs;
        }
    }
  require(pairs > 0, "within-cell spread: needs at least two archives that fill a common cell (got " +
                         std::to_string(archives.size()) + " archives)");
  return std::sqrt(sum / (2.0 * static_cast<double>(pairs)));
}

Matrix cell_centers(const CellLayout& grid, const std::vector<std::size_t>& cells) {
  Matrix out(grid.dims(), static_cast<Eigen::Index>(cells.size()));
  for (std::size_t i = 0; i < cells.size(); ++i) out.col(static_cast<Eigen::Index>(i)) = grid.cell_center(cells[i]);
  return out;
}

}  // namespace mlei::qd
