#pragma once
// Offsets and limits of the binary archive encoding (the .bin map format): version 1 for a grid,
// version 2 for a CVT (docs/map-format.md has the tables).
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace mlei::qd::archive_layout {

inline constexpr std::string_view kMagic{"\x89MLEIMAP", 8};
inline constexpr std::uint32_t kGridVersion = 1, kCvtVersion = 2;
/// The binning field's code for a CVT (0 and 1 are Binning::kFloor and kRound).
inline constexpr std::uint32_t kCvtCode = 2;
inline constexpr std::size_t kVersionAt = 8, kDimsAt = 12, kBinningAt = 16, kGenomeAt = 20, kElitesAt = 24;
/// Bytes before the per-dimension arrays (grid: bins, lower, upper; CVT: K, lower, upper, centroids).
inline constexpr std::size_t kFixedHeader = 32;
inline constexpr std::size_t kChecksumSize = 4;
/// Limits far above any real map, so that a corrupt header cannot ask for absurd allocations.
inline constexpr std::uint32_t kMaxDims = 64;
inline constexpr std::uint32_t kMaxGenome = std::uint32_t{1} << 24;

inline constexpr std::size_t header_size(std::size_t dims) { return kFixedHeader + 20 * dims; }
inline constexpr std::size_t cvt_header_size(std::size_t dims, std::size_t centroids) {
  return kFixedHeader + 8 + 16 * dims + 8 * dims * centroids;
}
inline constexpr std::size_t elite_size(std::size_t dims, std::size_t genome) { return 8 + 8 * (dims + 1 + genome); }

}  // namespace mlei::qd::archive_layout
