#include "mlei/experiments/arm_report.hpp"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mlei/bo/options_json.hpp"
#include "mlei/core/atomic_file.hpp"
#include "mlei/core/csv.hpp"
#include "mlei/core/error.hpp"
#include "mlei/experiments/arm_options.hpp"

namespace mlei::experiments {

namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// The summary's layout, as published: variants by description, 20 columns wide.
constexpr TableLayout kLayout{"%-20s", " %20d", " %6.3f (%5.3f-%5.3f)"};
std::string description(const std::string& variant) { return find_arm_variant(variant).description; }

void write_episodes(std::ostream& out, const ArmResults& res) {
  const int dofs = res.setup.arm.dofs();
  const std::size_t max_priors = res.setup.prior_targets.size() + 1;
  std::vector<std::string> header{"variant", "replicate", "episode",    "reward",      "distance", "best_distance",
                                  "random",  "prior",     "prior_name", "acquisition", "score",    "ask_seconds"};
  for (int j = 0; j < dofs; ++j) header.push_back("q" + std::to_string(j));
  header.insert(header.end(), {"end_x", "end_y"});
  for (std::size_t p = 0; p < max_priors; ++p) header.push_back("loglik_" + std::to_string(p));
  CsvWriter csv(out, header);
  for (const ArmRun& run : res.runs) {
    for (const bo::TraceEntry& e : run.trace) {
      Eigen::Vector2d end = res.setup.arm.forward(e.x);
      std::vector<std::string> row{run.variant,
                                   std::to_string(run.replicate),
                                   std::to_string(e.iteration),
                                   CsvWriter::number(e.reward),
                                   CsvWriter::number(-e.reward),
                                   CsvWriter::number(-e.best_reward),
                                   e.random ? "1" : "0",
                                   e.prior >= 0 ? std::to_string(e.prior) : "",
                                   e.prior >= 0 ? run.prior_names[static_cast<std::size_t>(e.prior)] : "",
                                   e.random ? "" : CsvWriter::number(e.acquisition),
                                   e.random ? "" : CsvWriter::number(e.score),
                                   CsvWriter::number(e.seconds)};
      for (int j = 0; j < dofs; ++j) row.push_back(CsvWriter::number(e.x[j]));
      row.push_back(CsvWriter::number(end.x()));
      row.push_back(CsvWriter::number(end.y()));
      for (std::size_t p = 0; p < max_priors; ++p)
        row.push_back(p < e.log_likelihoods.size() ? CsvWriter::number(e.log_likelihoods[p]) : "");
      csv.row(row);
    }
  }
}

nlohmann::json setup_json(const ArmResults& res, const ArmSummary& s) {
  nlohmann::json j;
  const ArmExperimentOptions& o = res.options;
  j["target"] = {res.setup.target.x(), res.setup.target.y()};
  j["links"] = res.setup.arm.dofs();
  j["targets_seed"] = res.setup.targets_seed;
  nlohmann::json priors = nlohmann::json::array();
  priors.push_back({{"name", "zero"}});
  for (std::size_t k = 0; k < res.setup.prior_targets.size(); ++k)
    priors.push_back({{"name", "target"},
                      {"target", {res.setup.prior_targets[k].x(), res.setup.prior_targets[k].y()}},
                      {"drawn", k >= 4}});
  j["priors"] = priors;
  j["options"] = arm_option_table().to_json(o);
  nlohmann::json variants = nlohmann::json::array();
  for (std::size_t v = 0; v < s.variants.size(); ++v)
    variants.push_back({{"name", s.variants[v]},
                        {"description", description(s.variants[v])},
                        {"episodes_to_reach", s.episodes_to_reach[v]},
                        {"fraction_reached", s.fraction_reached[v]}});
  j["variants"] = variants;
  j["tests"] = tests_json(s.tests, "episode");
  j["seconds"] = res.seconds;
  return j;
}

// The best configuration of MLEI's median replicate (by final best distance), for Fig. 3a.
void write_solution(std::ostream& out, const ArmResults& res) {
  std::vector<const ArmRun*> mlei;
  for (const ArmRun& r : res.runs)
    if (r.variant == "mlei") mlei.push_back(&r);
  if (mlei.empty())
    for (const ArmRun& r : res.runs) mlei.push_back(&r);
  std::sort(mlei.begin(), mlei.end(),
            [](const ArmRun* a, const ArmRun* b) { return a->trace.back().best_reward > b->trace.back().best_reward; });
  const ArmRun* chosen = mlei[mlei.size() / 2];
  const bo::TraceEntry* best = &chosen->trace.front();
  for (const bo::TraceEntry& e : chosen->trace)
    if (e.reward > best->reward) best = &e;
  Eigen::Matrix2Xd pts = res.setup.arm.joint_positions(best->x);
  CsvWriter csv(out, {"variant", "replicate", "episode", "joint", "x", "y"});
  for (Eigen::Index j = 0; j < pts.cols(); ++j)
    csv.row({chosen->variant, std::to_string(chosen->replicate), std::to_string(best->iteration), std::to_string(j),
             CsvWriter::number(pts(0, j)), CsvWriter::number(pts(1, j))});
}

}  // namespace

