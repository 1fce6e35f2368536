// `mlei session`: BO for a robot driven from any language, one JSON request per line on stdin and
// one response per line on stdout; the state lives in a folder and survives crashes
// (session/session.hpp, docs/session.md).
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "import_flags.hpp"
#include "mlei/core/error.hpp"
#include "mlei/core/option_table.hpp"
#include "mlei/selection/registry.hpp"
#include "mlei/session/session.hpp"

namespace mlei::cli {
namespace {

struct SessionArgs {
  std::string dir;
  bool resume = false;
  std::vector<std::string> maps;
  std::vector<double> lower, upper;
  std::vector<std::string> densities;  ///< each "MEANS:STDS"
  std::string bo_config;               ///< a JSON file of bo::Options fields
  ImportFlags import;
  session::SessionConfig config;
};

// The --bo-config file: a JSON object of bo::Options fields. A field that has its own flag may be
// set one way only, so a session never depends on which of the two won.
nlohmann::json read_bo_config(const std::string& path, const std::vector<const CLI::Option*>& flags) {
  std::ifstream in(path);
  if (!in) throw InputError("--bo-config: cannot open " + path);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object())
    throw InputError("--bo-config " + path + ": not a JSON object of BO options (docs/session.md)");
  for (const CLI::Option* o : flags) {
    std::string key = o->get_name().substr(2);  // "--fixed-prior" -> "fixed_prior"
    for (char& c : key)
      if (c == '-') c = '_';
    if (o->count() > 0 && j.contains(key))
      throw InputError("--bo-config " + path + " sets '" + key + "' and so does " + o->get_name() + ": give it once");
  }
  return j;
}

// "--density 0.3,0.7:0.1,0.2": the means, then the standard deviations (one for all, or one per
// dimension), comma-separated.
session::SessionConfig::Belief parse_belief(const std::string& text, Eigen::Index dims) {
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos || text.find(':', colon + 1) != std::string::npos)
    throw InputError("--density " + text + ": expected MEANS:STDS, e.g. 0.3,0.7:0.1");
  const auto numbers = [&text](const std::string& part) {
    return option_value_from_text(OptionKind::kNumbers, part, "--density " + text).get<std::vector<double>>();
  };
  const std::vector<double> mean = numbers(text.substr(0, colon)), std = numbers(text.substr(colon + 1));
  session::SessionConfig::Belief b;
  b.mean = Eigen::Map<const Vector>(mean.data(), static_cast<Eigen::Index>(mean.size()));
  b.std = std.size() == 1 ? Vector::Constant(dims, std[0])
                          : Vector(Eigen::Map<const Vector>(std.data(), static_cast<Eigen::Index>(std.size())));
  return b;
}

void run_session(const SessionArgs& a, const std::vector<const CLI::Option*>& config_flags) {
  session::Session s = [&] {
    if (!a.resume) {
      session::SessionConfig c = a.config;
      for (const std::string& m : a.maps) c.maps.emplace_back(m);
      c.import = import_options(a.import);
      c.centroids = a.import.centroids;
      if (!a.bo_config.empty()) c.bo = read_bo_config(a.bo_config, config_flags);
      c.lower = Eigen::Map<const Vector>(a.lower.data(), static_cast<Eigen::Index>(a.lower.size()));
      c.upper = Eigen::Map<const Vector>(a.upper.data(), static_cast<Eigen::Index>(a.upper.size()));
      for (const std::string& d : a.densities) c.densities.push_back(parse_belief(d, c.lower.size()));
      return session::Session::create(a.dir, c);
    }
    for (const CLI::Option* o : config_flags)
      if (o->count() > 0)
        throw InputError(o->get_name() + " is not for --resume: a session keeps the options it started with");
    return session::Session::resume(a.dir);
  }();
  for (const std::string& note : s.resume_notes()) std::fprintf(stderr, "mlei session: %s\n", note.c_str());
  // One response per line read, whatever its bytes (a blank line too: a client waiting for an
  // answer to each line it sends must get one), flushed one by one: the client waits for each.
  std::ios::sync_with_stdio(false);
  for (std::string line; std::getline(std::cin, line);) std::cout << s.handle(line) << '\n' << std::flush;
}

}  // namespace

