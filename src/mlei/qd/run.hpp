#pragma once
// The MAP-Elites driver: ask -> evaluate -> tell until an evaluation budget is spent, with
// per-batch statistics, periodic checkpoints and a progress bar. How a batch is evaluated (on
// this machine's cores, over MPI ranks) is the caller's choice.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "mlei/core/progress.hpp"
#include "mlei/qd/map_elites.hpp"

namespace mlei::qd {

/// Evaluates a whole batch and returns one result per genome, in the same order.
using BatchEvaluator = std::function<std::vector<EvaluationResult>(const std::vector<Vector>& genomes)>;

struct RunOptions {
  /// Stop once this many evaluations were made (counting those before a resume). The last
  /// batch is cut short to stay within the budget.
  std::uint64_t evaluations = 100000;
  /// Checkpoint file; empty: no checkpoints.
  std::filesystem::path checkpoint;
  /// Write a checkpoint every this many batches (and always after the last one).
  std::uint64_t checkpoint_every = 10;
  /// Per-batch statistics CSV; empty: none. A resumed run drops the rows after its checkpoint
  /// and appends to the file.
  std::filesystem::path stats;
  /// QD-score offset: a lower bound of the task's reward, so every elite adds a positive term.
  double qd_offset = 0;
  /// Stored in the checkpoint; a resume for another task is refused.
  std::string task;
  /// Where the run reports its evaluations, labelled "MAP-Elites" (none by default).
  ProgressSink progress;
  /// Polled after every batch: true stops the run there (after a checkpoint), e.g.
  /// mlei::interrupt_requested on SIGINT / SIGTERM. Empty: never.
  std::function<bool()> stop_requested;
};

struct RunSummary {
  std::uint64_t batches_run = 0;  ///< in this session
  std::uint64_t evaluations_run = 0;
  double seconds = 0;  ///< wall-clock time of this session
  bool interrupted = false;  ///< stopped by stop_requested before the budget was spent
  Counters counters;   ///< over the whole run
};

/// One row of the statistics CSV.
struct BatchStats {
  BatchSummary batch;
  std::uint64_t evaluations = 0;  ///< over the whole run, this batch included
  std::size_t cells_filled = 0;
  double coverage = 0;
  double qd_score = 0;
  double best_reward = 0;  ///< NaN while the archive is empty
  double elapsed_seconds = 0;
  /// Wall-clock seconds spent in the evaluator in this session (elapsed minus this is what the
  /// algorithm itself cost: asking, inserting, the emitters' updates, the statistics).
  double evaluation_seconds = 0;
};

/// The CSV header of the statistics file.
std::vector<std::string> stats_header();
std::vector<std::string> stats_row(const BatchStats& stats);

/// Runs `me` until `options.evaluations` evaluations are done. `elapsed_before` is the time
/// already spent on the run (from a checkpoint) so that elapsed times continue.
RunSummary run_map_elites(MapElites& me, const BatchEvaluator& evaluate, const RunOptions& options,
                          double elapsed_before = 0);

/// Keeps the header and the rows of batches < `batches` of a statistics file (atomically), so a
/// resumed run appends after its checkpoint. Rows cut by a kill are dropped. No file: nothing.
void trim_stats_file(const std::filesystem::path& path, std::uint64_t batches);

}  // namespace mlei::qd