ArmSummary summarize(const ArmResults& res) {
  const BestCurves best = res.best_distances();
  ArmSummary s;
  static_cast<Comparison&>(s) = compare_variants(res.options.variants, best, res.options.effective_test_episodes());
  const int E = res.options.episodes();
  for (std::size_t v = 0; v < s.variants.size(); ++v) {
    const auto first =
        std::find_if(s.median[v].begin(), s.median[v].end(), [&](double d) { return d < res.options.reach_threshold; });
    s.episodes_to_reach.push_back(first == s.median[v].end() ? -1 : static_cast<int>(first - s.median[v].begin()) + 1);
    const std::vector<double> last = at_step(best[v], E);
    const auto reached =
        std::count_if(last.begin(), last.end(), [&](double d) { return d < res.options.reach_threshold; });
    s.fraction_reached.push_back(static_cast<double>(reached) / static_cast<double>(last.size()));
  }
  return s;
}

std::string format_summary(const ArmResults& res, const ArmSummary& s) {
  std::ostringstream out;
  const int E = res.options.episodes();
  std::vector<int> shown;
  for (int e : {1, res.options.initial_samples, 5, 8, 10, 15, E})
    if (e >= 1 && e <= E && std::find(shown.begin(), shown.end(), e) == shown.end()) shown.push_back(e);
  std::sort(shown.begin(), shown.end());
  out << "Best distance to the target [m], median (first - third quartile) over " << res.options.replicates
      << " replicates\n";
  const std::vector<std::string> table = quartile_table(s, shown, "variant \\ episode", kLayout, description);
  out << table[0] << "   reach " << fmt("%.2f", res.options.reach_threshold) << " m\n";
  for (std::size_t v = 0; v < s.variants.size(); ++v) {
    out << table[v + 1];
    if (s.episodes_to_reach[v] > 0)
      out << "   episode " << s.episodes_to_reach[v];
    else
      out << "   > " << E;
    out << " (" << fmt("%.0f", 100 * s.fraction_reached[v]) << " % of replicates by episode " << E << ")\n";
  }
  if (!s.tests.empty())
    out << "\nTwo-sided Mann-Whitney U, MLEI against each baseline (best distance):\n"
        << format_tests(s, kLayout, description, "episode", "farther", "closer or equal");
  out << "\n" << fmt("%.1f", res.seconds) << " s for " << res.runs.size() << " runs\n";
  return out.str();
}

void write_arm_results(const ArmResults& res, const ArmSummary& s, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  write_file_atomically(dir / "episodes.csv", [&](std::ostream& o) { write_episodes(o, res); });
  write_file_atomically(dir / "summary.csv",
                        [&](std::ostream& o) { write_curves_csv(o, s, "episode", "best_distance"); });
  write_file_atomically(dir / "summary.txt", format_summary(res, s));
  write_file_atomically(dir / "setup.json", setup_json(res, s).dump(2) + "\n");
  write_file_atomically(dir / "solution.csv", [&](std::ostream& o) { write_solution(o, res); });
}

}  // namespace mlei::experiments
