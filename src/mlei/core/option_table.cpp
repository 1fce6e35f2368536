#include "mlei/core/option_table.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace mlei {
namespace {

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> out;
  if (text.empty()) return out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(item);
  if (text.back() == ',') out.emplace_back();
  return out;
}

// The whole of `text` as a number, or an InputError saying what the flag expected.
double number(const std::string& text, const std::string& flag) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE)
    throw InputError(flag + ": '" + text + "' is not a number");
  return v;
}

long long integer(const std::string& text, const std::string& flag) {
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE)
    throw InputError(flag + ": '" + text + "' is not an integer");
  return v;
}

}  // namespace

bool OptionRange::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (min_open ? !(v > min) : !(v >= min)) return false;
  return max_open ? v < max : v <= max;
}

std::string OptionRange::text() const {
  const auto number = [](double v) {
    std::ostringstream out;
    out << v;
    return out.str();
  };
  const bool low = std::isfinite(min), high = std::isfinite(max);
  if (low && high)
    return "in " + std::string(min_open ? "(" : "[") + number(min) + ", " + number(max) + (max_open ? ")" : "]");
  if (low) return (min_open ? "> " : ">= ") + number(min);
  if (high) return (max_open ? "< " : "<= ") + number(max);
  return "finite";
}

void require_in_range(const std::string& what, const std::string& key, const OptionRange& range,
                      const nlohmann::json& value) {
  const auto check = [&](const nlohmann::json& v) {
    if (!v.is_number()) return;
    const double x = v.get<double>();
    if (!range.contains(x)) {
      std::ostringstream shown;
      shown << x;
      throw InputError(what + ": '" + key + "' must be " + range.text() + " (got " + shown.str() + ")");
    }
  };
  if (value.is_array())
    for (const nlohmann::json& v : value) check(v);
  else
    check(value);
}

std::string to_string(OptionKind kind) {
  static const char* const names[] = {"bool", "int",     "unsigned", "number", "text",
                                      "ints", "numbers", "texts",    "object"};
  return names[static_cast<int>(kind)];
}

nlohmann::json option_value_from_text(OptionKind kind, const std::string& text, const std::string& flag) {
  switch (kind) {
    case OptionKind::kBool:
      if (text == "true" || text == "1" || text == "yes" || text == "on") return true;
      if (text == "false" || text == "0" || text == "no" || text == "off") return false;
      throw InputError(flag + ": '" + text + "' is not true or false");
    case OptionKind::kInt:
      return integer(text, flag);
    case OptionKind::kUnsigned: {
      const long long v = integer(text, flag);
      if (v < 0) throw InputError(flag + ": '" + text + "' is negative; it must be an unsigned integer");
      return static_cast<std::uint64_t>(v);
    }
    case OptionKind::kNumber:
      return number(text, flag);
    case OptionKind::kText:
      return text;
    case OptionKind::kInts: {
      nlohmann::json out = nlohmann::json::array();
      for (const std::string& item : split_commas(text)) out.push_back(integer(item, flag));
      return out;
    }
    case OptionKind::kNumbers: {
      nlohmann::json out = nlohmann::json::array();
      for (const std::string& item : split_commas(text)) out.push_back(number(item, flag));
      return out;
    }
    case OptionKind::kTexts: {
      nlohmann::json out = nlohmann::json::array();
      for (const std::string& item : split_commas(text)) out.push_back(item);
      return out;
    }
    case OptionKind::kObject: {
      try {
        nlohmann::json v = nlohmann::json::parse(text);
        require(v.is_object(), flag + ": expected a JSON object, got " + text);
        return v;
      } catch (const nlohmann::json::parse_error& e) {
        throw InputError(flag + ": not JSON (" + e.what() + ")");
      }
    }
  }
  throw InputError(flag + ": an option of unknown kind");
}

nlohmann::json option_at(const nlohmann::json& options, const std::string& path) {
  const nlohmann::json* node = &options;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!node->is_object() || !node->contains(key)) return nullptr;
    node = &(*node)[key];
    if (dot == std::string::npos) return *node;
    start = dot + 1;
  }
}

void set_option_at(nlohmann::json& options, const std::string& path, nlohmann::json value) {
  nlohmann::json* node = &options;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!node->is_object()) *node = nlohmann::json::object();
    if (dot == std::string::npos) {
      (*node)[key] = std::move(value);
      return;
    }
    node = &(*node)[key];
    start = dot + 1;
  }
}

}  // namespace mlei
