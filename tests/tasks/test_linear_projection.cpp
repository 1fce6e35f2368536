// The linear-projection benchmarks against their published definitions (Fontaine et al. 2020;
// pyribs' examples/sphere.py): known values at the optimum, the worst corner and the centre, the
// folded measures and the genome mapping.
#include <gtest/gtest.h>

#include <cmath>

#include "mlei/core/error.hpp"
#include "mlei/tasks/linear_projection.hpp"

using namespace mlei;
using namespace mlei::tasks;

namespace {
LinearProjection task(ProjectedFunction f, int dims = 100) { return LinearProjection({f, dims, 100}); }
}  // namespace

TEST(LinearProjection, ObjectiveIs100AtTheShiftedOptimumAnd0AtTheWorstCorner) {
  for (ProjectedFunction f : {ProjectedFunction::kSphere, ProjectedFunction::kRastrigin}) {
    const LinearProjection t = task(f);
    EXPECT_NEAR(t.objective(Vector::Constant(100, 2.048)), 100.0, 1e-12) << to_string(f);
    EXPECT_NEAR(t.objective(Vector::Constant(100, -5.12)), 0.0, 1e-12) << to_string(f);
  }
  // At x = 0: sphere 100 (1 - 2.048^2 / 7.168^2); Rastrigin with cos(2 pi 2.048) and cos(2 pi 7.168).
  const double sphere0 = 100 * (1 - 2.048 * 2.048 / (7.168 * 7.168));
  EXPECT_NEAR(task(ProjectedFunction::kSphere).objective(Vector::Zero(100)), sphere0, 1e-10);
  EXPECT_NEAR(sphere0, 91.8367, 1e-4);
  const double worst = 1000 + 100 * (7.168 * 7.168 - 10 * std::cos(2 * M_PI * 7.168));
  const double at0 = 1000 + 100 * (2.048 * 2.048 - 10 * std::cos(2 * M_PI * 2.048));
  EXPECT_NEAR(task(ProjectedFunction::kRastrigin).objective(Vector::Zero(100)), 100 * (1 - at0 / worst), 1e-10);
  EXPECT_NEAR(100 * (1 - at0 / worst), 91.7707, 1e-4);
  // Not clipped: beyond the domain the objective goes below 0.
  EXPECT_LT(task(ProjectedFunction::kSphere).objective(Vector::Constant(100, -10.0)), 0.0);
}

TEST(LinearProjection, MeasuresSumTheHalvesWithOutsideComponentsFolded) {
  const LinearProjection t = task(ProjectedFunction::kSphere, 4);
  Vector x(4);
  x << 1.0, 10.0, -5.12, -8.0;  // 10 -> 0.512 and -8 -> -0.64; -5.12 is inside
  const Eigen::Vector2d m = t.measures(x);
  EXPECT_DOUBLE_EQ(m[0], 1.0 + 0.512);
  EXPECT_DOUBLE_EQ(m[1], -5.12 - 0.64);
}

TEST(LinearProjection, GenomesMapToTwiceTheDomainAndDescriptorsToTheUnitSquare) {
  const LinearProjection t = task(ProjectedFunction::kSphere);
  EXPECT_DOUBLE_EQ(t.solution(Vector::Constant(100, 0.75))[0], 5.12);
  EXPECT_DOUBLE_EQ(t.solution(Vector::Constant(100, 0.0))[0], -10.24);
  EXPECT_DOUBLE_EQ(LinearProjection::genome_scale(), 20.48);
  // Every component at 5.12: measures (256, 256), the corner of [-256, 256]^2.
  const qd::EvaluationResult r = t.evaluate(Vector::Constant(100, 0.75));
  EXPECT_DOUBLE_EQ(r.descriptor[0], 1.0);
  EXPECT_DOUBLE_EQ(r.descriptor[1], 1.0);
  const qd::EvaluationResult c = t.evaluate(Vector::Constant(100, 0.5));
  EXPECT_DOUBLE_EQ(c.descriptor[0], 0.5);
  EXPECT_NEAR(c.reward, 91.8367, 1e-4);
  EXPECT_EQ(t.grid().cells(), 10000u);
  EXPECT_EQ(t.describe(), "linear-projection function=sphere dims=100 bins=100");
}

TEST(LinearProjection, BadInputIsRefused) {
  EXPECT_THROW(LinearProjection({ProjectedFunction::kSphere, 3, 100}), InputError);
  EXPECT_THROW(LinearProjection({ProjectedFunction::kSphere, 100, 0}), InputError);
  const LinearProjection t = task(ProjectedFunction::kSphere, 4);
  EXPECT_THROW(t.evaluate(Vector::Constant(3, 0.5)), InputError);
  EXPECT_THROW(t.evaluate(Vector::Constant(4, 1.5)), InputError);
  EXPECT_THROW(t.evaluate(Vector::Constant(4, NAN)), InputError);
  EXPECT_THROW(parse_projected_function("ackley", "--task"), InputError);
}
