#pragma once
// The two ways the paper's experiments are run:
//   paper  as the paper's code runs them (resibots/pautrat_2018_mlei on Limbo; hexapod.md, "The
//          paper's BO settings"): sigma_f fixed at 1, RPROP on the length scales only, each fit
//          warm-started from the previous one; on the hexapod, every variant searches the cells
//          filled in all the loaded maps, with GP inputs on the scale of bin indices;
//   mlei   our defaults, which differ where we measured that MLEI does better
//          (docs/arm-experiment.md and docs/hexapod-experiments.md have the numbers for both,
//          side by side).
// Both never re-propose an evaluated (prior, candidate) pair (a defect of the paper's code, not a
// setting), unless asked (bo::RepeatRule::kAllow).
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "mlei/bo/optimizer.hpp"
#include "mlei/bo/options_json.hpp"
#include "mlei/core/option_table.hpp"

namespace mlei::experiments {

enum class Protocol { kPaper, kMlei };

/// "paper" / "mlei"; throws InputError on anything else.
Protocol parse_protocol(const std::string& name);
std::string to_string(Protocol protocol);

// A protocol is data: the values of the settings it fixes, as an experiment's option table writes
// them. An experiment's defaults are the mlei protocol; `paper` lists what the paper's code
// changes. Both protocols' settings name the same keys.

/// `paper` for Protocol::kPaper, else `defaults` at the keys `paper` names (nested objects key by key).
nlohmann::json protocol_settings(Protocol protocol, const nlohmann::json& defaults, const nlohmann::json& paper);

/// A run's configuration from a file's (e.g. a setup.json's "options"; may be empty) and the flags
/// given over it: a "protocol" among the flags first replaces every setting the protocols differ
/// on by its own (`settings`; may be empty for an experiment without protocols, whose flags have
/// none), then every flag replaces the file's value.
nlohmann::json layer_configuration(nlohmann::json file, const nlohmann::json& flags,
                                   const std::function<nlohmann::json(Protocol)>& settings);

/// The options every experiment's table has: "protocol" (T::protocol, the preset its settings came
/// from) and "bo" (T::bo, the BO options of every variant, bo::option_table()).
template <class T>
OptionField<T> protocol_option() {
  return named_option<T>(
      "protocol", "the preset the protocol-dependent settings came from: mlei or paper",
      [](T& o) -> Protocol& { return o.protocol; }, parse_protocol);
}
template <class T>
OptionField<T> bo_options_option() {
  return nested_option<T, bo::Options>(
      "bo", "the GP, fit and search settings of every variant", [](T& o) -> bo::Options& { return o.bo; },
      [] { return bo::option_table(); });
}

/// `defaults`, then the settings of the protocol `config` names ("protocol"; mlei when absent),
/// then every value of `config`, through `table` (which refuses unknown keys and bad values).
template <class T>
T configure(const OptionTable<T>& table, const nlohmann::json& given,
            const std::function<nlohmann::json(Protocol)>& settings, T defaults) {
  const nlohmann::json config = given.is_null() ? nlohmann::json::object() : given;  // null: nothing given
  require(config.is_object(), table.what() + ": the configuration must be a JSON object of option: value");
  const Protocol protocol = config.contains("protocol") && config["protocol"].is_string()
                                ? parse_protocol(config["protocol"].get<std::string>())
                                : Protocol::kMlei;
  return table.from_json(config, table.from_json(settings(protocol), std::move(defaults)));
}

}  // namespace mlei::experiments
