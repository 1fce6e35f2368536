#include "mlei/experiments/adaptation_options.hpp"

namespace mlei::experiments {
namespace {

using Field = OptionField<AdaptationOptions>;
using Options = AdaptationOptions;

template <class V, class Member>
Field plain(const char* key, const char* help, Member member) {
  return plain_option<Options, V>(key, help, member);
}

}  // namespace

const OptionTable<AdaptationOptions>& adaptation_option_table() {
  static const OptionTable<AdaptationOptions> table(
      "hexapod adaptation options",
      with_ranges<AdaptationOptions>(
          {
              {"case",
               "the case, A-F (the panels of Fig. 4)",
               OptionKind::kText,
               [](const Options& o) { return nlohmann::json(o.adaptation_case.id); },
               [](Options& o, const nlohmann::json& v) { o.adaptation_case = paper_case(v.get<std::string>()); },
               {}},
              plain<std::vector<std::string>>(
                  "variants", "the variants to run, in order", [](Options & o) -> auto& { return o.variants; }),
              plain<int>(
                  "replicates", "replicates per variant", [](Options & o) -> auto& { return o.replicates; }),
              plain<int>(
                  "iterations", "trials on the robot per replicate", [](Options & o) -> auto& { return o.iterations; }),
              plain<int>(
                  "maps_per_replicate", "maps each replicate draws per prior situation (the paper: 5)",
                  [](Options & o) -> auto& { return o.maps_per_replicate; }),
              plain<std::vector<int>>(
                  "test_iterations", "trials after which MLEI is compared with each baseline",
                  [](Options & o) -> auto& { return o.test_iterations; }),
              plain<std::uint64_t>(
                  "seed", "seed of the runs (replicate r draws its maps from a stream derived from it)",
                  [](Options & o) -> auto& { return o.seed; }),
              plain<int>(
                  "threads", "worker threads (0 = all cores); results do not depend on it",
                  [](Options & o) -> auto& { return o.threads; }),
              protocol_option<Options>(),
              named_option<Options>(
                  "cells",
                  "cells a map may propose: own (every cell it fills) or intersection (those all the maps fill)",
                  [](Options & o) -> auto& { return o.cells; }, parse_cell_set),
              plain<double>(
                  "imputation_variance_scale",
                  "a map's value where it has no gait is its nearest cells' mean, with this multiple of the "
                  "documented variance",
                  [](Options & o) -> auto& { return o.imputation_variance_scale; }),
              plain<double>(
                  "policy_spread_scale",
                  "each map's GP counts a trial of another map's gait with the variance (this x the within-cell "
                  "spread of its situation's maps)^2 (0: as its own gait)",
                  [](Options & o) -> auto& { return o.policy_spread_scale; }),
              named_option<Options>(
                  "gait_evidence",
                  "what a map learns from a trial of another map's gait: map (its own value at the cell) or simulated "
                  "(that gait simulated in the map's situation)",
                  [](Options & o) -> auto& { return o.gait_evidence; }, parse_gait_evidence),
              plain<double>(
                  "cell_mean_shrinkage",
                  "MLEI's maps: each reward r at a cell becomes m + B (r - m), m the mean of its situation's "
                  "drawn maps there (1: the maps as they are)",
                  [](Options & o) -> auto& { return o.cell_mean_shrinkage; }),
              plain<bool>(
                  "pool_situations",
                  "MLEI weighs each map by the likelihood of its situation (the product over that situation's "
                  "maps) instead of its own",
                  [](Options & o) -> auto& { return o.pool_situations; }),
              {"priors",
               "the priors of the variants over all the maps: maps (each map predicts its own gaits) or situations "
               "(every map as each prior situation predicts it)",
               OptionKind::kText,
               [](const Options& o) { return nlohmann::json(o.situations_predict_every_map ? "situations" : "maps"); },
               [](Options& o, const nlohmann::json& v) {
                 o.situations_predict_every_map = parse_adaptation_priors(v.get<std::string>());
               },
               {}},
              plain<std::vector<std::string>>(
                  "weighed_situations",
                  "only these prior situations for the variants over all the maps (empty: all the case's)",
                  [](Options & o) -> auto& { return o.weighed_situations; }),
              nested_option<Options, PriorMapOptions>(
                  "maps", "how missing prior maps are built", [](Options & o) -> auto& { return o.maps; },
                  [] { return prior_map_option_table(); }),
              bo_options_option<Options>(),
          },
          {{"replicates", OptionRange::at_least(1)},
           {"iterations", OptionRange::at_least(1)},
           {"maps_per_replicate", OptionRange::at_least(1)},
           {"threads", OptionRange::at_least(0)},
           {"imputation_variance_scale", OptionRange::at_least(0)},
           {"policy_spread_scale", OptionRange::at_least(0)},
           {"cell_mean_shrinkage", OptionRange::closed(0, 1)}}));
  return table;
}

nlohmann::json adaptation_protocol_settings(Protocol protocol) {
  // What the paper's code does differently (protocol.hpp; hexapod.md, "The paper's BO settings").
  static const nlohmann::json paper = {
      {"protocol", "paper"},
      {"cells", "intersection"},
      {"policy_spread_scale", 0.0},
      {"gait_evidence", "map"},
      {"pool_situations", false},
      {"priors", "maps"},
      {"bo",
       {{"restart_from_initial", false},
        {"reward_unit", "absolute"},
        {"gap_stds", nlohmann::json::array({0.0})},
        {"gap_weights", nlohmann::json::array()}}},
  };
  return protocol_settings(protocol, adaptation_option_table().to_json(AdaptationOptions{}), paper);
}

namespace {

// The defaults of a run: case A, with the variants it allows.
AdaptationOptions defaults() {
  AdaptationOptions o;
  o.adaptation_case = paper_case("A");
  o.variants = default_variants(o.adaptation_case);
  return o;
}

}  // namespace

AdaptationOptions adaptation_options(Protocol protocol) {
  return adaptation_option_table().from_json(adaptation_protocol_settings(protocol), defaults());
}

AdaptationOptions configure_adaptation(const nlohmann::json& config) {
  AdaptationOptions o = configure(adaptation_option_table(), config, adaptation_protocol_settings, defaults());
  // A case's variants when none are asked for: those it allows (ei-right only with a right prior).
  if (!config.is_object() || !config.contains("variants")) o.variants = default_variants(o.adaptation_case);
  return o;
}

}  // namespace mlei::experiments
