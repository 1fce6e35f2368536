#include "mlei/qd/map_elites_options.hpp"

#include <string>

#include "mlei/qd/emitter.hpp"
#include "mlei/qd/variation.hpp"

namespace mlei::qd {

namespace {
using O = MapElitesOptions;

template <class V, class Member>
OptionField<O> plain(std::string key, std::string help, Member member) {
  return plain_option<O, V>(std::move(key), std::move(help), member);
}

// Text (KIND[:COUNT],...) or the JSON array emitters_json writes; written as that array.
OptionField<O> emitters_option() {
  return {"emitters",
          "where offspring come from, each emitter with its share of the batch: KIND[:COUNT],... with KIND mutation "
          "(the paper's: the mutation of a uniform elite), iso-line (Vassiliades & Mouret 2018), cma-me (Fontaine "
          "et al. 2020) or cma-mae (Fontaine & Nikolaidis 2023), e.g. cma-mae:15; or a JSON array of objects with "
          "kind, count, batch, sigma_iso (0.01), sigma_line (0.2), sigma0 (0.1), x0 (0.5), in genome units "
          "(genomes are in [0, 1]), and es (cma-es, or sep-cma-es for a diagonal covariance). docs/map-elites.md",
          OptionKind::kText,
          [](const O& o) { return emitters_value(o.emitters); },
          [](O& o, const nlohmann::json& v) { o.emitters = emitters_from_value(v, "emitters"); },
          {}};
}
}  // namespace

const OptionTable<MapElitesOptions>& map_elites_option_table() {
  static const OptionTable<O> table(
      "MAP-Elites options",
      with_ranges<O>(
          {
              plain<std::size_t>(
                  "initial", "random genomes of the first batch (0: the emitters start at once)",
                  [](O & o) -> auto& { return o.initial; }),
              plain<std::size_t>(
                  "batch", "offspring per batch after the first", [](O & o) -> auto& { return o.batch; }),
              emitters_option(),
              plain<double>(
                  "archive_learning_rate",
                  "CMA-MAE's alpha: each cell's threshold moves by this fraction toward a reward beating it, "
                  "and emitters rank by the improvement over it (1: no thresholds)",
                  [](O & o) -> auto& { return o.archive_learning_rate; }),
              plain<double>(
                  "threshold_min", "the threshold of an empty cell, with archive_learning_rate below 1",
                  [](O & o) -> auto& { return o.threshold_min; }),
              named_option<O>(
                  "mutation",
                  "variation operator: grid (genes on {0, 1/steps, ..., 1}, each redrawn with probability "
                  "mutation_rate, "
                  "as Sferes2) or polynomial (bounded polynomial mutation)",
                  [](O & o) -> auto& { return o.variation.kind; },
                  [](const std::string& s) { return parse_mutation_kind(s); }),
              plain<double>(
                  "mutation_rate", "per-gene mutation probability", [](O & o) -> auto& { return o.variation.rate; }),
              plain<int>(
                  "grid_steps", "grid mutation: genes take grid_steps + 1 values",
                  [](O & o) -> auto& { return o.variation.grid_steps; }),
              plain<double>(
                  "eta", "polynomial mutation: distribution index (larger = smaller steps)",
                  [](O & o) -> auto& { return o.variation.eta; }),
          },
          {{"batch", OptionRange::at_least(1)},
           {"archive_learning_rate", OptionRange::above_up_to(0, 1)},
           {"threshold_min", OptionRange{}},
           {"mutation_rate", OptionRange::closed(0, 1)},
           {"grid_steps", OptionRange::at_least(1)},
           {"eta", OptionRange::above(0)}}));
  return table;
}

MapElitesOptions configure_map_elites(const nlohmann::json& config, double qd_offset) {
  const OptionTable<O>& table = map_elites_option_table();
  O base;
  // The emitters first: the learning rate's default is theirs, whatever order the keys come in.
  if (config.is_object() && config.contains("emitters"))
    base = table.from_json(nlohmann::json{{"emitters", config["emitters"]}}, base);
  base.archive_learning_rate = default_archive_learning_rate(base.emitters);
  base.threshold_min = qd_offset;
  O o = table.from_json(config.is_null() ? nlohmann::json::object() : config, base);
  o.validate();
  return o;
}

}  // namespace mlei::qd
