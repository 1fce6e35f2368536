// `mlei hexapod adapt`: the paper's hexapod adaptation experiments (section IV-B, Fig. 4 A-F).
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bo_flags.hpp"
#include "commands.hpp"
#include "map_flags.hpp"
#include "figures.hpp"
#include "mlei/core/error.hpp"
#include "mlei/core/progress.hpp"
#include "mlei/experiments/hexapod_report.hpp"

namespace mlei::cli {
namespace {

struct AdaptArgs {
  std::string case_id = "A";
  std::string maps_dir = "results/hexapod_maps";
  std::string out;  // default: results/hexapod_<case>
  experiments::PriorMapOptions maps;
  experiments::AdaptationOptions options;
  std::string protocol = "mlei";
  // Settings a protocol presets; a flag given on the command line overrides the preset.
  std::optional<std::string> cells, repeats, gait_evidence;
  std::optional<bool> fit_restart, fit_signal, pool_situations;
  std::optional<double> initial_length_scale, policy_spread;
  double combination_weight_std = 0.5, combination_offset_std = 0.5;  // ei-combined's options
  std::optional<std::string> signal_scale, reward_unit;
  GapFlags gap;
  std::optional<std::string> group_pooling, priors;
  bool no_plots = false, quiet = false;
};

void run_adapt(AdaptArgs a, bool variants_given) {
  experiments::AdaptationOptions o = a.options;
  o.protocol = experiments::parse_protocol(a.protocol);
  const bo::Options preset = experiments::adaptation_bo_options(o.protocol);
  o.cells = a.cells ? experiments::parse_cell_set(*a.cells) : experiments::adaptation_cells(o.protocol);
  o.pool_situations = a.pool_situations.value_or(experiments::adaptation_pools_situations(o.protocol));
  o.policy_spread_scale = a.policy_spread.value_or(experiments::adaptation_policy_spread(o.protocol));
  o.gait_evidence = a.gait_evidence ? experiments::parse_gait_evidence(*a.gait_evidence)
                                    : experiments::adaptation_gait_evidence(o.protocol);
  o.bo.repeats = a.repeats ? bo::parse_repeat_rule(*a.repeats) : preset.repeats;
  o.bo.fit.fit_signal_variance = a.fit_signal.value_or(preset.fit.fit_signal_variance);
  o.bo.fit.warm_start = preset.fit.warm_start;
  o.bo.fit.initial_length_scale = a.initial_length_scale.value_or(preset.fit.initial_length_scale);
  o.bo.signal_scale = a.signal_scale ? bo::parse_signal_scale(*a.signal_scale) : preset.signal_scale;
  o.bo.reward_unit = a.reward_unit ? bo::parse_reward_unit(*a.reward_unit) : preset.reward_unit;
  o.bo.fit.restart_from_initial = a.fit_restart.value_or(preset.fit.restart_from_initial);
  o.bo.gap = a.gap.apply(preset.gap);
  o.bo.selection_options["combination_weight_std"] = a.combination_weight_std;
  o.bo.selection_options["combination_offset_std"] = a.combination_offset_std;
  o.bo.group_pooling = a.group_pooling ? acquisition::parse_group_pooling(*a.group_pooling) : preset.group_pooling;
  o.situations_predict_every_map =
      a.priors ? experiments::parse_adaptation_priors(*a.priors) : experiments::adaptation_priors(o.protocol);
  o.adaptation_case = experiments::paper_case(a.case_id);
  if (!variants_given) o.variants = experiments::default_variants(o.adaptation_case);
  if (!a.quiet) o.progress = stderr_progress_bar();
  o.validate();
  if (!a.quiet) a.maps.progress = stderr_progress_bar();
  a.maps.threads = o.threads;
  a.maps.validate();
  const std::filesystem::path out = a.out.empty() ? "results/hexapod_" + o.adaptation_case.id : a.out;

  std::map<std::string, std::vector<qd::GridArchive>> maps;
  for (const experiments::Situation& s : o.adaptation_case.priors)
    maps[s.name()] = experiments::prior_maps(s, a.maps, a.maps_dir);
  if (!a.quiet)
    std::fprintf(stderr, "hexapod case %s (%s): %d replicates x %zu variants, %d trials, %d maps per situation\n",
                 o.adaptation_case.id.c_str(), o.adaptation_case.target.name().c_str(), o.replicates, o.variants.size(),
                 o.iterations, o.maps_per_replicate);
  experiments::MapEvaluations evaluations;
  if (o.situations_predict_every_map) evaluations = experiments::load_map_evaluations(o.adaptation_case, a.maps, a.maps_dir);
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
          "(cached beside the maps; for the 15 x 4 000 maps of A-F an estimated 40 minutes in all); writes trials.csv,\n"
          "a summary with Mann-Whitney U tests and the figure.");
  cmd->add_option("--case", a.case_id, "A, B, C, D, E or F (the panels of Fig. 4)")->capture_default_str();
  cmd->add_option("--protocol", a.protocol,
                  "paper: the paper's code (every variant searches the cells all the replicate's maps fill;\n"
                  "sigma_f fixed at 1 m, warm-started length-scale fits, GP inputs on the scale of bins); mlei:\n"
                  "ours (each map searches its own cells, another map's gait in a cell is not the map's own,\n"
                  "a map is weighed by the likelihood of its situation, rewards in the unit of the maps'\n"
                  "spread, the fit also restarts from the initial values, every map as each situation\n"
                  "predicts it, each situation's gap to the robot learned); the flags below override it")
      ->capture_default_str();
  cmd->add_option("--cells", a.cells, "Cells a map may propose: own (every cell it fills) or intersection");
  cmd->add_option("--imputation-variance", a.options.imputation_variance_scale,
                  "A map's value where it has no gait is its nearest cells' mean, with this multiple of the\n"
                  "documented variance (docs/hexapod-experiments.md)")
      ->capture_default_str();
  cmd->add_option("--policy-spread", a.policy_spread,
                  "Another map's gait in a cell is not this map's: each map's GP counts a trial of another\n"
                  "map's gait with the variance (this x the within-cell spread of its situation's maps)^2\n"
                  "(mlei: 1; paper: 0, as its own gait)");
  cmd->add_option("--gait-evidence", a.gait_evidence,
                  "What a map learns from a trial of another map's gait, for the variants over all the maps:\n"
                  "map (its own value at the cell, with the policy spread) or simulated (that gait simulated\n"
                  "in the map's situation, one episode per prior situation and trial; mlei: simulated;\n"
                  "paper: map, as its code)");
  cmd->add_option("--shrinkage", a.options.cell_mean_shrinkage,
                  "MLEI's maps: each map's reward r at a cell becomes m + B (r - m), m the mean of its\n"
                  "situation's drawn maps there, since MLEI's maximum over many maps favours the gaits whose\n"
                  "promise their siblings do not confirm (1: the maps as they are, both protocols; 0.75 helped\n"
                  "with --gait-evidence map; ei-random and single-map variants: always 1)")
      ->capture_default_str();
  cmd->add_option("--situations", a.options.weighed_situations,
                  "Only these of the case's prior situations (comma-separated names as in summary.txt, e.g.\n"
                  "medium_stairs or flat/remove:1) for the variants over all the maps (ei-random, mlei, ...):\n"
                  "what each would get if it knew which situations to consider. Same maps drawn; ei-flat\n"
                  "and ei-right unchanged")
      ->delimiter(',');
  cmd->add_option("--pool-situations", a.pool_situations,
                  "MLEI weighs each map by the likelihood of its situation, the product of the likelihoods\n"
                  "of that situation's maps (true/false; mlei: true; paper: false, each map its own)");
  cmd->add_option("--priors", a.priors,
                  "The priors of the variants over all the maps: maps (each drawn map predicts its own gaits;\n"
                  "paper) or situations (every drawn map as each prior situation predicts it; mlei: the maps'\n"
                  "gaits are simulated in every prior situation once, cached beside the maps)");
  cmd->add_option("--group-pooling", a.group_pooling,
                  "With --pool-situations: a situation's log-likelihood is the sum of its maps' (each an\n"
                  "independent witness) or their mean (one model: with simulated evidence its maps hold the\n"
                  "same data)");
  cmd->add_option("--repeats", a.repeats,
                  "pair (never run an evaluated (map, cell) pair again, both protocols), candidate (never the\n"
                  "same cell again) or allow (the paper's code as published)");
  add_mlei_model_flags(*cmd, a.options.bo);
  cmd->add_option("--combination-weight-std", a.combination_weight_std,
                  "ei-combined: each map's weight in the mixture is N(1/maps, s^2), integrated out")
      ->capture_default_str();
  cmd->add_option("--combination-offset-std", a.combination_offset_std,
                  "ei-combined: the mixture's offset is N(0, s^2), in the models' unit")
      ->capture_default_str();
  cmd->add_option("--initial-length-scale", a.initial_length_scale,
                  "The GP's initial length scales over the cell centres in [0, 1]^6 (both protocols: 0.2,\n"
                  "one cell, as the paper's bin indices with length scale 1)");
  cmd->add_option("--signal-scale", a.signal_scale,
                  "sigma_f of each map's GP: absolute (1 m, the paper) or prior-spread (the spread of the\n"
                  "map's rewards)");
  cmd->add_option("--reward-unit", a.reward_unit,
                  "The unit of the models: absolute (metres; paper) or prior-spread (the spread of the rewards\n"
                  "in all the variant's maps; mlei): sigma_f and the noise variance are in that unit");
  cmd->add_option("--signal-std", a.options.bo.fit.initial_signal_std,
                  "sigma_f, in the models' unit (--reward-unit), or with --signal-scale prior-spread its\n"
                  "multiple of each map's spread")
      ->capture_default_str();
  cmd->add_option("--fit-sigma-f", a.fit_signal, "Fit sigma_f with the length scales (true/false; the paper: false)");
  add_gap_flags(*cmd, a.gap, "each situation's gap between its simulator and the robot",
                "0,0.25,0.5,1,2 with --protocol mlei, 0 with paper");
  cmd->add_option("--fit-restart", a.fit_restart,
                  "Also fit the GP from the initial hyper-parameters and keep the likelier (true/false)");
  cmd->add_option("--maps", a.maps_dir, "Folder of the prior maps (built there when missing, reused after)")
      ->capture_default_str();
  cmd->add_option("--maps-per-situation", a.maps.maps_per_situation, "Maps built per prior situation (the paper: 15)")
      ->capture_default_str();
  cmd->add_option("--map-evaluations", a.maps.evaluations, "MAP-Elites evaluations per map")->capture_default_str();
  cmd->add_option("--map-seed", a.maps.seed, "Seed of the maps (map k of a situation uses a stream derived from it)")
      ->capture_default_str();
  add_map_emitter_flag(*cmd, a.maps);
  cmd->add_option("--replicates", a.options.replicates, "Replicates per variant")->capture_default_str();
  cmd->add_option("--iterations", a.options.iterations, "Trials on the robot per replicate")->capture_default_str();
  cmd->add_option("--maps-per-replicate", a.options.maps_per_replicate,
                  "Maps each replicate draws per prior situation (the paper: 5)")
      ->capture_default_str();
  auto* variants = cmd->add_option("--variants", a.options.variants,
                                   variants_help("Variants to run, comma-separated (default: those the case allows):",
                                                 experiments::adaptation_variants(), 13))
                       ->delimiter(',');
  cmd->add_option("--test-iterations", a.options.test_iterations,
                  "Trials after which MLEI is compared with each baseline")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--seed", a.options.seed,
                  "Seed of the runs (replicate r draws its maps from a stream derived from it)")
      ->capture_default_str();
  cmd->add_option("--threads", a.options.threads, "Worker threads (0 = all cores); results do not depend on it")
      ->capture_default_str();
  cmd->add_option("--out", a.out, "Output folder (default: results/hexapod_<case>)");
  cmd->add_flag("--no-plots", a.no_plots, "Do not draw the figure (it needs python3 with matplotlib)");
  cmd->add_flag("--quiet", a.quiet, "No progress bars");
  cmd->callback([args, variants] { run_adapt(*args, variants->count() > 0); });
}

}  // namespace mlei::cli
