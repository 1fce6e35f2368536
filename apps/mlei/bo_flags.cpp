#include "bo_flags.hpp"

namespace mlei::cli {

void add_mlei_model_flags(CLI::App& cmd, bo::Options& options) {
  cmd.add_option("--likelihood-weight", options.likelihood_weight,
                 "MLEI maximises log EI + w x log-likelihood (1: the paper's EI x likelihood)")
      ->capture_default_str();
  cmd.add_option("--prior-scale-std", options.prior_scaling.scale_std,
                 "Integrate each prior's scale a ~ N(1, s^2) out of the GP (0: the prior as it is)")
      ->capture_default_str();
  cmd.add_option("--prior-offset-std", options.prior_scaling.offset_std,
                 "Integrate each prior's offset b ~ N(0, s^2) out of the GP (0: the prior as it is)")
      ->capture_default_str();
}

bo::GapPrior GapFlags::apply(const bo::GapPrior& preset) const {
  if (stds) return bo::GapPrior{*stds, weights};
  bo::GapPrior gap = preset;
  if (!weights.empty()) gap.weights = weights;
  return gap;
}

void add_gap_flags(CLI::App& cmd, GapFlags& flags, const std::string& what, const std::string& defaults) {
  cmd.add_option("--gap-stds", flags.stds,
                 "The gap prior of every variant (bo::GapPrior, docs/trust.md): the values, in the models'\n"
                 "unit, of " + what + ", integrated out\n(0: every prior exact; comma-separated; default: " +
                     defaults + ")")
      ->delimiter(',');
  cmd.add_option("--gap-weights", flags.weights, "The gap values' prior probabilities (default: uniform)")
      ->delimiter(',');
}

}  // namespace mlei::cli
