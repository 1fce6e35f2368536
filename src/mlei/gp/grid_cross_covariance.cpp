#include "mlei/gp/grid_cross_covariance.hpp"

#include <algorithm>
#include <limits>

#include "mlei/core/error.hpp"

namespace mlei::gp {

namespace {

// Beyond this many combinations per group the tables stop being small next to the points.
constexpr long kMaxCombinations = 4096;

long combinations(const std::vector<Eigen::ArrayXd>& axes, int from, int to) {
  long count = 1;
  for (int d = from; d < to; ++d) {
    count *= axes[static_cast<std::size_t>(d)].size();
    if (count > kMaxCombinations) return kMaxCombinations + 1;
  }
  return count;
}

}  // namespace

std::optional<TensorGrid> TensorGrid::of_rows(const Eigen::Ref<const Matrix>& Pt, double min_mean_run) {
  const Eigen::Index m = Pt.rows(), dims = Pt.cols();
  if (m == 0 || dims == 0 || !Pt.allFinite()) return std::nullopt;
  TensorGrid g;
  Eigen::ArrayXXi bins(m, dims);
  for (Eigen::Index d = 0; d < dims; ++d) {
    std::vector<double> values(Pt.col(d).data(), Pt.col(d).data() + m);
    std::sort(values.begin(), values.end());
    values.erase(std::unique(values.begin(), values.end()), values.end());
    if (static_cast<long>(values.size()) > kMaxCombinations) return std::nullopt;
    for (Eigen::Index i = 0; i < m; ++i)
      bins(i, d) = static_cast<int>(std::lower_bound(values.begin(), values.end(), Pt(i, d)) - values.begin());
    g.axes_.push_back(Eigen::Map<const Eigen::ArrayXd>(values.data(), static_cast<Eigen::Index>(values.size())));
  }
  // The split with the smallest tables.
  const int D = static_cast<int>(dims);
  long best = std::numeric_limits<long>::max();
  for (int s = 0; s <= D; ++s) {
    const long a = combinations(g.axes_, 0, s), b = combinations(g.axes_, s, D);
    if (a <= kMaxCombinations && b <= kMaxCombinations && a + b < best) {
      best = a + b;
      g.split_ = s;
      g.outer_count_ = static_cast<int>(a);
      g.inner_count_ = static_cast<int>(b);
    }
  }
  if (best == std::numeric_limits<long>::max()) return std::nullopt;
  g.outer_ = Eigen::ArrayXi::Zero(m);
  g.inner_ = Eigen::ArrayXi::Zero(m);
  for (int d = 0; d < D; ++d) {
    Eigen::ArrayXi& index = d < g.split_ ? g.outer_ : g.inner_;
    index = index * static_cast<int>(g.axes_[static_cast<std::size_t>(d)].size()) + bins.col(d);
  }
  long runs = 1;
  for (Eigen::Index i = 1; i < m; ++i) runs += g.outer_[i] != g.outer_[i - 1] || g.inner_[i] != g.inner_[i - 1] + 1;
  if (static_cast<double>(m) < min_mean_run * static_cast<double>(runs)) return std::nullopt;
  return g;
}

GridCrossCovariance::GridCrossCovariance(const TensorGrid& grid, const Kernel& kernel, const Matrix& X)
    : grid_(&grid), signal_variance_(kernel.signal_variance()) {
  require(kernel.type() == KernelType::kSquaredExponentialArd,
          "grid cross-covariance: only the squared exponential is a product over the dimensions");
  require(kernel.dim() == grid.dim() && X.rows() == grid.dim(),
          "grid cross-covariance: points have the wrong dimension");
  const Eigen::Index n = X.cols();
  const Eigen::ArrayXd inv_l2 = (-2.0 * kernel.log_params().head(grid.dim())).array().exp();
  // One group's table: rows are its combinations, row-major like TensorGrid's indices. Each step
  // multiplies by one dimension's factors, all >= 1e-95 or 0, and drops what falls below 1e-95,
  // so every product stays a normal number.
  auto table = [&](int from, int to) {
    Matrix t = Matrix::Ones(1, n);
    for (int d = from; d < to; ++d) {
      const Eigen::ArrayXd& axis = grid.axis(d);
      Matrix factor(axis.size(), n);
      for (Eigen::Index o = 0; o < n; ++o) {
        Eigen::ArrayXd r2 = inv_l2[d] * (axis - X(d, o)).square();
        correlations_inplace(KernelType::kSquaredExponentialArd, r2);
        factor.col(o) = r2.matrix();
      }
      Matrix next(t.rows() * factor.rows(), n);
      for (Eigen::Index a = 0; a < t.rows(); ++a)
        for (Eigen::Index v = 0; v < factor.rows(); ++v)
          next.row(a * factor.rows() + v) = t.row(a).cwiseProduct(factor.row(v));
      drop_negligible_correlations(Eigen::Map<Eigen::ArrayXd>(next.data(), next.size()));
      t = std::move(next);
    }
    return t;
  };
  outer_table_ = table(0, grid.split());
  inner_table_ = table(grid.split(), grid.dim());
}

void GridCrossCovariance::rows(long start, long len, Matrix& out) const {
  require(start >= 0 && len >= 0 && start + len <= grid_->size(), "grid cross-covariance: rows out of range");
  struct Run {
    long offset, length;
    int outer, inner;
  };
  std::vector<Run> runs;
  const Eigen::ArrayXi& outer = grid_->outer();
  const Eigen::ArrayXi& inner = grid_->inner();
  for (long i = 0; i < len; ++i) {
    const long g = start + i;
    if (!runs.empty() && outer[g] == runs.back().outer && inner[g] == runs.back().inner + runs.back().length)
      ++runs.back().length;
    else
      runs.push_back({i, 1, outer[g], inner[g]});
  }
  const Eigen::Index n = inner_table_.cols();
  out.resize(len, n);
  // One pass both scales by sf^2 and drops what is negligible (compared with sf^2 times the
  // negligible correlation): a plain loop, which the compiler vectorises (Eigen's select it does not).
  const double negligible = signal_variance_ * kNegligibleCorrelation;
  for (Eigen::Index o = 0; o < n; ++o) {
    double* column = out.col(o).data();
    const double* inner_column = inner_table_.col(o).data();
    for (const Run& r : runs) {
      const double a = signal_variance_ * outer_table_(r.outer, o);
      const double* in = inner_column + r.inner;
      double* v = column + r.offset;
      for (long j = 0; j < r.length; ++j) {
        const double k = a * in[j];
        v[j] = k < negligible ? 0.0 : k;
      }
    }
  }
}

}  // namespace mlei::gp
