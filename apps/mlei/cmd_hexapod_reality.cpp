// `mlei hexapod reality-check` (how far a reality is from the map simulator, on a map's gaits) and
// `mlei hexapod reality-gap` (the paper's experiment 3 through `mlei session`; experiments/reality_gap.hpp).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "map_flags.hpp"
#include "figures.hpp"
#include "mlei/core/atomic_file.hpp"
#include "mlei/core/csv.hpp"
#include "mlei/core/error.hpp"
#include "mlei/experiments/reality_gap.hpp"
#include "mlei/io/map_file.hpp"
#include "mlei/tasks/hexapod/reality.hpp"

namespace mlei::cli {
namespace {

namespace hexapod = tasks::hexapod;

// The executable the replicates' sessions run: this one.
std::filesystem::path this_executable() { return std::filesystem::read_symlink("/proc/self/exe"); }

struct CheckArgs {
  std::string map, env = "flat", damage = "none", ctrl = "54", out;
  std::vector<std::string> realities{"default"};  ///< as given: specs and lists of them
  experiments::GapOptions gap;
  bool quiet = false;
};

// One reality's gap, as reality-check has always printed it.
void print_one(const CheckArgs& a, const std::string& spec, const hexapod::ModelOptions& model,
               const experiments::GapMeasurement& g) {
  std::printf("reality '%s': %s\n", spec.c_str(), hexapod::describe_reality(model).c_str());
  std::printf("%zu gaits of %s (%s, %s, %s controller), %.1f s\n", g.simulator.size(), a.map.c_str(), a.env.c_str(),
              a.damage.c_str(), a.ctrl.c_str(), g.seconds);
  std::printf("Spearman rho between the two: %.3f\n", g.spearman);
  std::printf("median distance: %.3f m in the simulator, %.3f m in the reality; median loss %.3f m\n",
              g.median_simulator, g.median_reality, g.median_loss);
  std::printf("fell only in the reality: %zu\n", g.fell);
  std::printf("the simulator's best tenth keeps %.0f %% of its distance in the reality (median)\n",
              100 * g.best_tenth_kept);
}

// Several realities on the same gaits: one row each, then what each one is.
void print_table(const CheckArgs& a, const std::vector<std::string>& specs,
                 const std::vector<hexapod::ModelOptions>& models,
                 const std::vector<experiments::GapMeasurement>& gaps) {
  double seconds = 0;
  for (const experiments::GapMeasurement& g : gaps) seconds += g.seconds;
  int width = 7;  // "reality"
  for (const std::string& s : specs) width = std::max(width, static_cast<int>(s.size()));
  std::printf("%zu gaits of %s (%s, %s, %s controller) in %zu realities, %.1f s; median distance in the simulator "
              "%.3f m\n",
              gaps[0].simulator.size(), a.map.c_str(), a.env.c_str(), a.damage.c_str(), a.ctrl.c_str(), specs.size(),
              seconds, gaps[0].median_simulator);
  std::printf("%-*s  Spearman rho  median distance (m)  median loss (m)  fell only in reality  best tenth kept\n",
              width, "reality");
  for (std::size_t r = 0; r < specs.size(); ++r) {
    const experiments::GapMeasurement& g = gaps[r];
    std::printf("%-*s  %12.3f  %19.3f  %15.3f  %20zu  %13.0f %%\n", width, specs[r].c_str(), g.spearman,
                g.median_reality, g.median_loss, g.fell, 100 * g.best_tenth_kept);
  }
  std::printf("\n");
  for (std::size_t r = 0; r < specs.size(); ++r)
    std::printf("%-*s  %s\n", width, specs[r].c_str(), hexapod::describe_reality(models[r]).c_str());
}

// Every reality's gaits in one CSV: reality, cell, the distance in the simulator and in the reality.
void write_gaps_csv(const std::string& path, const std::vector<std::string>& specs,
                    const std::vector<experiments::GapMeasurement>& gaps) {
  write_file_atomically(path, [&](std::ostream& f) {
    CsvWriter csv(f, {"reality", "cell", "simulator", "distance"});
    for (std::size_t r = 0; r < specs.size(); ++r)
      for (std::size_t i = 0; i < gaps[r].cells.size(); ++i)
        csv.row({specs[r], std::to_string(gaps[r].cells[i]), CsvWriter::number(gaps[r].simulator[i]),
                 CsvWriter::number(gaps[r].reality[i])});
  });
}

void check(CheckArgs& a) {
  // Every reality is resolved before anything runs: a bad spec, file or factor stops the command.
  std::vector<std::string> specs;
  for (const std::string& given : a.realities)
    for (std::string& s : hexapod::expand_reality_list(given)) specs.push_back(std::move(s));
  std::vector<hexapod::ModelOptions> models;
  for (const std::string& s : specs) models.push_back(hexapod::reality_model(s));
  const qd::GridArchive map = io::load_map(a.map);
  const hexapod::Scenario simulator = hexapod::Scenario::parse(a.env, a.damage, a.ctrl);
  if (map.genome_size() != static_cast<int>(simulator.parameter_count()))
    throw InputError(a.map + ": genomes of " + std::to_string(map.genome_size()) + " values, the --ctrl " + a.ctrl +
                     " controller has " + std::to_string(simulator.parameter_count()));
  if (!a.quiet) a.gap.progress = stderr_progress_bar();
  // The same gaits (the same map and --seed) in every reality.
  std::vector<experiments::GapMeasurement> gaps;
  for (const hexapod::ModelOptions& m : models) {
    const hexapod::Scenario reality = hexapod::Scenario::parse(a.env, a.damage, a.ctrl, m);
    gaps.push_back(experiments::measure_reality_gap(map, simulator, reality, a.gap));
  }
  if (specs.size() == 1)
    print_one(a, specs[0], models[0], gaps[0]);
  else
    print_table(a, specs, models, gaps);
  if (!a.out.empty()) {
    if (specs.size() == 1)
      experiments::write_gap_csv(a.out, gaps[0]);
    else
      write_gaps_csv(a.out, specs, gaps);
    std::printf("wrote %s\n", a.out.c_str());
  }
}

struct GapArgs {
  experiments::RealityGapOptions o;
  std::string out = "results/hexapod_reality_gap";
  std::size_t gap_gaits = 200;
  std::string reward_unit = bo::to_string(experiments::RealityGapOptions{}.reward_unit);
  std::string realities = "default";
  std::vector<double> gap_stds = experiments::RealityGapOptions{}.gap.stds;
  std::vector<double> gap_weights;
  std::string group_pooling = acquisition::to_string(experiments::RealityGapOptions{}.group_pooling);
  bool no_plots = false, quiet = false;
};

void gap(GapArgs& a) {
  a.o.reward_unit = bo::parse_reward_unit(a.reward_unit);
  a.o.realities = hexapod::expand_reality_list(a.realities);
  a.o.gap = bo::GapPrior{a.gap_stds, a.gap_weights};
  a.o.group_pooling = acquisition::parse_group_pooling(a.group_pooling);
  a.o.session_executable = this_executable();
  a.o.work_dir = std::filesystem::path(a.out) / "sessions";
  if (!a.quiet) {
    a.o.progress = stderr_progress_bar();
    a.o.prior_maps.progress = stderr_progress_bar();
  }
  a.o.gap_gaits = a.gap_gaits;
  const experiments::RealityGapResults results = experiments::run_reality_gap(a.o);
  experiments::write_reality_gap(results, a.o, a.out);
  std::printf("%s", experiments::format_reality_gap(results, a.o).c_str());
  std::printf("wrote %s/{trials.csv, gap.csv, summary.txt, setup.json} in %.0f s\n", a.out.c_str(), results.seconds);
  if (a.no_plots) return;
  const PythonRun run = run_python("plot_reality_gap.py", {a.out + "/trials.csv", a.out + "/reality_gap"});
  if (run.exit_code == 0)
    std::printf("wrote %s/reality_gap.png and .svg\n", a.out.c_str());
  else
    std::fprintf(stderr, "the figure needs python3 with matplotlib (python3-matplotlib): %s\n", run.command.c_str());
}

}  // namespace

void add_hexapod_reality_commands(CLI::App& hexapod) {
  auto c = std::make_shared<CheckArgs>();
  auto* check_cmd = hexapod.add_subcommand(
      "reality-check",
      "How far a reality (mlei hexapod run --reality) is from the map simulator: the gaits of a map, each run in\n"
      "both, compared by Spearman's rank correlation of their distances and by the distance lost.\n"
      "Example: mlei hexapod reality-check --map ite_nature2015_archive0.dat --ctrl 36 --gaits 500");
  check_cmd->add_option("--map", c->map, "The map whose gaits are run (any map file)")->required();
  check_cmd->add_option("--env", c->env, "Terrain")->capture_default_str();
  check_cmd->add_option("--damage", c->damage, "Damage (as mlei hexapod run)")->capture_default_str();
  check_cmd->add_option("--ctrl", c->ctrl, "Controller of the map's genomes: 36 or 54")->capture_default_str();
  check_cmd
      ->add_option("--reality", c->realities,
                   "The realities, each measured on the same gaits: a preset (default, simulator), random:SEED,\n"
                   "a JSON file of factors (as mlei hexapod run --reality), or a comma list of them, with\n"
                   "random:A..B for random:A to random:B; give it several times for more. Several print one\n"
                   "table, a row per reality")
      ->expected(1)
      ->take_all()  // each --reality one spec or list; all of them kept
      ->capture_default_str();
  check_cmd->add_option("--gaits", c->gap.gaits, "Elites drawn from the map (all when it has fewer)")
      ->check(at_least(2))
      ->capture_default_str();
  check_cmd->add_option("--seed", c->gap.seed, "Which elites")->capture_default_str();
  check_cmd->add_option("--threads", c->gap.threads, "Worker threads (0 = all cores)")->check(at_least(0));
  check_cmd->add_option("--out", c->out,
                        "Write each gait's distance in both to this CSV file (several realities: the columns\n"
                        "reality, cell, simulator, distance)");
  check_cmd->add_flag("--quiet", c->quiet, "No progress bar");
  check_cmd->callback([c] { check(*c); });

  auto g = std::make_shared<GapArgs>();
  auto* gap_cmd = hexapod.add_subcommand(
      "reality-gap",
      "The paper's experiment 3 in simulation: priors built in the map simulator (the damage maps of case E: the\n"
      "intact robot and each leg removed, on flat ground), trials in a reality that differs from it (--reality).\n"
      "Two robots: the rear left leg removed (a damage among the priors) and shortened (not among them); MLEI over\n"
      "all the replicate's maps against EI with one map of the intact robot (IT&E). Every replicate is a\n"
      "`mlei session` driven over pipes as a robot's program would drive it. Missing maps are built first (as\n"
      "mlei hexapod adapt --case E). Writes trials.csv, gap.csv, summary.txt, setup.json and the figure.");
  gap_cmd->add_option("--maps", g->o.maps, "Folder of the prior maps (built there when missing)")
      ->capture_default_str();
  gap_cmd->add_option("--maps-per-situation", g->o.prior_maps.maps_per_situation, "Maps per prior situation")
      ->check(at_least(1))
      ->capture_default_str();
  gap_cmd->add_option("--map-evaluations", g->o.prior_maps.evaluations, "MAP-Elites evaluations per map")
      ->capture_default_str();
  gap_cmd->add_option("--map-seed", g->o.prior_maps.seed, "Seed of the maps")->capture_default_str();
  add_map_emitter_flag(*gap_cmd, g->o.prior_maps);
  gap_cmd
      ->add_option("--reality", g->realities,
                   "The realities, comma-separated, each a preset (default, simulator), random:SEED (random:A..B\n"
                   "for several) or a JSON file of factors (as mlei hexapod run --reality): a table each, and\n"
                   "with several their replicates pooled")
      ->capture_default_str();
  gap_cmd->add_option("--replicates", g->o.replicates, "Replicates per robot and variant")
      ->check(at_least(1))
      ->capture_default_str();
  gap_cmd->add_option("--iterations", g->o.iterations, "Trials per replicate")
      ->check(at_least(1))
      ->capture_default_str();
  gap_cmd->add_option("--maps-per-replicate", g->o.maps_per_replicate, "Maps each replicate draws per prior situation")
      ->check(at_least(1))
      ->capture_default_str();
  gap_cmd->add_option("--test-iterations", g->o.test_iterations, "Trials after which MLEI is compared with EI")
      ->capture_default_str();
  gap_cmd->add_option("--gap-gaits", g->gap_gaits, "Gaits of an intact map on which the gap is measured")
      ->check(at_least(2))
      ->capture_default_str();
  gap_cmd
      ->add_option("--policy-spread", g->o.policy_spread_scale,
                   "MLEI: another map's gait in a cell counts with this x the within-cell spread of its\n"
                   "situation's maps (as mlei hexapod adapt; 0: as the map's own gait)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  gap_cmd
      ->add_option("--reward-unit", g->reward_unit,
                   "The models' unit: prior-spread (the maps' spread, as mlei hexapod adapt) or absolute (metres)")
      ->capture_default_str();
  std::string variants_help = "Variants, in order (mlei is compared with each other one):";
  for (const auto& v : experiments::reality_variants()) variants_help += "\n  " + v.name + ": " + v.description;
  gap_cmd->add_option("--variants", g->o.variants, variants_help)->delimiter(',')->capture_default_str();
  gap_cmd
      ->add_option("--gap-stds", g->gap_stds,
                   "The gap prior of mlei: the values of each situation's gap delta, integrated out, in the\n"
                   "models' unit (the maps' spread with --reward-unit prior-spread)")
      ->delimiter(',')
      ->capture_default_str();
  gap_cmd->add_option("--gap-weights", g->gap_weights, "Their prior probabilities (default: uniform)")
      ->delimiter(',');
  gap_cmd->add_option("--group-pooling", g->group_pooling,
                      "The MLEI variants: a situation's log-likelihood is the sum of its maps' (each an independent\n"
                      "witness) or their mean (one model; with simulated evidence its maps hold the same data)")
      ->capture_default_str();
  gap_cmd->add_option("--likelihood-weight", g->o.likelihood_weight,
                      "The MLEI variants maximise log EI + w x log-likelihood (1: the paper's EI x likelihood)")
      ->capture_default_str();
  gap_cmd->add_option("--prior-scale-std", g->o.prior_scaling.scale_std,
                      "The MLEI variants: integrate each map's scale a ~ N(1, s^2) out of its GP (0: off)")
      ->capture_default_str();
  gap_cmd->add_option("--prior-offset-std", g->o.prior_scaling.offset_std,
                      "The MLEI variants: integrate each map's offset b ~ N(0, s^2) out of its GP, in the models'\n"
                      "unit (0: off)")
      ->capture_default_str();
  gap_cmd->add_option("--seed", g->o.seed, "Seed of the runs")->capture_default_str();
  gap_cmd->add_option("--threads", g->o.threads, "Sessions run at once (0 = all cores)")->check(at_least(0));
  gap_cmd->add_option("--out", g->out, "Output folder")->capture_default_str();
  gap_cmd->add_flag("--no-plots", g->no_plots, "Do not draw the figure");
  gap_cmd->add_flag("--quiet", g->quiet, "No progress bars");
  gap_cmd->callback([g] { gap(*g); });
}

}  // namespace mlei::cli
