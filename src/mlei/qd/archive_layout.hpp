#pragma once
// Offsets and limits of the binary archive encoding (the .bin map format), version 1
// (docs/map-format.md has the table).
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace mlei::qd::archive_layout {

inline constexpr std::string_view kMagic{"\x89MLEIMAP", 8};
inline constexpr std::uint32_t kVersion = 1;
inline constexpr std::size_t kVersionAt = 8, kDimsAt = 12, kBinningAt = 16, kGenomeAt = 20, kElitesAt = 24;
/// Bytes before the per-dimension arrays (bins, lower, upper).
inline constexpr std::size_t kFixedHeader = 32;
inline constexpr std::size_t kChecksumSize = 4;
/// Limits far above any real map, so that a corrupt header cannot ask for absurd allocations.
inline constexpr std::uint32_t kMaxDims = 64;
inline constexpr std::uint32_t kMaxGenome = std::uint32_t{1} << 24;

inline constexpr std::size_t header_size(std::size_t dims) { return kFixedHeader + 20 * dims; }
inline constexpr std::size_t elite_size(std::size_t dims, std::size_t genome) { return 8 + 8 * (dims + 1 + genome); }

}  // namespace mlei::qd::archive_layout
