#pragma once
// NLopt's local searches from several starts, one after another or side by side. Side by side,
// their requests for the objective come in batches: each search runs in a thread of its own that
// hands its next point to the calling thread and waits; once every search still running has
// asked, the calling thread computes all their values in one call. That pays where one call for
// many points costs far less than a call per point (a simulator, a vectorised Python prior); it
// costs two thread switches per evaluation, which is most of the search's time when the objective
// takes microseconds (measured: docs/performance.md), so cheap objectives run one after another.
// A search sees exactly the values it would see alone, so the results do not depend on the
// schedule when the objective computes each point alone; the objective is only ever called on the
// calling thread (a Python prior takes the GIL there, as it would without the threads).
#include <functional>
#include <vector>

#include "mlei/core/types.hpp"

namespace mlei::search {

enum class LocalAlgorithm {
  kBobyqa,  ///< NLopt's LN_BOBYQA (at least 2 dimensions)
  kSbplx,   ///< NLopt's LN_SBPLX (any dimension)
};

enum class LocalSchedule {
  kOneAfterAnother,  ///< on the calling thread, one point per call of the objective
  kSideBySide,       ///< a thread per search, the points of all the running searches per call
};

struct LocalEvaluation {
  Vector point;
  double value;  ///< as the objective gave it (the search itself sees -1e300 for a value that is not finite)
};

/// Maximises over [0, 1]^d from each start (clamped to the cube), with at most `max_evaluations`
/// evaluations and a relative x tolerance of 1e-8 each. `values` gets the points of a batch as the
/// columns of a matrix and returns their values. Returns each search's evaluations, in its own
/// order, in the order of the starts. An exception thrown by `values` stops every search and comes
/// out unchanged; NLopt's own failures (a roundoff-limited step) end only that search.
std::vector<std::vector<LocalEvaluation>> maximize_from_starts(
    LocalAlgorithm algorithm, const std::vector<Vector>& starts, int max_evaluations,
    const std::function<Vector(const Matrix& points)>& values, LocalSchedule schedule = LocalSchedule::kSideBySide);

}  // namespace mlei::search
