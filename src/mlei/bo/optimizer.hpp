#pragma once
// The Bayesian optimiser with automatic prior selection (paper Procedure 1), as ask / tell:
//
//   mlei::bo::Optimizer opt(space, priors, options);
//   for (int t = 0; t < budget; ++t) {
//     mlei::bo::Suggestion s = opt.ask();     // next policy (and the prior that chose it)
//     opt.tell(s.x, run_on_robot(s.x));       // its measured reward
//   }
//
// One GP per prior holds the same observations. Each ask() after the initial random trials
// fits every GP's hyper-parameters (RPROP), computes every prior's log-likelihood once, and
// maximises the acquisition of the prior selection strategy (MLEI by default) over a
// continuous box (NLopt) or a finite candidate set (exhaustive). Deterministic for a seed,
// whatever the thread count.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mlei/acquisition/acquisition.hpp"
#include "mlei/bo/gap_prior.hpp"
#include "mlei/bo/trace.hpp"
#include "mlei/core/box.hpp"
#include "mlei/gp/fit.hpp"
#include "mlei/gp/gaussian_process.hpp"
#include "mlei/prior/density.hpp"
#include "mlei/prior/prior.hpp"
#include "mlei/search/box_search.hpp"
#include "mlei/search/candidate_search.hpp"
#include "mlei/search/prior_model.hpp"
#include "mlei/selection/strategy.hpp"

