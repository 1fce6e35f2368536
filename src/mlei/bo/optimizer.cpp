#include "mlei/bo/optimizer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "mlei/bo/options_json.hpp"
#include "mlei/core/enum_names.hpp"
#include "mlei/core/error.hpp"
#include "mlei/core/parallel.hpp"
#include "mlei/core/random.hpp"
#include "mlei/selection/registry.hpp"

namespace mlei::bo {

namespace {
// Stream identifiers for derive_seed, so each use of randomness has its own stream.
enum Stream : std::uint64_t { kInitial = 1, kSelection = 2, kSearch = 3 };

// The population standard deviation of the values `known` marks in columns [first, first + count).
// The mean and the standard deviation of the values priors first..first+count-1 know.
struct KnownMoments {
  double mean, spread;
};
KnownMoments known_moments(const Matrix& values, const search::CandidateMask& known, Eigen::Index first,
                           Eigen::Index count) {
  double n = 0, sum = 0, sum2 = 0;
  for (Eigen::Index p = first; p < first + count; ++p)
    for (Eigen::Index i = 0; i < values.rows(); ++i)
      if (known(i, p)) n += 1, sum += values(i, p), sum2 += values(i, p) * values(i, p);
  return {sum / n, std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n)))};
}
}  // namespace

constexpr NameTable<RepeatRule, 3> kRepeatRules{
    {{RepeatRule::kNewPair, "pair"}, {RepeatRule::kNewCandidate, "candidate"}, {RepeatRule::kAllow, "allow"}}};
constexpr NameTable<SignalScale, 2> kSignalScales{
    {{SignalScale::kAbsolute, "absolute"}, {SignalScale::kPriorSpread, "prior-spread"}}};
constexpr NameTable<RewardUnit, 2> kRewardUnits{
    {{RewardUnit::kAbsolute, "absolute"}, {RewardUnit::kPriorSpread, "prior-spread"}}};

RepeatRule parse_repeat_rule(const std::string& name) { return parse_name(kRepeatRules, name, "repeat rule"); }
std::string to_string(RepeatRule rule) { return name_of(kRepeatRules, rule); }
SignalScale parse_signal_scale(const std::string& name) { return parse_name(kSignalScales, name, "signal scale"); }
std::string to_string(SignalScale scale) { return name_of(kSignalScales, scale); }
RewardUnit parse_reward_unit(const std::string& name) { return parse_name(kRewardUnits, name, "reward unit"); }
std::string to_string(RewardUnit unit) { return name_of(kRewardUnits, unit); }

void Options::validate(int num_priors) const {
  require(num_priors > 0, "BO: at least one prior is needed (use a zero prior for plain BO)");
  option_table().check_ranges(*this);  // every single number's range (options_json.cpp)
  require(fit.length_scale_prior_shape == 0 || fit.length_scale_prior_rate > 0,
          "BO: with length_scale_prior_shape > 0, length_scale_prior_rate must be > 0");
  gp::initial_log_params(1, fit);  // throws on bad initial hyper-parameters
  selection::make_strategy(selection, selection_options)->check(num_priors, acquisition, gap.is_exact());
  const bool ucb = acquisition.kind == acquisition::AcquisitionKind::kUcb;
  require(likelihood_groups.empty() || static_cast<int>(likelihood_groups.size()) == num_priors,
          "BO: likelihood_groups has " + std::to_string(likelihood_groups.size()) + " entries for " +
              std::to_string(num_priors) + " priors");
  require(policy_groups.empty() || static_cast<int>(policy_groups.size()) == num_priors,
          "BO: policy_groups has " + std::to_string(policy_groups.size()) + " entries for " +
              std::to_string(num_priors) + " priors");
  require(policy_spread.empty() || static_cast<int>(policy_spread.size()) == num_priors,
          "BO: policy_spread has " + std::to_string(policy_spread.size()) + " entries for " +
              std::to_string(num_priors) + " priors");
  gap.validate();
  if (!gap.is_exact()) {
    require(!ucb, "BO: the gap prior integrates the gap into EI; it cannot be used with UCB (use gap = exact)");
  }
}

