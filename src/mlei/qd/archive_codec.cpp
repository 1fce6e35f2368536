#include "mlei/qd/archive_codec.hpp"

#include <zlib.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "mlei/core/error.hpp"
#include "mlei/qd/archive_layout.hpp"
#include "mlei/qd/grid_limits.hpp"

namespace mlei::qd {

static_assert(std::numeric_limits<double>::is_iec559, "the binary map format stores IEEE-754 doubles");

namespace {

using namespace archive_layout;

class Encoder {
 public:
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes_.push_back(static_cast<char>((v >> (8 * i)) & 0xffu));
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) bytes_.push_back(static_cast<char>((v >> (8 * i)) & 0xffu));
  }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void raw(std::string_view s) { bytes_.append(s); }
  void reserve(std::size_t n) { bytes_.reserve(n); }
  std::string& bytes() { return bytes_; }

 private:
  std::string bytes_;
};

/// Reads fields at known offsets of a buffer whose size was checked beforehand.
class Decoder {
 public:
  Decoder(std::string_view bytes, const std::string& source) : bytes_(bytes), source_(source) {}
  std::uint32_t u32(std::size_t at) const {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = (v << 8) | byte(at + static_cast<std::size_t>(i));
    return v;
  }
  std::uint64_t u64(std::size_t at) const {
    std::uint64_t v = 0;
    for (int i = 7; i >= 0; --i) v = (v << 8) | byte(at + static_cast<std::size_t>(i));
    return v;
  }
  double f64(std::size_t at) const { return std::bit_cast<double>(u64(at)); }
  [[noreturn]] void fail(std::size_t at, const std::string& message) const {
    throw InputError(source_ + ": byte " + std::to_string(at) + ": " + message);
  }
  /// The double at `at`; fails naming "<what> <index>" (index omitted if negative) of elite
  /// `elite` (omitted if negative). The message is only built on failure: this runs per value.
  double finite(std::size_t at, const char* what, long long index = -1, long long elite = -1) const {
    double v = f64(at);
    if (!std::isfinite(v)) {
      // Appending piecewise: GCC 12 raises a false -Wrestrict on `"literal" + std::string`.
      std::string m;
      if (elite >= 0) {
        m += "elite ";
        m += std::to_string(elite);
        m += ": ";
      }
      m += what;
      if (index >= 0) {
        m += ' ';
        m += std::to_string(index);
      }
      m += " is not finite";
      fail(at, m);
    }
    return v;
  }

 private:
  std::uint8_t byte(std::size_t at) const { return static_cast<std::uint8_t>(bytes_[at]); }
  std::string_view bytes_;
  const std::string& source_;
};

std::uint32_t crc32_of(std::string_view bytes) {
  uLong crc = crc32_z(0L, Z_NULL, 0);
  crc = crc32_z(crc, reinterpret_cast<const Bytef*>(bytes.data()), bytes.size());
  return static_cast<std::uint32_t>(crc);
}

struct Header {
  std::uint32_t dims = 0, genome_size = 0;
  std::uint64_t elites = 0;
  CellLayout shape;
  std::size_t cells = 0;
  std::size_t size = 0;  // bytes before the elites
};

// lower and upper at `at` (grid: after the bins; CVT: after K).
void read_range(const Decoder& dec, Header& h, std::size_t at) {
  h.shape.lower.resize(h.dims);
  h.shape.upper.resize(h.dims);
  for (std::uint32_t d = 0; d < h.dims; ++d) {
    std::size_t lo = at + 8 * d, hi = lo + 8 * h.dims;
    h.shape.lower[d] = dec.finite(lo, "lower bound of dimension", d);
    h.shape.upper[d] = dec.finite(hi, "upper bound of dimension", d);
    if (!(h.shape.lower[d] < h.shape.upper[d]))
      dec.fail(lo, "descriptor range of dimension " + std::to_string(d) + " is empty");
  }
}

void read_grid(std::string_view bytes, const Decoder& dec, Header& h, std::uint32_t binning, const std::string& source,
               std::size_t max_cells) {
  h.size = header_size(h.dims);
  if (bytes.size() < h.size)
    dec.fail(bytes.size(), "truncated header: the file has " + std::to_string(bytes.size()) + " bytes, a " +
                               std::to_string(h.dims) + "-D header " + std::to_string(h.size));
  std::vector<long long> bins(h.dims);
  for (std::uint32_t d = 0; d < h.dims; ++d) bins[d] = dec.u32(kFixedHeader + 4 * d);
  h.cells = checked_cells(bins, max_cells, source + ": byte " + std::to_string(kFixedHeader));
  h.shape.bins.assign(bins.begin(), bins.end());
  h.shape.binning = binning == 0 ? Binning::kFloor : Binning::kRound;
  read_range(dec, h, kFixedHeader + 4 * h.dims);
}