namespace mlei::bo {

/// Whether a finite-candidate search may propose again what was already evaluated. A candidate
/// run with prior p is a (prior, candidate) pair; with maps, the pair is one gait (the gait that
/// map p stores in that cell), and another map's gait in the same cell is another policy.
enum class RepeatRule {
  kNewPair,       ///< never propose an evaluated (prior, candidate) pair again (the default)
  kNewCandidate,  ///< never propose an evaluated candidate again, under any prior
  kAllow,         ///< the acquisition alone decides (the paper's code)
};
/// "pair" / "candidate" / "allow"; throws InputError on anything else.
RepeatRule parse_repeat_rule(const std::string& name);
std::string to_string(RepeatRule rule);

/// The GP's signal standard deviation sigma_f (the scale of what the prior gets wrong), before
/// any fit and throughout when fit.fit_signal_variance is false.
enum class SignalScale {
  kAbsolute,     ///< fit.initial_signal_std, in reward units (the paper: 1)
  kPriorSpread,  ///< fit.initial_signal_std x the spread (standard deviation) of the prior's values
                 ///< over the candidates it knows: the model then does not depend on the reward's
                 ///< unit (finite candidate sets only; a flat prior keeps the absolute scale)
};
/// "absolute" / "prior-spread"; throws InputError on anything else.
SignalScale parse_signal_scale(const std::string& name);
std::string to_string(SignalScale scale);

/// The unit the models see rewards and priors in.
enum class RewardUnit {
  kAbsolute,     ///< as given (the paper's code): the noise variance, sigma_f and their bounds are in
                 ///< reward units, so scaling the rewards changes what BO does
  kPriorSpread,  ///< divided by the spread (standard deviation) of all the priors' values over the
                 ///< candidates they know, one unit for every prior: multiplying rewards and priors
                 ///< by any c > 0 then leaves every suggestion the same. Finite candidate sets only;
                 ///< a continuous search (its priors' spread is unknown) and flat priors keep kAbsolute
};
/// "absolute" / "prior-spread"; throws InputError on anything else.
RewardUnit parse_reward_unit(const std::string& name);
std::string to_string(RewardUnit unit);

struct Options {
  /// Random trials before BO starts (the arm experiment's 3). 0 (finite candidate sets only):
  /// the first trial is the candidate the priors predict best, as in Intelligent Trial & Error
  /// and the paper's hexapod experiments.
  int initial_samples = 3;
  /// How a trial's prior is chosen: the name of a prior-selection rule (selection/registry.hpp:
  /// mlei, fixed, random, sample, average, combine, pibo, or one registered by the program).
  std::string selection = "mlei";
  /// The rules' options, one flat JSON object of key: value (fixed_prior, policy_mixture,
  /// combination_weight_std, ...; selection::strategies() lists every rule's with its default). A
  /// rule reads its own keys and takes its defaults for the others; keys of other rules may be
  /// there too, so that one configuration serves every variant of an experiment.
  nlohmann::json selection_options = nlohmann::json::object();
  /// MLEI maximises log EI + likelihood_weight x log-likelihood: 1 is the paper's EI x likelihood;
  /// below 1 the likelihood counts for less against EI (0: the most optimistic prior wins).
  double likelihood_weight = 1.0;
  /// Priors that stand or fall together (e.g. maps built in the same situation): empty, each prior
  /// is weighted by its own log-likelihood (the paper); otherwise one group index >= 0 per prior,
  /// and every prior of a group is weighted by the sum of its group's log-likelihoods
  /// (acquisition::pool_log_likelihoods), so one map's failure counts against its siblings.
  std::vector<int> likelihood_groups;
  /// Finite candidate sets: priors that hold the same policy at each candidate, one group index >= 0
  /// per prior (empty: each prior its own policies), e.g. one map's gaits as each situation's
  /// simulator predicts them (the map re-evaluated there). A trial of a candidate with one of them is
  /// a trial of that policy for all of them: each takes it as its own policy (no policy spread), the
  /// repeat rule withdraws it from all, and FirstTrial::kMean averages over them.
  std::vector<int> policy_groups;
  /// The first trial without random trials (selection::FirstTrial) of the rules that do not decide it
  /// themselves (model averaging and the combination take the mean).
  selection::FirstTrial first_trial = selection::FirstTrial::kBest;
  /// How a group's log-likelihoods make its own (acquisition::GroupPooling): kSum, the product of
  /// the likelihoods (each prior an independent witness), or kMean (the group one model, e.g. maps
  /// all told their situation's simulated predictions). The gap of the group is learned from it too.
  acquisition::GroupPooling group_pooling = acquisition::GroupPooling::kSum;
  /// Finite candidate sets whose priors each hold their own policy per candidate (maps: one gait per
  /// cell): per prior, the standard deviation, in reward units, of the rewards of different policies
  /// at one candidate. An observation of prior p's own policy (the (p, candidate) pair it asked for)
  /// tells p's GP its residual exactly; one of another prior's policy, or a point told without being
  /// asked for, is that policy's reward, which may differ from p's value by about this much: its
  /// variance is added to that observation in p's GP, in the posterior and the likelihood. Empty:
  /// 0 for every prior (the paper), which counts another gait of a cell as the same gait.
  std::vector<double> policy_spread;
  /// The standard deviation, in reward units, of a prediction told with tell(x, reward, predictions)
  /// around the prior's true value for that policy: 0 (the default) takes it as exact (the policy
  /// simulated in the very simulator that made the prior); across a reality gap, the gap's size.
  double prediction_std = 0.0;
  /// How far the priors are trusted (bo/gap_prior.hpp): each value a prior gives (at a candidate,
  /// at an observation, a told prediction) is its prediction of that policy's reward up to a gap
  /// delta per policy, delta integrated out over this hyper-prior, one delta per likelihood group
  /// (each prior alone without groups), in reward_unit. MLEI weighs each prior by the marginal
  /// likelihood and uses the EI of the matching posterior mixture. exact() (delta = 0) is the
  /// paper's model. Not with UCB, the prior combination or a continuous search (yet).
  GapPrior gap = GapPrior::exact();
  acquisition::AcquisitionSpec acquisition;
  gp::KernelType kernel = gp::KernelType::kSquaredExponentialArd;
  /// The unit of rewards and priors inside the models (and so of noise_variance, sigma_f, the prior
  /// scaling and ei_jitter): see RewardUnit. The experiments' presets use kAbsolute, as the paper.
  RewardUnit reward_unit = RewardUnit::kPriorSpread;
  /// sigma_n^2 added to the kernel matrix's diagonal (the paper's code adds 1e-5), in reward_unit^2.
  double noise_variance = 1e-5;
  /// Each prior's scale and offset integrated out (gp::PriorScaling; off in the paper).
  gp::PriorScaling prior_scaling;
  /// Fit the hyper-parameters at every iteration (otherwise they stay at fit's initial values).
  bool fit_hyperparameters = true;
  /// One set of hyper-parameters for all priors' GPs (maximising the sum of their
  /// log-likelihoods) instead of one per prior (the paper's code).
  bool share_hyperparameters = false;
  gp::FitOptions fit;
  SignalScale signal_scale = SignalScale::kAbsolute;
  search::BoxSearchOptions box_search;
  /// Finite candidate sets: what may be proposed again. When every pair a prior knows has been
  /// evaluated, the search falls back to allowing repeats (Suggestion::repeat says so).
  RepeatRule repeats = RepeatRule::kNewPair;
  /// Worker threads for fitting and search (0 = all cores). Results do not depend on it.
  int threads = 0;
  std::uint64_t seed = 0;

  /// Throws InputError naming the first invalid field.
  void validate(int num_priors) const;
};

class Optimizer {
 public:
  /// Continuous search over `space`. `densities`: the user's beliefs of where the optimum lies, for
  /// the rules that use them (selection "pibo"); each of the space's dimension.
  Optimizer(Box space, std::vector<prior::PriorPtr> priors, Options options,
            std::vector<prior::DensityPtr> densities = {});
  /// Search over a finite set of candidates (columns of `candidates`, in the space's units). Each
  /// prior proposes only the candidates it knows (Prior::value_at; a map: the cells it fills);
  /// throws InputError if a prior knows none of them.
  Optimizer(Box space, Matrix candidates, std::vector<prior::PriorPtr> priors, Options options,
            std::vector<prior::DensityPtr> densities = {});