Optimizer::Optimizer(Box space, std::vector<prior::PriorPtr> priors, Options options,
                     std::vector<prior::DensityPtr> densities)
    : space_(std::move(space)), priors_(std::move(priors)), densities_(std::move(densities)), options_(options) {
  make_models();
  require(options_.initial_samples >= 1,
          "BO: a continuous search needs initial_samples >= 1 (starting from the prior's best needs candidates)");
  require(!strategy_->needs_candidates(), "BO: selection '" + options_.selection + "' needs a finite candidate set");
  require(!options_.gap.shrink,
          "BO: gap_shrinkage shrinks the priors' values on a finite candidate set; a continuous "
          "search has none");
  // A continuous prior's value at x is about the policy x itself: there is no other policy there.
  for (double s : options_.policy_spread)
    require(s == 0, "BO: policy_spread is for finite candidate sets whose priors hold their own policies");
  strategy_->prepare(problem());
}

Optimizer::Optimizer(Box space, Matrix candidates, std::vector<prior::PriorPtr> priors, Options options,
                     std::vector<prior::DensityPtr> densities)
    : space_(std::move(space)), priors_(std::move(priors)), densities_(std::move(densities)), options_(options) {
  make_models();
  require(candidates.rows() == space_.dim(), "BO: candidates have " + std::to_string(candidates.rows()) +
                                                 " dimensions, the space " + std::to_string(space_.dim()));
  require(candidates.cols() > 0, "BO: the candidate set is empty");
  Matrix U(candidates.rows(), candidates.cols());
  for (Eigen::Index i = 0; i < candidates.cols(); ++i) {
    require(space_.contains(candidates.col(i)), "BO: candidate " + std::to_string(i) + " lies outside the space");
    U.col(i) = space_.to_unit(candidates.col(i));
  }
  // Priors are looked up once here, never again during the search.
  const Eigen::Index N = candidates.cols(), P = static_cast<Eigen::Index>(priors_.size());
  Matrix values(N, P);
  search::CandidateMask known(N, P);
  parallel_for(priors_.size(), options_.threads, [&](std::size_t p) {
    const auto j = static_cast<Eigen::Index>(p);
    // Only what the search needs: the values a prior knows. An imputation (a map's empty cell)
    // is computed in tell(), if ever that candidate is run.
    std::vector<Eigen::Index> rows;
    for (Eigen::Index i = 0; i < N; ++i) {
      known(i, j) = priors_[p]->knows(candidates.col(i));
      if (known(i, j)) rows.push_back(i);
    }
    // One batched call (Prior::evaluate) for the values it knows: a prior that computes them in
    // bulk (a simulator, a Python function) is then called once.
    Matrix X(candidates.rows(), static_cast<Eigen::Index>(rows.size()));
    for (std::size_t k = 0; k < rows.size(); ++k) X.col(static_cast<Eigen::Index>(k)) = candidates.col(rows[k]);
    const Vector v = priors_[p]->evaluate(X);
    require(v.size() == X.cols(), "BO: prior '" + priors_[p]->name() + "' gave " + std::to_string(v.size()) +
                                      " values for " + std::to_string(X.cols()) + " candidates");
    prior::require_finite_values(*priors_[p], X, v, "on the candidate set");
    values.col(j).setZero();
    for (std::size_t k = 0; k < rows.size(); ++k) values(rows[k], j) = v[static_cast<Eigen::Index>(k)];
  });
  require(values.allFinite(), "BO: a prior gave a non-finite value on the candidate set");
  for (Eigen::Index p = 0; p < P; ++p)
    require(known.col(p).any(), "BO: prior '" + priors_[static_cast<std::size_t>(p)]->name() +
                                    "' knows none of the candidates (a map fills none of their cells)");
  if (options_.reward_unit == RewardUnit::kPriorSpread) {
    // One unit for all priors: a unit per prior would shift their log-likelihoods by different
    // amounts (n log unit) and so change MLEI's choice.
    const double spread = known_moments(values, known, 0, P).spread;
    if (spread > 0 && std::isfinite(spread)) unit_ = spread;
    values /= unit_;
  }
  if (options_.signal_scale == SignalScale::kPriorSpread) {
    for (Eigen::Index p = 0; p < P; ++p) {
      const double spread = known_moments(values, known, p, 1).spread;
      if (spread > 0) set_signal_std(static_cast<std::size_t>(p), options_.fit.initial_signal_std * spread);
    }
  }
  if (options_.gap.shrink) shrink_priors_to_mean(values, known);
  candidate_x_ = std::move(candidates);
  offered_ = known;
  candidates_.emplace(std::move(U), std::move(values), std::move(known));
  strategy_->prepare(problem());
}

