#pragma once
// What the readers of archives that store no grid (Sferes2 .dat, pyribs .csv) share: the check of
// the grid options, the empty archive those options describe, and the refusal of a file whose
// elites collide in filled cells (docs/map-format.md, "Duplicates").
#include <cstddef>
#include <string>
#include <string_view>

#include "mlei/io/map_file.hpp"

namespace mlei::io::detail {

/// Throws InputError("<format> import: ...") for bins < 1, an empty range, a max_merged_fraction
/// outside [0, 1] or a centroid outside the range.
void check_grid_options(const ArchiveImportOptions& options, std::string_view format);

/// The empty archive of `dims` dimensions the options describe (a grid, or a CVT when they have
/// centroids, which must then have `dims` dimensions); more than max_cells cells are refused, naming
/// `source`.
qd::GridArchive grid_archive(const MapReadOptions& options, int dims, int genome_size, const std::string& source);

/// "a grid of D dimensions of B bins (round binning)" or "a CVT of K centroids", for messages.
std::string cells_description(const qd::GridArchive& archive);

/// Throws InputError when more than max_merged_fraction of the `rows` elites fell into a cell
/// already filled, naming the count, the grid and the `layout` the reader used.
void check_merges(std::size_t merged, std::size_t rows, const qd::GridArchive& archive,
                  const ArchiveImportOptions& options, const std::string& source, std::string_view items,
                  const std::string& layout);

}  // namespace mlei::io::detail