  /// The next point to evaluate. Calling ask() again without tell() returns the same suggestion.
  /// All or nothing: if it throws (a prior's exception or non-finite value, Interrupted from
  /// check_stop()), the optimiser is as before the call, its models' hyper-parameters included.
  Suggestion ask();
  /// Adds an observation (x need not be the last suggestion: any point of the space works). The
  /// repeat rule withdraws the suggestion's (prior, candidate) pair when x is the pending one.
  /// Throws InputError if x has the wrong dimension or lies outside the space, or the reward is
  /// NaN or infinite; nothing is changed then.
  void tell(const Vector& x, double reward);
  /// As tell(x, reward), with what each prior predicts for the policy that was run, in reward units
  /// (one entry per prior; NaN where a prior has no prediction): a prior's given prediction is its
  /// value at this observation, with the variance Options::prediction_std^2 (0: exact) instead of
  /// policy_spread's, in its GP and in kCombine's features.
  /// With maps, e.g., the gait run simulated in each map's situation: a map then learns from
  /// another map's gait what its own situation predicts for that very gait. Throws InputError for
  /// a wrong count or an infinite prediction.
  void tell(const Vector& x, double reward, const std::vector<double>& predictions);
  /// ask / objective / tell `budget` times; returns the trace.
  const Trace& run(const std::function<double(const Vector&)>& objective, int budget);

  const Trace& trace() const { return trace_; }
  int observations() const { return static_cast<int>(trace_.size()); }
  double best_reward() const;
  Vector best_x() const;
  const Box& space() const { return space_; }
  const Options& options() const { return options_; }
  const std::vector<prior::PriorPtr>& priors() const { return priors_; }
  const std::vector<prior::DensityPtr>& densities() const { return densities_; }
  /// The GP of prior p, with the hyper-parameters of the last ask().
  /// Its data, predictions and log-likelihood are in reward_unit() (so are a suggestion's
  /// acquisition, score and log-likelihoods, except the first trial's prior prediction).
  /// With a gap prior of several values, the GP of prior p under its most probable gap at the last
  /// ask() (the first value before any); model(p, k) is its GP under gap value k.
  const gp::GaussianProcess& model(int p) const;
  const gp::GaussianProcess& model(int p, int k) const;
  /// log p(delta_k | data) of prior p's group at the last ask() (the hyper-prior before any).
  const std::vector<double>& gap_log_weights(int p) const { return gap_log_weights_.at(static_cast<std::size_t>(p)); }
  /// The prior-selection rule (e.g. dynamic_cast to selection::Combine for the mixture's weights),
  /// with the state of the last ask() or tell(); the reference stays valid while the optimiser lives
  /// (a failed ask or tell, which restores the rule, excepted).
  const selection::Strategy& strategy() const { return *strategy_; }
  /// What one unit of the models is in rewards (1 with RewardUnit::kAbsolute).
  double reward_unit() const { return unit_; }
  bool finite() const { return candidates_.has_value(); }

 private:
  void make_models();
  /// What the rule sees of this optimiser (it points into it).
  selection::Problem problem() const;
  Suggestion random_suggestion();
  Suggestion prior_best_suggestion() const;
  bool same_policy(int p, int q) const;
  /// Per GP, the first GP whose fit it would repeat exactly (itself when none).
  std::vector<std::size_t> identical_fits() const;
  void fit_models();
  /// ask() after the initial trials: the fit, the priors' weights and the search (which ask()
  /// undoes if it throws).
  Suggestion search_step();
  void withdraw(const Suggestion& s);
  void set_signal_std(std::size_t prior, double signal_std);
  /// With gap.shrink: each prior's GPs regress its values to their mean over the candidates it knows.
  void shrink_priors_to_mean(const Matrix& values, const search::CandidateMask& known);
  std::vector<search::PriorModel> prior_models() const;  // every prior's mixture over its gaps
  /// After the fit: every prior's log-likelihood (marginal over its gap) and its group's, and the
  /// gaps' posteriors, into the suggestion and gap_log_weights_. Returns the groups' log marginals.
  std::vector<double> weigh_priors(Suggestion& s);
  std::size_t gp_index(std::size_t p, std::size_t k) const { return p * static_cast<std::size_t>(components_) + k; }

  Box space_;
  std::vector<prior::PriorPtr> priors_;
  std::vector<prior::DensityPtr> densities_;
  Options options_;
  double unit_ = 1.0;
  int components_ = 1;                                // the gap prior's values: GPs per prior
  std::vector<gp::GaussianProcess> gps_;              // prior-major: prior p's GP under gap value k is gps_[p K + k]
  std::vector<gp::FitOptions> fits_;                  // per GP: the fit options with that GP's initial sigma_f
  std::vector<std::vector<double>> gap_log_weights_;  // per prior: log p(delta_k | data) at the last ask
  std::optional<search::CandidateSearch> candidates_;
  Matrix candidate_x_;             // candidates in the space's units
  search::CandidateMask offered_;  // N x P: known and, by the repeat rule, not yet evaluated
  selection::StrategyPtr strategy_;
  Trace trace_;
  std::optional<Suggestion> pending_;
  bool fitted_ = false;
};

}  // namespace mlei::bo
