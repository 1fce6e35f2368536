#pragma once
// Statistics and result files of a hexapod adaptation experiment.
//
// Files written in the output folder (all atomically):
//   trials.csv    one row per (variant, replicate, trial): the map and cell whose gait ran, the
//                 map's prediction, the distance walked, the best so far, the chosen map's
//                 log-likelihood, the cells and (map, cell) pairs searched, whether the gait was
//                 a repeat, and the wall time of the BO step
//   summary.csv   per variant and trial: median, first and third quartiles of the best distance
//   summary.txt   the table printed at the end (medians and quartiles, p-values, MLEI's choices,
//                 map coverage, what each variant searched)
//   setup.json    the case, its target and prior situations, the options
//   fig4_<case>.{png,svg}   drawn by python/plot_hexapod.py (box plots at each test iteration)
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "mlei/experiments/comparison.hpp"
#include "mlei/experiments/hexapod_adaptation.hpp"

namespace mlei::experiments {

/// The variants' best distances (Comparison, over trials; MLEI is the reference), and MLEI's
/// choices.
struct AdaptationSummary : Comparison {
  /// How often MLEI ran a gait from each prior situation, over all its trials.
  std::map<std::string, int> mlei_choices;
};

AdaptationSummary summarize(const AdaptationResults& results);
std::string format_summary(const AdaptationResults& results, const AdaptationSummary& summary);
/// Writes every file above except the figure.
void write_adaptation_results(const AdaptationResults& results, const AdaptationSummary& summary,
                              const std::filesystem::path& dir);

}  // namespace mlei::experiments
