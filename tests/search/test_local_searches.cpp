// The local refinements of the box search: one after another and side by side give the same
// evaluations (a search sees the values it would see alone), one after another calls the
// objective with one point on the calling thread, and an objective's exception comes out as it was.
#include <gtest/gtest.h>

#include <thread>

#include "mlei/core/error.hpp"
#include "mlei/search/local_searches.hpp"

using namespace mlei;
using namespace mlei::search;

namespace {
// A smooth bump with its maximum at (0.3, 0.6, ...), computed per column.
Vector bump(const Matrix& points) {
  Vector out(points.cols());
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    double s = 0;
    for (Eigen::Index k = 0; k < points.rows(); ++k) s += std::pow(points(k, i) - (k % 2 ? 0.6 : 0.3), 2);
    out[i] = std::exp(-4 * s);
  }
  return out;
}
}  // namespace

TEST(LocalSearches, BothSchedulesMakeTheSameEvaluations) {
  for (const auto& [algorithm, d] : {std::pair{LocalAlgorithm::kBobyqa, 3}, std::pair{LocalAlgorithm::kSbplx, 1}}) {
    const std::vector<Vector> starts = {Vector::Constant(d, 0.9), Vector::Constant(d, 0.1), Vector::Constant(d, 0.5)};
    const auto side = maximize_from_starts(algorithm, starts, 60, bump, LocalSchedule::kSideBySide);
    const auto one = maximize_from_starts(algorithm, starts, 60, bump, LocalSchedule::kOneAfterAnother);
    ASSERT_EQ(side.size(), 3u);
    ASSERT_EQ(one.size(), 3u);
    for (std::size_t s = 0; s < 3; ++s) {
      ASSERT_EQ(side[s].size(), one[s].size());
      ASSERT_GT(one[s].size(), 5u);
      for (std::size_t i = 0; i < one[s].size(); ++i) {
        EXPECT_EQ(side[s][i].point, one[s][i].point);
        EXPECT_EQ(side[s][i].value, one[s][i].value);
      }
    }
    double best = 0;
    for (const auto& log : one)
      for (const LocalEvaluation& e : log) best = std::max(best, e.value);
    EXPECT_GT(best, 0.999);
  }
}

TEST(LocalSearches, OneAfterAnotherCallsWithOnePointOnTheCallingThread) {
  const std::thread::id caller = std::this_thread::get_id();
  int calls = 0;
  const auto values = [&](const Matrix& points) {
    EXPECT_EQ(points.cols(), 1);
    EXPECT_EQ(std::this_thread::get_id(), caller);
    ++calls;
    return bump(points);
  };
  const auto logs = maximize_from_starts(LocalAlgorithm::kBobyqa, {Vector::Constant(2, 0.8), Vector::Constant(2, 0.2)},
                                         40, values, LocalSchedule::kOneAfterAnother);
  EXPECT_EQ(static_cast<std::size_t>(calls), logs[0].size() + logs[1].size());
}

TEST(LocalSearches, AnObjectivesExceptionComesOutUnchanged) {
  for (LocalSchedule schedule : {LocalSchedule::kSideBySide, LocalSchedule::kOneAfterAnother}) {
    int calls = 0;
    const auto values = [&](const Matrix& points) -> Vector {
      if (++calls == 7) throw InputError("prior 'p' failed at the 7th point");
      return bump(points);
    };
    try {
      maximize_from_starts(LocalAlgorithm::kBobyqa, {Vector::Constant(2, 0.8), Vector::Constant(2, 0.2)}, 40, values,
                           schedule);
      FAIL() << "no exception";
    } catch (const InputError& e) {
      EXPECT_STREQ(e.what(), "prior 'p' failed at the 7th point");
    }
  }
}
