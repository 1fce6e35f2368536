#include "mlei/experiments/arm_options.hpp"

namespace mlei::experiments {
namespace {

using Options = ArmExperimentOptions;

template <class V, class Member>
OptionField<Options> plain(const char* key, const char* help, Member member) {
  return plain_option<Options, V>(key, help, member);
}

}  // namespace

const OptionTable<ArmExperimentOptions>& arm_option_table() {
  static const OptionTable<Options> table(
      "arm options",
      with_ranges<Options>(
          {
              plain<int>(
                  "replicates", "replicates per variant", [](Options & o) -> auto& { return o.replicates; }),
              plain<int>(
                  "initial_samples", "random trials before BO starts",
                  [](Options & o) -> auto& { return o.initial_samples; }),
              plain<int>(
                  "iterations", "BO iterations after the random trials",
                  [](Options & o) -> auto& { return o.iterations; }),
              plain<std::vector<std::string>>(
                  "variants", "the variants to run, in order", [](Options & o) -> auto& { return o.variants; }),
              plain<std::uint64_t>(
                  "seed", "seed of the runs (replicate r uses a stream derived from it)",
                  [](Options & o) -> auto& { return o.seed; }),
              plain<std::uint64_t>(
                  "targets_seed", "seed of the 5 random prior targets (drawn once, written to setup.json)",
                  [](Options & o) -> auto& { return o.targets_seed; }),
              plain<double>(
                  "constant_prior", "value of the constant prior (ei-constant)",
                  [](Options & o) -> auto& { return o.constant_prior; }),
              plain<double>(
                  "reach_threshold", "a replicate reaches the target once its best distance is under this (m)",
                  [](Options & o) -> auto& { return o.reach_threshold; }),
              plain<std::vector<int>>(
                  "test_episodes",
                  "episodes at which MLEI is compared with each baseline (empty: 5, 10, 20 and the last)",
                  [](Options & o) -> auto& { return o.test_episodes; }),
              plain<int>(
                  "threads", "worker threads (0 = all cores); results do not depend on it",
                  [](Options & o) -> auto& { return o.threads; }),
              protocol_option<Options>(),
              bo_options_option<Options>(),
          },
          {{"replicates", OptionRange::at_least(1)},
           {"initial_samples", OptionRange::at_least(1)},
           {"iterations", OptionRange::at_least(0)},
           {"reach_threshold", OptionRange::above(0)},
           {"constant_prior", OptionRange{}},
           {"threads", OptionRange::at_least(0)}}));
  return table;
}

nlohmann::json arm_protocol_settings(Protocol protocol) {
  // The paper's code keeps the library's fit and its exact inner search (DIRECT-L then BOBYQA),
  // where ours restarts the fit and takes the best of random points (docs/arm-experiment.md).
  const nlohmann::json library = bo::options_to_json(bo::Options{});
  nlohmann::json paper = {{"protocol", "paper"}, {"bo", nlohmann::json::object()}};
  for (const char* key : {"restart_from_initial", "box_search", "random_candidates", "local_candidates", "local_scale"})
    paper["bo"][key] = library[key];
  return protocol_settings(protocol, arm_option_table().to_json(ArmExperimentOptions{}), paper);
}

ArmExperimentOptions arm_options(Protocol protocol) {
  return arm_option_table().from_json(arm_protocol_settings(protocol), ArmExperimentOptions{});
}

ArmExperimentOptions configure_arm(const nlohmann::json& config) {
  return configure(arm_option_table(), config, arm_protocol_settings, ArmExperimentOptions{});
}

}  // namespace mlei::experiments
