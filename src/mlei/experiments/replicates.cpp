#include "mlei/experiments/replicates.hpp"

namespace mlei::experiments {

bo::Options run_bo_options(bo::Options base, const std::string& selection, std::uint64_t seed) {
  base.selection = selection;
  base.selection_options["fixed_prior"] = 0;
  base.threads = 1;
  base.seed = seed;
  return base;
}

}  // namespace mlei::experiments
