// The mlei text map format (docs/map-format.md): a header of "key: value" lines, then one elite per
// line with shortest round-trip numbers, so that reading it back gives bit-identical doubles.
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

constexpr std::string_view kTextMagic = "mlei-map-text";
constexpr unsigned kGridVersion = 1, kCvtVersion = 2;
constexpr unsigned long long kMaxDims = 64, kMaxGenome = 1ull << 24;

using detail::LineReader;
using detail::TextPos;

/// The values of the header line "key: v1 v2 ...", which must be the next content line.
std::vector<std::string_view> header_values(LineReader& lines, std::string& line, std::string_view key) {
  if (!lines.next(line))
    throw InputError(lines.pos().str() + ": the file ends before the header line '" + std::string(key) + ":'");
  std::vector<std::string_view> tokens = detail::split_tokens(line);
  if (tokens.empty() || tokens[0] != std::string(key) + ":")
    throw InputError(lines.pos().str() + ": expected the header line '" + std::string(key) + ": ...'");
  tokens.erase(tokens.begin());
  return tokens;
}

void expect_count(const std::vector<std::string_view>& values, std::size_t n, const TextPos& pos,
                  std::string_view key) {
  if (values.size() != n)
    throw InputError(pos.str() + ": '" + std::string(key) + ":' has " + std::to_string(values.size()) +
                     " values, expected " + std::to_string(n));
}

struct TextHeader {
  qd::CellLayout shape;
  int genome_size = 0;
  unsigned long long elites = 0;
};

// "lower:" and "upper:", then checks that the range is not empty.
void read_range(LineReader& lines, std::string& line, std::size_t dims, TextHeader& h) {
  for (std::string_view key : {"lower", "upper"}) {
    std::vector<std::string_view> v = header_values(lines, line, key);
    expect_count(v, dims, lines.pos(), key);
    Vector& bound = key == "lower" ? h.shape.lower : h.shape.upper;
    bound.resize(static_cast<Eigen::Index>(dims));
    for (std::size_t d = 0; d < dims; ++d)
      bound[static_cast<Eigen::Index>(d)] = detail::parse_finite(v[d], lines.pos(), std::string(key) + " bound");
  }
  for (std::size_t d = 0; d < dims; ++d)
    if (!(h.shape.lower[static_cast<Eigen::Index>(d)] < h.shape.upper[static_cast<Eigen::Index>(d)]))
      throw InputError(lines.pos().str() + ": descriptor range of dimension " + std::to_string(d) + " is empty");
}

// K lines of `dims` numbers after the header, each inside the range. They are collected as they
// are read: a header's K alone must not allocate (a 20-byte file may announce 2^25 centroids).
void read_centroids(LineReader& lines, std::string& line, std::size_t dims, std::size_t k, TextHeader& h) {
  std::vector<double> values;
  for (std::size_t c = 0; c < k; ++c) {
    if (!lines.next(line))
      throw InputError(lines.pos().str() + ": the file ends after " + std::to_string(c) +
                       " centroids, its header announces " + std::to_string(k));
    const std::vector<std::string_view> t = detail::split_tokens(line);
    if (t.size() != dims)
      throw InputError(lines.pos().str() + ": " + std::to_string(t.size()) + " values, a centroid line has " +
                       std::to_string(dims));
    for (std::size_t d = 0; d < dims; ++d) {
      const auto di = static_cast<Eigen::Index>(d);
      const double v = detail::parse_finite(t[d], lines.pos(), "centroid value");
      if (v < h.shape.lower[di] || v > h.shape.upper[di])
        throw InputError(lines.pos().str() + ": centroid " + std::to_string(c) +
                         " is outside the descriptor range in dimension " + std::to_string(d));
      values.push_back(v);
    }
  }
  h.shape.centroids =
      Eigen::Map<const Matrix>(values.data(), static_cast<Eigen::Index>(dims), static_cast<Eigen::Index>(k));
}

TextHeader read_header(LineReader& lines, const MapReadOptions& options) {
  std::string line;
  if (!lines.next(line)) throw InputError(lines.pos().source + ": empty file, not a map");
  std::vector<std::string_view> magic = detail::split_tokens(line);
  if (magic.size() != 2 || magic[0] != kTextMagic)
    throw InputError(lines.pos().str() + ": not an mlei text map (the first line must be '" + std::string(kTextMagic) +
                     " 1' or, for a CVT map, '" + std::string(kTextMagic) + " 2')");
  const unsigned long long version = detail::parse_count(magic[1], lines.pos(), "format version", 1u << 30);
  if (version != kGridVersion && version != kCvtVersion)
    throw InputError(lines.pos().str() + ": unsupported text map version " + std::string(magic[1]) +
                     " (this reader knows versions 1, a grid, and 2, a CVT)");
  TextHeader h;
  auto v = header_values(lines, line, "dims");
  expect_count(v, 1, lines.pos(), "dims");
  auto dims = static_cast<std::size_t>(detail::parse_count(v[0], lines.pos(), "dims", kMaxDims));
  if (dims == 0) throw InputError(lines.pos().str() + ": dims must be at least 1");

  std::size_t cells = 0;
  if (version == kGridVersion) {
    v = header_values(lines, line, "bins");
    expect_count(v, dims, lines.pos(), "bins");
    std::vector<long long> bins;
    for (auto t : v)
      bins.push_back(static_cast<long long>(detail::parse_count(t, lines.pos(), "bin count", 1ull << 40)));
    cells = qd::checked_cells(bins, options.max_cells, lines.pos().str());
    h.shape.bins.assign(bins.begin(), bins.end());
    read_range(lines, line, dims, h);
    v = header_values(lines, line, "binning");
    expect_count(v, 1, lines.pos(), "binning");
    h.shape.binning = parse_binning(std::string(v[0]), lines.pos().str());
  } else {
    v = header_values(lines, line, "centroids");
    expect_count(v, 1, lines.pos(), "centroids");
    cells = static_cast<std::size_t>(detail::parse_count(v[0], lines.pos(), "centroid count", options.max_cells));
    if (cells == 0) throw InputError(lines.pos().str() + ": a CVT map needs at least 1 centroid");
    read_range(lines, line, dims, h);
  }

  v = header_values(lines, line, "genome_size");
  expect_count(v, 1, lines.pos(), "genome_size");
  h.genome_size = static_cast<int>(detail::parse_count(v[0], lines.pos(), "genome_size", kMaxGenome));
  if (h.genome_size == 0) throw InputError(lines.pos().str() + ": genome_size must be at least 1");

  v = header_values(lines, line, "elites");
  expect_count(v, 1, lines.pos(), "elites");
  h.elites = detail::parse_count(v[0], lines.pos(), "elites", cells);
  if (version == kCvtVersion) read_centroids(lines, line, dims, cells, h);
  return h;
}

}  // namespace

