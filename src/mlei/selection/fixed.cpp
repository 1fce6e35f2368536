// EI under one prior, whatever the data say of the others (EI with the zero, constant or
// flat-ground prior).
#include "mlei/core/error.hpp"
#include "mlei/selection/registry.hpp"

namespace mlei::selection {
namespace {

class Fixed : public ChoiceStrategy {
 public:
  explicit Fixed(const Params& p) : prior_(p.at("fixed_prior").get<int>()) {}
  std::string name() const override { return "fixed"; }
  void check(int num_priors, const acquisition::AcquisitionSpec&, bool) const override {
    require(prior_ >= 0 && prior_ < num_priors, "BO: fixed prior " + std::to_string(prior_) + " is not one of the " +
                                                    std::to_string(num_priors) + " priors");
  }
  std::unique_ptr<Strategy> clone() const override { return std::make_unique<Fixed>(*this); }

  acquisition::PriorChoice choose(const Problem&, const std::vector<double>&, Rng&) const override {
    return {{prior_}, {0.0}};
  }

 private:
  int prior_;
};

}  // namespace

StrategyInfo fixed_strategy() {
  return {"fixed",
          "EI under the prior fixed_prior",
          {{"fixed_prior", 0, "the prior of selection=fixed (0-based)"}},
          [](const Params& p) { return std::make_unique<Fixed>(p); }};
}

}  // namespace mlei::selection