void Optimizer::make_models() {
  options_.validate(static_cast<int>(priors_.size()));
  strategy_ = selection::make_strategy(options_.selection, options_.selection_options);
  components_ = options_.gap.size();
  for (const auto& d : densities_) {
    require(d != nullptr, "BO: a density is null");
    require(d->dim() == space_.dim(), "BO: density '" + d->name() + "' has " + std::to_string(d->dim()) +
                                          " dimensions, the space " + std::to_string(space_.dim()));
  }
  for (const auto& p : priors_) {
    require(p != nullptr, "BO: a prior is null");
    for (double delta : options_.gap.stds) {
      gps_.emplace_back(gp::Kernel(options_.kernel, space_.dim()), options_.noise_variance, options_.prior_scaling,
                        delta * delta);
      fits_.push_back(options_.fit);
      gps_.back().set_hyperparameters(gp::initial_log_params(space_.dim(), options_.fit), options_.noise_variance);
    }
    gap_log_weights_.push_back(options_.gap.log_weights());
  }
}

void Optimizer::shrink_priors_to_mean(const Matrix& values, const search::CandidateMask& known) {
  for (Eigen::Index p = 0; p < values.cols(); ++p) {
    const KnownMoments m = known_moments(values, known, p, 1);
    if (!(m.spread > 0)) continue;  // a constant prior ranks nothing: shrunk it would be the same
    for (std::size_t k = 0; k < static_cast<std::size_t>(components_); ++k)
      gps_[gp_index(static_cast<std::size_t>(p), k)].shrink_to_mean(m.mean, m.spread * m.spread);
  }
}

selection::Problem Optimizer::problem() const {
  selection::Problem p;
  p.num_priors = static_cast<int>(priors_.size());
  p.acquisition = options_.acquisition;
  p.likelihood_groups = &options_.likelihood_groups;
  p.policy_groups = &options_.policy_groups;
  p.first_trial = options_.first_trial;
  p.threads = options_.threads;
  if (candidates_) {
    p.candidates = &*candidates_;
    p.candidate_points = &candidate_x_;
  }
  p.space = &space_;
  p.priors = &priors_;
  p.densities = &densities_;
  p.box_search = options_.box_search;
  p.kernel = options_.kernel;
  p.noise_variance = options_.noise_variance;
  p.fit = options_.fit;
  p.unit = unit_;
  p.policy_spread = &options_.policy_spread;
  return p;
}

void Optimizer::set_signal_std(std::size_t p, double sf) {
  for (std::size_t k = 0; k < static_cast<std::size_t>(components_); ++k) {
    const std::size_t j = gp_index(p, k);
    fits_[j].initial_signal_std = sf;
    gps_[j].set_hyperparameters(gp::initial_log_params(space_.dim(), fits_[j]), options_.noise_variance);
  }
}

const gp::GaussianProcess& Optimizer::model(int p) const {
  const std::vector<double>& w = gap_log_weights(p);
  const auto k = static_cast<int>(std::max_element(w.begin(), w.end()) - w.begin());  // the first maximum
  return model(p, k);
}

const gp::GaussianProcess& Optimizer::model(int p, int k) const {
  require(p >= 0 && p < static_cast<int>(priors_.size()) && k >= 0 && k < components_,
          "BO: model(" + std::to_string(p) + ", " + std::to_string(k) + ") is not one of the " +
              std::to_string(priors_.size()) + " priors x " + std::to_string(components_) + " gap values");
  return gps_[gp_index(static_cast<std::size_t>(p), static_cast<std::size_t>(k))];
}

std::vector<search::PriorModel> Optimizer::prior_models() const {
  std::vector<search::PriorModel> out(priors_.size());
  for (std::size_t p = 0; p < priors_.size(); ++p) {
    for (std::size_t k = 0; k < static_cast<std::size_t>(components_); ++k)
      out[p].components.push_back(&gps_[gp_index(p, k)]);
    out[p].log_weights = gap_log_weights_[p];
  }
  return out;
}

