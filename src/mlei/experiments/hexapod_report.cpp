#include "mlei/experiments/hexapod_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mlei/bo/options_json.hpp"
#include "mlei/core/atomic_file.hpp"
#include "mlei/core/csv.hpp"
#include "mlei/core/error.hpp"
#include "mlei/experiments/adaptation_options.hpp"
#include "mlei/stats/statistics.hpp"

namespace mlei::experiments {
namespace {

// The summary's layout, as published: variants by name, 10 columns wide.
constexpr TableLayout kLayout{"%-10s", "  trial %-16d", "  %.3f (%.3f-%.3f)    "};
std::string variant_name(const std::string& variant) { return variant; }

void write_trials_csv(std::ostream& out, const AdaptationResults& res) {
  CsvWriter csv(out,
                {"variant", "replicate", "trial", "situation", "map", "cell", "predicted_by", "predicted", "distance",
                 "best_distance", "log_likelihood", "gap", "candidates", "pairs", "repeat", "ask_seconds"});
  for (const AdaptationRun& r : res.runs)
    for (std::size_t t = 0; t < r.trials.size(); ++t) {
      const AdaptationTrial& e = r.trials[t];
      csv.row({r.variant, std::to_string(r.replicate), std::to_string(t + 1), e.situation, std::to_string(e.map),
               std::to_string(e.cell), e.predicted_by, CsvWriter::number(e.predicted), CsvWriter::number(e.reward),
               CsvWriter::number(e.best), CsvWriter::number(e.log_likelihood),
               std::isnan(e.gap) ? "" : CsvWriter::number(e.gap), std::to_string(r.candidates), std::to_string(r.pairs),
               e.repeat ? "1" : "0", CsvWriter::number(e.seconds)});
    }
}

nlohmann::json setup_json(const AdaptationResults& res, const AdaptationSummary& s) {
  const AdaptationOptions& o = res.options;
  const AdaptationCase& c = o.adaptation_case;
  nlohmann::json priors = nlohmann::json::array();
  for (const Situation& p : c.priors) priors.push_back(p.name());
  return {{"case", c.id},
          {"description", c.description},
          {"target", c.target.name()},
          {"prior_situations", priors},
          {"options", adaptation_option_table().to_json(o)},
          {"tests", tests_json(s.tests, "iteration")},
          {"map_cells", res.map_cells},
          {"seconds", res.seconds}};
}

}  // namespace

AdaptationSummary summarize(const AdaptationResults& res) {
  const BestCurves best =
      best_curves(res.runs, res.options.variants.size(), res.options.replicates, [](const AdaptationRun& r) {
        std::vector<double> curve;
        for (const AdaptationTrial& t : r.trials) curve.push_back(t.best);
        return curve;
      });
  AdaptationSummary s;
  static_cast<Comparison&>(s) = compare_variants(res.options.variants, best, res.options.test_iterations);
  for (const AdaptationRun& r : res.runs)
    if (r.variant == "mlei")
      for (const AdaptationTrial& e : r.trials) ++s.mlei_choices[e.situation];
  return s;
}

std::string format_summary(const AdaptationResults& res, const AdaptationSummary& s) {
  const AdaptationOptions& o = res.options;
  std::ostringstream out;
  char line[256];
  out << "case " << o.adaptation_case.id << ": " << o.adaptation_case.description << "\n";
  out << "best distance walked in 10 s (m), median (quartiles) over " << o.replicates << " replicates\n";
  for (const std::string& row : quartile_table(s, o.test_iterations, "variant", kLayout, variant_name))
    out << row << "\n";
  if (!s.tests.empty()) {
    out << "MLEI against each baseline (two-sided Mann-Whitney U on the best distances):\n"
        << format_tests(s, kLayout, variant_name, "trial", "higher", "lower or equal");
    out << "MLEI's trials by prior situation:";
    for (const auto& [situation, n] : s.mlei_choices) out << " " << situation << " " << n;
    out << "\n";
  }
  out << "cells filled per map (mean):";
  for (const auto& [situation, cells] : res.map_cells) {
    std::snprintf(line, sizeof line, " %s %.0f", situation.c_str(), cells);
    out << line;
  }
  out << "\nsearched per replicate (median cells / (map, cell) pairs), repeated gaits:";
  for (const std::string& v : s.variants) {
    std::vector<double> cells, pairs;
    int repeats = 0;
    for (const AdaptationRun& r : res.runs) {
      if (r.variant != v) continue;
      cells.push_back(static_cast<double>(r.candidates));
      pairs.push_back(static_cast<double>(r.pairs));
      for (const AdaptationTrial& t : r.trials) repeats += t.repeat;
    }
    std::snprintf(line, sizeof line, " %s %.0f/%.0f, %d;", v.c_str(), stats::quantile(cells, 0.5),
                  stats::quantile(pairs, 0.5), repeats);
    out << line;
  }
  out << "\n";
  std::snprintf(line, sizeof line, "%.1f s for %zu runs\n", res.seconds, res.runs.size());
  out << line;
  return out.str();
}

void write_adaptation_results(const AdaptationResults& res, const AdaptationSummary& s,
                              const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  write_file_atomically(dir / "trials.csv", [&](std::ostream& out) { write_trials_csv(out, res); });
  write_file_atomically(dir / "summary.csv",
                        [&](std::ostream& out) { write_curves_csv(out, s, "trial", "best_distance"); });
  write_file_atomically(dir / "summary.txt", format_summary(res, s));
  write_file_atomically(dir / "setup.json", setup_json(res, s).dump(2) + "\n");
}

}  // namespace mlei::experiments
