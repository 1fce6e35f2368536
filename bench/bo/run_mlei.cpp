// mlei's runner of the BO benchmark suite (docs/bo-benchmarks.md): EI through mlei::bo::Optimizer
// with the library's defaults (squared-exponential ARD GP, hyper-parameters fitted by RPROP at every
// iteration, DIRECT-L then BOBYQA on log EI), on one thread.
//   ei-constant  a constant prior at the mean of the initial design's observations
//   ei-zero      the zero prior (plain BO)
//   ei-matern    ei-constant with the Matern 5/2 ARD kernel (BoTorch's and Limbo's kernel family)
//   ei-lsprior   ei-constant with BoTorch's Gamma(3, 6) hyper-prior on the length scales (MAP-II)
//   ei-lsprior-noise  ei-lsprior with the noise variance fitted even when the function is noiseless
//                (as BoTorch always does): the fixed 1e-5 otherwise limits how close EI gets
// With --noisy 1 the GP fits its noise variance too: the user knows the evaluations are noisy.
// --bo-options sets any other option (the JSON keys of docs/session.md) over these.
#include <cstdio>

#include "mlei/bo/optimizer.hpp"
#include "mlei/bo/options_json.hpp"
#include "suite_run.hpp"

namespace mlei::bench {
namespace {

class MleiRun final : public SuiteOptimizer {
 public:
  MleiRun(const tasks::TestFunction& f, bool constant_prior, bo::Options options)
      : domain_(f.domain()), constant_prior_(constant_prior), options_(std::move(options)) {}
  void tell(const Vector& x, double observed) override {
    if (opt_)
      opt_->tell(x, -observed);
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
    const prior::PriorPtr prior = constant_prior_ ? prior::PriorPtr(std::make_shared<prior::ConstantPrior>(mean))
                                                  : prior::PriorPtr(std::make_shared<prior::ZeroPrior>());
    opt_ = std::make_unique<bo::Optimizer>(domain_, std::vector<prior::PriorPtr>{prior}, options_);
    for (const auto& [x, reward] : design_) opt_->tell(x, reward);
  }

  Box domain_;
  bool constant_prior_;
  bo::Options options_;
  std::vector<std::pair<Vector, double>> design_;
  std::unique_ptr<bo::Optimizer> opt_;
};

}  // namespace
}  // namespace mlei::bench

int main(int argc, char** argv) {
  using namespace mlei;
  using namespace mlei::bench;
  CLI::App app("mlei's runner of the BO benchmark suite (docs/bo-benchmarks.md)");
  SuiteArgs args;
  add_suite_flags(app, args, {"ei-constant", "ei-zero", "ei-matern", "ei-lsprior", "ei-lsprior-noise"});
  std::string patch;
  app.add_option("--bo-options", patch,
                 "A JSON object of BO options (docs/session.md) over the method's, e.g. '{\"ei_jitter\": 0.01}'");
  CLI11_PARSE(app, argc, argv);
  bo::Options options;
  options.threads = 1;
  options.fit.fit_noise = args.noisy || args.method == "ei-lsprior-noise";
  if (args.method == "ei-matern") options.kernel = gp::KernelType::kMatern52Ard;
  if (args.method == "ei-lsprior" || args.method == "ei-lsprior-noise") {
    options.fit.length_scale_prior_shape = 3;
    options.fit.length_scale_prior_rate = 6;
  }
  try {
    if (!patch.empty()) options = bo::options_from_json(nlohmann::json::parse(patch), options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: --bo-options: %s\n", e.what());
    return 2;
  }
  return run_suite(args, "mlei", ask_tell(args, [&](const tasks::TestFunction& f, std::uint64_t seed) {
                     bo::Options o = options;
                     o.seed = seed;
                     return std::make_unique<MleiRun>(f, args.method != "ei-zero", o);
                   }));
}
