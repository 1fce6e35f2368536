#include "mlei/io/map_file.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include "mlei/core/atomic_file.hpp"
#include "mlei/core/error.hpp"
#include "mlei/io/text_numbers.hpp"
#include "mlei/qd/archive_codec.hpp"
#include "mlei/qd/archive_layout.hpp"

namespace mlei::io {

std::string to_string(MapFormat format) {
  switch (format) {
    case MapFormat::kBinary:
      return "binary";
    case MapFormat::kText:
      return "text";
    case MapFormat::kSferes:
      return "sferes";
    case MapFormat::kPyribsCsv:
      return "pyribs-csv";
  }
  return "unknown";
}

std::optional<MapFormat> format_from_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".bin") return MapFormat::kBinary;
  if (ext == ".txt" || ext == ".map") return MapFormat::kText;
  if (ext == ".dat") return MapFormat::kSferes;
  if (ext == ".csv") return MapFormat::kPyribsCsv;
  return std::nullopt;
}

std::optional<MapFormat> format_from_content(std::string_view head) {
  if (head.substr(0, qd::archive_layout::kMagic.size()) == qd::archive_layout::kMagic) return MapFormat::kBinary;
  constexpr std::string_view text_magic = "mlei-map-text";
  if (head.substr(0, text_magic.size()) == text_magic) return MapFormat::kText;
  if (looks_like_pyribs_csv(head)) return MapFormat::kPyribsCsv;
  return std::nullopt;
}

void write_map_binary(std::ostream& out, const qd::GridArchive& archive) {
  const std::string bytes = qd::encode_archive(archive);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

qd::GridArchive read_map_binary(std::istream& in, const std::string& source_name, const MapReadOptions& options) {
  std::ostringstream all;
  all << in.rdbuf();
  if (in.bad()) throw Error("cannot read " + source_name);
  return qd::decode_archive(all.str(), source_name, options.max_cells);
}

std::filesystem::path centroids_path(const std::filesystem::path& map) {
  return std::filesystem::path(map).replace_extension(".centroids.dat");
}

std::vector<std::filesystem::path> save_map(const std::filesystem::path& path, const qd::GridArchive& archive,
                                            MapFormat format) {
  std::vector<std::filesystem::path> written;
  // A CVT map in a format that keeps no cells needs its centroids to be read back: they go next to
  // it, first, so that a map file never lacks them.
  if ((format == MapFormat::kSferes || format == MapFormat::kPyribsCsv) && archive.shape().is_cvt()) {
    save_centroids(centroids_path(path), archive.shape().centroids);
    written.push_back(centroids_path(path));
  }
  switch (format) {
    case MapFormat::kBinary:
      write_file_atomically(
          path, [&](std::ostream& out) { write_map_binary(out, archive); }, true);
      break;
    case MapFormat::kText:
      write_file_atomically(path, [&](std::ostream& out) { write_map_text(out, archive); });
      break;
    case MapFormat::kSferes:
      write_file_atomically(path, [&](std::ostream& out) { write_sferes_archive(out, archive); });
      break;
    case MapFormat::kPyribsCsv:
      write_file_atomically(path, [&](std::ostream& out) { write_pyribs_csv(out, archive); });
      break;
  }
  written.insert(written.begin(), path);
  return written;
}

std::vector<std::filesystem::path> save_map(const std::filesystem::path& path, const qd::GridArchive& archive) {
  std::optional<MapFormat> format = format_from_extension(path);
  if (!format)
    throw InputError(path.string() + ": unknown map extension '" + path.extension().string() +
                     "' (use .bin for the binary format, .txt or .map for text, .dat for Sferes2, .csv for pyribs)");
  return save_map(path, archive, *format);
}

qd::GridArchive read_map(std::string_view content, const std::string& source_name, std::optional<MapFormat> format_hint,
                         const MapReadOptions& options, MapReadReport* report) {
  if (content.empty()) throw InputError(source_name + ": empty file, not a map");
  MapFormat format = format_from_content(content).value_or(format_hint.value_or(MapFormat::kSferes));
  MapReadReport local;
  MapReadReport& r = report ? *report : local;
  r = MapReadReport{};
  r.format = format;
  if (format == MapFormat::kBinary) {
    qd::GridArchive archive = qd::decode_archive(content, source_name, options.max_cells);
    r.descriptor_dims = archive.dims();
    r.genome_size = archive.genome_size();
    return archive;
  }
  std::istringstream in{std::string(content)};
  if (format == MapFormat::kText) return read_map_text(in, source_name, options, &r);
  if (format == MapFormat::kPyribsCsv) return read_pyribs_csv(in, source_name, options, &r);
  return read_sferes_archive(in, source_name, options, &r);
}

Matrix read_centroids(std::istream& in, const std::string& source_name) {
  detail::LineReader lines(in, source_name);
  std::vector<double> values;
  std::size_t dims = 0, count = 0;
  std::string line;
  while (lines.next(line)) {
    const std::vector<std::string_view> t = detail::split_tokens(line);
    if (dims == 0) dims = t.size();
    if (t.size() != dims)
      throw InputError(lines.pos().str() + ": " + std::to_string(t.size()) + " values, the first centroid has " +
                       std::to_string(dims));
    if (dims > qd::archive_layout::kMaxDims)
      throw InputError(lines.pos().str() + ": " + std::to_string(dims) + " values, a centroid has at most " +
                       std::to_string(qd::archive_layout::kMaxDims));
    for (std::string_view v : t) values.push_back(detail::parse_finite(v, lines.pos(), "centroid value"));
    ++count;
  }
  if (count == 0) throw InputError(source_name + ": empty file, no centroid lines");
  return Eigen::Map<const Matrix>(values.data(), static_cast<Eigen::Index>(dims), static_cast<Eigen::Index>(count));
}

Matrix load_centroids(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot open centroids file " + path.string());
  return read_centroids(in, path.string());
}

void write_centroids(std::ostream& out, const Matrix& centroids) {
  for (Eigen::Index k = 0; k < centroids.cols(); ++k) {
    for (Eigen::Index d = 0; d < centroids.rows(); ++d) out << (d ? " " : "") << detail::shortest(centroids(d, k));
    out << '\n';
  }
}

void save_centroids(const std::filesystem::path& path, const Matrix& centroids) {
  write_file_atomically(path, [&](std::ostream& out) { write_centroids(out, centroids); });
}

qd::GridArchive load_map(const std::filesystem::path& path, const MapReadOptions& options, MapReadReport* report) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot open map file " + path.string());
  std::ostringstream all;
  all << in.rdbuf();
  if (in.bad()) throw Error("cannot read " + path.string());
  return read_map(all.view(), path.string(), format_from_extension(path), options, report);
}

}  // namespace mlei::io
