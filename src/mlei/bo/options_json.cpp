#include "mlei/bo/options_json.hpp"

#include <map>

#include "mlei/core/error.hpp"
#include "mlei/selection/registry.hpp"

namespace mlei::bo {
namespace {

using nlohmann::json;

using Field = OptionField<Options>;

template <class T, class Member>
Field plain(const char* key, const char* help, Member member) {
  return plain_option<Options, T>(key, help, member);
}

template <class Member, class Parse>
Field named(const char* key, const char* help, Member member, Parse parse) {
  return named_option<Options>(key, help, member, parse);
}

// Every BO option but the rules' (fields() adds them), without the ranges (ranged_fields()).
std::vector<Field> options_fields() {
  return {
      plain<int>("initial_samples",
                 "random trials before BO starts (0, finite candidates only: start from the prior's best)",
                 [](Options& o) -> int& { return o.initial_samples; }),
      {"selection",
       "",
       OptionKind::kText,
       [](const Options& o) { return json(o.selection); },
       [](Options& o, const json& v) {
         selection::require_strategy(v.get<std::string>());
         o.selection = v.get<std::string>();
       },
       {}},
      plain<double>("likelihood_weight",
                    "MLEI maximises log EI + this x log-likelihood (1: the paper's EI x likelihood)",
                    [](Options& o) -> double& { return o.likelihood_weight; }),
      plain<std::vector<int>>(
          "likelihood_groups",
          "one group index per prior: a prior is weighted by its group's summed log-likelihoods (empty: its own)",
          [](Options& o) -> std::vector<int>& { return o.likelihood_groups; }),
      plain<std::vector<int>>(
          "policy_groups",
          "finite candidates, one per prior: priors that hold the same policies (e.g. one map re-evaluated in "
          "several situations) share their trials (empty: each prior its own)",
          [](Options& o) -> std::vector<int>& { return o.policy_groups; }),
      named(
          "first_trial",
          "without random trials: best (the candidate some prior values most, IT&E) or mean (the policy whose "
          "priors' mean value is highest)",
          [](Options & o) -> auto& { return o.first_trial; },
          [](const std::string& s) { return selection::parse_first_trial(s); }),
      named(
          "group_pooling",
          "a group's log-likelihood from its priors': sum (the product of their likelihoods) or mean (the group "
          "one model, e.g. maps told the same simulated predictions)",
          [](Options & o) -> auto& { return o.group_pooling; },
          [](const std::string& s) { return acquisition::parse_group_pooling(s); }),
      plain<std::vector<double>>(
          "policy_spread",
          "finite candidates, one per prior: sd of the rewards of other priors' policies at a candidate around "
          "this prior's value (empty: 0, the paper)",
          [](Options& o) -> std::vector<double>& { return o.policy_spread; }),
      plain<double>("prediction_std",
                    "sd of a prediction told with a tell around the prior's true value for that policy, in reward "
                    "units (0: exact)",
                    [](Options& o) -> double& { return o.prediction_std; }),
      plain<std::vector<double>>(
          "gap_stds",
          "the gap prior: the values of each prior's (each likelihood group's) gap delta, integrated out, in "
          "reward_unit ([0]: every prior exact, the paper; [0, 0.25, 0.5, 1, 2]: learned from the trials)",
          [](Options& o) -> std::vector<double>& { return o.gap.stds; }),
      plain<std::vector<double>>("gap_weights",
                                 "the gap prior's probabilities, one per gap_stds value (empty: uniform)",
                                 [](Options& o) -> std::vector<double>& { return o.gap.weights; }),
      plain<bool>("gap_shrinkage",
                  "finite candidates: under each gap value shrink every prior's values toward their mean by V / (V + "
                  "delta^2), V their variance (false: a value is the prior mean whatever the gap)",
                  [](Options& o) -> bool& { return o.gap.shrink; }),
      named(
          "acquisition", "ei (expected improvement) or ucb (upper confidence bound)",
          [](Options & o) -> auto& { return o.acquisition.kind; },
          [](const std::string& s) { return acquisition::parse_acquisition(s); }),
      plain<double>("ei_jitter", "EI's exploration margin xi, in reward units (reward_unit)",
                    [](Options& o) -> double& { return o.acquisition.ei_jitter; }),
      plain<double>("ucb_kappa", "UCB's mean + kappa x standard deviation",
                    [](Options& o) -> double& { return o.acquisition.ucb_kappa; }),
      named(
          "kernel", "se (squared exponential ARD, the paper's) or matern52 (Matern 5/2 ARD)",
          [](Options & o) -> auto& { return o.kernel; }, [](const std::string& s) { return gp::parse_kernel_type(s); }),
      named(
          "reward_unit",
          "absolute (as given, the paper) or prior-spread (rewards divided by the priors' spread: unit-free)",
          [](Options & o) -> auto& { return o.reward_unit; },
          [](const std::string& s) { return parse_reward_unit(s); }),
      plain<double>("noise_variance", "sigma_n^2 on the kernel diagonal, in reward_unit^2 (the paper: 1e-5)",
                    [](Options& o) -> double& { return o.noise_variance; }),
      plain<double>("prior_scale_std",
                    "s_a: the prior's uncertain scale a ~ N(1, s_a^2), integrated out (0: off, the paper)",
                    [](Options& o) -> double& { return o.prior_scaling.scale_std; }),
      plain<double>("prior_offset_std", "s_b: the prior's uncertain offset b ~ N(0, s_b^2), integrated out (0: off)",
                    [](Options& o) -> double& { return o.prior_scaling.offset_std; }),
      plain<bool>("fit_hyperparameters",
                  "fit the GP hyper-parameters at every iteration (RPROP on the log marginal likelihood)",
                  [](Options& o) -> bool& { return o.fit_hyperparameters; }),
      plain<bool>("share_hyperparameters", "one set of hyper-parameters for all priors' GPs instead of one each",
                  [](Options& o) -> bool& { return o.share_hyperparameters; }),
      plain<int>("fit_iterations", "RPROP iterations per fit (the paper: 300)",
                 [](Options& o) -> int& { return o.fit.iterations; }),
      plain<bool>("fit_signal_variance",
                  "fit sigma_f too (false: sigma_f stays initial_signal_std, as the paper's code)",
                  [](Options& o) -> bool& { return o.fit.fit_signal_variance; }),
      plain<bool>("fit_noise", "fit the noise variance too", [](Options& o) -> bool& { return o.fit.fit_noise; }),
      plain<double>("fit_tolerance",
                    "stop a fit once its log-likelihood gained less than this x max(1, |value|) in 10 iterations (0: "
                    "always fit_iterations, the paper)",
                    [](Options& o) -> double& { return o.fit.relative_tolerance; }),
      plain<double>("length_scale_prior_shape",
                    "a Gamma(shape, rate) hyper-prior on each length scale, fitted with the likelihood (0: none, the "
                    "paper; BoTorch: 3)",
                    [](Options& o) -> double& { return o.fit.length_scale_prior_shape; }),
      plain<double>("length_scale_prior_rate", "the rate of that Gamma hyper-prior, per unit-cube length (BoTorch: 6)",
                    [](Options& o) -> double& { return o.fit.length_scale_prior_rate; }),
      plain<bool>("warm_start", "start each fit from the previous one (the paper's code)",
                  [](Options& o) -> bool& { return o.fit.warm_start; }),
      plain<bool>("restart_from_initial", "with warm_start, also fit from the initial values and keep the likelier",
                  [](Options& o) -> bool& { return o.fit.restart_from_initial; }),
      plain<double>("initial_length_scale", "initial length scales, in the unit cube the GP sees (the paper: 1)",
                    [](Options& o) -> double& { return o.fit.initial_length_scale; }),
      plain<double>("initial_signal_std", "initial sigma_f (the paper: 1)",
                    [](Options& o) -> double& { return o.fit.initial_signal_std; }),
      named(
          "signal_scale", "sigma_f in absolute units or x the prior's spread over its candidates (prior-spread)",
          [](Options & o) -> auto& { return o.signal_scale; },
          [](const std::string& s) { return parse_signal_scale(s); }),
      named(
          "box_search", "continuous search: direct-bobyqa (DIRECT-L then BOBYQA) or random (best of random points)",
          [](Options & o) -> auto& { return o.box_search.strategy; },
          [](const std::string& s) { return search::parse_box_strategy(s); }),
      plain<int>("global_evaluations", "direct-bobyqa: DIRECT-L evaluations per prior",
                 [](Options& o) -> int& { return o.box_search.global_evaluations; }),
      plain<int>("local_restarts", "direct-bobyqa: BOBYQA starts besides the global optimum",
                 [](Options& o) -> int& { return o.box_search.local_restarts; }),
      plain<int>("local_evaluations", "direct-bobyqa: BOBYQA evaluations per start",
                 [](Options& o) -> int& { return o.box_search.local_evaluations; }),
      plain<int>("random_candidates", "random: uniform points per step",
                 [](Options& o) -> int& { return o.box_search.random_candidates; }),
      plain<int>("local_candidates", "random: further points around the best observation",
                 [](Options& o) -> int& { return o.box_search.local_candidates; }),
      plain<double>("local_scale", "random: their standard deviation in the unit cube",
                    [](Options& o) -> double& { return o.box_search.local_scale; }),
      named(
          "repeats",
          "finite candidates: pair (never re-propose an evaluated (prior, candidate) pair), candidate, allow",
          [](Options & o) -> auto& { return o.repeats; }, [](const std::string& s) { return parse_repeat_rule(s); }),
      plain<int>("threads", "worker threads for fits and searches (0: all cores); results do not depend on it",
                 [](Options& o) -> int& { return o.threads; }),
      plain<std::uint64_t>("seed", "seed of every random choice: the same seed gives the same trials",
                           [](Options& o) -> std::uint64_t& { return o.seed; }),
  };
}

// The numbers' ranges, in one place: the JSON reader and Options::validate (check_ranges) refuse a
// value outside them. What depends on several options (a count per prior, the gap values
// increasing, the hyper-prior's rate with its shape) stays in validate().
const std::vector<Field>& ranged_fields() {
  static const std::vector<Field> table = [] {
    const OptionRange non_negative = OptionRange::at_least(0), positive = OptionRange::above(0);
    return with_ranges(options_fields(), {{"initial_samples", non_negative},
                                          {"likelihood_weight", non_negative},
                                          {"likelihood_groups", non_negative},
                                          {"policy_groups", non_negative},
                                          {"policy_spread", non_negative},
                                          {"prediction_std", non_negative},
                                          {"gap_stds", non_negative},
                                          {"gap_weights", positive},
                                          {"noise_variance", non_negative},
                                          {"prior_scale_std", non_negative},
                                          {"prior_offset_std", non_negative},
                                          {"fit_iterations", non_negative},
                                          {"fit_tolerance", non_negative},
                                          {"length_scale_prior_shape", non_negative},
                                          {"length_scale_prior_rate", non_negative},
                                          {"initial_length_scale", positive},
                                          {"initial_signal_std", positive},
                                          {"global_evaluations", positive},
                                          {"local_restarts", non_negative},
                                          {"local_evaluations", positive},
                                          {"threads", non_negative}});
  }();
  return table;
}

// A rule option's kind, from the JSON type of its default.
OptionKind kind_of(const json& value) {
  if (value.is_boolean()) return OptionKind::kBool;
  if (value.is_number_unsigned()) return OptionKind::kUnsigned;
  if (value.is_number_integer()) return OptionKind::kInt;
  if (value.is_number()) return OptionKind::kNumber;
  return OptionKind::kText;
}

// The selection's help lists the registered rules; each rule's options follow the BO options, as
// their rule declares them (selection/registry.hpp).
std::vector<Field> fields() {
  const std::vector<selection::StrategyInfo> rules = selection::strategies();
  std::vector<Field> out = ranged_fields();
  for (Field& f : out) {
    if (f.key != "selection") continue;
    std::string help = "prior selection:";
    for (const selection::StrategyInfo& r : rules) help += " " + r.name + " (" + r.help + "),";
    help.back() = ' ';
    f.help = help + "-- each rule's options follow";
  }
  for (const selection::StrategyInfo& r : rules)
    for (const selection::OptionInfo& option : r.options) {
      const std::string key = option.key;
      out.push_back({key,
                     option.help,
                     kind_of(option.default_value),
                     [key](const Options& o) { return selection::option_value(o.selection_options, key); },
                     [key](Options& o, const json& v) {
                       try {
                         selection::check_option(key, v);
                       } catch (const InputError&) {  // reported as every other field's wrong type
                         throw json::type_error::create(302, "wrong type", &v);
                       }
                       o.selection_options[key] = v;
                     },
                     {}});
    }
  return out;
}

}  // namespace

OptionTable<Options> option_table() { return OptionTable<Options>("BO options", fields()); }

std::vector<std::pair<std::string, std::string>> option_help() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const Field& f : fields()) out.emplace_back(f.key, f.range ? f.help + " (" + f.range->text() + ")" : f.help);
  return out;
}

std::vector<std::string> option_keys() { return option_table().keys(); }

json options_to_json(const Options& options) { return option_table().to_json(options); }

Options options_from_json(const json& config, Options base) { return option_table().from_json(config, base); }

}  // namespace mlei::bo
