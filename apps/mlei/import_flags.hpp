#pragma once
// The flags of the map readers' import options (io::ArchiveImportOptions: how a Sferes .dat or a
// pyribs .csv, which store no cells, is read), shared by `mlei map` and `mlei session`.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "mlei/io/map_file.hpp"

namespace mlei::cli {

struct ImportFlags {
  int descriptor_dims = 0, reward_column = 0, bins = 5;
  std::string binning = "round";
  bool allow_merges = false;
  std::vector<double> range{0.0, 1.0};
  std::string centroids;  ///< a CVT archive's centroids file
};

/// Adds --descriptor-dims, --reward-column, --allow-merges, --bins, --binning, --range and
/// --centroids to `cmd`, and returns them.
std::vector<const CLI::Option*> add_import_flags(CLI::App* cmd, ImportFlags& flags);

/// The options the flags give; the centroids file is not read (its path is flags.centroids).
/// Throws InputError for an unknown --binning.
io::ArchiveImportOptions import_options(const ImportFlags& flags);

}  // namespace mlei::cli
