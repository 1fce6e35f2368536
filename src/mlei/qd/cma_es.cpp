#include "mlei/qd/cma_es.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "mlei/core/error.hpp"
#include "mlei/qd/normal_draws.hpp"

namespace mlei::qd {
namespace {

// The strategy parameters of a generation with `mu` parents (Hansen 2016, table 1; for the
// separable variant, the learning rates of pycma's sep-CMA-ES).
struct Parameters {
  Vector weights;
  double mueff, cc, cs, c1, cmu, damps, chi_n;
};

Parameters parameters(int n, std::size_t mu, bool separable) {
  Parameters p;
  p.weights.resize(static_cast<Eigen::Index>(mu));
  for (std::size_t i = 0; i < mu; ++i)
    p.weights[static_cast<Eigen::Index>(i)] = std::log(static_cast<double>(mu) + 0.5) - std::log(double(i + 1));
  p.weights /= p.weights.sum();
  p.mueff = 1.0 / p.weights.squaredNorm();
  const double d = n;
  p.cs = (p.mueff + 2) / (d + p.mueff + 5);
  p.c1 = 2 / ((d + 1.3) * (d + 1.3) + p.mueff);
  if (separable) {
    p.cc = (1 + 1 / d + p.mueff / d) / (std::sqrt(d) + 1 / d + 2 * p.mueff / d);
    p.c1 /= d + 2 * std::sqrt(d) + p.mueff / d;
    p.cmu = std::min(1 - p.c1, (p.mueff + 1 / p.mueff - 2) / (d + 4 * std::sqrt(d) + p.mueff / 2));
  } else {
    p.cc = (4 + p.mueff / d) / (d + 4 + 2 * p.mueff / d);
    p.cmu = std::min(1 - p.c1, 2 * (p.mueff - 2 + 1 / p.mueff) / ((d + 2) * (d + 2) + p.mueff));
  }
  p.damps = 1 + 2 * std::max(0.0, std::sqrt((p.mueff - 1) / (d + 1)) - 1) + p.cs;
  p.chi_n = std::sqrt(d) * (1 - 1 / (4 * d) + 1 / (21 * d * d));
  return p;
}

bool inside(const auto& x) { return (x.array() >= 0.0).all() && (x.array() <= 1.0).all(); }

}  // namespace

CmaEs::CmaEs(int dims, double sigma0, Vector mean, bool separable) : n_(dims), separable_(separable) {
  require(dims >= 1, "CMA-ES: at least one dimension");
  reset(std::move(mean), sigma0);
}

void CmaEs::reset(Vector mean, double sigma0) {
  require(mean.size() == n_, "CMA-ES: the mean has the wrong size");
  require(std::isfinite(sigma0) && sigma0 > 0, "CMA-ES: sigma0 must be positive");
  mean_ = std::move(mean);
  sigma_ = sigma0;
  if (separable_) {
    C_.resize(0, 0);
    B_.resize(0, 0);
  } else {
    C_ = B_ = Matrix::Identity(n_, n_);
  }
  D_ = Vector::Ones(n_);
  pc_ = ps_ = Vector::Zero(n_);
  generation_ = evaluations_ = decomposed_at_ = 0;
}

Matrix CmaEs::covariance() const {
  if (separable_) return D_.cwiseAbs2().asDiagonal();
  return C_;
}

Matrix CmaEs::ask(std::size_t lambda, Rng& rng) const {
  // All the first draws at once (one matrix product), then the samples that left the box again.
  const auto cols = static_cast<Eigen::Index>(lambda);
  Matrix z(n_, cols);
  fill_normal(rng, z.data(), static_cast<std::size_t>(z.size()));
  Matrix out = separable_ ? Matrix((sigma_ * D_).asDiagonal() * z) : Matrix(sigma_ * (B_ * (D_.asDiagonal() * z)));
  out.colwise() += mean_;
  Vector zk(n_);
  for (Eigen::Index k = 0; k < cols; ++k) {
    for (int attempt = 1; !inside(out.col(k)); ++attempt) {
      if (attempt == kMaxResamples) {
        out.col(k) = out.col(k).cwiseMax(0.0).cwiseMin(1.0);
        break;
      }
      fill_normal(rng, zk.data(), static_cast<std::size_t>(n_));
      out.col(k) = mean_ + sigma_ * (separable_ ? Vector(D_.cwiseProduct(zk)) : Vector(B_ * D_.cwiseProduct(zk)));
    }
  }
  return out;
}

void CmaEs::tell(const Matrix& parents, std::size_t lambda) {
  require(parents.rows() == n_, "CMA-ES: parents of the wrong dimension");
  const std::size_t mu = static_cast<std::size_t>(parents.cols());
  evaluations_ += lambda;
  if (mu == 0) return;
  const Parameters p = parameters(n_, mu, separable_);
  ++generation_;
  const Vector old_mean = mean_;
  mean_ = parents * p.weights;
  const Matrix steps = (parents.colwise() - old_mean) / sigma_;  // y_i
  const Vector y = (mean_ - old_mean) / sigma_;

  // C^(-1/2) y from the last decomposition.
  const Vector whitened = separable_ ? Vector(y.cwiseQuotient(D_)) : Vector(B_ * (B_.transpose() * y).cwiseQuotient(D_));
  ps_ = (1 - p.cs) * ps_ + std::sqrt(p.cs * (2 - p.cs) * p.mueff) * whitened;
  const double ps_norm = ps_.norm();
  const double decay = 1 - std::pow(1 - p.cs, 2.0 * static_cast<double>(generation_));
  const bool hsig = ps_norm / std::sqrt(decay) / p.chi_n < 1.4 + 2.0 / (n_ + 1);
  pc_ = (1 - p.cc) * pc_ + (hsig ? std::sqrt(p.cc * (2 - p.cc) * p.mueff) : 0.0) * y;

  // Without hsig the rank-one term lacks the variance that pc dropped; add it back (Hansen, eq. 47).
  const double c1a = p.c1 * (1 - (hsig ? 0.0 : 1.0) * p.cc * (2 - p.cc));
  if (separable_) {
    Vector c = D_.cwiseAbs2() * (1 - c1a - p.cmu) + p.c1 * pc_.cwiseAbs2() +
               p.cmu * (steps.cwiseAbs2() * p.weights);
    D_ = c.cwiseMax(1e-300).cwiseSqrt();
  } else {
    C_ *= 1 - c1a - p.cmu;
    C_.noalias() += p.c1 * pc_ * pc_.transpose();
    C_.noalias() += p.cmu * steps * p.weights.asDiagonal() * steps.transpose();
  }

  sigma_ *= std::exp(std::min(1.0, (p.cs / p.damps) * (ps_norm / p.chi_n - 1)));

  if (separable_) return;
  const double gap = 0.5 * static_cast<double>(lambda) / (p.c1 + p.cmu) / n_;
  if (static_cast<double>(evaluations_ - decomposed_at_) >= gap) decompose();
}

void CmaEs::decompose() {
  C_ = 0.5 * (C_ + C_.transpose());
  Eigen::SelfAdjointEigenSolver<Matrix> eig(C_);
  B_ = eig.eigenvectors();
  D_ = eig.eigenvalues().cwiseMax(1e-300).cwiseSqrt();
  decomposed_at_ = evaluations_;
}

bool CmaEs::converged() const {
  const double dmax = D_.maxCoeff(), dmin = D_.minCoeff();
  return (dmax * dmax) / (dmin * dmin) > 1e14 || sigma_ * dmax < 1e-11;
}

std::vector<double> CmaEs::state() const {
  std::vector<double> s;
  const std::size_t n = static_cast<std::size_t>(n_);
  s.reserve(4 + 4 * n + (separable_ ? 0 : 2 * n * n));
  s.push_back(sigma_);
  s.push_back(static_cast<double>(generation_));
  s.push_back(static_cast<double>(evaluations_));
  s.push_back(static_cast<double>(decomposed_at_));
  for (const Vector* v : {&mean_, &pc_, &ps_, &D_}) s.insert(s.end(), v->data(), v->data() + n);
  if (!separable_)
    for (const Matrix* m : {&C_, &B_}) s.insert(s.end(), m->data(), m->data() + n * n);
  return s;
}

void CmaEs::restore(const std::vector<double>& s) {
  const std::size_t n = static_cast<std::size_t>(n_);
  const std::size_t expected = 4 + 4 * n + (separable_ ? 0 : 2 * n * n);
  if (s.size() != expected)
    throw InputError("CMA-ES state of " + std::to_string(s.size()) + " numbers, expected " + std::to_string(expected) +
                     " for " + std::to_string(n) + " genes" + (separable_ ? " (separable)" : ""));
  for (double v : s)
    if (!std::isfinite(v)) throw InputError("CMA-ES state holds a non-finite number");
  if (!(s[0] > 0)) throw InputError("CMA-ES state: the step size is not positive");
  std::size_t at = 0;
  sigma_ = s[at++];
  generation_ = static_cast<std::uint64_t>(s[at++]);
  evaluations_ = static_cast<std::uint64_t>(s[at++]);
  decomposed_at_ = static_cast<std::uint64_t>(s[at++]);
  for (Vector* v : {&mean_, &pc_, &ps_, &D_}) {
    *v = Eigen::Map<const Vector>(s.data() + at, n_);
    at += n;
  }
  if (separable_) return;
  for (Matrix* m : {&C_, &B_}) {
    *m = Eigen::Map<const Matrix>(s.data() + at, n_, n_);
    at += n * n;
  }
}

}  // namespace mlei::qd
