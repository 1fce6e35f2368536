#include "mlei/qd/run.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "mlei/core/atomic_file.hpp"
#include "mlei/core/csv.hpp"
#include "mlei/core/error.hpp"
#include "mlei/core/progress.hpp"
#include "mlei/qd/checkpoint.hpp"

namespace mlei::qd {
namespace {

using Clock = std::chrono::steady_clock;

BatchStats make_stats(const MapElites& me, const BatchSummary& batch, double qd_offset, double elapsed,
                      double evaluating) {
  BatchStats s;
  s.batch = batch;
  s.evaluations = me.counters().evaluations;
  s.cells_filled = me.archive().size();
  s.coverage = me.archive().coverage();
  s.qd_score = me.archive().qd_score(qd_offset);
  const Elite* best = me.archive().best();
  s.best_reward = best ? best->reward : std::numeric_limits<double>::quiet_NaN();
  s.elapsed_seconds = elapsed;
  s.evaluation_seconds = evaluating;
  return s;
}

std::string join(const std::vector<std::string>& fields) {
  std::string line;
  for (const std::string& f : fields) line += (line.empty() ? "" : ",") + f;  // numbers only: no quoting needed
  return line + "\n";
}

// Appends rows and flushes each, so a kill loses at most the row being written.
class StatsLog {
 public:
  StatsLog(const std::filesystem::path& path, bool fresh) {
    if (path.empty()) return;
    namespace fs = std::filesystem;
    bool write_header = fresh || !fs::exists(path) || fs::file_size(path) == 0;
    if (write_header) write_file_atomically(path, join(stats_header()));
    out_.open(path, std::ios::app);
    if (!out_) throw Error("cannot write statistics file " + path.string());
  }
  void add(const BatchStats& s) {
    if (!out_.is_open()) return;
    out_ << join(stats_row(s));
    out_.flush();
    if (!out_) throw Error("cannot write the statistics file (disk full?)");
  }

 private:
  std::ofstream out_;
};

}  // namespace

std::vector<std::string> stats_header() {
  return {"batch",    "evaluations", "alive",    "dead",     "failed",      "added",
          "improved", "cells_filled", "coverage", "qd_score", "best_reward", "elapsed_s", "evaluation_s"};
}

std::vector<std::string> stats_row(const BatchStats& s) {
  auto n = [](auto v) { return std::to_string(v); };
  return {n(s.batch.batch),  n(s.evaluations),  n(s.batch.alive),
          n(s.batch.dead),   n(s.batch.failed), n(s.batch.added),
          n(s.batch.improved), n(s.cells_filled), CsvWriter::number(s.coverage),
          CsvWriter::number(s.qd_score), CsvWriter::number(s.best_reward),
          CsvWriter::number(s.elapsed_seconds), CsvWriter::number(s.evaluation_seconds)};
}

void trim_stats_file(const std::filesystem::path& path, std::uint64_t batches) {
  if (path.empty() || !std::filesystem::exists(path)) return;
  std::ifstream in(path);
  if (!in) throw Error("cannot read statistics file " + path.string());
  std::string line, kept;
  bool header = true;
  while (std::getline(in, line)) {
    if (in.eof()) break;  // no newline: a row cut by a kill
    if (header) {
      header = false;
      kept += line + "\n";
      continue;
    }
    std::istringstream fields(line);
    std::uint64_t batch = 0;
    if (fields >> batch && batch < batches) kept += line + "\n";
  }
  write_file_atomically(path, kept);
}

RunSummary run_map_elites(MapElites& me, const BatchEvaluator& evaluate, const RunOptions& options,
                          double elapsed_before) {
  require(options.checkpoint_every >= 1, "MAP-Elites run: RunOptions::checkpoint_every must be at least 1");
  require(std::isfinite(options.qd_offset), "QD-score offset must be finite");
  const Clock::time_point start = Clock::now();
  auto elapsed = [&] { return elapsed_before + std::chrono::duration<double>(Clock::now() - start).count(); };
  StatsLog log(options.stats, me.batches() == 0);
  std::uint64_t done_before = me.counters().evaluations;
  std::uint64_t todo = options.evaluations > done_before ? options.evaluations - done_before : 0;
  Progress bar("MAP-Elites", todo, options.progress);

  auto save = [&] {
    if (options.checkpoint.empty()) return;
    write_checkpoint(options.checkpoint, Checkpoint{me.state(), options.task, options.evaluations, elapsed()});
  };

  RunSummary summary;
  double evaluating = 0;
  while (me.counters().evaluations < options.evaluations) {
    const std::vector<Vector>& genomes = me.ask(options.evaluations - me.counters().evaluations);
    const Clock::time_point evaluation_start = Clock::now();
    std::vector<EvaluationResult> results = evaluate(genomes);
    evaluating += std::chrono::duration<double>(Clock::now() - evaluation_start).count();
    BatchSummary batch = me.tell(results);
    ++summary.batches_run;
    summary.evaluations_run += batch.size;
    log.add(make_stats(me, batch, options.qd_offset, elapsed(), evaluating));
    bar.advance(batch.size);
    bool last = me.counters().evaluations >= options.evaluations;
    if (!last && options.stop_requested && options.stop_requested()) {
      save();
      summary.interrupted = true;
      break;
    }
    if (last || me.batches() % options.checkpoint_every == 0) save();
  }
  if (summary.batches_run == 0) save();
  bar.finish();
  summary.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  summary.counters = me.counters();
  return summary;
}

}  // namespace mlei::qd
