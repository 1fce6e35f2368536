// pyribs archives saved as CSV (`archive.data(return_type="pandas").to_csv(path)`): a header of
// column names, then one elite per line. The columns read are index (the cell, checked),
// objective (the reward), measures_0.. (the descriptor) and solution_0.. (the genome); any other
// (pandas' unnamed row index, threshold, metadata) is ignored. The grid is not stored: it comes
// from ArchiveImportOptions, as for Sferes files (docs/map-format.md, "pyribs CSV").
#include <algorithm>
#include <istream>
#include <limits>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "mlei/core/error.hpp"
#include "mlei/io/archive_import.hpp"
#include "mlei/io/map_file.hpp"
#include "mlei/io/text_numbers.hpp"

namespace mlei::io {

namespace {

std::vector<std::string_view> split_commas(std::string_view line) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= line.size(); ++i)
    if (i == line.size() || line[i] == ',') {
      std::string_view field = line.substr(start, i - start);
      while (!field.empty() && field.front() == ' ') field.remove_prefix(1);
      while (!field.empty() && field.back() == ' ') field.remove_suffix(1);
      if (field.size() >= 2 && field.front() == '"' && field.back() == '"') field = field.substr(1, field.size() - 2);
      out.push_back(field);
      start = i + 1;
    }
  return out;
}

// The k of a column named "<prefix>k", or nothing when the rest of the name is not a number. A
// number too long for size_t saturates (it is then larger than any column count), where stoul
// would throw out_of_range on a header the fuzzer wrote.
std::optional<std::size_t> column_number(std::string_view name, const std::string& prefix) {
  if (name.size() <= prefix.size() || name.substr(0, prefix.size()) != prefix) return std::nullopt;
  constexpr std::size_t kSaturated = std::numeric_limits<std::size_t>::max() / 10;
  std::size_t k = 0;
  for (const char c : name.substr(prefix.size())) {
    if (c < '0' || c > '9') return std::nullopt;
    k = k >= kSaturated ? kSaturated : 10 * k + static_cast<std::size_t>(c - '0');
  }
  return k;
}

// Columns "<prefix>0", "<prefix>1", ... in the header, in index order; every one from 0 must be there.
std::vector<std::size_t> vector_columns(const std::vector<std::string_view>& header, const std::string& prefix,
                                        const std::string& source) {
  std::vector<std::size_t> columns;
  for (std::size_t k = 0;; ++k) {
    const std::string name = prefix + std::to_string(k);
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) break;
    columns.push_back(static_cast<std::size_t>(it - header.begin()));
  }
  for (std::string_view h : header)
    if (const std::optional<std::size_t> k = column_number(h, prefix); k && *k >= columns.size())
      throw InputError(source + ":1: column '" + std::string(h) + "' without " + prefix +
                       std::to_string(columns.size()));
  if (columns.empty()) throw InputError(source + ":1: no column " + prefix + "0: not a pyribs archive CSV");
  return columns;
}

}  // namespace

bool looks_like_pyribs_csv(std::string_view head) {
  const std::string_view first = head.substr(0, head.find('\n'));
  const std::vector<std::string_view> names = split_commas(first);
  return std::find(names.begin(), names.end(), "objective") != names.end() &&
         std::find(names.begin(), names.end(), "measures_0") != names.end();
}

void write_pyribs_csv(std::ostream& out, const qd::GridArchive& archive) {
  out << "index,objective";
  for (int d = 0; d < archive.dims(); ++d) out << ",measures_" << d;
  for (int g = 0; g < archive.genome_size(); ++g) out << ",solution_" << g;
  out << '\n';
  for (const qd::Elite* e : archive.elites()) {
    out << e->cell << ',' << detail::shortest(e->reward);
    for (Eigen::Index d = 0; d < e->descriptor.size(); ++d) out << ',' << detail::shortest(e->descriptor[d]);
    for (double g : e->genome) out << ',' << detail::shortest(g);
    out << '\n';
  }
}

