#pragma once
// DIRECT-L (Gablonsky and Kelley's locally biased DIRECT) over the unit cube, evaluating its points
// in batches. It is NLopt's GN_DIRECT_L (its cdirect code, with NLopt 2.7's rules: the half longest
// side as a rectangle's size, rounded to float; every longest side trisected, in increasing order
// of the best value along it; one rectangle per (size, value) on the lower convex hull; the same
// ties), so it evaluates exactly the points NLopt evaluates, in the same order, and stops where
// NLopt stops for a budget and a relative x tolerance (tests/search/test_direct.cpp compares them).
//
// What differs is when the values are computed: NLopt asks for one point at a time, whereas the
// points of one DIRECT iteration (every side of every rectangle it divides) are known before any
// of their values is needed, so this asks for all of them in one call. A prior that is cheaper per
// point in bulk (a vectorised Python function, a batch of simulations) is then called once per
// iteration instead of once per point. The values are used in NLopt's order, so the result does
// not depend on the batching; a batch may hold a few points the sequential run then does not
// evaluate (a rectangle that a new minimum found earlier in the iteration no longer makes
// potentially optimal), which are computed but never used.
#include <functional>
#include <vector>

#include "mlei/core/types.hpp"

namespace mlei::search {

struct DirectOptions {
  int max_evaluations = 1000;   ///< as NLopt's maxeval (the centre and the first division may exceed a budget < 3)
  double x_tolerance = 1e-8;    ///< stop once every rectangle divided in an iteration has all sides <= this
};

/// The values to minimise at the columns of a dim x n matrix of points in [0, 1]^dim, n values.
using BatchFunction = std::function<Vector(const Matrix& points)>;

struct DirectEvaluation {
  Vector point;
  double value;
};

/// Minimises over [0, 1]^dim; returns every evaluation in the order NLopt's GN_DIRECT_L makes them.
/// An exception thrown by `f` comes out of it unchanged.
std::vector<DirectEvaluation> direct_l(int dim, const DirectOptions& options, const BatchFunction& f);

}  // namespace mlei::search
