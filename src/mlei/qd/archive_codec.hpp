#pragma once
// The binary encoding of an archive, version 1 for a grid and 2 for a CVT (docs/map-format.md): little-endian integers,
// doubles as their IEEE-754 bit patterns and a CRC-32 of everything before it, so bytes written on
// any machine decode bit-identical on any other. It is the .bin map format (io/map_file.hpp) and
// the archive part of a MAP-Elites checkpoint (qd/checkpoint.hpp).
#include <cstddef>
#include <string>
#include <string_view>

#include "mlei/qd/grid_archive.hpp"

namespace mlei::qd {

/// Grids with more cells are refused by default. An archive stores every cell (about 56 bytes each
/// even when empty), so a corrupt or hostile size field must not make a reader allocate gigabytes:
/// 2^25 cells is about 1.9 GB.
inline constexpr std::size_t kDefaultMaxCells = std::size_t{1} << 25;

std::string encode_archive(const GridArchive& archive);

/// Throws InputError naming `source` and the byte offset for any malformed input; a grid of more
/// than `max_cells` cells is refused before it is allocated.
GridArchive decode_archive(std::string_view bytes, const std::string& source,
                           std::size_t max_cells = kDefaultMaxCells);

}  // namespace mlei::qd
