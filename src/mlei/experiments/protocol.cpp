#include "mlei/experiments/protocol.hpp"

#include "mlei/core/enum_names.hpp"
#include "mlei/core/error.hpp"

namespace mlei::experiments {

constexpr NameTable<Protocol, 2> kProtocols{{{Protocol::kPaper, "paper"}, {Protocol::kMlei, "mlei"}}};

Protocol parse_protocol(const std::string& name) { return parse_name(kProtocols, name, "protocol"); }
std::string to_string(Protocol protocol) { return name_of(kProtocols, protocol); }

namespace {

// `defaults` restricted to the keys of `shape`, recursively into objects.
nlohmann::json at_keys_of(const nlohmann::json& defaults, const nlohmann::json& shape) {
  nlohmann::json out = nlohmann::json::object();
  for (auto it = shape.begin(); it != shape.end(); ++it) {
    require(defaults.contains(it.key()), "protocol settings: '" + it.key() + "' is not an option");
    const nlohmann::json& value = defaults[it.key()];
    out[it.key()] = it.value().is_object() ? at_keys_of(value, it.value()) : value;
  }
  return out;
}

}  // namespace

nlohmann::json protocol_settings(Protocol protocol, const nlohmann::json& defaults, const nlohmann::json& paper) {
  return protocol == Protocol::kPaper ? paper : at_keys_of(defaults, paper);
}

nlohmann::json layer_configuration(nlohmann::json file, const nlohmann::json& flags,
                                   const std::function<nlohmann::json(Protocol)>& settings) {
  if (file.is_null()) file = nlohmann::json::object();
  require(file.is_object(), "configuration: expected a JSON object of option: value");
  if (flags.contains("protocol")) file.merge_patch(settings(parse_protocol(flags["protocol"].get<std::string>())));
  file.merge_patch(flags);
  return file;
}

}  // namespace mlei::experiments
