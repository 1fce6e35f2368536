// `mlei hexapod adapt`: the paper's hexapod adaptation experiments (section IV-B, Fig. 4 A-F).
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "figures.hpp"
#include "mlei/core/error.hpp"
#include "mlei/core/progress.hpp"
#include "mlei/experiments/adaptation_options.hpp"
#include "mlei/experiments/hexapod_report.hpp"
#include "option_flags.hpp"

namespace mlei::cli {
namespace {

struct AdaptArgs {
  std::string maps_dir = "results/hexapod_maps";
  std::string out;  // default: results/hexapod_<case>
  std::string config;
  OptionFlags flags{experiments::adaptation_option_table().describe(), [](experiments::Protocol p) {
                      return experiments::adaptation_option_table().to_json(experiments::adaptation_options(p));
                    }};
  bool no_plots = false, quiet = false;
};

void run_adapt(const AdaptArgs& a) {
  const nlohmann::json config = a.flags.configuration(a.config, experiments::adaptation_option_table().keys(),
                                                      experiments::adaptation_protocol_settings);
  experiments::AdaptationOptions o = experiments::configure_adaptation(config);
  if (!a.quiet) o.progress = stderr_progress_bar();
  o.validate();
  experiments::PriorMapOptions map_options = o.maps;
  if (!a.quiet) map_options.progress = stderr_progress_bar();
  map_options.threads = o.threads;
  map_options.validate();
  const std::filesystem::path out = a.out.empty() ? "results/hexapod_" + o.adaptation_case.id : a.out;

  std::map<std::string, std::vector<qd::GridArchive>> maps;
  for (const experiments::Situation& s : o.adaptation_case.priors)
    maps[s.name()] = experiments::prior_maps(s, map_options, a.maps_dir);
  if (!a.quiet)
    std::fprintf(stderr, "hexapod case %s (%s): %d replicates x %zu variants, %d trials, %d maps per situation\n",
                 o.adaptation_case.id.c_str(), o.adaptation_case.target.name().c_str(), o.replicates, o.variants.size(),
                 o.iterations, o.maps_per_replicate);
  experiments::MapEvaluations evaluations;
  if (o.situations_predict_every_map)
    evaluations = experiments::load_map_evaluations(o.adaptation_case, map_options, a.maps_dir);
  const experiments::AdaptationResults results = experiments::run_adaptation(o, maps, evaluations);
  const experiments::AdaptationSummary summary = experiments::summarize(results);
  experiments::write_adaptation_results(results, summary, out);
  std::printf("%s", experiments::format_summary(results, summary).c_str());
  std::printf("results in %s (trials.csv, summary.csv, summary.txt, setup.json)\n", out.c_str());
  if (!a.no_plots) draw_figures("plot_hexapod.py", out, {"fig4_" + o.adaptation_case.id});
}

}  // namespace

void add_hexapod_adapt_command(CLI::App& hexapod) {
  auto args = std::make_shared<AdaptArgs>();
  AdaptArgs& a = *args;
  std::string cases, with_right;
  for (const experiments::AdaptationCase& c : experiments::paper_cases()) {
    cases += "  " + c.id + "  " + c.description + "\n";
    if (c.right_prior >= 0) with_right += (with_right.empty() ? "" : ", ") + c.id;
  }
  CLI::App* cmd = hexapod.add_subcommand(
      "adapt",
      "The hexapod adaptation experiments of the paper (section IV-B, Fig. 4): the robot, in a situation\n"
      "it has no map for, runs Bayesian optimisation over the cells of behavior-performance maps built\n"
      "by MAP-Elites in other situations. Cases (--case):\n" +
          cases + "Variants: see --variants (ei-right only in cases " + with_right +
          "). Missing maps are built first and\n"
          "cached in --maps (MAP-Elites, --map-evaluations each: at the default budget 1.3-4.5 minutes per\n"
          "map on the 2-core test machines, so 1.3-4.5 hours for the 60 maps of case A;\n"
          "--maps-per-situation 5 --map-evaluations 4000 takes 6-18 minutes), then, with --priors situations\n"
          "(the mlei protocol), each map's gaits simulated once in the case's other prior situations\n"
          "(cached beside the maps; for the 15 x 4 000 maps of A-F an estimated 40 minutes in all); writes "
          "trials.csv,\n"
          "a summary with Mann-Whitney U tests and the figure.");
  a.flags.add(*cmd,
              {
                  {"--case", "case", "A, B, C, D, E or F (the panels of Fig. 4)"},
                  {"--protocol", "protocol",
                   "paper: the paper's code (every variant searches the cells all the replicate's maps fill; sigma_f "
                   "fixed at 1 m, warm-started length-scale fits, GP inputs on the scale of bins); mlei: ours (each "
                   "map searches its own cells, another map's gait in a cell is not the map's own, a map is weighed "
                   "by the likelihood of its situation, rewards in the unit of the maps' spread, the fit also "
                   "restarts from the initial values, every map as each situation predicts it, each situation's gap "
                   "to the robot learned); the flags below override it"},
                  {"--cells", "cells"},
                  {"--imputation-variance", "imputation_variance_scale"},
                  {"--policy-spread", "policy_spread_scale"},
                  {"--gait-evidence", "gait_evidence"},
                  {"--shrinkage", "cell_mean_shrinkage"},
                  {"--situations", "weighed_situations",
                   "Only these of the case's prior situations (comma-separated names as in summary.txt, e.g. "
                   "medium_stairs or flat/remove:1) for the variants over all the maps (ei-random, mlei, ...): what "
                   "each would get if it knew which situations to consider. Same maps drawn; ei-flat and ei-right "
                   "unchanged"},
                  {"--pool-situations", "pool_situations"},
                  {"--priors", "priors"},
                  {"--group-pooling", "bo.group_pooling",
                   "With --priors maps and --pool-situations: a situation's log-likelihood is the sum of its maps' "
                   "(each an independent witness) or their mean (one model); with --priors situations its priors "
                   "hold the same data and are pooled by their mean, whatever this says"},
                  {"--repeats", "bo.repeats"},
                  {"--likelihood-weight", "bo.likelihood_weight"},
                  {"--prior-scale-std", "bo.prior_scale_std"},
                  {"--prior-offset-std", "bo.prior_offset_std"},
                  {"--combination-weight-std", "bo.combination_weight_std",
                   "ei-combined: each map's weight in the mixture is N(1/maps, s^2), integrated out"},
                  {"--combination-offset-std", "bo.combination_offset_std",
                   "ei-combined: the mixture's offset is N(0, s^2), in the models' unit"},
                  {"--initial-length-scale", "bo.initial_length_scale",
                   "The GP's initial length scales over the cell centres in [0, 1]^6 (0.2 is one cell, as the "
                   "paper's bin indices with length scale 1)"},
                  {"--signal-scale", "bo.signal_scale"},
                  {"--reward-unit", "bo.reward_unit"},
                  {"--signal-std", "bo.initial_signal_std",
                   "sigma_f, in the models' unit (--reward-unit), or with --signal-scale prior-spread its multiple "
                   "of each map's spread"},
                  {"--fit-sigma-f", "bo.fit_signal_variance"},
                  {"--gap-stds", "bo.gap_stds",
                   "The gap prior of every variant (bo::GapPrior, docs/trust.md): the values, in the models' unit, "
                   "of each situation's gap between its simulator and the robot, integrated out (0: every prior "
                   "exact; comma-separated)"},
                  {"--gap-weights", "bo.gap_weights"},
                  {"--gap-shrinkage", "bo.gap_shrinkage"},
                  {"--fit-restart", "bo.restart_from_initial"},
                  {"--maps-per-situation", "maps.maps_per_situation"},
                  {"--map-evaluations", "maps.evaluations"},
                  {"--map-seed", "maps.seed"},
                  {"--map-emitters", "maps.emitters",
                   "Emitters of the prior maps' MAP-Elites, sharing its batches of 200 (as mlei map-elites "
                   "--emitters; the paper's: mutation). A maps folder holds maps of one setting: give each its own "
                   "--maps",
                   false, "mutation"},
                  {"--replicates", "replicates"},
                  {"--iterations", "iterations"},
                  {"--maps-per-replicate", "maps_per_replicate"},
                  {"--variants", "variants",
                   variants_help("Variants to run, comma-separated:", experiments::adaptation_variants(), 13), false,
                   "those the case allows: ei-flat, ei-random, mlei, and ei-right where a prior is the robot's"},
                  {"--test-iterations", "test_iterations"},
                  {"--seed", "seed"},
                  {"--threads", "threads"},
              });
  add_config_flag(*cmd, a.config, "docs/hexapod-experiments.md lists the keys", true);
  cmd->add_option("--maps", a.maps_dir, "Folder of the prior maps (built there when missing, reused after)")
      ->capture_default_str();
  cmd->add_option("--out", a.out, "Output folder (default: results/hexapod_<case>)");
  cmd->add_flag("--no-plots", a.no_plots, "Do not draw the figure (it needs python3 with matplotlib)");
  cmd->add_flag("--quiet", a.quiet, "No progress bars");
  cmd->callback([args] { run_adapt(*args); });
}

}  // namespace mlei::cli
