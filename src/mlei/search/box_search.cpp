#include "mlei/search/box_search.hpp"

#include <cmath>
#include <limits>
#include <nlopt.hpp>

#include "mlei/core/error.hpp"
#include "mlei/core/parallel.hpp"
#include "mlei/core/random.hpp"

namespace mlei::search {

namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();

// The acquisition of one prior at unit-cube points; remembers the best point it was asked about,
// so an NLopt failure (roundoff, forced stop) never loses the progress made.
struct Objective {
  const gp::GaussianProcess* gp;
  const prior::Prior* prior;
  const Box* space;
  const acquisition::AcquisitionSpec* acq;
  double best_value = kNegInf;
  Vector best_u;

  double operator()(const Vector& u) {
    double prior_value = (*prior)(space->from_unit(u));
    gp::Prediction pr = gp->predict(u, prior_value);
    double sigma = std::sqrt(pr.variance);
    double v = acquisition::acquisition_value(*acq, pr.mean, sigma, gp->best_reward());
    if (v > best_value || best_u.size() == 0) {
      best_value = v;
      best_u = u;
    }
    return v;
  }
};

double nlopt_objective(unsigned n, const double* x, double* grad, void* data) {
  (void)grad;  // derivative-free algorithms only
  Vector u = Eigen::Map<const Vector>(x, n);
  double v = (*static_cast<Objective*>(data))(u);
  // NLopt needs finite values; -inf (EI exactly 0) becomes a very low finite value.
  return std::isfinite(v) ? v : -1e300;
}

void run_nlopt(nlopt::algorithm algorithm, Objective& objective, Vector start, int max_evaluations) {
  const unsigned d = static_cast<unsigned>(start.size());
  nlopt::opt opt(algorithm, d);
  opt.set_lower_bounds(std::vector<double>(d, 0.0));
  opt.set_upper_bounds(std::vector<double>(d, 1.0));
  opt.set_max_objective(nlopt_objective, &objective);
  opt.set_maxeval(max_evaluations);
  opt.set_xtol_rel(1e-8);
  std::vector<double> x(start.data(), start.data() + d);
  for (double& v : x) v = std::clamp(v, 0.0, 1.0);
  double f = 0;
  try {
    opt.optimize(x, f);
  } catch (const std::exception&) {
    // Roundoff-limited or similar: the objective kept the best point it saw.
  }
}

BoxSearchResult search_one(const gp::GaussianProcess& gp, const prior::Prior& prior, const Box& space,
                           const acquisition::AcquisitionSpec& acq, const BoxSearchOptions& o, Rng& rng) {
  const int d = gp.dim();
  Objective objective{&gp, &prior, &space, &acq, kNegInf, Vector()};
  run_nlopt(nlopt::GN_DIRECT_L, objective, Vector::Constant(d, 0.5), o.global_evaluations);
  std::vector<Vector> starts;
  if (objective.best_u.size() > 0) starts.push_back(objective.best_u);
  if (gp.size() > 0) {  // the best observation: EI is often highest close to it
    Eigen::Index i;
    gp.rewards().maxCoeff(&i);
    starts.push_back(gp.points().col(i));
  }
  for (int r = 0; r < o.local_restarts; ++r) starts.push_back(rng.uniform(Vector::Zero(d), Vector::Ones(d)));
  // BOBYQA needs at least 2 dimensions; a 1-D problem is refined with Sbplx.
  nlopt::algorithm local = d >= 2 ? nlopt::LN_BOBYQA : nlopt::LN_SBPLX;
  for (const Vector& s : starts) run_nlopt(local, objective, s, o.local_evaluations);
  BoxSearchResult r;
  r.u = objective.best_u;
  r.best.acquisition = objective.best_value;
  return r;
}

// The best of one shared set of random points, for every prior of the choice.
BoxSearchResult random_search(const std::vector<const gp::GaussianProcess*>& gps,
                              const std::vector<prior::PriorPtr>& priors, const Box& space,
                              const acquisition::PriorChoice& choice, const acquisition::AcquisitionSpec& acq,
                              const BoxSearchOptions& o, std::uint64_t seed, int threads) {
  const int d = space.dim();
  Rng rng(seed, {stream_tag("rand")});
  const gp::GaussianProcess& any = *gps[static_cast<std::size_t>(choice.priors.front())];
  const int local = any.size() > 0 ? o.local_candidates : 0;
  const int count = o.random_candidates + local;
  Matrix U(d, count), X(d, count);
  for (int i = 0; i < o.random_candidates; ++i) U.col(i) = rng.uniform(Vector::Zero(d), Vector::Ones(d));
  if (local > 0) {
    Eigen::Index b;
    any.rewards().maxCoeff(&b);  // the GPs share their observations
    const Vector centre = any.points().col(b);
    for (int i = o.random_candidates; i < count; ++i) {
      Vector u = centre;
      for (int k = 0; k < d; ++k) u[k] += o.local_scale * rng.normal();
      U.col(i) = u.cwiseMax(0.0).cwiseMin(1.0);
    }
  }
  for (int i = 0; i < count; ++i) X.col(i) = space.from_unit(U.col(i));
  const std::size_t m = choice.priors.size();
  std::vector<BoxSearchResult> results(m);
  parallel_for(m, threads, [&](std::size_t c) {
    const auto p = static_cast<std::size_t>(choice.priors[c]);
    const gp::GaussianProcess& gp = *gps[p];
    Vector mean, variance;
    gp.predict(U, priors[p]->evaluate(X), mean, variance);
    BoxSearchResult& r = results[c];
    r.best.prior = choice.priors[c];
    r.best.acquisition = kNegInf;
    for (int i = 0; i < count; ++i) {
      const double sigma = std::sqrt(variance[i]);
      const double v = acquisition::acquisition_value(acq, mean[i], sigma, gp.best_reward());
      if (v > r.best.acquisition || r.u.size() == 0) {
        r.best.acquisition = v;
        r.u = U.col(i);
      }
    }
    r.best.score = choice.log_weights[c] + r.best.acquisition;
  });
  std::size_t best = 0;
  for (std::size_t c = 1; c < m; ++c)
    if (results[c].best.score > results[best].best.score) best = c;
  return results[best];
}

}  // namespace

