#pragma once
// The comparison of the variants' best-so-far curves every experiment reports: quartiles over the
// replicates, a two-sided Mann-Whitney U test of one reference variant, MLEI, against each other
// variant, and the table, test lines, CSV and JSON the reports write them as.
#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "mlei/core/error.hpp"

namespace mlei::experiments {

/// best[v][r][s]: the best value of replicate r of variant v after step s + 1 (episode, trial).
using BestCurves = std::vector<std::vector<std::vector<double>>>;

/// The curves of runs in run_replicates' order (variant-major, then replicate): best[v][r] is
/// curve(runs[v * replicates + r]). Throws InputError when there is not one run per pair.
template <class Run, class Curve>
BestCurves best_curves(const std::vector<Run>& runs, std::size_t variants, int replicates, Curve curve) {
  const std::size_t R = static_cast<std::size_t>(replicates);
  require(runs.size() == variants * R, "comparison: the runs are not one per (variant, replicate)");
  BestCurves best(variants);
  for (std::size_t job = 0; job < runs.size(); ++job) best[job / R].push_back(curve(runs[job]));
  return best;
}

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

/// How a report prints a comparison, as printf formats: of a variant's label (a string), of a
/// step's column heading (an int) and of a cell (median, first and third quartiles). Each report
/// keeps the layout its summary.txt was published with.
struct TableLayout {
  const char* label;    ///< e.g. "%-20s"
  const char* heading;  ///< e.g. " %20d"
  const char* cell;     ///< e.g. " %6.3f (%5.3f-%5.3f)"
};

/// What a report calls a variant in its tables.
using VariantLabel = std::function<std::string(const std::string& variant)>;

/// The cell of the variant at index `variant` after `step` (1-based) steps.
std::string quartile_cell(const Comparison& comparison, std::size_t variant, int step, const char* format);

/// The table of the medians and quartiles at `steps`: a heading line (`corner`, then each
/// step's heading), then a line per variant (its label, then its cells). Without line ends, so
/// that a report may add columns.
std::vector<std::string> quartile_table(const Comparison& comparison, const std::vector<int>& steps,
                                        const std::string& corner, const TableLayout& layout,
                                        const VariantLabel& label);

/// The tests, a line each: "  vs <label> <step> <s>: U = <u>, p = <p> (MLEI <larger | smaller>)",
/// `larger` where the reference's values are the larger.
std::string format_tests(const Comparison& comparison, const TableLayout& layout, const VariantLabel& label,
                         const std::string& step, const std::string& larger, const std::string& smaller);

/// The tests for a setup.json: baseline, <step>, u, p_value, mlei_higher (the reference's values
/// the larger).
nlohmann::json tests_json(const std::vector<VariantTest>& tests, const std::string& step);

/// One CSV row per variant and step: variant, <step>, median_<value>, q25_<value>, q75_<value>.
void write_curves_csv(std::ostream& out, const Comparison& comparison, const std::string& step,
                      const std::string& value);

}  // namespace mlei::experiments
