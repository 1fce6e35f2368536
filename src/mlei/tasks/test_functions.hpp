#pragma once
// The standard test functions of Bayesian optimisation, for the benchmark suite (bench/bo/,
// docs/bo-benchmarks.md): Branin, Six-Hump Camel, Goldstein-Price, Hartmann-3 and -6, Ackley,
// Levy and Rosenbrock, with the definitions, domains and global minima of the literature
// (Surjanovic & Bingham's Virtual Library of Simulation Experiments; the same as BoTorch's
// botorch.test_functions.synthetic). They are to be minimised; BO maximises -f.
//
// Ackley's usual box [-32.768, 32.768]^d has its optimum at the exact centre, the first point
// DIRECT samples, which flatters any DIRECT-based search: the "-offcentre" variants put it on
// [-5, 10]^d, where the optimum 0 is a third of the way along every axis.
#include <string>
#include <vector>

#include "mlei/core/box.hpp"
#include "mlei/core/types.hpp"

namespace mlei::tasks {

class TestFunction {
 public:
  enum class Kind { kBranin, kSixHumpCamel, kGoldsteinPrice, kHartmann3, kHartmann6, kAckley, kLevy, kRosenbrock };

  TestFunction(std::string name, Kind kind, Box domain, double noise_std);

  /// e.g. "branin", "hartmann6", "ackley10-offcentre".
  const std::string& name() const { return name_; }
  int dim() const { return domain_.dim(); }
  const Box& domain() const { return domain_; }
  /// The global minimum's value.
  double minimum() const;
  /// Every global minimiser (one for most; Branin has three, Six-Hump Camel two), in the domain.
  std::vector<Vector> minimizers() const;
  /// The standard deviation of the Gaussian noise of the suite's noisy variant, at about the scale
  /// of the regret BO reaches on it, so that the noise matters near the optimum
  /// (docs/bo-benchmarks.md lists the values).
  double noise_std() const { return noise_std_; }
  /// f(x). Throws InputError for a wrong size or a non-finite coordinate; a point outside the
  /// domain is evaluated (the formulas are defined everywhere).
  double operator()(const Vector& x) const;

 private:
  std::string name_;
  Kind kind_;
  Box domain_;
  double noise_std_;
};

/// The suite: branin, six-hump-camel, goldstein-price, hartmann3, hartmann6, ackley5,
/// ackley5-offcentre, rosenbrock4, ackley10, ackley10-offcentre, levy10, rosenbrock10.
const std::vector<TestFunction>& test_functions();

/// One of them by name; InputError listing the names otherwise.
const TestFunction& test_function(const std::string& name);

}  // namespace mlei::tasks
