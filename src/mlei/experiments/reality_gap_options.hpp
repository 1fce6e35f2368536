#pragma once
// `mlei hexapod reality-gap`'s options as data (core/option_table.hpp): one table of
// RealityGapOptions, setup.json's "options", and a run's options from its configuration. The
// experiment has one protocol, ours.
#include <nlohmann/json.hpp>

#include "mlei/core/option_table.hpp"
#include "mlei/experiments/reality_gap.hpp"

namespace mlei::experiments {

const OptionTable<RealityGapOptions>& reality_gap_option_table();

/// The defaults with `config`'s values. Throws InputError naming an unknown key or a bad value;
/// not validated.
RealityGapOptions configure_reality_gap(const nlohmann::json& config);

}  // namespace mlei::experiments
