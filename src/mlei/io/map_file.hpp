#pragma once
// Behavior-performance map files: the mlei binary format, the mlei text format, the Sferes2
// `archive_*.dat` text files of the original Intelligent Trial & Error experiments (and of CVT-MAP-
// Elites, with a centroids file) and pyribs' CSV. The formats are documented in docs/map-format.md.
//
// Every reader throws mlei::InputError naming the source, and the line (text formats) or the byte
// offset (binary format), for any malformed input; none of them crashes or allocates more than the
// file's content and MapReadOptions::max_cells justify.
#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mlei/qd/archive_codec.hpp"
#include "mlei/qd/grid_archive.hpp"

namespace mlei::io {

enum class MapFormat {
  kBinary,  ///< mlei binary map (.bin): exact, checksummed, portable
  kText,    ///< mlei text map (.txt, .map): exact, human-readable
  kSferes,  ///< Sferes2 archive_*.dat (.dat): descriptor, reward, genome per line; no grid shape
  kPyribsCsv,  ///< pyribs' archive data frame as CSV (.csv): index, objective, measures_*, solution_*; no grid shape
};

/// "binary", "text", "sferes", "pyribs-csv".
std::string to_string(MapFormat format);
/// The format for a file name: .bin binary, .txt/.map text, .dat Sferes; nullopt otherwise.
std::optional<MapFormat> format_from_extension(const std::filesystem::path& path);
/// The format announced by the first bytes of a file (the binary magic or the text header line);
/// nullopt if neither (Sferes files have no magic).
std::optional<MapFormat> format_from_content(std::string_view head);

/// How to build the grid for a Sferes2 archive, which stores no grid shape. The defaults are those of
/// the Intelligent Trial & Error map (Cully et al., Nature 2015): 5 bins per dimension over [0, 1],
/// Binning::kRound (bin = round(4 v)), which puts each of the fixture's 13161 elites in its own cell.
/// A Sferes line is "descriptor... reward genome..." (grid MAP-Elites, Nature 2015) or "reward
/// descriptor... genome..." (fitness first, as Sferes2's CVT archives); docs/map-format.md.
struct ArchiveImportOptions {
  /// Number of descriptor columns; 0 infers it (see reward_column).
  int descriptor_dims = 0;
  /// 1-based column of the reward: 1 for fitness first, descriptor_dims + 1 for descriptor first;
  /// 0 detects it: the only column with a value outside [0, 1] (Sferes2 keeps the descriptor and the
  /// genes in [0, 1]). A fitness-first file needs descriptor_dims: its descriptor and genome columns
  /// cannot be told apart by their values.
  int reward_column = 0;
  int bins = 5;                               ///< bins along every dimension
  qd::Binning binning = qd::Binning::kRound;  ///< how a descriptor value picks its bin
  double lower = 0.0;                         ///< descriptor range, every dimension
  double upper = 1.0;
  /// A Sferes grid archive has one line per cell, so lines that fall into an already filled cell
  /// mean a wrong layout, grid or range: more than this fraction of them is refused (1 allows any,
  /// e.g. to force a CVT archive onto a grid; the better elite of a cell is kept).
  double max_merged_fraction = 0.01;
  /// A CVT archive (CVT-MAP-Elites: pymap_elites, Sferes2's cvt_map_elites, pyribs' CVTArchive):
  /// its centroids, dims x K in descriptor units (read_centroids reads the centroids file). The cells
  /// are then their Voronoi cells and bins/binning are unused; descriptor_dims is their dimension.
  /// A Sferes-style line may then also be pymap_elites' "fitness centroid... descriptor... genome...",
  /// detected when the columns after the fitness are a centroid on every line.
  Matrix centroids;
};

struct MapReadOptions {
  /// Grids with more cells are refused before they are allocated (qd/archive_codec.hpp says why).
  std::size_t max_cells = qd::kDefaultMaxCells;
  ArchiveImportOptions archive;
};

/// What a reader found beside the archive.
struct MapReadReport {
  MapFormat format = MapFormat::kBinary;
  std::size_t lines = 0;   ///< elite lines read (text and Sferes formats)
  std::size_t merged = 0;  ///< Sferes lines that fell in an already filled cell (the better one is kept)
  int descriptor_dims = 0;
  int genome_size = 0;
  int reward_column = 0;  ///< Sferes: 1-based
  /// How the Sferes layout was chosen ("given", or the detection rule that fired).
  std::string layout_rule;
};

// Binary format --------------------------------------------------------------------------------
void write_map_binary(std::ostream& out, const qd::GridArchive& archive);
/// Errors name `source_name` and the byte offset.
qd::GridArchive read_map_binary(std::istream& in, const std::string& source_name,
                                const MapReadOptions& options = {});

// Text format ----------------------------------------------------------------------------------
void write_map_text(std::ostream& out, const qd::GridArchive& archive);
qd::GridArchive read_map_text(std::istream& in, const std::string& source_name, const MapReadOptions& options = {},
                              MapReadReport* report = nullptr);

// Sferes2 archive_*.dat ------------------------------------------------------------------------
/// One line per elite: descriptor, reward, genome, with shortest round-trip numbers. The grid shape
/// is not stored: reading it back needs the same ArchiveImportOptions.
void write_sferes_archive(std::ostream& out, const qd::GridArchive& archive);
qd::GridArchive read_sferes_archive(std::istream& in, const std::string& source_name,
                                    const MapReadOptions& options = {}, MapReadReport* report = nullptr);

// pyribs CSV ----------------------------------------------------------------------------------
/// A header "index,objective,measures_0..,solution_0.." then one elite per line, shortest
/// round-trip numbers; the index is the cell (pyribs' own order: the last dimension fastest).
void write_pyribs_csv(std::ostream& out, const qd::GridArchive& archive);
/// Reads the columns index (checked against the grid when present), objective, measures_K and
/// solution_K, in any order; other columns are ignored. The grid comes from options.archive.
qd::GridArchive read_pyribs_csv(std::istream& in, const std::string& source_name, const MapReadOptions& options = {},
                                MapReadReport* report = nullptr);
/// Whether the first line is a header with the columns objective and measures_0.
bool looks_like_pyribs_csv(std::string_view head);

// CVT centroids -------------------------------------------------------------------------------
/// K lines of D whitespace-separated numbers, centroid k on line k (pymap_elites' centroids_K_D.dat,
/// numpy.savetxt of pyribs' archive.centroids): a D x K matrix. Throws InputError naming the line for
/// an empty file, lines of different lengths, anything that is not a finite number.
Matrix read_centroids(std::istream& in, const std::string& source_name);
Matrix load_centroids(const std::filesystem::path& path);
/// One centroid per line, shortest round-trip numbers (what read_centroids reads); written atomically.
void write_centroids(std::ostream& out, const Matrix& centroids);
void save_centroids(const std::filesystem::path& path, const Matrix& centroids);

// Files ----------------------------------------------------------------------------------------
/// Writes atomically (a crash never leaves a half file); the format comes from the extension
/// (.bin, .txt/.map, .dat, .csv). Throws InputError for any other extension. A CVT map written in a
/// format that keeps no cells (Sferes .dat, pyribs .csv) also gets its centroids file,
/// centroids_path(path), written first, so that it reads back (ArchiveImportOptions::centroids).
/// Returns the files written: the map, then the centroids file if any.
std::vector<std::filesystem::path> save_map(const std::filesystem::path& path, const qd::GridArchive& archive);
std::vector<std::filesystem::path> save_map(const std::filesystem::path& path, const qd::GridArchive& archive,
                                            MapFormat format);
/// Where save_map puts a CVT map's centroids: "run/archive.dat" -> "run/archive.centroids.dat".
std::filesystem::path centroids_path(const std::filesystem::path& map);
/// Reads a map, the format detected from the content (binary magic, text header) first, else from
/// the extension; a file with neither is read as a Sferes archive.
qd::GridArchive load_map(const std::filesystem::path& path, const MapReadOptions& options = {},
                         MapReadReport* report = nullptr);

/// Reads any map from memory (the fuzz target's entry point; load_map reads the file then calls it).
qd::GridArchive read_map(std::string_view content, const std::string& source_name,
                         std::optional<MapFormat> format_hint, const MapReadOptions& options = {},
                         MapReadReport* report = nullptr);

}  // namespace mlei::io