void write_map_text(std::ostream& out, const qd::GridArchive& archive) {
  const qd::CellLayout& s = archive.shape();
  auto row = [&](std::string_view key, auto&& values) {
    out << key << ':';
    for (auto x : values) out << ' ' << detail::shortest(static_cast<double>(x));
    out << '\n';
  };
  out << kTextMagic << ' ' << (s.is_cvt() ? kCvtVersion : kGridVersion) << '\n';
  out << "dims: " << s.dims() << '\n';
  if (s.is_cvt()) {
    out << "centroids: " << archive.cells() << '\n';
  } else {
    out << "bins:";
    for (int b : s.bins) out << ' ' << b;
    out << '\n';
  }
  row("lower", s.lower);
  row("upper", s.upper);
  if (!s.is_cvt()) out << "binning: " << to_string(s.binning) << '\n';
  out << "genome_size: " << archive.genome_size() << '\n';
  out << "elites: " << archive.size() << '\n';
  if (s.is_cvt()) {
    out << "# centroids (" << archive.cells() << " lines of " << s.dims() << " values)\n";
    write_centroids(out, s.centroids);
  }
  out << "# cell, descriptor (" << s.dims() << "), reward, genome (" << archive.genome_size() << ")\n";
  for (const qd::Elite* e : archive.elites()) {
    out << e->cell;
    for (double x : e->descriptor) out << ' ' << detail::shortest(x);
    out << ' ' << detail::shortest(e->reward);
    for (double x : e->genome) out << ' ' << detail::shortest(x);
    out << '\n';
  }
}

qd::GridArchive read_map_text(std::istream& in, const std::string& source_name, const MapReadOptions& options,
                              MapReadReport* report) {
  LineReader lines(in, source_name);
  TextHeader h = read_header(lines, options);
  qd::GridArchive archive(h.shape, h.genome_size);
  const int dims = h.shape.dims();
  const std::size_t width = 1 + static_cast<std::size_t>(dims) + 1 + static_cast<std::size_t>(h.genome_size);
  Vector descriptor(dims), genome(h.genome_size);
  std::string line;
  for (unsigned long long e = 0; e < h.elites; ++e) {
    if (!lines.next(line))
      throw InputError(lines.pos().str() + ": the file ends after " + std::to_string(e) +
                       " elites, its header announces " + std::to_string(h.elites));
    std::vector<std::string_view> t = detail::split_tokens(line);
    TextPos pos = lines.pos();
    if (t.size() != width)
      throw InputError(pos.str() + ": " + std::to_string(t.size()) + " values, an elite line has " +
                       std::to_string(width) + " (cell, " + std::to_string(dims) + " descriptor values, reward, " +
                       std::to_string(h.genome_size) + " genes)");
    auto cell = static_cast<std::size_t>(detail::parse_count(t[0], pos, "cell", archive.cells() - 1));
    for (int d = 0; d < dims; ++d) descriptor[d] = detail::parse_finite(t[1 + d], pos, "descriptor value");
    double reward = detail::parse_finite(t[1 + dims], pos, "reward");
    for (int g = 0; g < h.genome_size; ++g) genome[g] = detail::parse_finite(t[2 + dims + g], pos, "gene");
    if (archive.cell_of(descriptor) != cell)
      throw InputError(pos.str() + ": the descriptor falls in cell " + std::to_string(archive.cell_of(descriptor)) +
                       ", not in the stated cell " + std::to_string(cell));
    if (archive.at(cell)) throw InputError(pos.str() + ": cell " + std::to_string(cell) + " appears twice");
    archive.insert(descriptor, reward, genome);
  }
  if (lines.next(line))
    throw InputError(lines.pos().str() + ": more elite lines than the " + std::to_string(h.elites) +
                     " its header announces");
  if (report) {
    report->format = MapFormat::kText;
    report->lines = h.elites;
    report->descriptor_dims = dims;
    report->genome_size = h.genome_size;
  }
  return archive;
}

}  // namespace mlei::io