std::vector<double> Optimizer::weigh_priors(Suggestion& s) {
  const std::size_t P = priors_.size(), K = static_cast<std::size_t>(components_);
  // Per gap value: every prior's log-likelihood, and its group's (the sum over the group).
  std::vector<std::vector<double>> own(K, std::vector<double>(P)), pooled(K);
  for (std::size_t k = 0; k < K; ++k) {
    for (std::size_t p = 0; p < P; ++p) own[k][p] = gps_[gp_index(p, k)].log_likelihood();
    pooled[k] = acquisition::pool_log_likelihoods(own[k], options_.likelihood_groups, options_.group_pooling);
  }
  std::vector<double> group(P);
  for (std::size_t p = 0; p < P; ++p) {
    std::vector<double> of_own(K), of_group(K);
    for (std::size_t k = 0; k < K; ++k) of_own[k] = own[k][p], of_group[k] = pooled[k][p];
    s.log_likelihoods.push_back(integrate_gap(options_.gap, of_own).log_marginal);
    const GapPosterior post = integrate_gap(options_.gap, of_group);
    group[p] = post.log_marginal;
    gap_log_weights_[p] = post.log_weights;
    if (K > 1) s.gap_stds.push_back(post.mean_std);
  }
  return group;
}

Suggestion Optimizer::random_suggestion() {
  Rng rng(options_.seed, {kInitial, static_cast<std::uint64_t>(observations())});
  Suggestion s;
  s.random = true;
  if (finite()) {
    // Among the candidates some prior still offers (all of them once every one was tried).
    std::vector<long> open;
    for (Eigen::Index i = 0; i < offered_.rows(); ++i)
      if (offered_.row(i).any()) open.push_back(static_cast<long>(i));
    const std::size_t n = open.empty() ? static_cast<std::size_t>(candidate_x_.cols()) : open.size();
    const std::size_t k = rng.index(n);
    s.candidate = open.empty() ? static_cast<long>(k) : open[k];
    s.x = candidate_x_.col(s.candidate);
  } else {
    const std::optional<Vector> drawn = strategy_->initial_point(problem(), rng);
    s.x = drawn ? *drawn : rng.uniform(space_.lower(), space_.upper());
  }
  return s;
}

// With no observation EI has no incumbent: like Intelligent Trial & Error, the first trial is the
// candidate the priors predict best, as the rule defines it (every prior has likelihood 1).
Suggestion Optimizer::prior_best_suggestion() const {
  Suggestion s;
  s.log_likelihoods.assign(priors_.size(), 0.0);
  const search::SearchResult r = strategy_->first_trial(problem(), offered_, Rng(options_.seed, {kSelection, 0}));
  require(r.candidate >= 0, "BO: the chosen prior offers no candidate");
  s.prior = r.prior;
  s.candidate = r.candidate;
  s.x = candidate_x_.col(s.candidate);
  s.acquisition = r.acquisition * unit_;  // the prior's prediction, in rewards
  s.score = s.acquisition;
  return s;
}

std::vector<std::size_t> Optimizer::identical_fits() const {
  // Two GPs fit alike when their residuals, the extra covariance of their observations (the
  // variances and the gap), their start (warm: their current hyper-parameters) and their fit
  // options are the same; they share the points (every GP holds every observation).
  auto same = [&](std::size_t a, std::size_t b) {
    const gp::GaussianProcess &x = gps_[a], &y = gps_[b];
    return x.residuals() == y.residuals() && x.extra_variances() == y.extra_variances() &&
           x.gap_variance() == y.gap_variance() && x.noise_variance() == y.noise_variance() &&
           x.prior_scaling() == y.prior_scaling() && x.kernel().log_params() == y.kernel().log_params() &&
           (!x.prior_scaling().active() || x.prior_values() == y.prior_values()) &&
           fits_[a].initial_signal_std == fits_[b].initial_signal_std;
  };
  std::vector<std::size_t> first(gps_.size());
  std::vector<std::size_t> representatives;
  for (std::size_t j = 0; j < gps_.size(); ++j) {
    first[j] = j;
    for (std::size_t r : representatives)
      if (same(r, j)) {
        first[j] = r;
        break;
      }
    if (first[j] == j) representatives.push_back(j);
  }
  return first;
}

bool Optimizer::same_policy(int p, int q) const {
  if (p == q) return true;
  if (p < 0 || q < 0 || options_.policy_groups.empty()) return false;
  return options_.policy_groups[static_cast<std::size_t>(p)] == options_.policy_groups[static_cast<std::size_t>(q)];
}

