#include "mlei/experiments/reality_gap_options.hpp"

#include "mlei/tasks/hexapod/reality.hpp"

namespace mlei::experiments {
namespace {

using Options = RealityGapOptions;

template <class V, class Member>
OptionField<Options> plain(const char* key, const char* help, Member member) {
  return plain_option<Options, V>(key, help, member);
}

}  // namespace

const OptionTable<RealityGapOptions>& reality_gap_option_table() {
  static const OptionTable<Options> table(
      "reality gap options",
      with_ranges<Options>(
          {
              {"realities",
               "the realities, each a preset (default, simulator), random:SEED (random:A..B for several) or a JSON "
               "file "
               "of factors (as mlei hexapod run --reality): a table each, and with several their replicates pooled",
               OptionKind::kTexts,
               [](const Options& o) { return nlohmann::json(o.realities); },
               [](Options& o, const nlohmann::json& v) {
                 option_detail::check_kind(OptionKind::kTexts, v);
                 o.realities.clear();
                 for (const nlohmann::json& spec : v)
                   for (std::string& r : tasks::hexapod::expand_reality_list(spec.get<std::string>())) {
                     tasks::hexapod::reality_model(r);  // refused here, naming the key, when it is no reality
                     o.realities.push_back(std::move(r));
                   }
               },
               {}},
              plain<std::vector<std::string>>(
                  "variants", "the variants, in order (mlei is compared with each other one)",
                  [](Options & o) -> auto& { return o.variants; }),
              plain<int>(
                  "replicates", "replicates per robot and variant", [](Options & o) -> auto& { return o.replicates; }),
              plain<int>(
                  "iterations", "trials per replicate", [](Options & o) -> auto& { return o.iterations; }),
              plain<int>(
                  "maps_per_replicate", "maps each replicate draws per prior situation",
                  [](Options & o) -> auto& { return o.maps_per_replicate; }),
              plain<std::vector<int>>(
                  "test_iterations", "trials after which MLEI is compared with each other variant",
                  [](Options & o) -> auto& { return o.test_iterations; }),
              plain<std::uint64_t>(
                  "seed", "seed of the runs", [](Options & o) -> auto& { return o.seed; }),
              plain<std::size_t>(
                  "gap_gaits", "gaits of an intact map on which each reality's gap is measured",
                  [](Options & o) -> auto& { return o.gap_gaits; }),
              plain<double>(
                  "policy_spread_scale",
                  "MLEI: another map's gait in a cell counts with this x the within-cell spread of its "
                  "situation's maps (as mlei hexapod adapt; 0: as the map's own gait)",
                  [](Options & o) -> auto& { return o.policy_spread_scale; }),
              named_option<Options>(
                  "reward_unit",
                  "the models' unit: prior-spread (the maps' spread, as mlei hexapod adapt) or absolute (metres)",
                  [](Options & o) -> auto& { return o.reward_unit; }, bo::parse_reward_unit),
              plain<std::vector<double>>(
                  "gap_stds",
                  "the gap prior of the variants that learn it: the values of each situation's gap delta, integrated "
                  "out, in the models' unit",
                  [](Options & o) -> auto& { return o.gap.stds; }),
              plain<std::vector<double>>(
                  "gap_weights", "their prior probabilities (empty: uniform)",
                  [](Options & o) -> auto& { return o.gap.weights; }),
              plain<bool>(
                  "gap_shrinkage",
                  "the variants that learn the gap: under each gap value shrink every map's values toward their mean "
                  "by V / (V + delta^2), V their variance (bo gap_shrinkage)",
                  [](Options & o) -> auto& { return o.gap.shrink; }),
              named_option<Options>(
                  "group_pooling",
                  "the MLEI variants: a situation's log-likelihood is the sum of its maps' (each an independent "
                  "witness) "
                  "or their mean (one model; with simulated evidence its maps hold the same data)",
                  [](Options & o) -> auto& { return o.group_pooling; }, acquisition::parse_group_pooling),
              plain<double>(
                  "likelihood_weight",
                  "the MLEI variants maximise log EI + w x log-likelihood (1: the paper's EI x likelihood)",
                  [](Options & o) -> auto& { return o.likelihood_weight; }),
              plain<double>(
                  "prior_scale_std",
                  "the MLEI variants: integrate each map's scale a ~ N(1, s^2) out of its GP (0: off)",
                  [](Options & o) -> auto& { return o.prior_scaling.scale_std; }),
              plain<double>(
                  "prior_offset_std",
                  "the MLEI variants: integrate each map's offset b ~ N(0, s^2) out of its GP, in the models' "
                  "unit (0: off)",
                  [](Options & o) -> auto& { return o.prior_scaling.offset_std; }),
              plain<double>(
                  "signal_std",
                  "the MLEI variants' GP signal sd sigma_f (fixed), in the models' unit: how much of a miss the "
                  "smooth residual may explain before the gap must (1: as mlei hexapod adapt)",
                  [](Options & o) -> auto& { return o.signal_std; }),
              plain<int>(
                  "threads", "sessions run at once (0 = all cores); the results do not depend on it",
                  [](Options & o) -> auto& { return o.threads; }),
              nested_option<Options, PriorMapOptions>(
                  "maps", "how missing prior maps are built", [](Options & o) -> auto& { return o.prior_maps; },
                  [] { return prior_map_option_table(); }),
          },
          {{"replicates", OptionRange::at_least(1)},
           {"iterations", OptionRange::at_least(1)},
           {"maps_per_replicate", OptionRange::at_least(1)},
           {"gap_gaits", OptionRange::at_least(2)},
           {"policy_spread_scale", OptionRange::at_least(0)},
           {"likelihood_weight", OptionRange::at_least(0)},
           {"prior_scale_std", OptionRange::at_least(0)},
           {"prior_offset_std", OptionRange::at_least(0)},
           {"signal_std", OptionRange::above(0)},
           {"threads", OptionRange::at_least(0)}}));
  return table;
}

RealityGapOptions configure_reality_gap(const nlohmann::json& config) {
  return reality_gap_option_table().from_json(config.is_null() ? nlohmann::json::object() : config,
                                              RealityGapOptions{});
}

}  // namespace mlei::experiments
