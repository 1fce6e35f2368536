#pragma once
// Each subcommand of `mlei` lives in its own file and registers itself on the root app.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <string>
#include <vector>

namespace mlei::cli {

/// Exit codes of `mlei`.
enum ExitCode : int {
  kOk = 0,
  kFailure = 1,     ///< the job ran and failed (I/O error, numerical failure)
  kUsage = 2,       ///< unknown or malformed option, bad input file, bad value
  kInterrupted = 130,
};

/// A check for integer flags: the value must be at least `min` (CLI11's PositiveNumber prints the
/// largest double in its message).
inline CLI::Validator at_least(long long min) {
  return CLI::Validator(
      [min](std::string& value) -> std::string {
        long long v = 0;
        if (!CLI::detail::lexical_cast(value, v)) return "'" + value + "' is not an integer";
        return v >= min ? std::string() : "must be at least " + std::to_string(min) + ", got " + value;
      },
      ">=" + std::to_string(min));
}

/// `intro`, then a line per entry of a variant table: its name in a column `width` wide, then its
/// description (the help of --variants, read from the table the experiment validates with).
template <class Variant>
std::string variants_help(std::string intro, const std::vector<Variant>& table, std::size_t width) {
  for (const Variant& v : table)
    intro += "\n  " + v.name + std::string(width + 1 - std::min(width, v.name.size()), ' ') + v.description;
  return intro;
}

/// `mlei arm`: the planar-arm experiment of the paper (cmd_arm.cpp).
void add_arm_command(CLI::App& app);

/// `mlei map info|convert|plot`: behavior-performance map files (cmd_map.cpp).
void add_map_command(CLI::App& app);

/// `mlei map-elites`: build a behavior-performance map with MAP-Elites (cmd_map_elites.cpp).
void add_map_elites_command(CLI::App& app);

/// `mlei session`: a crash-safe BO session over JSON lines on stdin/stdout (cmd_session.cpp).
void add_session_command(CLI::App& app);

/// `mlei hexapod run`: one episode of the hexapod simulator (cmd_hexapod.cpp).
void add_hexapod_command(CLI::App& app);

/// `mlei hexapod adapt`: the paper's hexapod adaptation experiments (cmd_hexapod_adapt.cpp).
void add_hexapod_adapt_command(CLI::App& hexapod);

/// `mlei hexapod reality-check | reality-gap`: the simulated reality gap (cmd_hexapod_reality.cpp).
void add_hexapod_reality_commands(CLI::App& hexapod);

}  // namespace mlei::cli
