// EI under a prior drawn uniformly at each step (the paper's "EI, random prior" baseline).
#include "mlei/selection/registry.hpp"

namespace mlei::selection {
namespace {

class Random : public ChoiceStrategy {
 public:
  std::string name() const override { return "random"; }
  std::unique_ptr<Strategy> clone() const override { return std::make_unique<Random>(*this); }

  acquisition::PriorChoice choose(const Problem& problem, const std::vector<double>&, Rng& rng) const override {
    return {{static_cast<int>(rng.index(static_cast<std::size_t>(problem.num_priors)))}, {0.0}};
  }
};

}  // namespace

StrategyInfo random_strategy() {
  return {"random", "EI under a prior drawn uniformly at each trial", {}, [](const Params&) {
            return std::make_unique<Random>();
          }};
}

}  // namespace mlei::selection
