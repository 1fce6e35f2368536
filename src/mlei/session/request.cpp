#include "mlei/session/request.hpp"

#include <climits>
#include <cstdint>
#include <initializer_list>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <utility>

#include "mlei/core/error.hpp"

namespace mlei::session {

using nlohmann::json;

namespace {

// No request nests deeper than an array in an object; refusing deeper input keeps every later
// step (comparisons, messages) away from recursion over a hostile structure.
constexpr std::size_t kMaxDepth = 16;

// The length of the well-formed UTF-8 sequence at text[i], or 0 if the bytes there are not one.
std::size_t utf8_sequence(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return k < text.size() ? static_cast<unsigned char>(text[k]) : 0u; };
  const unsigned b = byte(i);
  const auto continuation = [&](std::size_t k, unsigned lo = 0x80, unsigned hi = 0xBF) {
    return byte(k) >= lo && byte(k) <= hi;
  };
  if (b < 0x80) return 1;
  if (b >= 0xC2 && b <= 0xDF) return continuation(i + 1) ? 2 : 0;
  if (b >= 0xE0 && b <= 0xEF) {
    // E0 needs A0..BF next (no overlong form), ED 80..9F (no UTF-16 surrogates).
    const unsigned lo = b == 0xE0 ? 0xA0 : 0x80, hi = b == 0xED ? 0x9F : 0xBF;
    return continuation(i + 1, lo, hi) && continuation(i + 2) ? 3 : 0;
  }
  if (b >= 0xF0 && b <= 0xF4) {
    // F0 needs 90..BF next (no overlong form), F4 80..8F (nothing above U+10FFFF).
    const unsigned lo = b == 0xF0 ? 0x90 : 0x80, hi = b == 0xF4 ? 0x8F : 0xBF;
    return continuation(i + 1, lo, hi) && continuation(i + 2) && continuation(i + 3) ? 4 : 0;
  }
  return 0;
}

// The offset of the first byte that is not part of well-formed UTF-8.
std::optional<std::size_t> first_bad_utf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = utf8_sequence(text, i);
    if (n == 0) return i;
    i += n;
  }
  return std::nullopt;
}

std::string hex_byte(unsigned char b) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", b);
  return buf;
}

// A JSON value for an error message, never long: containers by their size.
std::string describe(const json& v) {
  if (v.is_array()) return "an array of " + std::to_string(v.size()) + " values";
  if (v.is_object()) return "an object";
  return printable(v.dump(), 60);
}

bool is_token_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '+' || c == '-' ||
         c == '.';
}

// The bare word around `position` (nlohmann's count of the bytes read when it stopped).
std::string_view word_at(std::string_view line, std::size_t position) {
  std::size_t start = std::min(position, line.size());
  if (start > 0 && start == line.size()) --start;
  while (start > 0 && is_token_char(line[start - 1])) --start;
  std::size_t end = start;
  while (end < line.size() && is_token_char(line[end])) ++end;
  return line.substr(start, end - start);
}

bool is_non_finite_word(std::string_view w) {
  if (!w.empty() && (w.front() == '-' || w.front() == '+')) w.remove_prefix(1);
  std::string lower;
  for (char c : w) lower += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return lower == "nan" || lower == "infinity" || lower == "inf";
}

// Builds the value of one line while keeping track of where the parser is, so that an error
// names the field it happened in; refuses a key given twice (nlohmann would keep the last).
class LineParser final : public nlohmann::json_sax<json> {
 public:
  explicit LineParser(std::string_view line) : line_(line), bad_byte_(first_bad_utf8(line)) {}

  json root;
  std::string error;

