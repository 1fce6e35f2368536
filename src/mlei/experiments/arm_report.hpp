#pragma once
// Statistics, result files and figures of the arm experiment.
//
// Files written in the output folder (all atomically):
//   episodes.csv  one row per (variant, replicate, episode): the point, its reward and distance,
//                 the best distance so far, the chosen prior, every prior's log-likelihood, the
//                 acquisition value and the wall time of the step
//   summary.csv   per variant and episode: median, first and third quartiles of the best distance
//   summary.txt   the table printed at the end (medians, episodes to reach 15 cm, p-values)
//   setup.json    the targets (true and prior ones, with the seed of the random ones) and options
//   solution.csv  the joint positions of the best arm configuration of MLEI's median replicate
//   fig3a_arm.{png,svg}, fig3b_distance.{png,svg}   figures drawn by python/plot_arm.py
#include <filesystem>
#include <string>
#include <vector>

#include "mlei/experiments/arm_experiment.hpp"
#include "mlei/experiments/comparison.hpp"

namespace mlei::experiments {

/// The variants' best distances (Comparison, over episodes; MLEI is the reference), and how
/// fast each reaches the target.
struct ArmSummary : Comparison {
  /// First episode whose median best distance is under the threshold; -1 if none.
  std::vector<int> episodes_to_reach;
  /// Fraction of replicates under the threshold at the last episode.
  std::vector<double> fraction_reached;
};

ArmSummary summarize(const ArmResults& results);
/// The summary table, as printed at the end of `mlei arm`.
std::string format_summary(const ArmResults& results, const ArmSummary& summary);
/// Writes every file above except the figures.
void write_arm_results(const ArmResults& results, const ArmSummary& summary, const std::filesystem::path& dir);

}  // namespace mlei::experiments
