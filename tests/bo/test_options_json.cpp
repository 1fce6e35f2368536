// bo::Options as JSON: every field round-trips, a subset changes only its fields, and each kind of
// bad configuration is an InputError naming the key.
#include <gtest/gtest.h>

#include <cmath>

#include "mlei/bo/options_json.hpp"
#include "mlei/core/error.hpp"

using namespace mlei;
using nlohmann::json;

namespace {

std::string error_of(const json& config) {
  try {
    bo::options_from_json(config);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(OptionsJson, EveryFieldRoundTrips) {
  bo::Options o;
  o.initial_samples = 0;
  o.selection = "random";
  o.likelihood_weight = 0.5;
  o.likelihood_groups = {0, 0, 1};
  o.policy_groups = {0, 1, 1};
  o.selection_options["policy_mixture"] = false;
  o.first_trial = selection::FirstTrial::kMean;
  o.group_pooling = acquisition::GroupPooling::kMean;
  o.gap = bo::GapPrior{{0, 0.5, 1.5}, {2, 1, 1}, true};
  o.policy_spread = {0.25, 0.5, 0};
  o.prediction_std = 0.3;
  o.selection_options["combination_weight_std"] = 0.2;
  o.selection_options["combination_offset_std"] = 0.1;
  o.selection_options["fixed_prior"] = 2;
  o.selection_options["pibo_beta"] = 2.5;
  o.selection_options["pibo_prior"] = 1;
  o.selection_options["pibo_initial"] = "uniform";
  o.acquisition.kind = acquisition::AcquisitionKind::kUcb;
  o.acquisition.ei_jitter = 0.01;
  o.acquisition.ucb_kappa = 3;
  o.kernel = gp::KernelType::kMatern52Ard;
  o.reward_unit = bo::RewardUnit::kAbsolute;
  o.noise_variance = 1e-4;
  o.prior_scaling.scale_std = 0.1;
  o.prior_scaling.offset_std = 0.2;
  o.fit_hyperparameters = false;
  o.share_hyperparameters = true;
  o.fit.iterations = 50;
  o.fit.fit_signal_variance = false;
  o.fit.fit_noise = true;
  o.fit.relative_tolerance = 1e-4;
  o.fit.length_scale_prior_shape = 3;
  o.fit.length_scale_prior_rate = 6;
  o.fit.warm_start = true;
  o.fit.restart_from_initial = true;
  o.fit.initial_length_scale = 0.2;
  o.fit.initial_signal_std = 2;
  o.signal_scale = bo::SignalScale::kPriorSpread;
  o.box_search.strategy = search::BoxStrategy::kRandomCandidates;
  o.box_search.global_evaluations = 10;
  o.box_search.local_restarts = 1;
  o.box_search.local_evaluations = 20;
  o.box_search.random_candidates = 30;
  o.box_search.local_candidates = 40;
  o.box_search.local_scale = 0.1;
  o.repeats = bo::RepeatRule::kAllow;
  o.threads = 1;
  o.seed = 123456789012345ull;
  const json j = bo::options_to_json(o);
  EXPECT_EQ(j.size(), bo::option_keys().size());
  // Every key differs from the default, so a field the codec dropped or mixed up would show.
  const json defaults = bo::options_to_json(bo::Options{});
  for (const std::string& key : bo::option_keys()) EXPECT_NE(j.at(key), defaults.at(key)) << key;
  EXPECT_EQ(bo::options_to_json(bo::options_from_json(j)), j);
}

TEST(OptionsJson, ASubsetChangesOnlyItsFields) {
  bo::Options base;
  base.seed = 9;
  const bo::Options o = bo::options_from_json({{"kernel", "matern52"}, {"warm_start", true}}, base);
  EXPECT_EQ(o.kernel, gp::KernelType::kMatern52Ard);
  EXPECT_TRUE(o.fit.warm_start);
  EXPECT_EQ(o.seed, 9u);
  EXPECT_EQ(o.noise_variance, base.noise_variance);
}

TEST(OptionsJson, BadConfigurationsNameTheKey) {
  EXPECT_NE(error_of({{"kernal", "se"}}).find("unknown option 'kernal' (known: initial_samples, selection"),
            std::string::npos);
  EXPECT_NE(error_of({{"kernel", "rbf"}}).find("'kernel': "), std::string::npos);
  EXPECT_NE(error_of({{"warm_start", 1}}).find("'warm_start' has the wrong type"), std::string::npos);
  EXPECT_NE(error_of({{"fit_iterations", 2.5}}).find("'fit_iterations' has the wrong type"), std::string::npos);
  EXPECT_NE(error_of({{"seed", -1}}).find("'seed' has the wrong type"), std::string::npos);
  EXPECT_NE(error_of({{"likelihood_groups", {0, 0.5}}}).find("'likelihood_groups' has the wrong type"),
            std::string::npos);
  EXPECT_NE(error_of({{"policy_spread", {0.1, "0.2"}}}).find("'policy_spread' has the wrong type"), std::string::npos);
  EXPECT_NE(error_of(json::array({1, 2})).find("must be a JSON object"), std::string::npos);
  // The rules' names and options, declared by the rules (selection/registry.hpp).
  EXPECT_NE(error_of({{"selection", "mixture"}}).find("'selection': unknown prior selection 'mixture' (expected mlei"),
            std::string::npos);
  EXPECT_NE(error_of({{"selection", 3}}).find("'selection' has the wrong type"), std::string::npos);
  EXPECT_NE(error_of({{"fixed_prior", 1.5}}).find("'fixed_prior' has the wrong type"), std::string::npos);
  EXPECT_NE(error_of({{"policy_mixture", "no"}}).find("'policy_mixture' has the wrong type"), std::string::npos);
}

TEST(OptionsJson, EveryKeyHasADescription) {
  const auto help = bo::option_help();
  const auto keys = bo::option_keys();
  ASSERT_EQ(help.size(), keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i) {
    EXPECT_EQ(help[i].first, keys[i]);
    EXPECT_GT(help[i].second.size(), 10u) << keys[i];
  }
}

TEST(OptionsJson, ALengthScaleHyperPriorNeedsAPositiveRate) {
  bo::Options o;
  o.fit.length_scale_prior_shape = 3;
  EXPECT_THROW(o.validate(1), InputError);  // rate 0
  o.fit.length_scale_prior_rate = 6;
  EXPECT_NO_THROW(o.validate(1));
  o.fit.length_scale_prior_shape = -1;
  EXPECT_THROW(o.validate(1), InputError);
  o.fit.length_scale_prior_shape = NAN;
  EXPECT_THROW(o.validate(1), InputError);
}