  bool null() override { return add(nullptr); }
  bool boolean(bool v) override { return add(v); }
  bool number_integer(number_integer_t v) override { return add(v); }
  bool number_unsigned(number_unsigned_t v) override { return add(v); }
  bool number_float(number_float_t v, const string_t&) override { return add(v); }
  bool string(string_t& v) override { return add(std::move(v)); }
  bool binary(binary_t&) override { return fail("binary values are not JSON"); }
  bool start_object(std::size_t) override { return open(json::object()); }
  bool start_array(std::size_t) override { return open(json::array()); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool key(string_t& k) override {
    Frame& f = frames_.back();
    f.key = std::move(k);
    f.pending = true;
    if (f.node->contains(f.key)) return fail("given twice (a field may appear once)");
    return true;
  }

  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception& ex) override {
    if (!error.empty()) return false;  // our own refusal stopped the parser
    const std::string column = "column " + std::to_string(position);
    if (bad_byte_) {
      error = where() + "the request is not UTF-8: byte " + hex_byte(static_cast<unsigned char>(line_[*bad_byte_])) +
              " at column " + std::to_string(*bad_byte_ + 1);
    } else if (ex.id == 406) {  // nlohmann: "number overflow"
      error = where() + "the number " + printable(last_token, 40) +
              " is too large for a double (at most about 1.8e308 in magnitude)";
    } else if (const std::string_view w = word_at(line_, position); is_non_finite_word(w)) {
      error = where() + printable(w, 20) + " is not a JSON number (JSON has no NaN or Infinity; give a finite number)";
    } else {
      // nlohmann's own words, without its "[json.exception.parse_error.101] parse error at line 1, " prefix.
      std::string what = ex.what();
      if (const std::size_t at = what.find("column "); at != std::string::npos) what = what.substr(at);
      else what = column + ": " + what;
      const std::string field = where();
      error = "malformed JSON" + (field.empty() ? std::string() : " in " + field.substr(0, field.size() - 2)) + ": " +
              printable(what, 200);
    }
    return false;
  }

 private:
  struct Frame {
    json* node;
    std::string key;       // the last key read, in an object
    bool pending = false;  // its value is being read
  };

  // "field \"a[2]\": " for the value being read, or "" at the top level.
  std::string where() const {
    std::string path;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      const bool last = i + 1 == frames_.size();
      if (f.node->is_array()) {
        const std::size_t index = last ? f.node->size() : f.node->size() - 1;
        path += "[" + std::to_string(index) + "]";
      } else if (!last || f.pending) {
        path += (path.empty() ? "" : ".") + printable(f.key, 40);
      } else {
        break;
      }
    }
    return path.empty() ? "" : "field \"" + path + "\": ";
  }

  bool fail(const std::string& message) {
    error = where() + message;
    return false;
  }

  json* place(json v) {
    if (frames_.empty()) {
      root = std::move(v);
      return &root;
    }
    Frame& f = frames_.back();
    if (f.node->is_array()) {
      f.node->push_back(std::move(v));
      return &f.node->back();
    }
    json& slot = (*f.node)[f.key];
    slot = std::move(v);
    f.pending = false;
    return &slot;
  }

  bool add(json v) {
    place(std::move(v));
    return true;
  }
  bool open(json v) {
    if (frames_.size() >= kMaxDepth) return fail("nested deeper than " + std::to_string(kMaxDepth) + " levels");
    frames_.push_back(Frame{place(std::move(v)), std::string(), false});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return true;
  }

  std::string_view line_;
  std::optional<std::size_t> bad_byte_;
  std::vector<Frame> frames_;
};

[[noreturn]] void refuse(const std::string& field, const std::string& message) {
  throw InputError("field \"" + field + "\" " + message);
}

int parse_id(const json& req) {
  if (!req.contains("id")) throw InputError("tell needs an integer \"id\" (the trial's, from its ask)");
  const json& v = req["id"];
  if (!v.is_number_integer()) refuse("id", "must be an integer (the trial's, from its ask), not " + describe(v));
  // Checked before the conversion: a 64-bit id would wrap around into another trial's.
  constexpr auto kMax = static_cast<std::uint64_t>(INT_MAX);
  const bool in_range = v.is_number_unsigned() ? v.get<std::uint64_t>() >= 1 && v.get<std::uint64_t>() <= kMax
                                               : v.get<std::int64_t>() >= 1 && v.get<std::int64_t>() <= INT_MAX;
  if (!in_range)
    refuse("id", "is " + describe(v) + ", not a trial id (1, 2, ...)");
  return v.get<int>();
}

