#include "mlei/experiments/protocol.hpp"

#include "mlei/core/error.hpp"

namespace mlei::experiments {

Protocol parse_protocol(const std::string& name) {
  if (name == "paper") return Protocol::kPaper;
  if (name == "mlei") return Protocol::kMlei;
  throw InputError("unknown protocol '" + name + "' (expected paper or mlei)");
}

std::string to_string(Protocol protocol) { return protocol == Protocol::kPaper ? "paper" : "mlei"; }

}  // namespace mlei::experiments
