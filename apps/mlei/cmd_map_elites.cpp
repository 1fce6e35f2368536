// `mlei map-elites`: builds a behavior-performance map with MAP-Elites, on all cores of this
// machine or over MPI ranks, with checkpoints that survive a kill -9 and per-batch statistics.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "commands.hpp"
#include "map_elites_distributed.hpp"
#include "map_elites_task.hpp"
#include "mlei/core/error.hpp"
#include "mlei/core/interrupt.hpp"
#include "mlei/core/parallel.hpp"
#include "mlei/core/progress.hpp"
#include "mlei/core/random.hpp"
#include "mlei/io/map_file.hpp"
#include "mlei/qd/checkpoint.hpp"
#include "mlei/qd/cvt.hpp"
#include "mlei/qd/local_evaluation.hpp"
#include "mlei/qd/map_elites_options.hpp"
#include "mlei/qd/run.hpp"
#include "option_flags.hpp"

namespace mlei::cli {
namespace {

namespace fs = std::filesystem;

struct MapElitesArgs {
  MapElitesTaskArgs task;
  std::uint64_t evaluations = 100000;
  /// The algorithm's options (qd/map_elites_options.hpp): their flags come from the table.
  OptionFlags algorithm{qd::map_elites_option_table().describe(), [](experiments::Protocol) {
                          return qd::map_elites_option_table().to_json(qd::MapElitesOptions{});
                        }};
  std::uint64_t seed = 1;
  int threads = 0;
  std::string out, checkpoint, stats;
  std::uint64_t checkpoint_every = 10;
  bool resume = false;
  std::size_t cvt = 0;  ///< 0: the task's grid
  std::size_t cvt_samples = qd::CvtOptions{}.samples;
  bool mpi = false;
  std::size_t mpi_chunk = 0;
  bool quiet = false;
};

qd::CvtOptions cvt_options(const MapElitesArgs& a) {
  qd::CvtOptions o;
  o.samples = a.cvt_samples;
  o.threads = a.threads;
  return o;
}

void check_cvt_args(const MapElitesArgs& a) {
  if (a.cvt == 0) return;
  require(a.cvt_samples >= a.cvt, "--cvt-samples (" + std::to_string(a.cvt_samples) +
                                      ") must be at least the number of cells, --cvt (" + std::to_string(a.cvt) + ")");
  require(a.cvt_samples <= 1000000000, "--cvt-samples must be at most 1e9");
}

// --cvt K: the task description names the CVT, so that a resume with another K (or other samples)
// is refused as another task.
void describe_cvt(const MapElitesArgs& a, MapElitesTask& task) {
  if (a.cvt > 0) task.description += " cvt=" + std::to_string(a.cvt) + " cvt_samples=" + std::to_string(a.cvt_samples);
}

// --cvt K: the task's descriptor box cut into the Voronoi cells of K k-means centroids, from a
// stream of --seed of their own.
void use_cvt(const MapElitesArgs& a, MapElitesTask& task) {
  if (a.cvt == 0) return;
  const auto start = std::chrono::steady_clock::now();
  qd::CvtSummary summary;
  Matrix centroids = qd::cvt_centroids(a.cvt, task.grid.lower, task.grid.upper, cvt_options(a),
                                       derive_seed(a.seed, {stream_tag("cvt_map")}), &summary);
  task.grid = CellLayout::cvt(std::move(centroids), task.grid.lower, task.grid.upper);
  if (!a.quiet)
    std::fprintf(stderr, "CVT of %zu cells: k-means on %zu samples, %d iterations (%s) in %.2f s\n", a.cvt,
                 a.cvt_samples, summary.iterations, summary.converged ? "converged" : "iteration limit",
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

void check_paths(const MapElitesArgs& a) {
  if (!io::format_from_extension(a.out))
    throw InputError("--out " + a.out + ": unknown map format; use .bin (binary), .txt (text) or .dat (Sferes2)");
  if (a.resume && a.checkpoint.empty()) throw InputError("--resume needs --checkpoint FILE (the run to continue)");
  if (!a.checkpoint.empty()) qd::check_checkpoint_file(a.checkpoint, a.resume);
}

qd::MapElites start_or_resume(const MapElitesArgs& a, MapElitesTask& task, const qd::MapElitesOptions& options,
                              double& elapsed_before) {
  if (!a.resume) {
    use_cvt(a, task);
    return qd::MapElites(qd::GridArchive(task.grid, task.genome_size), options, a.seed);
  }
  qd::Checkpoint cp = qd::read_checkpoint(a.checkpoint);
  // The centroids again (the same for the seed), to check the checkpoint's; not for a checkpoint of
  // another task, which check_resumable refuses at once.
  if (cp.task == task.description) use_cvt(a, task);
  qd::check_resumable(cp, a.checkpoint, task.description, options, a.seed, task.grid, task.genome_size);
  qd::trim_stats_file(a.stats, cp.state.batches);
  elapsed_before = cp.elapsed_seconds;
  if (!a.quiet)
    std::fprintf(stderr, "resuming %s at batch %llu (%llu evaluations done, %zu cells filled)\n", a.checkpoint.c_str(),
                 static_cast<unsigned long long>(cp.state.batches),
                 static_cast<unsigned long long>(cp.state.counters.evaluations), cp.state.archive.size());
  return qd::MapElites(std::move(cp.state));
}

void print_summary(const qd::MapElites& me, const qd::RunSummary& s, const MapElitesArgs& a, double qd_offset,
                   int workers) {
  const qd::Counters& c = me.counters();
  const qd::GridArchive& archive = me.archive();
  std::printf("map-elites: %llu evaluations (%llu alive, %llu dead, %llu failed) in %llu batches\n",
              static_cast<unsigned long long>(c.evaluations), static_cast<unsigned long long>(c.alive),
              static_cast<unsigned long long>(c.dead), static_cast<unsigned long long>(c.failed),
              static_cast<unsigned long long>(me.batches()));
  std::printf("cells filled: %zu of %zu (coverage %.4f), QD-score %.6g (offset %g)\n", archive.size(), archive.cells(),
              archive.coverage(), archive.qd_score(qd_offset), qd_offset);
  if (const qd::Elite* best = archive.best()) std::printf("best reward: %.6g (cell %zu)\n", best->reward, best->cell);
  double rate = s.seconds > 0 ? static_cast<double>(s.evaluations_run) / s.seconds : 0;
  std::printf("this session: %llu evaluations in %.2f s (%.0f evaluations/s, %d %s)\n",
              static_cast<unsigned long long>(s.evaluations_run), s.seconds, rate, workers,
              a.mpi ? "MPI worker ranks" : "threads");
  for (const auto& [message, count] : c.failures)
    std::printf("failed %llu x: %s\n", static_cast<unsigned long long>(count), message.c_str());
  std::printf("map written to %s\n", a.out.c_str());
}

void run(const MapElitesArgs& a) {
  require(a.threads >= 0, "--threads must be 0 (all cores) or positive");
  require(a.evaluations >= 1, "--evaluations must be at least 1");
  require(a.checkpoint_every >= 1, "--checkpoint-every must be at least 1");
  check_cvt_args(a);
  MapElitesTask task = make_map_elites_task(a.task);
  qd::MapElitesOptions options = qd::configure_map_elites(a.algorithm.given(), task.qd_offset);
  describe_cvt(a, task);
  auto root = [&](const qd::BatchEvaluator& evaluate, int workers) {
    check_paths(a);
    double elapsed_before = 0;
    qd::MapElites me = start_or_resume(a, task, options, elapsed_before);
    qd::RunOptions ro;
    ro.evaluations = a.evaluations;
    ro.checkpoint = a.checkpoint;
    ro.checkpoint_every = a.checkpoint_every;
    ro.stats = a.stats;
    ro.qd_offset = task.qd_offset;
    ro.task = task.description;
    if (!a.quiet) ro.progress = stderr_progress_bar();
    // Over MPI the ranks get the signals too and stop on their own; graceful stops are local.
    std::optional<InterruptGuard> guard;
    if (!a.mpi) {
      guard.emplace();
      ro.stop_requested = interrupt_requested;
    }
    qd::RunSummary summary = qd::run_map_elites(me, evaluate, ro, elapsed_before);
    io::save_map(a.out, me.archive());
    print_summary(me, summary, a, task.qd_offset, workers);
    if (summary.interrupted)
      throw Interrupted("stopped after batch " + std::to_string(me.batches()) + " (" +
                        std::to_string(me.counters().evaluations) + " evaluations); the map so far is in " + a.out +
                        (a.checkpoint.empty() ? "" : "; continue with the same command and --resume"));
  };
  if (a.mpi) {
    run_over_mpi(task.evaluate, a.threads == 0 ? 1 : a.threads, a.mpi_chunk,
                 [&](const qd::BatchEvaluator& evaluate, int ranks) {
                   root(evaluate, ranks > 1 ? ranks - 1 : resolve_threads(a.threads));
                 });
    return;
  }
  root([&](const std::vector<Vector>& genomes) { return qd::evaluate_batch(genomes, task.evaluate, a.threads); },
       resolve_threads(a.threads));
}

}  // namespace

void add_map_elites_command(CLI::App& app) {
  auto args = std::make_shared<MapElitesArgs>();
  CLI::App* cmd = app.add_subcommand(
      "map-elites",
      "Build a behavior-performance map with MAP-Elites (the priors of the paper, section IV-B-3).\n"
      "Starts with --initial random genomes, then evaluates batches of --batch offspring, keeping in\n"
      "each cell of the descriptor grid the best genome found. The offspring come from --emitters:\n"
      "by default the paper's mutants of elites chosen uniformly; iso-line, cma-me and cma-mae are\n"
      "the modern operators (several may share a batch, as pyribs' scheduler does). With\n"
      "--cvt K the cells are the Voronoi cells of K centroids of the descriptor box (CVT-MAP-Elites).\n"
      "The run depends only on --seed and the options (not on --threads or MPI ranks).\n\n"
      "Examples:\n"
      "  mlei map-elites --task arm --evaluations 100000 --out arm.bin --stats arm.csv\n"
      "  mlei map-elites --task hexapod --env flat --damage none --evaluations 20000000 \\\n"
      "      --out flat.bin --checkpoint flat.ckpt --checkpoint-every 50    # kill it, then add --resume\n"
      "  mlei map-elites --task hexapod --cvt 10000 --evaluations 1000000 --out cvt.bin   # CVT-MAP-Elites\n"
      "  mlei map-elites --task arm --emitters cma-mae:15 --batch 540 --initial 0 --out arm.bin   # CMA-MAE\n"
      "  mpirun -np 64 --hostfile hosts mlei map-elites --mpi --task hexapod ... (docs/map-elites.md)");
  cmd->add_option("--task", args->task.task,
                  "What to illuminate: arm (planar arm repertoire), hexapod, or the QD benchmarks sphere and "
                  "rastrigin (linear projection, Fontaine et al. 2020: docs/qd-benchmarks.md)")
      ->capture_default_str();
  cmd->add_option("--evaluations", args->evaluations,
                  "Evaluation budget of the whole run (a resumed run may raise it to go on)")
      ->capture_default_str();
  args->algorithm.add(*cmd, {{"--batch", "batch"},
                             {"--initial", "initial",
                              "Random genomes of the first batch (0: the emitters start at "
                              "once: CMA emitters from their x0, the others from random "
                              "genomes while the archive is empty)"}});
  cmd->add_option("--seed", args->seed, "Seed of the run; the same seed gives the same map")->capture_default_str();
  cmd->add_option("--threads", args->threads,
                  "Threads evaluating on this machine (0 = all cores); with --mpi, threads per worker rank (0 = 1)")
      ->capture_default_str();
  cmd->add_option("--out", args->out, "Map file written at the end (.bin binary, .txt text, .dat Sferes2)")->required();
  cmd->add_option("--checkpoint", args->checkpoint,
                  "Checkpoint file, rewritten atomically every --checkpoint-every batches and at the end");
  cmd->add_option("--checkpoint-every", args->checkpoint_every, "Batches between checkpoints")
      ->check(at_least(1))
      ->capture_default_str();
  cmd->add_flag("--resume", args->resume,
                "Continue the run saved in --checkpoint (same task, options and seed); ends with the map an "
                "uninterrupted run would give");
  cmd->add_option("--stats", args->stats,
                  "Per-batch statistics CSV (evaluations, alive/dead/failed, cells filled, coverage, QD-score, "
                  "best reward, elapsed seconds, seconds spent evaluating)");
  args->algorithm.add(
      *cmd,
      {{"--emitters", "emitters", "", false, "mutation"},
       {"--archive-learning-rate", "archive_learning_rate", "", false, "0.01 with a cma-mae emitter, else 1 = none"},
       {"--threshold-min", "threshold_min", "", false, "the task's QD-score offset, a lower bound of its reward"},
       {"--mutation", "mutation"},
       {"--mutation-rate", "mutation_rate"},
       {"--grid-steps", "grid_steps"},
       {"--eta", "eta"}});
  cmd->add_option("--arm-dofs", args->task.arm_dofs, "Arm task: number of joints (links of 1 m)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--arm-bins", args->task.arm_bins, "Arm task: bins per axis of the end-effector grid")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cmd->add_option("--projection-dims", args->task.projection_dims,
                  "Sphere / rastrigin: dimension of the solution (genes mapped to [-10.24, 10.24])")
      ->capture_default_str();
  cmd->add_option("--projection-bins", args->task.projection_bins, "Sphere / rastrigin: bins per measure")
      ->capture_default_str();
  cmd->add_option("--env", args->task.env, "Hexapod task: flat, easy_stairs, medium_stairs or hard_stairs")
      ->capture_default_str();
  cmd->add_option("--damage", args->task.damage, "Hexapod task: none, or e.g. remove:1,shorten:3")
      ->capture_default_str();
  cmd->add_option("--ctrl", args->task.ctrl, "Hexapod task: controller with 54 or 36 parameters")
      ->capture_default_str();
  cmd->add_option("--descriptor", args->task.descriptor,
                  "Hexapod task: body-orientation (the paper's, 6 x 5 bins) or duty-cycle")
      ->capture_default_str();
  cmd->add_option("--cvt", args->cvt,
                  "Cells: 0 = the task's grid; K = the Voronoi cells of K centroids of the task's descriptor box "
                  "(CVT-MAP-Elites), by k-means on --cvt-samples uniform samples drawn from --seed (as pymap_elites "
                  "and pyribs' CVTArchive); --arm-bins is then unused")
      ->check(at_least(0))
      ->capture_default_str();
  cmd->add_option("--cvt-samples", args->cvt_samples,
                  "CVT: uniform samples of the descriptor box clustered by k-means (at least --cvt)")
      ->check(at_least(1))
      ->capture_default_str();
  cmd->add_flag("--mpi", args->mpi,
                "Distribute evaluations over MPI ranks (start with mpirun): rank 0 runs MAP-Elites, the others "
                "evaluate");
  cmd->add_option("--mpi-chunk", args->mpi_chunk, "Genomes per MPI message (0 = automatic)")->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "No progress bar");
  cmd->callback([args] { run(*args); });
}

}  // namespace mlei::cli