BoxStrategy parse_box_strategy(const std::string& name) {
  if (name == "direct-bobyqa") return BoxStrategy::kDirectBobyqa;
  if (name == "random") return BoxStrategy::kRandomCandidates;
  throw InputError("unknown box search '" + name + "' (expected direct-bobyqa or random)");
}

std::string to_string(BoxStrategy strategy) {
  return strategy == BoxStrategy::kDirectBobyqa ? "direct-bobyqa" : "random";
}

BoxSearchResult maximize_box(const std::vector<const gp::GaussianProcess*>& gps,
                             const std::vector<prior::PriorPtr>& priors, const Box& space,
                             const acquisition::PriorChoice& choice, const acquisition::AcquisitionSpec& acq,
                             const BoxSearchOptions& options, std::uint64_t seed, int threads) {
  require(priors.size() == gps.size(), "box search: one prior per GP is needed");
  for (const auto& p : priors) require(p != nullptr, "box search: a prior is null");
  require(!choice.priors.empty(), "box search: no prior to search");
  require(options.global_evaluations > 0 && options.local_evaluations > 0 && options.local_restarts >= 0 &&
              options.random_candidates > 0 && options.local_candidates >= 0 && options.local_scale > 0,
          "box search: evaluation budgets must be positive");
  for (int p : choice.priors)
    require(p >= 0 && p < static_cast<int>(gps.size()), "box search: prior index out of range");
  if (options.strategy == BoxStrategy::kRandomCandidates)
    return random_search(gps, priors, space, choice, acq, options, seed, threads);
  const std::size_t m = choice.priors.size();
  std::vector<BoxSearchResult> results(m);
  parallel_for(m, threads, [&](std::size_t c) {
    int p = choice.priors[c];
    require(p >= 0 && p < static_cast<int>(gps.size()), "box search: prior index out of range");
    require(gps[p]->dim() == space.dim(), "box search: GP and space dimensions differ");
    Rng rng(seed, {static_cast<std::uint64_t>(p)});
    results[c] = search_one(*gps[p], *priors[static_cast<std::size_t>(p)], space, acq, options, rng);
    results[c].best.prior = p;
    results[c].best.score = choice.log_weights[c] + results[c].best.acquisition;
  });
  std::size_t best = 0;
  for (std::size_t c = 1; c < m; ++c)
    if (results[c].best.score > results[best].best.score) best = c;
  return results[best];
}

}  // namespace mlei::search