void add_session_command(CLI::App& app) {
  auto a = std::make_shared<SessionArgs>();
  auto* cmd = app.add_subcommand(
      "session",
      "Bayesian optimisation for a robot (or any evaluator) in any language: one JSON request per line on\n"
      "stdin, one JSON response per line on stdout. Every accepted tell is on disk (DIR/journal.jsonl,\n"
      "fsync'ed) before its response, so a session killed at any point and resumed with --resume gives\n"
      "the same trials as one never interrupted. docs/session.md has the protocol; an exchange over two\n"
      "maps (-> request, <- response):\n"
      "  $ mlei session --dir run1 --maps intact.bin damaged.bin\n"
      "  -> {\"op\": \"ask\"}\n"
      "  <- "
      "{\"cell\":10416,\"genome\":[0.95,0.1,...],\"id\":1,\"ok\":true,\"predicted\":1.0929,\"prior\":\"damaged.bin\",.."
      "."
      "}\n"
      "  -> {\"op\": \"tell\", \"id\": 1, \"reward\": 1.093}\n"
      "  <- {\"best\":1.093,\"id\":1,\"ok\":true}\n"
      "  -> {\"op\": \"tell\", \"id\": 2, \"reward\": NaN}\n"
      "  <- {\"error\":\"field \\\"reward\\\": NaN is not a JSON number (JSON has no NaN or Infinity; give a "
      "finite number)\",\"ok\":false}\n"
      "  -> {\"op\": \"status\"}      (the trials so far)      -> {\"op\": \"best\"}      (the best trial)\n"
      "  $ mlei session --dir run1 --resume      (after a crash: the same state, the pending trial again)");
  cmd->add_option("--dir", a->dir,
                  "The session's folder (its configuration, journal and lock: one process at a time runs it;\n"
                  "another is refused, naming the pid that holds it)")
      ->required();
  cmd->add_flag("--resume", a->resume, "Continue the session in --dir (replaying its journal)");
  std::vector<const CLI::Option*> config_flags;
  config_flags.push_back(cmd->add_option("--maps", a->maps,
                                         "Map files (any format mlei reads): one prior per map; the trials are their "
                                         "cells, with the gait to run"));
  for (const CLI::Option* o : add_import_flags(cmd, a->import)) config_flags.push_back(o);
  config_flags.push_back(
      cmd->add_option("--lower", a->lower, "Without maps: the box's lower bounds, one per dimension")->delimiter(','));
  config_flags.push_back(
      cmd->add_option("--upper", a->upper, "Without maps: the box's upper bounds, one per dimension")->delimiter(','));
  config_flags.push_back(
      cmd->add_option("--density", a->densities,
                      "Without maps: a belief of where the optimum lies, MEANS:STDS (e.g. 0.3,0.7:0.1; one std\n"
                      "for all dimensions or one each), a normal per coordinate truncated to the box, for\n"
                      "--selection pibo (its options pibo_beta, pibo_prior, pibo_initial go in --bo-config);\n"
                      "give it again for more (their equal mixture)")
          ->take_all());
  config_flags.push_back(
      cmd->add_option("--prior", a->config.prior, "Without maps: zero or constant")->capture_default_str());
  config_flags.push_back(cmd->add_option("--constant-prior", a->config.constant_prior, "The constant prior's value")
                             ->capture_default_str());
  std::string rules;  // the registered prior-selection rules, as the registry describes them
  for (const selection::StrategyInfo& r : selection::strategies()) rules += "\n  " + r.name + ": " + r.help;
  config_flags.push_back(cmd->add_option("--selection", a->config.selection,
                                         "How a trial's prior is chosen (their options go in --bo-config):" + rules)
                             ->capture_default_str());
  config_flags.push_back(
      cmd->add_option("--fixed-prior", a->config.fixed_prior, "The prior of --selection fixed (0-based)")
          ->check(at_least(0))
          ->capture_default_str());
  config_flags.push_back(cmd->add_option("--initial-samples", a->config.initial_samples,
                                         "Random trials first (-1: none over maps, 3 in a box)")
                             ->check(at_least(-1))
                             ->capture_default_str());
  config_flags.push_back(cmd->add_option("--kernel", a->config.kernel, "se or matern52")->capture_default_str());
  config_flags.push_back(cmd->add_option("--seed", a->config.seed, "Seed")->capture_default_str());
  config_flags.push_back(
      cmd->add_option(
             "--bo-config", a->bo_config,
             "A JSON file of any other BO options (bo::Options fields, e.g. {\"likelihood_groups\": [0, 0, 1],\n"
             "\"warm_start\": true}; docs/session.md lists the keys); kept in DIR/session.json")
          ->check(CLI::ExistingFile));
  cmd->callback([a, config_flags] { run_session(*a, config_flags); });
}

}  // namespace mlei::cli
