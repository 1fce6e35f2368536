// Sferes2 MAP-Elites archive_*.dat files: one elite per line, "descriptor... reward genome...",
// whitespace-separated, with no header. The sizes are not stored, so the reader infers where the
// descriptor ends (docs/map-format.md, "Sferes2 import").
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "mlei/core/error.hpp"
#include "mlei/io/map_file.hpp"
#include "mlei/io/text_numbers.hpp"
#include "mlei/qd/grid_limits.hpp"

namespace mlei::io {

namespace {

struct Table {
  std::size_t width = 0;
  std::vector<double> values;       // row-major, `width` per row
  std::vector<std::size_t> lines;   // file line of each row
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

/// The reward column: the only one with a value outside [0, 1], since Sferes2 keeps both the
/// descriptor and the genome in [0, 1] and the reward is unbounded.
int infer_descriptor_dims(const Table& t, const std::string& source, std::string& rule) {
  std::vector<std::size_t> outside;
  for (std::size_t c = 0; c < t.width; ++c)
    for (std::size_t r = 0; r < t.rows(); ++r)
      if (t.at(r, c) < 0.0 || t.at(r, c) > 1.0) {
        outside.push_back(c);
        break;
      }
  auto hint = std::string("; give the descriptor dimension (SferesImportOptions::descriptor_dims)");
  if (outside.empty())
    throw InputError(source + ": cannot tell which column is the reward: every value is in [0, 1]" + hint);
  if (outside.size() > 1) {
    std::string cols;
    for (std::size_t c : outside) cols += (cols.empty() ? "" : ", ") + std::to_string(c + 1);
    throw InputError(source + ": cannot tell which column is the reward: columns " + cols +
                     " all have values outside [0, 1]" + hint);
  }
  std::size_t c = outside[0];
  if (c == 0 || c + 1 == t.width)
    throw InputError(source + ": column " + std::to_string(c + 1) +
                     " is the only one outside [0, 1], but the reward needs descriptor columns before it and genes "
                     "after it" + hint);
  rule = "inferred: column " + std::to_string(c + 1) + " is the only one with values outside [0, 1], so it is the reward";
  return static_cast<int>(c);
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
  const SferesImportOptions& o = options.sferes;
  if (o.descriptor_dims < 0) throw InputError("sferes import: descriptor_dims must be 0 (infer) or positive");
  if (o.bins < 1) throw InputError("sferes import: bins must be at least 1");
  if (!(o.lower < o.upper)) throw InputError("sferes import: the descriptor range [lower, upper] is empty");
  Table t = read_table(in, source_name);
  std::string rule = "given";
  int dims = o.descriptor_dims;
  if (dims == 0) dims = infer_descriptor_dims(t, source_name, rule);
  if (static_cast<std::size_t>(dims) + 2 > t.width)
    throw InputError(source_name + ": lines have " + std::to_string(t.width) + " values, too few for " +
                     std::to_string(dims) + " descriptor values, a reward and at least one gene");
  int genome_size = static_cast<int>(t.width) - dims - 1;
  qd::checked_cells(std::vector<long long>(static_cast<std::size_t>(dims), o.bins), options.max_cells,
                    source_name + ": " + std::to_string(dims) + " dimensions of " + std::to_string(o.bins) + " bins");
  qd::GridShape shape{std::vector<int>(static_cast<std::size_t>(dims), o.bins), Vector::Constant(dims, o.lower),
                      Vector::Constant(dims, o.upper), o.binning};
  qd::GridArchive archive(shape, genome_size);
  Vector descriptor(dims), genome(genome_size);
  std::size_t merged = 0;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    for (int d = 0; d < dims; ++d) {
      descriptor[d] = t.at(r, static_cast<std::size_t>(d));
      if (descriptor[d] < o.lower || descriptor[d] > o.upper)
        throw InputError(source_name + ":" + std::to_string(t.lines[r]) + ": descriptor value " +
                         detail::shortest(descriptor[d]) + " (column " + std::to_string(d + 1) +
                         ") is outside the descriptor range [" + detail::shortest(o.lower) + ", " +
                         detail::shortest(o.upper) + "]");
    }
    for (int g = 0; g < genome_size; ++g) genome[g] = t.at(r, static_cast<std::size_t>(dims + 1 + g));
    if (archive.insert(descriptor, t.at(r, static_cast<std::size_t>(dims)), genome) != qd::Insertion::kNew) ++merged;
  }
  if (report) {
    report->format = MapFormat::kSferes;
    report->lines = t.rows();
    report->merged = merged;
    report->descriptor_dims = dims;
    report->genome_size = genome_size;
    report->descriptor_dims_rule = rule;
  }
  return archive;
}

}  // namespace mlei::io
