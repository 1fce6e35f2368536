#include "mlei/io/text_numbers.hpp"

#include <charconv>
#include <cmath>

#include "mlei/core/error.hpp"

namespace mlei::io::detail {

namespace {
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::string quoted(std::string_view token) {
  // Keep messages readable when the token is binary garbage or a whole line.
  std::string s(token.substr(0, 40));
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
  return "'" + s + (token.size() > 40 ? "...'" : "'");
}

// The token as a finite double in `value`; nullptr, or why it is not one.
const char* finite_or_why(std::string_view token, double& value) {
  std::string_view t = token;
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);  // from_chars refuses a leading '+'
  auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (ec == std::errc::result_out_of_range) return "is out of the range of a double";
  if (ec != std::errc() || end != t.data() + t.size() || t.empty()) return "is not a number";
  if (!std::isfinite(value)) return "is not finite";
  return nullptr;
}
}  // namespace

std::vector<std::string_view> split_tokens(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    std::size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
  return tokens;
}

double parse_finite(std::string_view token, const TextPos& pos, std::string_view what) {
  double value = 0;
  if (const char* why = finite_or_why(token, value))
    throw InputError(pos.str() + ": " + std::string(what) + " " + quoted(token) + " " + why);
  return value;
}

std::vector<double> parse_finite_numbers(std::string_view text, const std::string& where, std::string_view what) {
  std::vector<double> values;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && (is_space(text[i]) || text[i] == '\n')) ++i;
    const std::size_t start = i;
    while (i < text.size() && !is_space(text[i]) && text[i] != '\n') ++i;
    if (i == start) break;
    const std::string_view token = text.substr(start, i - start);
    double value = 0;
    if (const char* why = finite_or_why(token, value))
      throw InputError(where + ": " + std::string(what) + " " + std::to_string(values.size() + 1) + ", " +
                       quoted(token) + ", " + why);
    values.push_back(value);
  }
  return values;
}

unsigned long long parse_count(std::string_view token, const TextPos& pos, std::string_view what,
                               unsigned long long max) {
  unsigned long long value = 0;
  auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc() || end != token.data() + token.size() || token.empty())
    throw InputError(pos.str() + ": " + std::string(what) + " " + quoted(token) + " is not a non-negative integer");
  if (value > max)
    throw InputError(pos.str() + ": " + std::string(what) + " " + std::to_string(value) + " is larger than " +
                     std::to_string(max));
  return value;
}

bool LineReader::next(std::string& line) {
  while (std::getline(in_, line)) {
    ++line_;
    std::size_t first = line.find_first_not_of(" \t\r\v\f");
    if (first == std::string::npos || line[first] == '#') continue;
    return true;
  }
  if (in_.bad()) throw Error("cannot read " + source_);
  return false;
}

std::string shortest(double value) {
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, end);
}

}  // namespace mlei::io::detail
