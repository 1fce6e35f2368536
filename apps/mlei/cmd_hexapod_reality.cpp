// `mlei hexapod reality-check` (how far a reality is from the map simulator, on a map's gaits) and
// `mlei hexapod reality-gap` (the paper's experiment 3 through `mlei session`; experiments/reality_gap.hpp).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "figures.hpp"
#include "mlei/core/atomic_file.hpp"
#include "mlei/core/csv.hpp"
#include "mlei/core/error.hpp"
#include "mlei/experiments/reality_gap_options.hpp"
#include "mlei/io/map_file.hpp"
#include "mlei/tasks/hexapod/reality.hpp"
#include "option_flags.hpp"
#include "session_process.hpp"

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
  std::printf(
      "%zu gaits of %s (%s, %s, %s controller) in %zu realities, %.1f s; median distance in the simulator "
      "%.3f m\n",
      gaps[0].simulator.size(), a.map.c_str(), a.env.c_str(), a.damage.c_str(), a.ctrl.c_str(), specs.size(), seconds,
      gaps[0].median_simulator);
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
  std::string maps = "results/hexapod_maps";
  std::string out = "results/hexapod_reality_gap";
  std::string config;
  OptionFlags flags{experiments::reality_gap_option_table().describe(), [](experiments::Protocol) {
                      return experiments::reality_gap_option_table().to_json(experiments::RealityGapOptions{});
                    }};
  bool no_plots = false, quiet = false, in_process = false;
};

void gap(const GapArgs& a) {
  const nlohmann::json config = a.flags.configuration(a.config, experiments::reality_gap_option_table().keys(), {});
  experiments::RealityGapOptions o = experiments::configure_reality_gap(config);
  o.maps = a.maps;
  if (!a.in_process) o.open_session = session_process_opener(this_executable());
  o.work_dir = std::filesystem::path(a.out) / "sessions";
  if (!a.quiet) {
    o.progress = stderr_progress_bar();
    o.prior_maps.progress = stderr_progress_bar();
  }
  const experiments::RealityGapResults results = experiments::run_reality_gap(o);
  experiments::write_reality_gap(results, o, a.out);
  std::printf("%s", experiments::format_reality_gap(results, o).c_str());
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
  gap_cmd->add_option("--maps", g->maps, "Folder of the prior maps (built there when missing)")->capture_default_str();
  const std::string variants_text =
      variants_help("Variants, in order (mlei is compared with each other one):", experiments::reality_variants(), 13);
  g->flags.add(*gap_cmd, {
                             {"--maps-per-situation", "maps.maps_per_situation", "Maps per prior situation"},
                             {"--map-evaluations", "maps.evaluations"},
                             {"--map-seed", "maps.seed"},
                             {"--map-emitters", "maps.emitters",
                              "Emitters of the prior maps' MAP-Elites, sharing its batches of 200 (as mlei "
                              "map-elites --emitters; the paper's: mutation). A maps folder holds maps of one "
                              "setting: give each its own --maps",
                              false, "mutation"},
                             {"--reality", "realities"},
                             {"--replicates", "replicates"},
                             {"--iterations", "iterations"},
                             {"--maps-per-replicate", "maps_per_replicate"},
                             {"--test-iterations", "test_iterations"},
                             {"--gap-gaits", "gap_gaits"},
                             {"--policy-spread", "policy_spread_scale"},
                             {"--reward-unit", "reward_unit"},
                             {"--variants", "variants", variants_text},
                             {"--gap-stds", "gap_stds"},
                             {"--gap-weights", "gap_weights"},
                             {"--gap-shrinkage", "gap_shrinkage"},
                             {"--group-pooling", "group_pooling"},
                             {"--likelihood-weight", "likelihood_weight"},
                             {"--prior-scale-std", "prior_scale_std"},
                             {"--prior-offset-std", "prior_offset_std"},
                             {"--signal-std", "signal_std"},
                             {"--seed", "seed"},
                             {"--threads", "threads"},
                         });
  add_config_flag(*gap_cmd, g->config, "the flags above, as their keys in setup.json", false);
  gap_cmd->add_option("--out", g->out, "Output folder")->capture_default_str();
  gap_cmd->add_flag("--in-process", g->in_process,
                    "Run each replicate's session in this process instead of a `mlei session` process driven over "
                    "pipes (the same trials, without the processes)");
  gap_cmd->add_flag("--no-plots", g->no_plots, "Do not draw the figure");
  gap_cmd->add_flag("--quiet", g->quiet, "No progress bars");
  gap_cmd->callback([g] { gap(*g); });
}

}  // namespace mlei::cli
