// CVT centroids (k-means on uniform samples of a box): determinism, the fixed point of Lloyd's
// algorithm, known optima, and the errors of bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "expect_input_error.hpp"
#include "mlei/core/error.hpp"
#include "mlei/core/cell_layout.hpp"
#include "mlei/qd/cvt.hpp"

using namespace mlei;
using namespace mlei::qd;

namespace {

Vector vec(std::initializer_list<double> v) {
  Vector out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) out[i++] = x;
  return out;
}

CvtOptions small(std::size_t samples, int threads = 1) {
  CvtOptions o;
  o.samples = samples;
  o.threads = threads;
  return o;
}

using test::expect_input_error;

}  // namespace

TEST(Cvt, DefaultsArePymapElitesOnes) {
  CvtOptions o;
  EXPECT_EQ(o.samples, 25000u);
  EXPECT_EQ(o.max_iterations, 100);
  EXPECT_EQ(o.threads, 0);
}

TEST(Cvt, SameCentroidsForASeedWhateverTheThreadCount) {
  const Vector lower = vec({-1, 0, 5}), upper = vec({2, 10, 6});
  const Matrix one = cvt_centroids(40, lower, upper, small(3000, 1), 7);
  EXPECT_EQ(one.rows(), 3);
  EXPECT_EQ(one.cols(), 40);
  for (int threads : {2, 3, 0}) EXPECT_TRUE(cvt_centroids(40, lower, upper, small(3000, threads), 7) == one) << threads;
  EXPECT_FALSE(cvt_centroids(40, lower, upper, small(3000, 1), 8) == one);
}

// The bits of a small case: the same on every machine and standard library (the samples come from
// raw mt19937_64 draws, the distances from fixed-order sums, with any -march).
TEST(Cvt, GoldenCentroidsForASeed) {
  CvtOptions o = small(200);
  const Matrix c = cvt_centroids(3, vec({-0.1, 0.3}), vec({0.7, 1.9}), o, 42);
  // Fused multiply-adds would change the last bit of four of these (cvt.cpp is built without them).
  const double expected[3][2] = {{0x1.d9b2066fdbf8bp-3, 0x1.8a7942375e3d9p+0},
                                 {0x1.3c8cf6f91ebcfp-3, 0x1.47cd5a483fe2dp-1},
                                 {0x1.2ce288138d144p-1, 0x1.af324af7b5a92p-1}};
  for (int k = 0; k < 3; ++k)
    for (int d = 0; d < 2; ++d) EXPECT_EQ(c(d, k), expected[k][d]) << k << " " << d;
}

// At convergence (a stable assignment) each centroid is the mean of the samples whose nearest
// centroid it is, recomputed here with the samples scaled to the box and the archive's cell_of.
TEST(Cvt, EachCentroidIsTheMeanOfItsSamplesAtConvergence) {
  const Vector lower = vec({-3, 10}), upper = vec({1, 12});
  CvtOptions o = small(2000);
  o.tolerance = 0;
  o.max_iterations = 1000;
  CvtSummary summary;
  const Matrix c = cvt_centroids(12, lower, upper, o, 3, &summary);
  ASSERT_TRUE(summary.converged);
  EXPECT_LT(summary.iterations, 1000);
  EXPECT_EQ(summary.last_shift, 0);
  const CellLayout shape = CellLayout::cvt(c, lower, upper);
  const Matrix unit = cvt_samples(2, o, 3);
  Matrix sums = Matrix::Zero(2, 12);
  std::vector<int> counts(12, 0);
  for (Eigen::Index j = 0; j < unit.cols(); ++j) {
    const Vector x = (lower.array() + unit.col(j).array() * (upper - lower).array()).matrix();
    const std::size_t cell = shape.cell_of(x);
    sums.col(static_cast<Eigen::Index>(cell)) += x;
    ++counts[cell];
  }
  for (int k = 0; k < 12; ++k) {
    ASSERT_GT(counts[k], 0) << k;
    const Vector mean = sums.col(k) / counts[k];
    for (int d = 0; d < 2; ++d) EXPECT_NEAR(c(d, k), mean[d], 1e-12 * (upper[d] - lower[d])) << k << " " << d;
  }
}

