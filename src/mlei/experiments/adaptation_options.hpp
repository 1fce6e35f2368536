#pragma once
// `mlei hexapod adapt`'s options as data: one table describes every field of AdaptationOptions
// (its key in setup.json, help, kind), the protocols are settings in that form, and a run's
// options are the defaults, then its protocol's settings, then what it was given (a setup.json, flags).
#include <nlohmann/json.hpp>

#include "mlei/core/option_table.hpp"
#include "mlei/experiments/hexapod_adaptation.hpp"

namespace mlei::experiments {

/// Every option of a run, as setup.json's "options" holds them ("bo" the BO options' keys, "maps"
/// how the prior maps are built).
const OptionTable<AdaptationOptions>& adaptation_option_table();

/// The settings of `protocol`: the same keys for both (every setting the protocols differ on), so
/// applying one over options that followed the other switches all of them.
nlohmann::json adaptation_protocol_settings(Protocol protocol);

/// The defaults with `protocol`'s settings applied.
AdaptationOptions adaptation_options(Protocol protocol);

/// A run's options from its configuration: the defaults, then the settings of the protocol that
/// `config` names ("protocol"; mlei when absent), then every other value of `config`. Throws
/// InputError naming an unknown key or a bad value; the result is not validated.
AdaptationOptions configure_adaptation(const nlohmann::json& config);

}  // namespace mlei::experiments
