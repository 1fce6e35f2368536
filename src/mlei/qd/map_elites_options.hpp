#pragma once
// MAP-Elites' options described once (core/option_table.hpp): `mlei map-elites`' flags, their
// help and defaults, and a run's configuration as JSON (--config) all come from this table.
#include <nlohmann/json.hpp>

#include "mlei/core/option_table.hpp"
#include "mlei/qd/map_elites.hpp"

namespace mlei::qd {

const OptionTable<MapElitesOptions>& map_elites_option_table();

/// A run's options from a configuration of the table's keys: the defaults, then its values. Two
/// defaults depend on others: unless the configuration sets them, the archive learning rate is the
/// emitters' (default_archive_learning_rate) and an empty cell's threshold is `qd_offset` (the
/// task's lower bound of the reward). Throws InputError naming the key for a bad value.
MapElitesOptions configure_map_elites(const nlohmann::json& config, double qd_offset);

}  // namespace mlei::qd