void Optimizer::fit_models() {
  if (fitted_ || !options_.fit_hyperparameters) return;
  if (options_.share_hyperparameters) {  // one set per gap value, shared by the priors
    for (std::size_t k = 0; k < static_cast<std::size_t>(components_); ++k) {
      std::vector<gp::GaussianProcess*> all;
      for (std::size_t p = 0; p < priors_.size(); ++p) all.push_back(&gps_[gp_index(p, k)]);
      gp::fit_shared_hyperparameters(all, fits_[gp_index(0, k)]);
    }
  } else {
    // GPs that hold the same data from the same start (the priors of one situation all told its
    // predictions, say) would be fitted to the same result: fit one of each and give the others its
    // hyper-parameters, which is the same arithmetic.
    const std::vector<std::size_t> first = identical_fits();
    std::vector<std::size_t> distinct;
    for (std::size_t j = 0; j < gps_.size(); ++j)
      if (first[j] == j) distinct.push_back(j);
    parallel_for(distinct.size(), options_.threads,
                 [&](std::size_t i) { gp::fit_hyperparameters(gps_[distinct[i]], fits_[distinct[i]]); });
    parallel_for(gps_.size(), options_.threads, [&](std::size_t j) {
      if (first[j] != j)
        gps_[j].set_hyperparameters(gps_[first[j]].kernel().log_params(), gps_[first[j]].noise_variance());
    });
  }
  strategy_->fit(problem());
  fitted_ = true;
}

Suggestion Optimizer::ask() {
  if (pending_) return *pending_;
  auto start = std::chrono::steady_clock::now();
  Suggestion s;
  if (observations() < options_.initial_samples) {
    s = random_suggestion();
  } else if (observations() == 0) {
    s = prior_best_suggestion();
  } else {
    // All or nothing: what the fit and the weighing change in the models is put back if anything
    // after them throws (a prior's exception in the search, Ctrl-C from Python: Interrupted), so
    // that a failed ask leaves the optimiser exactly as it was.
    std::vector<gp::GaussianProcess> gps = gps_;
    selection::StrategyPtr strategy = strategy_;
    std::vector<std::vector<double>> gap_log_weights = gap_log_weights_;
    const bool fitted = fitted_;
    try {
      s = search_step();
    } catch (...) {
      gps_.swap(gps);
      strategy_.swap(strategy);
      gap_log_weights_.swap(gap_log_weights);
      fitted_ = fitted;
      throw;
    }
  }
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  pending_ = s;
  return s;
}

Suggestion Optimizer::search_step() {
  Suggestion s;
  fit_models();
  // log EI + w log-likelihood (of the prior's group when priors are pooled), the gap integrated out
  // of both; what the weights mean is the rule's.
  std::vector<double> weights = weigh_priors(s);
  for (double& w : weights) w *= options_.likelihood_weight;
  const std::vector<search::PriorModel> models = prior_models();
  const auto t = static_cast<std::uint64_t>(observations());
  selection::Step step{models, weights, &offered_, Rng(options_.seed, {kSelection, t}),
                       derive_seed(options_.seed, {kSearch, t})};
  const selection::Problem problem = this->problem();
  Vector u;
  search::SearchResult r = strategy_->select(problem, step, u);
  if (finite()) {
    if (r.candidate < 0) {  // every pair the chosen priors know was evaluated: allow repeats
      step.offered = &candidates_->known();
      r = strategy_->select(problem, step, u);
      s.repeat = true;
    }
    s.x = candidate_x_.col(r.candidate);
  } else {
    s.x = space_.from_unit(u).cwiseMax(space_.lower()).cwiseMin(space_.upper());
  }
  s.prior = r.prior;
  s.candidate = r.candidate;
  s.acquisition = r.acquisition;
  s.score = r.score;
  return s;
}

void Optimizer::tell(const Vector& x, double reward) {
  tell(x, reward, std::vector<double>(priors_.size(), std::numeric_limits<double>::quiet_NaN()));
}

