#pragma once
// bo::Options as a flat JSON object, both ways: a session's or an experiment's BO configuration in
// a file (`mlei session --bo-config`, setup.json). Every field of Options (and of the options it
// holds: acquisition, fit, prior scaling, box search) has one key; docs/session.md lists them.
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "mlei/bo/optimizer.hpp"
#include "mlei/core/option_table.hpp"

namespace mlei::bo {

/// The description of every option (the registered rules' options included; built anew on each
/// call, since a rule may be registered at run time).
OptionTable<Options> option_table();

/// Every key, with the value `options` has.
nlohmann::json options_to_json(const Options& options);

/// `base` with the fields `config` names set to its values; the other fields keep base's. Throws
/// InputError naming the key for an unknown key (listing the known ones), a value of the wrong
/// JSON type, or a name an enum does not have. The result is not validated (Options::validate
/// needs the number of priors).
Options options_from_json(const nlohmann::json& config, Options base = {});

/// The keys options_to_json writes, in its order.
std::vector<std::string> option_keys();

/// Each key with a one-line description (the comments of Options say more), in the same order.
std::vector<std::pair<std::string, std::string>> option_help();

}  // namespace mlei::bo
