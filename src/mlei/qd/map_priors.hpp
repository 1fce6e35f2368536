#pragma once
// MAP-Elites archives as BO priors: what a user needs to run MLEI over maps of their own (the
// hexapod experiments use the same calls).
//
//   std::vector<const qd::GridArchive*> maps = {&a, &b};
//   std::vector<std::size_t> cells = qd::filled_cells(maps, qd::CellsFilled::kInAny);
//   std::vector<prior::PriorPtr> priors = {qd::archive_prior(a, "a"), qd::archive_prior(b, "b")};
//   bo::Optimizer opt(Box::unit(a.dims()), qd::cell_centers(a.shape(), cells), priors, options);
//
// With a finite candidate set, a map proposes only the cells it fills (prior::MapPrior::knows); a
// suggestion's candidate indexes `cells`, and its prior says whose elite to run there.
#include <string>
#include <vector>

#include "mlei/core/types.hpp"
#include "mlei/prior/map_prior.hpp"
#include "mlei/qd/grid_archive.hpp"

namespace mlei::qd {

/// A map prior holding the archive's rewards by cell; its empty cells answer by `empty`
/// (prior::EmptyCells: the nearest filled cells by default). Throws InputError for an empty archive.
prior::PriorPtr archive_prior(const GridArchive& archive, std::string name,
                              prior::EmptyCells empty = prior::EmptyCells::nearest());

enum class CellsFilled {
  kInAll,  ///< the cells every archive fills (the paper's code searches these)
  kInAny,  ///< the cells at least one archive fills
};

/// Cell indices in increasing order. Throws InputError when there is no archive or their grids differ.
std::vector<std::size_t> filled_cells(const std::vector<const GridArchive*>& archives, CellsFilled which);

/// How much the rewards of two maps' elites in one cell differ: sqrt(mean of (r_a - r_b)^2 / 2)
/// over every pair of archives and every cell both fill, i.e. the standard deviation of the reward
/// among the policies a cell may hold, for maps built independently in one situation (the
/// bo::Options::policy_spread of each of them). Throws InputError when the archives' grids differ
/// or no two of them share a cell (fewer than two archives included).
double within_cell_spread(const std::vector<const GridArchive*>& archives);

/// The centres of these cells, one column each: the candidate set of a bo::Optimizer.
Matrix cell_centers(const CellLayout& grid, const std::vector<std::size_t>& cells);

}  // namespace mlei::qd
