#pragma once
// A 5x7 bitmap font (upper case, digits, a little punctuation) for figure labels.
#include <array>
#include <cstdint>

namespace mlei::io::detail {

/// The glyph of `c`: 7 rows, bit 4 the leftmost dot. Lower case maps to upper case; characters
/// without a glyph draw as '?'.
const std::array<std::uint8_t, 7>& glyph(char c);

}  // namespace mlei::io::detail
