// Drives the MLEI optimiser from user code, as one would drive a robot: ask() for a policy,
// run it, tell() the reward. Two priors predict where the reward is high; only one is right.
#include <cmath>
#include <cstdio>
#include <memory>

#include "mlei/bo/optimizer.hpp"

int main() {
  using namespace mlei;
  Box space(Vector::Constant(2, -1.0), Vector::Constant(2, 1.0));
  auto bump = [](double cx, double cy) {
    return [=](const Vector& x) { return -std::pow(x[0] - cx, 2) - std::pow(x[1] - cy, 2); };
  };
  std::vector<prior::PriorPtr> priors{
      std::make_shared<prior::FunctionPrior>("left", bump(-0.5, 0.0)),
      std::make_shared<prior::FunctionPrior>("right", bump(0.6, 0.2)),
  };
  bo::Options options;  // MLEI, 3 random trials, SE kernel, RPROP fitting: the paper's defaults
  options.seed = 42;
  bo::Optimizer optimizer(space, priors, options);

  auto robot = [](const Vector& x) { return -std::pow(x[0] - 0.55, 2) - std::pow(x[1] - 0.25, 2); };  // the truth
  for (int episode = 1; episode <= 10; ++episode) {
    bo::Suggestion s = optimizer.ask();
    double reward = robot(s.x);
    optimizer.tell(s.x, reward);
    std::printf("episode %2d: x = (%+.3f, %+.3f) reward %+.4f prior %s\n", episode, s.x[0], s.x[1], reward,
                s.prior < 0 ? "(random)" : priors[s.prior]->name().c_str());
  }
  std::printf("best reward %.4f\n", optimizer.best_reward());
  return 0;
}