void read_cvt(std::string_view bytes, const Decoder& dec, Header& h, std::size_t max_cells) {
  if (bytes.size() < kFixedHeader + 8)
    dec.fail(bytes.size(), "truncated header: the file ends before the centroid count");
  const std::uint64_t k = dec.u64(kFixedHeader);
  if (k < 1 || k > max_cells)
    dec.fail(kFixedHeader,
             std::to_string(k) + " centroids: a CVT map needs 1 to " + std::to_string(max_cells) + " (max_cells)");
  h.cells = static_cast<std::size_t>(k);
  // k <= max_cells and dims <= 64 keep this far below 2^64; checked against the file before allocating.
  h.size = cvt_header_size(h.dims, h.cells);
  if (bytes.size() < h.size)
    dec.fail(bytes.size(), "truncated header: the file has " + std::to_string(bytes.size()) + " bytes, a " +
                               std::to_string(h.dims) + "-D header of " + std::to_string(k) + " centroids " +
                               std::to_string(h.size));
  read_range(dec, h, kFixedHeader + 8);
  h.shape.centroids.resize(h.dims, static_cast<Eigen::Index>(k));
  std::size_t at = kFixedHeader + 8 + 16 * h.dims;
  for (std::uint64_t c = 0; c < k; ++c)
    for (std::uint32_t d = 0; d < h.dims; ++d, at += 8) {
      const double v = dec.finite(at, "centroid value", static_cast<long long>(c));
      if (v < h.shape.lower[d] || v > h.shape.upper[d])
        dec.fail(
            at, "centroid " + std::to_string(c) + " is outside the descriptor range in dimension " + std::to_string(d));
      h.shape.centroids(d, static_cast<Eigen::Index>(c)) = v;
    }
}

Header read_header(std::string_view bytes, const Decoder& dec, const std::string& source, std::size_t max_cells) {
  if (bytes.empty()) throw InputError(source + ": empty file, not a map");
  if (bytes.size() < kMagic.size() || bytes.substr(0, kMagic.size()) != kMagic)
    dec.fail(0, "not an mlei binary map (the file does not start with the magic bytes \\x89MLEIMAP)");
  if (bytes.size() < kFixedHeader)
    dec.fail(bytes.size(), "truncated header: the file has " + std::to_string(bytes.size()) + " bytes, the header " +
                               std::to_string(kFixedHeader) + " at least");
  Header h;
  const std::uint32_t version = dec.u32(kVersionAt);
  if (version != kGridVersion && version != kCvtVersion)
    dec.fail(kVersionAt, "unsupported format version " + std::to_string(version) +
                             " (this reader knows versions 1, a grid, and 2, a CVT)");
  h.dims = dec.u32(kDimsAt);
  if (h.dims < 1 || h.dims > kMaxDims)
    dec.fail(kDimsAt,
             "descriptor dimension " + std::to_string(h.dims) + " is not in [1, " + std::to_string(kMaxDims) + "]");
  const std::uint32_t binning = dec.u32(kBinningAt);
  if (version == kGridVersion && binning > 1)
    dec.fail(kBinningAt, "unknown binning code " + std::to_string(binning) + " (0 floor, 1 round)");
  if (version == kCvtVersion && binning != kCvtCode)
    dec.fail(kBinningAt, "binning code " + std::to_string(binning) + " in a version 2 (CVT) map, which has code " +
                             std::to_string(kCvtCode));
  h.genome_size = dec.u32(kGenomeAt);
  if (h.genome_size < 1 || h.genome_size > kMaxGenome)
    dec.fail(kGenomeAt,
             "genome size " + std::to_string(h.genome_size) + " is not in [1, " + std::to_string(kMaxGenome) + "]");
  h.elites = dec.u64(kElitesAt);
  if (version == kGridVersion)
    read_grid(bytes, dec, h, binning, source, max_cells);
  else
    read_cvt(bytes, dec, h, max_cells);
  if (h.elites > h.cells)
    dec.fail(kElitesAt, std::to_string(h.elites) + " elites for a map of " + std::to_string(h.cells) + " cells");
  return h;
}

