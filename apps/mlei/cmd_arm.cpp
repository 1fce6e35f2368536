// `mlei arm`: the planar-arm experiment of the paper (section IV-A, Fig. 3).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "figures.hpp"
#include "mlei/core/error.hpp"
#include "mlei/core/progress.hpp"
#include "mlei/experiments/arm_options.hpp"
#include "mlei/experiments/arm_report.hpp"
#include "option_flags.hpp"

namespace mlei::cli {
namespace {

struct ArmArgs {
  std::string out = "results/arm";
  std::string config;
  OptionFlags flags{experiments::arm_option_table().describe(), [](experiments::Protocol p) {
                      return experiments::arm_option_table().to_json(experiments::arm_options(p));
                    }};
  bool no_plots = false, quiet = false;
};

void run_arm(const ArmArgs& a) {
  experiments::ArmExperimentOptions o = experiments::configure_arm(
      a.flags.configuration(a.config, experiments::arm_option_table().keys(), experiments::arm_protocol_settings));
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
  a.flags.add(
      *cmd,
      {
          {"--replicates", "replicates"},
          {"--variants", "variants",
           variants_help("Variants to run, comma-separated:", experiments::arm_variants(), 12)},
          {"--initial", "initial_samples"},
          {"--iterations", "iterations"},
          {"--seed", "seed"},
          {"--targets-seed", "targets_seed"},
          {"--test-episodes", "test_episodes"},
          {"--constant-prior", "constant_prior"},
          {"--protocol", "protocol",
           "paper: the paper's code (sigma_f fixed at 1, warm-started length-scale fits, DIRECT-L + BOBYQA "
           "inner search); mlei: ours (the same, plus a fit restarted from the initial values and, as the "
           "inner search, the best of 2000 uniform points and 2000 points around the best posture so far); "
           "the flags below override it"},
          {"--inner-search", "bo.box_search",
           "direct-bobyqa (the acquisition's maximiser) or random (the best of --random-candidates fresh "
           "uniform points per iteration)"},
          {"--random-candidates", "bo.random_candidates", "Uniform points per iteration of --inner-search random"},
          {"--local-candidates", "bo.local_candidates",
           "Points per iteration of --inner-search random drawn around the best posture"},
          {"--local-scale", "bo.local_scale",
           "Standard deviation of those points in the unit cube of the joint angles"},
          {"--likelihood-weight", "bo.likelihood_weight"},
          {"--prior-scale-std", "bo.prior_scale_std"},
          {"--prior-offset-std", "bo.prior_offset_std"},
          {"--gap-stds", "bo.gap_stds",
           "The gap prior of every variant (bo::GapPrior, docs/trust.md): the values, in the models' unit, "
           "of each prior's gap to the arm that runs, integrated out (0: every prior exact; comma-separated)"},
          {"--gap-weights", "bo.gap_weights"},
          {"--fit-sigma-f", "bo.fit_signal_variance"},
          {"--warm-start", "bo.warm_start"},
          {"--fit-restart", "bo.restart_from_initial"},
          {"--kernel", "bo.kernel"},
          {"--fit-iterations", "bo.fit_iterations"},
          {"--share-hyperparameters", "bo.share_hyperparameters",
           "One set of GP hyper-parameters for all priors (default: one per prior, as the paper's code)", true},
          {"--threads", "threads"},
      });
  add_config_flag(*cmd, a.config, "docs/arm-experiment.md lists the keys", true);
  cmd->add_option("--out", a.out, "Output folder")->capture_default_str();
  cmd->add_flag("--no-plots", a.no_plots, "Do not draw the figures (they need python3 with matplotlib)");
  cmd->add_flag("--quiet", a.quiet, "No progress bar");
  cmd->callback([args] { run_arm(*args); });
}

}  // namespace mlei::cli
