#pragma once
// Number parsing shared by the text map readers: locale-independent, exact (std::from_chars), and
// strict, so a reader can name the file and line of anything that is not a finite number.
#include <cstddef>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

namespace mlei::io::detail {

/// Where a token came from, for error messages: "FILE:LINE".
struct TextPos {
  const std::string& source;
  std::size_t line;
  std::string str() const { return source + ":" + std::to_string(line); }
};

/// The whitespace-separated tokens of a line (a trailing '\r' counts as whitespace).
std::vector<std::string_view> split_tokens(std::string_view line);
/// A finite double; throws InputError("FILE:LINE: <what> ...") otherwise.
double parse_finite(std::string_view token, const TextPos& pos, std::string_view what);
/// The finite numbers of a text separated by any whitespace, newlines included; throws
/// InputError("<where>: <what> K, '<token>', is not a number") for the K-th that is not one.
std::vector<double> parse_finite_numbers(std::string_view text, const std::string& where, std::string_view what);
/// A non-negative integer that fits in `max`; throws InputError otherwise.
unsigned long long parse_count(std::string_view token, const TextPos& pos, std::string_view what,
                               unsigned long long max);
/// Reads the lines of a stream that carry content: blank lines and lines starting with '#' are
/// skipped; line numbers count every line, as an editor shows them.
class LineReader {
 public:
  LineReader(std::istream& in, const std::string& source) : in_(in), source_(source) {}
  /// The next content line, or false at the end of the stream.
  bool next(std::string& line);
  TextPos pos() const { return TextPos{source_, line_}; }
  /// The position just after the last line, for "ends early" messages.
  std::size_t line_number() const { return line_; }

 private:
  std::istream& in_;
  const std::string& source_;
  std::size_t line_ = 0;
};

/// Shortest text that reads back as the same double.
std::string shortest(double value);

}  // namespace mlei::io::detail
