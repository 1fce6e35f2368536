#pragma once
// The skeleton every experiment shares: a table of variants, and every (variant, replicate) pair
// run on all threads, each run one BO on one thread whose seed depends on its replicate alone, so
// the variants of a replicate draw the same random numbers (common random numbers: the
// comparison is paired by design) and the results do not depend on the thread count.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "mlei/bo/optimizer.hpp"
#include "mlei/core/error.hpp"
#include "mlei/core/parallel.hpp"
#include "mlei/core/progress.hpp"

namespace mlei::experiments {

template <class Run>
struct ReplicateRuns {
  std::vector<Run> runs;  ///< variant-major, then replicate
  double seconds = 0;     ///< wall time of all of them
};

/// Calls run_one(variant, replicate, progress) -> Run for every pair on up to `threads` threads
/// (0 = all cores). Each run reports `steps` units of progress. Every run must depend only on its
/// own (variant, replicate), so the results do not depend on the thread count.
template <class Run, class RunOne>
ReplicateRuns<Run> run_replicates(const std::string& label, std::size_t variants, int replicates, int steps,
                                  int threads, const ProgressSink& sink, RunOne run_one) {
  const auto start = std::chrono::steady_clock::now();
  const std::size_t R = static_cast<std::size_t>(replicates);
  ReplicateRuns<Run> out;
  out.runs.resize(variants * R);
  Progress progress(label, out.runs.size() * static_cast<std::size_t>(steps), sink);
  parallel_for(out.runs.size(), threads,
               [&](std::size_t job) { out.runs[job] = run_one(job / R, static_cast<int>(job % R), progress); });
  progress.finish();
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

/// The BO settings of one run: `base` with the variant's prior selection (the first prior where
/// it is fixed), one thread (the runs are what runs in parallel) and the run's seed (derived from
/// its replicate only, see above).
bo::Options run_bo_options(bo::Options base, const std::string& selection, std::uint64_t seed);

/// The entry called `name` of a table of variants (anything with a `name`); throws InputError
/// "<what>: unknown variant '<name>' (known: ...)".
template <class Variant>
const Variant& find_variant(const std::vector<Variant>& table, const std::string& name, const std::string& what) {
  std::string known;
  for (const Variant& v : table) {
    if (v.name == name) return v;
    known += (known.empty() ? "" : ", ") + v.name;
  }
  throw InputError(what + ": unknown variant '" + name + "' (known: " + known + ")");
}

}  // namespace mlei::experiments
