#pragma once
// What an evaluation of a genome returns, and the callable that produces it. Header-only, so
// tasks can return it without linking the qd library.
#include <functional>
#include <string>

#include "mlei/core/types.hpp"

namespace mlei::qd {

/// The outcome of evaluating one genome (one simulation, one trial).
struct EvaluationResult {
  double reward = 0;
  Vector descriptor;
  /// false: the evaluation ran but the policy is not viable (robot turned over, unstable
  /// simulation); such a result is counted as dead and never enters the archive.
  bool alive = true;
  /// Non-empty: the evaluation failed (it threw, or returned a NaN or a descriptor of the wrong
  /// size); the text says why. A failed result is counted and never enters the archive.
  std::string error;

  bool failed() const { return !error.empty(); }
  static EvaluationResult dead() {
    EvaluationResult r;
    r.alive = false;
    return r;
  }
  static EvaluationResult failure(std::string why) {
    EvaluationResult r;
    r.alive = false;
    r.error = std::move(why);
    return r;
  }
};

/// Evaluates one genome. Must be thread-safe when used with more than one thread.
using Evaluator = std::function<EvaluationResult(const Vector& genome)>;

}  // namespace mlei::qd
