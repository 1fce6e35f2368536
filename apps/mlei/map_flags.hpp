#pragma once
// --map-emitters: the MAP-Elites emitters that build the prior maps of `mlei hexapod adapt` and
// `mlei hexapod reality-gap` (qd::parse_emitters' spec; the default is the paper's mutation).
#include <CLI/CLI.hpp>

#include "mlei/experiments/hexapod_priors.hpp"

namespace mlei::cli {

/// Adds --map-emitters to `cmd`: when given, it sets maps.map_elites' emitters, CMA-MAE's published
/// archive learning rate where an emitter is cma-mae, and the hexapod's reward lower bound as the
/// threshold of an empty cell (as `mlei map-elites --task hexapod` does).
void add_map_emitter_flag(CLI::App& cmd, experiments::PriorMapOptions& maps);

}  // namespace mlei::cli
