// mlei's runner of the BO benchmark suite (docs/bo-benchmarks.md): EI through mlei::bo::Optimizer
// with the library's defaults (squared-exponential ARD GP, hyper-parameters fitted by RPROP at every
// iteration, DIRECT-L then BOBYQA on log EI), on one thread.
//   ei-zero      the zero prior (plain BO)
//   ei-constant  a constant prior at the mean of the initial design's observations
// With --noisy 1 the GP fits its noise variance too: the user knows the evaluations are noisy.
#include <cmath>
#include <cstdio>
#include <numeric>

#include "mlei/bo/optimizer.hpp"
#include "mlei/bo/options_json.hpp"
#include "suite_run.hpp"

namespace mlei::bench {
namespace {

class MleiRun final : public SuiteOptimizer {
 public:
  MleiRun(const tasks::TestFunction& f, std::uint64_t seed, bool constant_prior, bool standardize, bool noisy,
          const bo::Options& options)
      : domain_(f.domain()), constant_prior_(constant_prior), standardize_(standardize), options_(options) {
    options_.seed = seed;
    options_.threads = 1;
    options_.fit.fit_noise = noisy;
  }
  void tell(const Vector& x, double observed) override {
    if (opt_)
      opt_->tell(x, -observed / scale_);
    else
      design_.emplace_back(x, -observed);
  }
  Vector ask() override {
    if (!opt_) start();
    return opt_->ask().x;
  }

 private:
  // The optimiser is made at the first ask, when the design's observations give the constant prior.
  void start() {
    double mean = 0;
    for (const auto& [x, reward] : design_) mean += reward / static_cast<double>(design_.size());
    if (standardize_) {
      double ss = 0;
      for (const auto& [x, reward] : design_) ss += (reward - mean) * (reward - mean);
      scale_ = std::sqrt(ss / static_cast<double>(design_.size() - 1));
      mean /= scale_;
    }
    const prior::PriorPtr prior = constant_prior_ ? prior::PriorPtr(std::make_shared<prior::ConstantPrior>(mean))
                                                  : prior::PriorPtr(std::make_shared<prior::ZeroPrior>());
    opt_ = std::make_unique<bo::Optimizer>(domain_, std::vector<prior::PriorPtr>{prior}, options_);
    for (const auto& [x, reward] : design_) opt_->tell(x, reward / scale_);
  }

  Box domain_;
  bool constant_prior_, standardize_;
  double scale_ = 1;
  bo::Options options_;
  std::vector<std::pair<Vector, double>> design_;
  std::unique_ptr<bo::Optimizer> opt_;
};

}  // namespace
}  // namespace mlei::bench

int main(int argc, char** argv) {
  using namespace mlei::bench;
  CLI::App app("mlei's runner of the BO benchmark suite (docs/bo-benchmarks.md)");
  SuiteArgs args;
  add_suite_flags(app, args, {"ei-constant", "ei-zero", "ei-standardized"});
  std::string patch;
  app.add_option("--bo-options", patch,
                 "A JSON object of BO options (docs/session.md) over the defaults, e.g. '{\"kernel\": \"matern52\"}'");
  CLI11_PARSE(app, argc, argv);
  mlei::bo::Options options;
  try {
    if (!patch.empty()) options = mlei::bo::options_from_json(nlohmann::json::parse(patch));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: --bo-options: %s\n", e.what());
    return 2;
  }
  return run_suite(args, "mlei", [&](const mlei::tasks::TestFunction& f, std::uint64_t seed) {
    return std::make_unique<MleiRun>(f, seed, args.method != "ei-zero", args.method == "ei-standardized", args.noisy,
                                     options);
  });
}
