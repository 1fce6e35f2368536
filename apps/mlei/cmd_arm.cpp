// `mlei arm`: the planar-arm experiment of the paper (section IV-A, Fig. 3).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bo_flags.hpp"
#include "commands.hpp"
#include "figures.hpp"
#include "mlei/core/error.hpp"
#include "mlei/core/progress.hpp"
#include "mlei/experiments/arm_report.hpp"

namespace mlei::cli {
namespace {

struct ArmArgs {
  experiments::ArmExperimentOptions options;
  std::string out = "results/arm";
  std::string kernel = "se";
  std::string protocol = "mlei";
  // Settings a protocol presets; a flag given on the command line overrides the preset.
  std::optional<bool> fit_signal, warm_start, fit_restart;
  std::optional<std::string> inner_search;
  std::optional<int> random_candidates, local_candidates;
  std::optional<double> local_scale;
  GapFlags gap;
  bool no_plots = false, quiet = false;
};

void run_arm(const ArmArgs& a) {
  experiments::ArmExperimentOptions o = a.options;
  o.protocol = experiments::parse_protocol(a.protocol);
  const bo::Options preset = experiments::arm_bo_options(o.protocol);
  o.bo.fit.fit_signal_variance = a.fit_signal.value_or(preset.fit.fit_signal_variance);
  o.bo.fit.warm_start = a.warm_start.value_or(preset.fit.warm_start);
  o.bo.fit.restart_from_initial = a.fit_restart.value_or(preset.fit.restart_from_initial);
  o.bo.box_search.strategy = a.inner_search ? search::parse_box_strategy(*a.inner_search) : preset.box_search.strategy;
  o.bo.box_search.random_candidates = a.random_candidates.value_or(preset.box_search.random_candidates);
  o.bo.box_search.local_candidates = a.local_candidates.value_or(preset.box_search.local_candidates);
  o.bo.box_search.local_scale = a.local_scale.value_or(preset.box_search.local_scale);
  o.bo.kernel = gp::parse_kernel_type(a.kernel);
  o.bo.gap = a.gap.apply(preset.gap);
  if (!a.quiet) o.progress = stderr_progress_bar();
  o.validate();
  std::filesystem::path out(a.out);
  if (!a.quiet)
    std::fprintf(stderr, "arm experiment: %d replicates x %zu variants, %d random + %d BO episodes, seed %llu\n",
                 o.replicates, o.variants.size(), o.initial_samples, o.iterations,
                 static_cast<unsigned long long>(o.seed));
  experiments::ArmResults results = experiments::run_arm_experiment(o);
  experiments::ArmSummary summary = experiments::summarize(results);
  experiments::write_arm_results(results, summary, out);
  std::printf("%s", experiments::format_summary(results, summary).c_str());
  std::printf("results in %s (episodes.csv, summary.csv, summary.txt, setup.json)\n", out.c_str());
  if (!a.no_plots) draw_figures("plot_arm.py", out, {"fig3a_arm", "fig3b_distance"});
}

}  // namespace

void add_arm_command(CLI::App& app) {
  auto args = std::make_shared<ArmArgs>();
  CLI::App* cmd = app.add_subcommand(
      "arm",
      "The planar-arm experiment of the paper (section IV-A, Fig. 3): a 5-DOF arm with 1 m links must\n"
      "bring its end effector to [3, 3]. Each run makes 3 random trials then 17 BO iterations; the\n"
      "variants are EI with the null prior (ei-zero), EI with the constant prior -7 (ei-constant), EI\n"
      "with one of the 10 priors drawn at random each iteration (ei-random) and MLEI over the 10 priors\n"
      "(mlei). Writes per-episode CSV, a summary with Mann-Whitney U tests and the figures of Fig. 3.");
  ArmArgs& a = *args;
  cmd->add_option("--replicates", a.options.replicates, "Replicates per variant")
      ->check(at_least(1))
      ->capture_default_str();
  cmd->add_option("--variants", a.options.variants,
                  variants_help("Variants to run, comma-separated:", experiments::arm_variants(), 12))
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--initial", a.options.initial_samples, "Random trials before BO starts")
      ->check(at_least(1))
      ->capture_default_str();
  cmd->add_option("--iterations", a.options.iterations, "BO iterations after the random trials")
      ->check(at_least(0))
      ->capture_default_str();
  cmd->add_option("--seed", a.options.seed, "Seed of the runs (replicate r uses a stream derived from it)")
      ->capture_default_str();
  cmd->add_option("--targets-seed", a.options.targets_seed,
                  "Seed of the 5 random prior targets (drawn once, written to setup.json)")
      ->capture_default_str();
  cmd->add_option("--test-episodes", a.options.test_episodes,
                  "Episodes at which MLEI is compared with each baseline (default: 5, 10, 20 and the last)")
      ->delimiter(',');
  cmd->add_option("--constant-prior", a.options.constant_prior, "Value of the constant prior")->capture_default_str();
  cmd->add_option("--protocol", a.protocol,
                  "paper: the paper's code (sigma_f fixed at 1, warm-started length-scale fits, DIRECT-L +\n"
                  "BOBYQA inner search); mlei: ours (the same, plus a fit restarted from the initial values\n"
                  "and, as the inner search, the best of 2000 uniform points and 2000 points around the best\n"
                  "posture so far); the flags below override it")
      ->capture_default_str();
  cmd->add_option("--inner-search", a.inner_search,
                  "direct-bobyqa (the acquisition's maximiser) or random (the best of --random-candidates\n"
                  "fresh uniform points per iteration)");
  cmd->add_option("--random-candidates", a.random_candidates,
                  "Uniform points per iteration of --inner-search random (mlei: 2000)");
  cmd->add_option("--local-candidates", a.local_candidates,
                  "Points per iteration of --inner-search random drawn around the best posture (mlei: 2000)");
  cmd->add_option("--local-scale", a.local_scale,
                  "Standard deviation of those points in the unit cube of the joint angles (mlei: 0.02)");
  add_mlei_model_flags(*cmd, a.options.bo);
  add_gap_flags(*cmd, a.gap, "each prior's gap to the arm that runs", "0");
  cmd->add_option("--fit-sigma-f", a.fit_signal, "Fit the GP's signal variance too (true/false)");
  cmd->add_option("--warm-start", a.warm_start, "Start each hyper-parameter fit from the previous one (true/false)");
  cmd->add_option("--fit-restart", a.fit_restart,
                  "With warm starts, also fit from the initial values and keep the likelier (true/false)");
  cmd->add_option("--kernel", a.kernel, "GP kernel: se (the paper's) or matern52")->capture_default_str();
  cmd->add_option("--fit-iterations", a.options.bo.fit.iterations, "RPROP iterations of the hyper-parameter fit")
      ->capture_default_str();
  cmd->add_flag("--share-hyperparameters", a.options.bo.share_hyperparameters,
                "One set of GP hyper-parameters for all priors (default: one per prior, as the paper's code)");
  cmd->add_option("--threads", a.options.threads, "Worker threads (0 = all cores); results do not depend on it")
      ->check(at_least(0))
      ->capture_default_str();
  cmd->add_option("--out", a.out, "Output folder")->capture_default_str();
  cmd->add_flag("--no-plots", a.no_plots, "Do not draw the figures (they need python3 with matplotlib)");
  cmd->add_flag("--quiet", a.quiet, "No progress bar");
  cmd->callback([args] { run_arm(*args); });
}

}  // namespace mlei::cli
