#pragma once
// One request line of `mlei session` (docs/session.md), parsed and checked before the session
// sees it. Any byte sequence is either a Request or an InputError whose message names the field
// and what is wrong with it: not UTF-8, NaN or a number out of range, a duplicated or unknown
// field, a wrong type. The fuzz target fuzz/fuzz_session_requests.cpp holds it to that.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace mlei::session {

enum class Op { kAsk, kTell, kStatus, kBest };

struct Request {
  Op op = Op::kStatus;
  // A tell's fields.
  int id = 0;
  double reward = 0;
  /// One per prior, NaN where the tell gave null or no predictions at all.
  std::vector<double> predictions;
  bool has_predictions = false;  ///< "predictions" was given (and not null)
};

/// A JSON object from one line. Throws InputError for an empty line, bytes that are not UTF-8,
/// malformed JSON, NaN or Infinity, a number a double cannot hold, a key given twice, or anything
/// but an object; the message names the field and the column.
nlohmann::json parse_json_line(std::string_view line);

/// The request of one line, for a session of `priors` priors (the length "predictions" must have).
/// Throws InputError naming the field and the problem.
Request parse_request(std::string_view line, std::size_t priors);

/// `text` for an error message: at most `max` characters, control characters escaped, bytes that
/// are not UTF-8 as \xNN, so a message never carries bytes a JSON response cannot hold.
std::string printable(std::string_view text, std::size_t max = 80);

}  // namespace mlei::session
