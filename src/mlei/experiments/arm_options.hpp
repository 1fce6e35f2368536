#pragma once
// `mlei arm`'s options as data, as adaptation_options.hpp is for `mlei hexapod adapt`: one table of
// ArmExperimentOptions (setup.json's "options"), the protocols as settings, and a run's options from
// its configuration.
#include <nlohmann/json.hpp>

#include "mlei/core/option_table.hpp"
#include "mlei/experiments/arm_experiment.hpp"

namespace mlei::experiments {

const OptionTable<ArmExperimentOptions>& arm_option_table();

/// The settings of `protocol`, the same keys for both (protocol.hpp).
nlohmann::json arm_protocol_settings(Protocol protocol);

/// The defaults with `protocol`'s settings applied.
ArmExperimentOptions arm_options(Protocol protocol);

/// The defaults, then the settings of the protocol `config` names (mlei when absent), then its
/// other values. Throws InputError naming an unknown key or a bad value; not validated.
ArmExperimentOptions configure_arm(const nlohmann::json& config);

}  // namespace mlei::experiments
