#include "mlei/qd/local_evaluation.hpp"

#include <exception>

#include "mlei/core/parallel.hpp"

namespace mlei::qd {

EvaluationResult evaluate_safely(const Evaluator& evaluate, const Vector& genome) {
  try {
    return evaluate(genome);
  } catch (const std::exception& e) {
    return EvaluationResult::failure(e.what()[0] ? e.what() : "evaluation threw an exception with no message");
  } catch (...) {
    return EvaluationResult::failure("evaluation threw a non-standard exception");
  }
}

std::vector<EvaluationResult> evaluate_batch(const std::vector<Vector>& genomes, const Evaluator& evaluate,
                                             int threads) {
  std::vector<EvaluationResult> results(genomes.size());
  parallel_for(genomes.size(), threads, [&](std::size_t i) { results[i] = evaluate_safely(evaluate, genomes[i]); });
  return results;
}

}  // namespace mlei::qd
