#pragma once
// What the arm and hexapod experiments share: every (variant, replicate) pair run on all threads,
// and the comparison of the variants' best-so-far curves (quartiles over the replicates, and a
// two-sided Mann-Whitney U test of one reference variant, MLEI, against each other variant).
#include <chrono>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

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

/// best[v][r][s]: the best value of replicate r of variant v after step s + 1 (episode, trial).
using BestCurves = std::vector<std::vector<std::vector<double>>>;

/// The values of every replicate of one variant after `step` steps.
std::vector<double> at_step(const std::vector<std::vector<double>>& replicates, int step);

struct VariantTest {
  std::string baseline;
  int step = 0;  ///< 1-based
  double u = 0, p_value = 1;
  /// U above its null mean: the reference's values tend to be the larger (p alone has no sign).
  bool reference_larger = false;
};

struct Comparison {
  std::vector<std::string> variants;
  /// [variant][step - 1], over the replicates.
  std::vector<std::vector<double>> median, q25, q75;
  /// The reference against each other variant (baseline-major, then test step); empty when the
  /// reference was not run.
  std::vector<VariantTest> tests;
};

/// Throws InputError when `best` does not have one curve set per variant, the replicates'
/// curves differ in length, or a test step is outside them.
Comparison compare_variants(const std::vector<std::string>& variants, const BestCurves& best,
                            const std::vector<int>& test_steps, const std::string& reference = "mlei");

/// The tests for a setup.json: baseline, <step>, u, p_value, mlei_higher (the reference's values
/// the larger).
nlohmann::json tests_json(const std::vector<VariantTest>& tests, const std::string& step);

/// One CSV row per variant and step: variant, <step>, median_<value>, q25_<value>, q75_<value>.
void write_curves_csv(std::ostream& out, const Comparison& comparison, const std::string& step,
                      const std::string& value);

}  // namespace mlei::experiments
