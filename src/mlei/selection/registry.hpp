#pragma once
// The prior-selection rules by name: what `selection` means in bo::Options, the CLI's --selection,
// the JSON configurations and the Python keyword. Each rule declares its options once (key,
// default, help); the BO options' JSON codec, the Python keywords and the help texts list them from
// here, and make_strategy hands a rule its own keys with the defaults filled in.
//
// Option keys are global (a configuration is one flat object whatever the rule), so a rule names
// its options after itself: fixed_prior, combination_weight_std.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "mlei/selection/strategy.hpp"

namespace mlei::selection {

struct OptionInfo {
  std::string key;
  /// The default, whose JSON type is the option's: a value given for it must be a boolean for a
  /// boolean, an integer for an integer, any number for a floating-point number.
  nlohmann::json default_value;
  std::string help;
};

struct StrategyInfo {
  std::string name;
  std::string help;
  std::vector<OptionInfo> options;
  /// Makes the rule from its options (every declared key, defaults filled in); throws InputError
  /// naming the key for a value out of range.
  std::function<std::unique_ptr<Strategy>(const Params&)> make;
};

/// Adds a rule (the built-in ones are there from the start). Throws InputError if its name, or one
/// of its option keys, is taken already.
void register_strategy(StrategyInfo info);

/// Every rule, the built-in ones first, in registration order.
std::vector<StrategyInfo> strategies();

/// The rule `name` with its options from `options` (a JSON object that may hold other rules' keys
/// too). Throws InputError for an unknown name (listing the known ones), an option of the wrong
/// type, or a key that no rule declares.
std::unique_ptr<Strategy> make_strategy(const std::string& name, const Params& options);

/// Throws InputError unless `name` is a registered rule.
void require_strategy(const std::string& name);

/// Throws InputError unless `key` is an option some rule declares and `value` has its type.
void check_option(const std::string& key, const nlohmann::json& value);

/// The value of option `key` in `options`, or its default; throws InputError for an unknown key.
nlohmann::json option_value(const Params& options, const std::string& key);

}  // namespace mlei::selection
