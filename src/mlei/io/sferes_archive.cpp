// Sferes2 MAP-Elites archive_*.dat files: one elite per line, "descriptor... reward genome..."
// (or fitness first; with centroids, pymap_elites' "fitness centroid descriptor genome"),
// whitespace-separated, with no header. The sizes are not stored, so the reader infers where the
// descriptor ends (docs/map-format.md, "Sferes2 import").
#include <istream>
#include <map>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "mlei/core/error.hpp"
#include "mlei/io/archive_import.hpp"
#include "mlei/io/map_file.hpp"
#include "mlei/io/text_numbers.hpp"

namespace mlei::io {

namespace {

struct Table {
  std::size_t width = 0;
  std::vector<double> values;      // row-major, `width` per row
  std::vector<std::size_t> lines;  // file line of each row
  std::size_t rows() const { return lines.size(); }
  double at(std::size_t r, std::size_t c) const { return values[r * width + c]; }
};

Table read_table(std::istream& in, const std::string& source) {
  detail::LineReader reader(in, source);
  Table table;
  std::string line;
  while (reader.next(line)) {
    std::vector<std::string_view> tokens = detail::split_tokens(line);
    if (table.width == 0) {
      if (tokens.size() < 3)
        throw InputError(reader.pos().str() + ": " + std::to_string(tokens.size()) +
                         " values; a Sferes archive line needs at least 3 (descriptor, reward, genome)");
      table.width = tokens.size();
    } else if (tokens.size() != table.width) {
      throw InputError(reader.pos().str() + ": " + std::to_string(tokens.size()) + " values, the first line has " +
                       std::to_string(table.width));
    }
    for (auto t : tokens) table.values.push_back(detail::parse_finite(t, reader.pos(), "value"));
    table.lines.push_back(reader.line_number());
  }
  if (table.rows() == 0) throw InputError(source + ": empty file, no elite lines");
  return table;
}

// Where the reward, the descriptor and the genes are in a line (0-based columns); pymap_elites
// also writes the elite's centroid (first_centroid >= 0).
struct Layout {
  int reward = 0, first_descriptor = 0, dims = 0, first_gene = 0;
  std::string rule;
  int first_centroid = -1;
};

Layout descriptor_first(int dims, std::string rule) { return {dims, 0, dims, dims + 1, std::move(rule)}; }
Layout fitness_first(int dims, std::string rule) { return {0, 1, dims, dims + 1, std::move(rule)}; }

// The columns with a value outside [0, 1]: Sferes2 keeps the descriptor and the genome in [0, 1]
// and the reward is unbounded, so a single such column is the reward.
std::vector<std::size_t> unbounded_columns(const Table& t) {
  std::vector<std::size_t> outside;
  for (std::size_t c = 0; c < t.width; ++c)
    for (std::size_t r = 0; r < t.rows(); ++r)
      if (t.at(r, c) < 0.0 || t.at(r, c) > 1.0) {
        outside.push_back(c);
        break;
      }
  return outside;
}

std::string column_list(const std::vector<std::size_t>& columns) {
  std::string out;
  for (std::size_t c : columns) out += (out.empty() ? "" : ", ") + std::to_string(c + 1);
  return out;
}

Layout given_reward_column(const ArchiveImportOptions& o, const std::string& source) {
  const int dims = o.descriptor_dims;
  if (o.reward_column == 1) {
    if (dims == 0)
      throw InputError(source +
                       ": the reward is column 1 (fitness first); how many descriptor columns follow it "
                       "cannot be told from the values: give ArchiveImportOptions::descriptor_dims");
    return fitness_first(dims, "given: reward in column 1, then the descriptor");
  }
  if (dims != 0 && dims != o.reward_column - 1)
    throw InputError(source + ": ArchiveImportOptions::reward_column " + std::to_string(o.reward_column) +
                     " and ArchiveImportOptions::descriptor_dims " + std::to_string(dims) +
                     " disagree: the reward comes first (column 1) or right after the descriptor (column " +
                     std::to_string(dims + 1) + ")");
  return descriptor_first(o.reward_column - 1,
                          "given: descriptor, then the reward in column " + std::to_string(o.reward_column));
}

Layout detect_layout(const Table& t, const ArchiveImportOptions& o, const std::string& source) {
  if (o.reward_column > 0) return given_reward_column(o, source);
  const std::vector<std::size_t> outside = unbounded_columns(t);
  const int dims = o.descriptor_dims;
  const std::string hint = "; give ArchiveImportOptions::reward_column (and ArchiveImportOptions::descriptor_dims)";
  if (outside.size() == 1) {
    const std::size_t c = outside[0];
    const std::string why = "column " + std::to_string(c + 1) + " is the only one with values outside [0, 1]";
    if (dims > 0 && c == static_cast<std::size_t>(dims)) return descriptor_first(dims, "given (" + why + ")");
    if (c == 0) {
      if (dims == 0)
        throw InputError(source + ": " + why +
                         ", so the reward comes first (fitness first); how many descriptor "
                         "columns follow it cannot be told from the values: give "
                         "ArchiveImportOptions::descriptor_dims (or, for a CVT-MAP-Elites archive, its centroids "
                         "file: ArchiveImportOptions::centroids)");
      return fitness_first(dims, "detected: " + why + ", so the reward comes first, then the descriptor");
    }
    if (dims > 0)
      throw InputError(source + ": ArchiveImportOptions::descriptor_dims " + std::to_string(dims) +
                       " puts the reward in column " +
                       std::to_string(dims + 1) + ", but " + why + hint);
    if (c + 1 == t.width)
      throw InputError(source + ": " + why + ", but the reward needs descriptor columns before it or genes after it" +
                       hint);
    return descriptor_first(static_cast<int>(c), "detected: " + why + ", so it is the reward");
  }
  // Nothing to detect from: a given dimension keeps the classic layout.
  if (dims > 0)
    return descriptor_first(dims, "given: descriptor, then the reward in column " + std::to_string(dims + 1));
  throw InputError(source + ": cannot tell which column is the reward: " +
                   (outside.empty() ? std::string("every value is in [0, 1]")
                                    : "columns " + column_list(outside) + " all have values outside [0, 1]") +
                   hint);
}

// Centroid index by its exact coordinates: pymap_elites writes an elite's centroid with the same
// digits as the centroids file, so the columns after its fitness match one exactly.
using CentroidIndex = std::map<std::vector<double>, std::size_t>;

CentroidIndex index_centroids(const Matrix& centroids) {
  CentroidIndex index;
  for (Eigen::Index k = 0; k < centroids.cols(); ++k)
    index.emplace(std::vector<double>(centroids.col(k).begin(), centroids.col(k).end()), static_cast<std::size_t>(k));
  return index;
}

std::optional<std::size_t> centroid_at(const Table& t, std::size_t row, int first, int dims,
                                       const CentroidIndex& index) {
  std::vector<double> key(static_cast<std::size_t>(dims));
  for (int d = 0; d < dims; ++d) key[static_cast<std::size_t>(d)] = t.at(row, static_cast<std::size_t>(first + d));
  const auto it = index.find(key);
  return it == index.end() ? std::nullopt : std::optional<std::size_t>(it->second);
}

// pymap_elites' "fitness centroid... descriptor... genome...": the columns after the fitness are a
// centroid on every line.
std::optional<Layout> pymap_elites_layout(const Table& t, const ArchiveImportOptions& o, const CentroidIndex& index) {
  const int dims = static_cast<int>(o.centroids.rows());
  if (o.reward_column > 1 || t.width < static_cast<std::size_t>(2 * dims + 2)) return std::nullopt;
  for (std::size_t r = 0; r < t.rows(); ++r)
    if (!centroid_at(t, r, 1, dims, index)) return std::nullopt;
  return Layout{0,
                1 + dims,
                dims,
                1 + 2 * dims,
                "detected: columns 2.." + std::to_string(dims + 1) +
                    " are a centroid on every line (pymap_elites: fitness, centroid, descriptor, genome)",
                1};
}

// Whether the lines are pymap_elites' "fitness centroid(dims) descriptor(dims) genome..." whatever
// centroids were given: the centroid columns differ from line to line (one elite per centroid),
// and on each line checked the descriptor columns lie in the Voronoi cell of that line's centroid
// columns among all the lines' (the nearest of them is its own) without being equal to them. A
// file laid out otherwise (a fitness-first "fitness descriptor genome", genes next to a descriptor)
// passes that on every line only by chance, which a few lines rule out.
bool looks_like_pymap_elites(const Table& t, int dims) {
  const auto d = static_cast<std::size_t>(dims);
  if (dims < 1 || t.width < 2 * d + 2 || t.rows() < 4) return false;
  auto block = [&](std::size_t r, std::size_t first) {
    std::vector<double> v(d);
    for (std::size_t k = 0; k < d; ++k) v[k] = t.at(r, first + k);
    return v;
  };
  std::vector<std::vector<double>> centroids;
  std::set<std::vector<double>> distinct;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    centroids.push_back(block(r, 1));
    if (!distinct.insert(centroids.back()).second) return false;
  }
  // Enough lines to rule chance out, few enough to keep this linear in the file's size.
  const std::size_t checked = std::min<std::size_t>(t.rows(), 256);
  for (std::size_t r = 0; r < checked; ++r) {
    const std::vector<double> descriptor = block(r, 1 + d);
    if (descriptor == centroids[r]) return false;
    auto distance = [&](const std::vector<double>& c) {
      double s = 0;
      for (std::size_t k = 0; k < d; ++k) s += (descriptor[k] - c[k]) * (descriptor[k] - c[k]);
      return s;
    };
    const double own = distance(centroids[r]);
    for (const std::vector<double>& c : centroids)
      if (distance(c) < own) return false;
  }
  return true;
}

std::string column_range(int first, int count) {  // 1-based, for messages
  return count == 1 ? std::to_string(first) : std::to_string(first) + ".." + std::to_string(first + count - 1);
}

// The centroids given do not match the pymap_elites lines: the first line whose centroid columns are
// none of them.
[[noreturn]] void refuse_other_runs_centroids(const Table& t, int dims, const CentroidIndex& index,
                                              const std::string& source) {
  std::size_t r = 0;
  while (r + 1 < t.rows() && centroid_at(t, r, 1, dims, index)) ++r;
  std::string values;
  for (int k = 0; k < dims; ++k)
    values += (k ? " " : "") + detail::shortest(t.at(r, static_cast<std::size_t>(1 + k)));
  throw InputError(source + ":" + std::to_string(t.lines[r]) + ": the lines are pymap_elites' (fitness, centroid, " +
                   "descriptor, genome), but this line's centroid (columns " + column_range(2, dims) + ": " + values +
                   ") is none of the " + std::to_string(index.size()) +
                   " centroids given: the centroids file belongs to another run (give the centroids_K_D.dat "
                   "written by the run that wrote this archive)");
}

}  // namespace

