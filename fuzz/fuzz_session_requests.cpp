// libFuzzer target over the session's request parser (scripts/fuzz.sh builds and runs it): what
// `mlei session` does with each line a client sends. Any bytes must give a Request or an
// mlei::InputError whose message can go into a one-line JSON response as it is (valid UTF-8, no
// control character); anything else (a crash, a sanitizer report, another exception, a leak) is a
// bug. An accepted tell must hold what the session relies on.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "mlei/core/error.hpp"
#include "mlei/session/request.hpp"

namespace {

void check_message(const std::string& message) {
  if (message.empty()) std::abort();
  for (char c : message)
    if (static_cast<unsigned char>(c) < 0x20) std::abort();  // a response is one line
  (void)nlohmann::json(message).dump();  // strict: throws (and so aborts the fuzzer) on bytes that are not UTF-8
}

void parse(std::string_view line, std::size_t priors) {
  try {
    const mlei::session::Request r = mlei::session::parse_request(line, priors);
    if (r.op == mlei::session::Op::kTell) {
      if (r.id < 1 || !std::isfinite(r.reward) || r.predictions.size() != priors) std::abort();
      for (double p : r.predictions)
        if (std::isinf(p)) std::abort();
    }
  } catch (const mlei::InputError& e) {
    check_message(e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  // The whole input as one line, then line by line as the session reads them; sessions of one
  // and of three priors.
  parse(bytes, 1);
  for (std::size_t start = 0; start <= bytes.size();) {
    const std::size_t end = std::min(bytes.find('\n', start), bytes.size());
    parse(bytes.substr(start, end - start), 3);
    start = end + 1;
  }
  return 0;
}
