#pragma once
// Readers over an in-memory buffer, for load_map and the fuzz target (no stream copies).
#include <string>
#include <string_view>

#include "mlei/io/map_file.hpp"

namespace mlei::io::detail {

qd::GridArchive read_map_binary_bytes(std::string_view bytes, const std::string& source, const MapReadOptions& options);

}  // namespace mlei::io::detail
