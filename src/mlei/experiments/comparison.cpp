#include "mlei/experiments/comparison.hpp"

#include <algorithm>
#include <cstdio>

#include "mlei/core/csv.hpp"
#include "mlei/core/error.hpp"
#include "mlei/stats/statistics.hpp"

namespace mlei::experiments {

namespace {

// printf into a string; the formats are a report's TableLayout, so one buffer holds any line.
template <class... Args>
std::string printed(const char* format, Args... args) {
  char buf[256];
  std::snprintf(buf, sizeof buf, format, args...);
  return buf;
}

}  // namespace

std::vector<double> at_step(const std::vector<std::vector<double>>& replicates, int step) {
  std::vector<double> out;
  for (const std::vector<double>& curve : replicates) out.push_back(curve.at(static_cast<std::size_t>(step - 1)));
  return out;
}

Comparison compare_variants(const std::vector<std::string>& variants, const BestCurves& best,
                            const std::vector<int>& test_steps, const std::string& reference) {
  require(best.size() == variants.size(), "comparison: one set of curves per variant is needed");
  require(!best.empty() && !best.front().empty(), "comparison: no replicate to compare");
  const std::size_t steps = best.front().front().size();
  for (const auto& replicates : best)
    for (const std::vector<double>& curve : replicates)
      require(curve.size() == steps, "comparison: the replicates' curves differ in length");
  for (int s : test_steps)
    require(s >= 1 && static_cast<std::size_t>(s) <= steps,
            "comparison: test step " + std::to_string(s) + " is outside 1.." + std::to_string(steps));

  Comparison c;
  c.variants = variants;
  for (const auto& replicates : best) {
    std::vector<double> med, lo, hi;
    for (std::size_t s = 1; s <= steps; ++s) {
      const std::vector<double> v = at_step(replicates, static_cast<int>(s));
      med.push_back(stats::quantile(v, 0.5));
      lo.push_back(stats::quantile(v, 0.25));
      hi.push_back(stats::quantile(v, 0.75));
    }
    c.median.push_back(med);
    c.q25.push_back(lo);
    c.q75.push_back(hi);
  }
  const auto ref = std::find(variants.begin(), variants.end(), reference);
  if (ref == variants.end()) return c;
  const std::size_t r = static_cast<std::size_t>(ref - variants.begin());
  for (std::size_t v = 0; v < variants.size(); ++v) {
    if (v == r) continue;
    for (int s : test_steps) {
      const std::vector<double> x = at_step(best[r], s), y = at_step(best[v], s);
      const stats::MannWhitneyResult m = stats::mann_whitney_u(x, y);
      const double null_mean = static_cast<double>(x.size() * y.size()) / 2.0;
      c.tests.push_back({variants[v], s, m.u, m.p_value, m.u > null_mean});
    }
  }
  return c;
}

std::string quartile_cell(const Comparison& c, std::size_t variant, int step, const char* format) {
  const std::size_t i = static_cast<std::size_t>(step - 1);
  return printed(format, c.median.at(variant).at(i), c.q25[variant][i], c.q75[variant][i]);
}

std::vector<std::string> quartile_table(const Comparison& c, const std::vector<int>& steps, const std::string& corner,
                                        const TableLayout& layout, const VariantLabel& label) {
  std::vector<std::string> lines{printed(layout.label, corner.c_str())};
  for (int s : steps) lines[0] += printed(layout.heading, s);
  for (std::size_t v = 0; v < c.variants.size(); ++v) {
    std::string line = printed(layout.label, label(c.variants[v]).c_str());
    for (int s : steps) line += quartile_cell(c, v, s, layout.cell);
    lines.push_back(line);
  }
  return lines;
}

std::string format_tests(const Comparison& c, const TableLayout& layout, const VariantLabel& label,
                         const std::string& step, const std::string& larger, const std::string& smaller) {
  std::string out;
  for (const VariantTest& t : c.tests)
    out += "  vs " + printed(layout.label, label(t.baseline).c_str()) + " " + step +
           printed(" %2d: U = %6.1f, p = %-9.3g (MLEI ", t.step, t.u, t.p_value) +
           (t.reference_larger ? larger : smaller) + ")\n";
  return out;
}

nlohmann::json tests_json(const std::vector<VariantTest>& tests, const std::string& step) {
  nlohmann::json out = nlohmann::json::array();
  for (const VariantTest& t : tests)
    out.push_back({{"baseline", t.baseline},
                   {step, t.step},
                   {"u", t.u},
                   {"p_value", t.p_value},
                   {"mlei_higher", t.reference_larger}});
  return out;
}

void write_curves_csv(std::ostream& out, const Comparison& c, const std::string& step, const std::string& value) {
  CsvWriter csv(out, {"variant", step, "median_" + value, "q25_" + value, "q75_" + value});
  for (std::size_t v = 0; v < c.variants.size(); ++v)
    for (std::size_t s = 0; s < c.median[v].size(); ++s)
      csv.row({c.variants[v], std::to_string(s + 1), CsvWriter::number(c.median[v][s]), CsvWriter::number(c.q25[v][s]),
               CsvWriter::number(c.q75[v][s])});
}

}  // namespace mlei::experiments