qd::GridArchive read_pyribs_csv(std::istream& in, const std::string& source, const MapReadOptions& options,
                                MapReadReport* report) {
  const ArchiveImportOptions& o = options.archive;
  detail::check_grid_options(o, "pyribs");
  detail::LineReader reader(in, source);
  std::string line;
  if (!reader.next(line)) throw InputError(source + ": empty file, not a pyribs archive CSV");
  const std::string header_line = line;
  const std::vector<std::string_view> header = split_commas(header_line);
  const auto objective = std::find(header.begin(), header.end(), "objective");
  if (objective == header.end()) throw InputError(source + ":1: no column 'objective': not a pyribs archive CSV");
  const std::size_t reward_column = static_cast<std::size_t>(objective - header.begin());
  const std::vector<std::size_t> measures = vector_columns(header, "measures_", source);
  const std::vector<std::size_t> solution = vector_columns(header, "solution_", source);
  const auto index_it = std::find(header.begin(), header.end(), "index");
  const std::optional<std::size_t> index_column =
      index_it == header.end() ? std::nullopt : std::optional<std::size_t>(index_it - header.begin());

  const int dims = static_cast<int>(measures.size()), genome_size = static_cast<int>(solution.size());
  qd::GridArchive archive = detail::grid_archive(options, dims, genome_size, source);
  Vector descriptor(dims), genome(genome_size);
  std::size_t rows = 0, merged = 0;
  constexpr const char* kLayout = "the header's objective, measures_*, solution_* columns";
  while (reader.next(line)) {
    const detail::TextPos pos = reader.pos();
    const std::vector<std::string_view> fields = split_commas(line);
    if (fields.size() != header.size())
      throw InputError(pos.str() + ": " + std::to_string(fields.size()) + " fields, the header has " +
                       std::to_string(header.size()));
    for (int d = 0; d < dims; ++d) {
      descriptor[d] = detail::parse_finite(fields[measures[static_cast<std::size_t>(d)]], pos, "measure");
      if (descriptor[d] < o.lower || descriptor[d] > o.upper)
        throw InputError(pos.str() + ": measures_" + std::to_string(d) + " = " + detail::shortest(descriptor[d]) +
                         " is outside the descriptor range [" + detail::shortest(o.lower) + ", " +
                         detail::shortest(o.upper) + "]");
    }
    for (int g = 0; g < genome_size; ++g)
      genome[g] = detail::parse_finite(fields[solution[static_cast<std::size_t>(g)]], pos, "solution value");
    const double reward = detail::parse_finite(fields[reward_column], pos, "objective");
    if (index_column) {
      const unsigned long long index = detail::parse_count(fields[*index_column], pos, "index", archive.cells() - 1);
      if (index != archive.cell_of(descriptor))
        throw InputError(pos.str() + ": index " + std::to_string(index) + " but the measures fall in cell " +
                         std::to_string(archive.cell_of(descriptor)) + " of " + detail::cells_description(archive) +
                         ": give the archive's cells (ArchiveImportOptions::bins, ArchiveImportOptions::binning, "
                         "ArchiveImportOptions::lower and ArchiveImportOptions::upper, or a CVTArchive's "
                         "ArchiveImportOptions::centroids; pyribs' GridArchive bins by floor)");
    }
    if (archive.insert(descriptor, reward, genome) != qd::Insertion::kNew) ++merged;
    ++rows;
  }
  if (rows == 0) throw InputError(source + ": no elite line after the header");
  detail::check_merges(merged, rows, archive, o, source, "elites", kLayout);
  if (report) {
    report->format = MapFormat::kPyribsCsv;
    report->lines = rows;
    report->merged = merged;
    report->descriptor_dims = dims;
    report->genome_size = genome_size;
    report->reward_column = static_cast<int>(reward_column) + 1;
    report->layout_rule = kLayout;
  }
  return archive;
}

}  // namespace mlei::io