void Optimizer::tell(const Vector& x, double reward, const std::vector<double>& predictions) {
  require(predictions.size() == priors_.size(), "BO: tell() got " + std::to_string(predictions.size()) +
                                                    " predictions for " + std::to_string(priors_.size()) + " priors");
  for (double v : predictions)
    require(std::isnan(v) || std::isfinite(v), "BO: tell() got an infinite prediction (NaN means none)");
  require(x.size() == space_.dim(), "BO: tell() got a point of " + std::to_string(x.size()) +
                                        " dimensions, the space has " + std::to_string(space_.dim()));
  require(x.allFinite(), "BO: tell() got a point with a non-finite coordinate");
  require(space_.contains(x), "BO: tell() got a point outside the search space");
  require(std::isfinite(reward), "BO: the reward of episode " + std::to_string(observations() + 1) +
                                     " is not finite (" + std::to_string(reward) + "); rewards must be numbers");
  // Evaluate every prior before touching any GP, so a failing prior leaves the state unchanged.
  // The values are in the models' unit (the candidate set's are already).
  const bool asked = pending_ && pending_->x == x;
  std::vector<prior::PriorValue> prior_values(priors_.size());
  // For a rule with a model of its own: every prior's value and its variance there.
  selection::Observation observed;
  observed.values.resize(static_cast<Eigen::Index>(priors_.size()));
  observed.variances.resize(static_cast<Eigen::Index>(priors_.size()));
  for (std::size_t p = 0; p < priors_.size(); ++p) {
    const auto j = static_cast<Eigen::Index>(p);
    const bool predicted = !std::isnan(predictions[p]);
    if (predicted) {
      prior_values[p] = {predictions[p] / unit_, std::pow(options_.prediction_std / unit_, 2), true};
    } else if (asked && pending_->candidate >= 0 && candidates_->known()(pending_->candidate, j)) {
      prior_values[p] = {candidates_->prior_values()(pending_->candidate, j), 0.0, true};
    } else {
      prior_values[p] = priors_[p]->value_at(x);
      prior::require_finite_values(*priors_[p], x, Vector::Constant(1, prior_values[p].value), "at the told point");
      require(std::isfinite(prior_values[p].variance) && prior_values[p].variance >= 0,
              "BO: prior '" + priors_[p]->name() + "' gave a variance that is not finite and >= 0 at the told point");
      prior_values[p].value /= unit_;
      prior_values[p].variance /= unit_ * unit_;
    }
    observed.values[j] = prior_values[p].value;
    observed.variances[j] = prior_values[p].variance;
    const bool own_policy = asked && same_policy(pending_->prior, static_cast<int>(p));
    if (!own_policy && !predicted && !options_.policy_spread.empty())
      prior_values[p].variance += options_.policy_spread[p] * options_.policy_spread[p] / (unit_ * unit_);
  }
  // All GPs or none: a GP that fails to add the point is rolled back with the others.
  Vector u = space_.to_unit(x);
  std::vector<gp::GaussianProcess> updated = gps_;
  for (std::size_t p = 0; p < priors_.size(); ++p)
    for (std::size_t k = 0; k < static_cast<std::size_t>(components_); ++k)
      updated[gp_index(p, k)].add(u, reward / unit_, prior_values[p].value, prior_values[p].variance);
  observed.u = u;
  observed.reward = reward / unit_;
  observed.asked_prior = asked ? pending_->prior : -1;
  observed.all_predicted = std::none_of(predictions.begin(), predictions.end(), [](double v) { return std::isnan(v); });
  // The rule takes it in place (a reference to it stays valid), and is put back if it throws.
  selection::StrategyPtr before = strategy_;
  try {
    strategy_->observe(problem(), observed);
  } catch (...) {
    strategy_.swap(before);
    throw;
  }
  gps_.swap(updated);
  if (asked) withdraw(*pending_);

  TraceEntry e;
  if (asked) static_cast<Suggestion&>(e) = *pending_;
  e.x = x;
  e.iteration = observations() + 1;
  e.reward = reward;
  e.best_reward = trace_.empty() ? reward : std::max(trace_.back().best_reward, reward);
  trace_.push_back(std::move(e));
  pending_.reset();
  fitted_ = false;
}

void Optimizer::withdraw(const Suggestion& s) {
  if (!finite() || s.candidate < 0 || options_.repeats == RepeatRule::kAllow) return;
  if (options_.repeats == RepeatRule::kNewCandidate || s.prior < 0) {
    offered_.row(s.candidate).setConstant(false);  // a random trial has no prior: withdraw it from all
  } else {
    for (Eigen::Index p = 0; p < offered_.cols(); ++p)
      if (same_policy(s.prior, static_cast<int>(p))) offered_(s.candidate, p) = false;
  }
}

const Trace& Optimizer::run(const std::function<double(const Vector&)>& objective, int budget) {
  require(budget >= 0, "BO: budget must be >= 0");
  for (int t = 0; t < budget; ++t) {
    Suggestion s = ask();
    tell(s.x, objective(s.x));
  }
  return trace_;
}

double Optimizer::best_reward() const {
  require(!trace_.empty(), "BO: no observation yet");
  return trace_.back().best_reward;
}

Vector Optimizer::best_x() const {
  require(!trace_.empty(), "BO: no observation yet");
  const TraceEntry* best = &trace_.front();
  for (const auto& e : trace_)
    if (e.reward > best->reward) best = &e;
  return best->x;
}

}  // namespace mlei::bo
