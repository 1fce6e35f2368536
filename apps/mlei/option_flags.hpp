#pragma once
// Command-line flags made from an option table (core/option_table.hpp). A command lists which
// options it offers and under which flag name; the kind, the help and the default under each
// protocol come from the table, and the flags given become a configuration patch that the
// experiment applies over its protocol and a --config file (experiments/protocol.hpp).
#include <CLI/CLI.hpp>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "mlei/core/option_table.hpp"
#include "mlei/experiments/protocol.hpp"

namespace mlei::cli {

struct FlagSpec {
  FlagSpec(std::string flag_name, std::string option_key, std::string help_text = "", bool switch_flag = false,
           std::string default_text = "")
      : flag(std::move(flag_name)),
        key(std::move(option_key)),
        help(std::move(help_text)),
        is_switch(switch_flag),
        shown_default(std::move(default_text)) {}

  std::string flag;           ///< e.g. "--shrinkage"
  std::string key;            ///< the option it sets, "outer.inner" for a nested one
  std::string help;           ///< empty: the table's help
  bool is_switch = false;     ///< a flag without a value that sets a boolean to true
  std::string shown_default;  ///< empty: the default as the table writes it
};

class OptionFlags {
 public:
  /// `options`: the table's description (OptionTable::describe()); `defaults(protocol)`: a run's
  /// options under each protocol, as the table writes them (for the help's defaults).
  OptionFlags(std::vector<OptionInfo> options, std::function<nlohmann::json(experiments::Protocol)> defaults);

  /// Adds each flag to `cmd`. A key the table does not have is a programming error (std::logic_error).
  void add(CLI::App& cmd, const std::vector<FlagSpec>& flags);

  /// The flags given, as a configuration ({"bo": {"kernel": "se"}, ...}). Throws InputError naming the
  /// flag for a value its kind cannot read.
  nlohmann::json given() const;

  /// A run's configuration: the --config file at `path` (empty: none; read_configuration, with the
  /// table's `keys`), then the flags given over it (experiments::layer_configuration, `settings` the
  /// protocols' or empty for an experiment without). Gap values given without their weights get
  /// uniform ones, not the weights the file or a protocol had for other values.
  nlohmann::json configuration(const std::string& path, const std::vector<std::string>& keys,
                               const std::function<nlohmann::json(experiments::Protocol)>& settings) const;

 private:
  struct Entry {
    FlagSpec spec;
    OptionKind kind;
    CLI::Option* option = nullptr;
    std::vector<std::string> values;  ///< a list's
    std::string text;                 ///< a single value's
    bool on = false;
  };
  std::vector<OptionInfo> options_;
  std::function<nlohmann::json(experiments::Protocol)> defaults_;
  std::vector<std::unique_ptr<Entry>> entries_;
};

/// The run's configuration file: a setup.json's "options" (its object), which must hold every one of
/// `keys` (the table's), or the file itself when it is a plain object of some options. Throws
/// InputError naming the file when it cannot be read or parsed, or a setup.json lacks keys.
nlohmann::json read_configuration(const std::string& path, const std::vector<std::string>& keys);

/// `--config FILE` on `cmd`, into `path`; `keys` says where the keys are listed, `has_protocols`
/// whether the command has a --protocol.
void add_config_flag(CLI::App& cmd, std::string& path, const std::string& keys, bool has_protocols);

}  // namespace mlei::cli
