#include "mlei/io/archive_import.hpp"

#include <cstdio>
#include <vector>

#include "mlei/core/error.hpp"
#include "mlei/io/text_numbers.hpp"
#include "mlei/qd/grid_limits.hpp"

namespace mlei::io::detail {

void check_grid_options(const ArchiveImportOptions& o, std::string_view format) {
  const std::string prefix = std::string(format) + " import: ";
  if (o.bins < 1) throw InputError(prefix + "bins must be at least 1");
  if (!(o.lower < o.upper)) throw InputError(prefix + "the descriptor range [lower, upper] is empty");
  if (!(o.max_merged_fraction >= 0 && o.max_merged_fraction <= 1))
    throw InputError(prefix + "max_merged_fraction must be in [0, 1]");
  for (Eigen::Index k = 0; k < o.centroids.cols(); ++k)
    for (Eigen::Index d = 0; d < o.centroids.rows(); ++d)
      if (!(o.centroids(d, k) >= o.lower && o.centroids(d, k) <= o.upper))
        throw InputError(prefix + "centroid " + std::to_string(k) + " is outside the descriptor range [" +
                         shortest(o.lower) + ", " + shortest(o.upper) + "] in dimension " + std::to_string(d) +
                         " (give the archive's range)");
}

std::string cells_description(const qd::GridArchive& archive) {
  const qd::CellLayout& s = archive.shape();
  if (s.is_cvt()) return "a CVT of " + std::to_string(archive.cells()) + " centroids";
  return "a grid of " + std::to_string(archive.dims()) + " dimensions of " + std::to_string(s.bins.front()) +
         " bins (" + to_string(s.binning) + " binning)";
}

qd::GridArchive grid_archive(const MapReadOptions& options, int dims, int genome_size, const std::string& source) {
  const ArchiveImportOptions& o = options.archive;
  if (o.centroids.size() > 0) {
    if (o.centroids.rows() != dims)
      throw InputError(source + ": the centroids have " + std::to_string(o.centroids.rows()) +
                       " dimensions, the archive's descriptor " + std::to_string(dims));
    if (static_cast<std::size_t>(o.centroids.cols()) > options.max_cells)
      throw InputError(source + ": " + std::to_string(o.centroids.cols()) +
                       " centroids, more than the limit given (max_cells)");
    return qd::GridArchive(
        qd::CellLayout::cvt(o.centroids, Vector::Constant(dims, o.lower), Vector::Constant(dims, o.upper)),
        genome_size);
  }
  qd::checked_cells(std::vector<long long>(static_cast<std::size_t>(dims), o.bins), options.max_cells,
                    source + ": " + std::to_string(dims) + " dimensions of " + std::to_string(o.bins) + " bins");
  qd::CellLayout shape{std::vector<int>(static_cast<std::size_t>(dims), o.bins),
                      Vector::Constant(dims, o.lower),
                      Vector::Constant(dims, o.upper),
                      o.binning,
                      {}};
  return qd::GridArchive(shape, genome_size);
}

void check_merges(std::size_t merged, std::size_t rows, const qd::GridArchive& archive, const ArchiveImportOptions& o,
                  const std::string& source, std::string_view items, const std::string& layout) {
  if (static_cast<double>(merged) <= o.max_merged_fraction * static_cast<double>(rows)) return;
  char share[32];
  std::snprintf(share, sizeof share, "%.1f %%", 100.0 * static_cast<double>(merged) / static_cast<double>(rows));
  throw InputError(source + ": " + std::to_string(merged) + " of " + std::to_string(rows) + " " + std::string(items) +
                   " (" + share + ") fall into a cell another one already filled, in " + cells_description(archive) +
                   " (layout " + layout +
                   "). An archive has one elite per cell: the layout, the cells (bins, binning, centroids) or the "
                   "range do not match the file. Give the right ones, or accept the merges (ArchiveImportOptions::"
                   "max_merged_fraction; the better elite of a cell is kept)");
}

}  // namespace mlei::io::detail
