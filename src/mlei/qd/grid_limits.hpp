#pragma once
// Size checks shared by the archive decoder and the map readers, done before an archive allocates
// its cells.
#include <cstddef>
#include <string>
#include <vector>

#include "mlei/core/error.hpp"

namespace mlei::qd {

/// The number of cells of `bins`; throws InputError("<where>: ...") if a count is below 1 or the
/// product exceeds max_cells (checked without overflow).
inline std::size_t checked_cells(const std::vector<long long>& bins, std::size_t max_cells, const std::string& where) {
  std::size_t cells = 1;
  for (std::size_t d = 0; d < bins.size(); ++d) {
    if (bins[d] < 1)
      throw InputError(where + ": dimension " + std::to_string(d) + " has " + std::to_string(bins[d]) +
                       " bins, needs at least 1");
    auto b = static_cast<unsigned long long>(bins[d]);
    if (b > max_cells || cells > max_cells / b)
      throw InputError(where + ": the grid has more than " + std::to_string(max_cells) +
                       " cells, the limit given (max_cells); refusing to allocate it");
    cells *= static_cast<std::size_t>(b);
  }
  return cells;
}

}  // namespace mlei::qd