void read_elites(const Decoder& dec, const Header& h, GridArchive& archive) {
  std::size_t at = h.size, stride = elite_size(h.dims, h.genome_size);
  Vector descriptor(h.dims), genome(h.genome_size);
  for (std::uint64_t e = 0; e < h.elites; ++e, at += stride) {
    std::uint64_t cell = dec.u64(at);
    if (cell >= h.cells)
      dec.fail(at, "elite " + std::to_string(e) + ": cell " + std::to_string(cell) + " is outside the map of " +
                       std::to_string(h.cells) + " cells");
    std::size_t p = at + 8;
    for (std::uint32_t d = 0; d < h.dims; ++d, p += 8)
      descriptor[d] = dec.finite(p, "descriptor value", d, static_cast<long long>(e));
    double reward = dec.finite(p, "reward", -1, static_cast<long long>(e));
    p += 8;
    for (std::uint32_t g = 0; g < h.genome_size; ++g, p += 8)
      genome[g] = dec.finite(p, "gene", g, static_cast<long long>(e));
    if (std::size_t own = archive.cell_of(descriptor); own != cell)
      dec.fail(at, "elite " + std::to_string(e) + ": its descriptor falls in cell " + std::to_string(own) +
                       ", not in the stored cell " + std::to_string(cell));
    if (archive.at(cell))
      dec.fail(at, "elite " + std::to_string(e) + ": cell " + std::to_string(cell) + " appears twice");
    archive.insert(descriptor, reward, genome);
  }
}

}  // namespace

std::string encode_archive(const GridArchive& archive) {
  const CellLayout& s = archive.shape();
  Encoder enc;
  const std::size_t dims = static_cast<std::size_t>(s.dims());
  enc.reserve((s.is_cvt() ? cvt_header_size(dims, archive.cells()) : header_size(dims)) +
              archive.size() *
                  elite_size(static_cast<std::size_t>(s.dims()), static_cast<std::size_t>(archive.genome_size())) +
              kChecksumSize);
  enc.raw(kMagic);
  enc.u32(s.is_cvt() ? kCvtVersion : kGridVersion);
  enc.u32(static_cast<std::uint32_t>(s.dims()));
  enc.u32(s.is_cvt() ? kCvtCode : s.binning == Binning::kFloor ? 0 : 1);
  enc.u32(static_cast<std::uint32_t>(archive.genome_size()));
  enc.u64(archive.size());
  if (s.is_cvt())
    enc.u64(archive.cells());
  else
    for (int b : s.bins) enc.u32(static_cast<std::uint32_t>(b));
  for (int d = 0; d < s.dims(); ++d) enc.f64(s.lower[d]);
  for (int d = 0; d < s.dims(); ++d) enc.f64(s.upper[d]);
  if (s.is_cvt())
    for (Eigen::Index c = 0; c < s.centroids.cols(); ++c)
      for (Eigen::Index d = 0; d < s.centroids.rows(); ++d) enc.f64(s.centroids(d, c));
  for (const Elite* e : archive.elites()) {
    enc.u64(e->cell);
    for (double v : e->descriptor) enc.f64(v);
    enc.f64(e->reward);
    for (double v : e->genome) enc.f64(v);
  }
  enc.u32(crc32_of(enc.bytes()));
  return std::move(enc.bytes());
}

GridArchive decode_archive(std::string_view bytes, const std::string& source, std::size_t max_cells) {
  Decoder dec(bytes, source);
  Header h = read_header(bytes, dec, source, max_cells);
  std::uint64_t expected =
      h.size + h.elites * elite_size(h.dims, h.genome_size) + kChecksumSize;  // < 2^63: sizes are capped
  if (bytes.size() < expected)
    dec.fail(bytes.size(), "truncated: the file has " + std::to_string(bytes.size()) + " bytes, its header announces " +
                               std::to_string(h.elites) + " elites, " + std::to_string(expected) + " bytes");
  if (bytes.size() > expected)
    dec.fail(expected, "unexpected data after the checksum: the file has " + std::to_string(bytes.size()) +
                           " bytes, its header announces " + std::to_string(expected));
  std::size_t crc_at = bytes.size() - kChecksumSize;
  std::uint32_t stored = dec.u32(crc_at), computed = crc32_of(bytes.substr(0, crc_at));
  if (stored != computed)
    dec.fail(crc_at, "checksum mismatch (stored " + std::to_string(stored) + ", computed " + std::to_string(computed) +
                         "): the file is corrupt");
  GridArchive archive(h.shape, static_cast<int>(h.genome_size));
  read_elites(dec, h, archive);
  return archive;
}

}  // namespace mlei::qd
