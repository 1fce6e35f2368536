#pragma once
// Evaluation of a batch of genomes on the cores of this machine.
#include <vector>

#include "mlei/qd/evaluation.hpp"

namespace mlei::qd {

/// Evaluates one genome; an exception is caught and turned into a failed result carrying its
/// message, so one bad simulation never stops a multi-hour run.
EvaluationResult evaluate_safely(const Evaluator& evaluate, const Vector& genome);

/// Evaluates every genome on up to `threads` threads (0 = all cores) and returns the results in
/// the order of `genomes`. `evaluate` must be thread-safe when threads != 1.
std::vector<EvaluationResult> evaluate_batch(const std::vector<Vector>& genomes, const Evaluator& evaluate,
                                             int threads);

}  // namespace mlei::qd