double parse_reward(const json& req) {
  if (!req.contains("reward")) throw InputError("tell needs a \"reward\" (a finite number)");
  const json& v = req["reward"];
  if (!v.is_number()) refuse("reward", "must be a finite number, not " + describe(v));
  return v.get<double>();  // parse_json_line let no NaN, Infinity or overflow through
}

std::vector<double> parse_predictions(const json& req, std::size_t priors, bool& given) {
  std::vector<double> out(priors, std::numeric_limits<double>::quiet_NaN());
  given = req.contains("predictions") && !req["predictions"].is_null();
  if (!given) return out;
  const json& v = req["predictions"];
  if (!v.is_array() || v.size() != priors)
    refuse("predictions", "must be an array of " + std::to_string(priors) +
                              " numbers or nulls, one per prior, not " + describe(v));
  for (std::size_t k = 0; k < priors; ++k) {
    if (v[k].is_null()) continue;
    if (!v[k].is_number())
      refuse("predictions[" + std::to_string(k) + "]", "must be a finite number or null, not " + describe(v[k]));
    out[k] = v[k].get<double>();
  }
  return out;
}

// Every field a request of this op may have, so that a misspelt one ("prediction") is refused
// instead of ignored.
void check_fields(const json& req, const std::string& op, std::initializer_list<const char*> allowed) {
  for (auto it = req.begin(); it != req.end(); ++it) {
    bool known = false;
    for (const char* a : allowed) known = known || it.key() == a;
    if (known) continue;
    std::string list;
    for (const char* a : allowed) list += (list.empty() ? "\"" : ", \"") + std::string(a) + "\"";
    throw InputError("unknown field \"" + printable(it.key(), 40) + "\" in a " + op + " request (its fields: " + list +
                     ")");
  }
}

}  // namespace

std::string printable(std::string_view text, std::size_t max) {
  std::string out;
  std::size_t shown = 0;
  for (std::size_t i = 0; i < text.size();) {
    if (shown >= max) return out + "...";
    const unsigned char b = static_cast<unsigned char>(text[i]);
    const std::size_t n = utf8_sequence(text, i);
    if (n == 0) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", b);
      out += buf;
      ++i;
    } else if (b < 0x20 || b == 0x7F) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04X", b);
      out += b == '\n' ? "\\n" : b == '\t' ? "\\t" : b == '\r' ? "\\r" : buf;
      ++i;
    } else {
      out.append(text.substr(i, n));
      i += n;
    }
    ++shown;
  }
  return out;
}

json parse_json_line(std::string_view line) {
  if (line.find_first_not_of(" \t\r\n") == std::string_view::npos)
    throw InputError("empty request: a request is one JSON object per line, e.g. {\"op\": \"status\"}");
  LineParser parser(line);
  if (!json::sax_parse(line, &parser) || !parser.error.empty())
    throw InputError(parser.error.empty() ? "malformed JSON" : parser.error);
  return std::move(parser.root);
}

Request parse_request(std::string_view line, std::size_t priors) {
  const json req = parse_json_line(line);
  if (!req.is_object())
    throw InputError("a request is a JSON object with \"op\": ask, tell, status or best (not " + describe(req) + ")");
  if (!req.contains("op")) throw InputError("a request needs an \"op\": ask, tell, status or best");
  if (!req["op"].is_string()) refuse("op", "must be a string: ask, tell, status or best, not " + describe(req["op"]));
  const std::string& op = req["op"].get_ref<const std::string&>();
  Request r;
  if (op == "ask") r.op = Op::kAsk;
  else if (op == "tell") r.op = Op::kTell;
  else if (op == "status") r.op = Op::kStatus;
  else if (op == "best") r.op = Op::kBest;
  else throw InputError("unknown op '" + printable(op, 40) + "' (ask, tell, status or best)");
  if (r.op != Op::kTell) {
    check_fields(req, op, {"op"});
    return r;
  }
  check_fields(req, op, {"op", "id", "reward", "predictions"});
  r.id = parse_id(req);
  r.reward = parse_reward(req);
  r.predictions = parse_predictions(req, priors, r.has_predictions);
  return r;
}

}  // namespace mlei::session