TEST(Cvt, OneCentroidIsTheBoxCentre) {
  const Vector lower = vec({-2, 1, 0}), upper = vec({6, 2, 1e-3});
  CvtSummary summary;
  const Matrix c = cvt_centroids(1, lower, upper, CvtOptions{}, 5, &summary);
  EXPECT_TRUE(summary.converged);
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(c(d, 0), 0.5 * (lower[d] + upper[d]), 0.01 * (upper[d] - lower[d])) << d;
}

// In one dimension the CVT of a uniform density has K equal cells: centroids at (k + 0.5) / K.
TEST(Cvt, EqualCellsOnALine) {
  const int k = 5;
  CvtOptions o;
  o.max_iterations = 500;
  o.tolerance = 1e-7;
  const Matrix c = cvt_centroids(k, vec({0}), vec({1}), o, 11);
  std::vector<double> x(c.data(), c.data() + c.size());
  std::sort(x.begin(), x.end());
  for (int i = 0; i < k; ++i) EXPECT_NEAR(x[i], (i + 0.5) / k, 0.01) << i;
}

TEST(Cvt, CentroidsAreInsideTheBoxAndMakeACellLayout) {
  const Vector lower = vec({-0.1, 0.7}), upper = vec({0.3, 0.70001});
  const Matrix c = cvt_centroids(200, lower, upper, small(2000, 2), 9);
  for (Eigen::Index k = 0; k < c.cols(); ++k)
    for (int d = 0; d < 2; ++d) {
      EXPECT_GE(c(d, k), lower[d]);
      EXPECT_LE(c(d, k), upper[d]);
    }
  const CellLayout shape = CellLayout::cvt(c, lower, upper);
  EXPECT_EQ(shape.cells(), 200u);
  EXPECT_EQ(shape.dims(), 2);
}

TEST(Cvt, StopsAtTheToleranceOrTheIterationLimit) {
  CvtOptions o = small(1000);
  o.tolerance = 10;  // larger than any move in the unit box
  CvtSummary s;
  cvt_centroids(20, vec({0, 0}), vec({1, 1}), o, 1, &s);
  EXPECT_EQ(s.iterations, 1);
  EXPECT_TRUE(s.converged);
  o.tolerance = 0;
  o.max_iterations = 2;
  cvt_centroids(20, vec({0, 0}), vec({1, 1}), o, 1, &s);
  EXPECT_EQ(s.iterations, 2);
  EXPECT_FALSE(s.converged);
  EXPECT_GT(s.last_shift, 0);
}

TEST(Cvt, BadInputIsAnInputErrorNamingTheField) {
  const Vector l = vec({0, 0}), u = vec({1, 1});
  const double nan = std::nan("");
  auto run = [](std::size_t k, Vector lo, Vector hi, CvtOptions o) { return [=] { cvt_centroids(k, lo, hi, o, 1); }; };
  expect_input_error(run(0, l, u, small(100)), "k is 0");
  expect_input_error(run(101, l, u, small(100)), "CvtOptions::samples");
  expect_input_error(run(10, Vector(), Vector(), small(100)), "no dimension");
  expect_input_error(run(10, l, vec({1, 1, 1}), small(100)), "(lower, upper)");
  expect_input_error(run(10, l, vec({1, 0}), small(100)), "empty or not finite in dimension 1");
  expect_input_error(run(10, l, vec({-1, 1}), small(100)), "empty or not finite in dimension 0");
  expect_input_error(run(10, vec({0, nan}), u, small(100)), "empty or not finite in dimension 1");
  CvtOptions o = small(100);
  o.samples = 2000000000;
  expect_input_error(run(10, l, u, o), "CvtOptions::samples");
  o = small(100);
  o.max_iterations = 0;
  expect_input_error(run(10, l, u, o), "CvtOptions::max_iterations");
  o = small(100);
  o.tolerance = -1;
  expect_input_error(run(10, l, u, o), "CvtOptions::tolerance");
  o.tolerance = nan;
  expect_input_error(run(10, l, u, o), "CvtOptions::tolerance");
  o = small(100);
  o.threads = -1;
  expect_input_error(run(10, l, u, o), "CvtOptions::threads");
  expect_input_error([] { cvt_samples(0, CvtOptions{}, 1); }, "no dimension");
}