void write_sferes_archive(std::ostream& out, const qd::GridArchive& archive) {
  // Spacing as Sferes2 writes it, so its own scripts still split the columns the same way.
  for (const qd::Elite* e : archive.elites()) {
    for (Eigen::Index d = 0; d < e->descriptor.size(); ++d) out << (d ? " " : "") << detail::shortest(e->descriptor[d]);
    out << "    " << detail::shortest(e->reward) << "    ";
    for (double g : e->genome) out << detail::shortest(g) << ' ';
    out << '\n';
  }
}

qd::GridArchive read_sferes_archive(std::istream& in, const std::string& source_name, const MapReadOptions& options,
                                    MapReadReport* report) {
  const ArchiveImportOptions& o = options.archive;
  if (o.descriptor_dims < 0) throw InputError("sferes import: descriptor_dims must be 0 (infer) or positive");
  if (o.reward_column < 0) throw InputError("sferes import: reward_column must be 0 (detect) or positive");
  detail::check_grid_options(o, "sferes");
  const Table t = read_table(in, source_name);
  const bool cvt = o.centroids.size() > 0;
  ArchiveImportOptions given = o;  // a CVT archive's descriptor has its centroids' dimension
  if (cvt && given.descriptor_dims == 0) given.descriptor_dims = static_cast<int>(o.centroids.rows());
  const CentroidIndex centroids = cvt ? index_centroids(o.centroids) : CentroidIndex{};
  const std::optional<Layout> pymap = cvt ? pymap_elites_layout(t, given, centroids) : std::nullopt;
  // Lines that are pymap_elites' while their centroid columns are not the centroids given: the
  // centroids are another run's (read as fitness first, the lines would pass for another layout).
  if (cvt && !pymap && given.reward_column <= 1 && looks_like_pymap_elites(t, static_cast<int>(o.centroids.rows())))
    refuse_other_runs_centroids(t, static_cast<int>(o.centroids.rows()), centroids, source_name);
  const Layout layout = pymap ? *pymap : detect_layout(t, given, source_name);
  const int dims = layout.dims;
  // A fitness-first layout read without centroids would take a pymap_elites line's centroid for its
  // descriptor and its descriptor for genes: refused, saying what the file looks like.
  if (!cvt && layout.reward == 0 && looks_like_pymap_elites(t, dims))
    throw InputError(source_name + ": the lines look like pymap_elites' (fitness, centroid, descriptor, genome): "
                     "on every line columns " + column_range(dims + 2, dims) + " lie in the Voronoi cell of columns " +
                     column_range(2, dims) + ", that line's centroid. Read as fitness first with " +
                     std::to_string(dims) + " descriptor columns (" + layout.rule +
                     "), the centroid would be taken for the descriptor and the descriptor for genes. Give the "
                     "run's centroids file (ArchiveImportOptions::centroids)");
  if (static_cast<std::size_t>(layout.first_gene) + 1 > t.width)
    throw InputError(source_name + ": lines have " + std::to_string(t.width) + " values, too few for " +
                     std::to_string(dims) + " descriptor values, a reward and at least one gene");
  const int genome_size = static_cast<int>(t.width) - layout.first_gene;
  qd::GridArchive archive = detail::grid_archive(options, dims, genome_size, source_name);
  Vector descriptor(dims), genome(genome_size);
  std::size_t merged = 0;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    for (int d = 0; d < dims; ++d) {
      const std::size_t column = static_cast<std::size_t>(layout.first_descriptor + d);
      descriptor[d] = t.at(r, column);
      if (descriptor[d] < o.lower || descriptor[d] > o.upper)
        throw InputError(source_name + ":" + std::to_string(t.lines[r]) + ": descriptor value " +
                         detail::shortest(descriptor[d]) + " (column " + std::to_string(column + 1) +
                         ") is outside the descriptor range [" + detail::shortest(o.lower) + ", " +
                         detail::shortest(o.upper) + "]");
    }
    if (layout.first_centroid >= 0) {
      const std::size_t stated = *centroid_at(t, r, layout.first_centroid, dims, centroids);
      if (const std::size_t own = archive.cell_of(descriptor); own != stated)
        throw InputError(source_name + ":" + std::to_string(t.lines[r]) + ": the line's centroid is centroid " +
                         std::to_string(stated) + ", but its descriptor's nearest is centroid " + std::to_string(own) +
                         ": the centroids do not belong to this archive");
    }
    for (int g = 0; g < genome_size; ++g) genome[g] = t.at(r, static_cast<std::size_t>(layout.first_gene + g));
    if (archive.insert(descriptor, t.at(r, static_cast<std::size_t>(layout.reward)), genome) != qd::Insertion::kNew)
      ++merged;
  }
  detail::check_merges(merged, t.rows(), archive, o, source_name, "lines", layout.rule);
  if (report) {
    report->format = MapFormat::kSferes;
    report->lines = t.rows();
    report->merged = merged;
    report->descriptor_dims = dims;
    report->genome_size = genome_size;
    report->reward_column = layout.reward + 1;
    report->layout_rule = layout.rule;
  }
  return archive;
}

}  // namespace mlei::io
