#pragma once
// The two ways the paper's experiments are run:
//   paper  as the paper's code runs them (resibots/pautrat_2018_mlei on Limbo; hexapod.md, "The
//          paper's BO settings"): sigma_f fixed at 1, RPROP on the length scales only, each fit
//          warm-started from the previous one; on the hexapod, every variant searches the cells
//          filled in all the loaded maps, with GP inputs on the scale of bin indices;
//   mlei   our defaults, which differ where we measured that MLEI does better
//          (docs/arm-experiment.md and docs/hexapod-experiments.md have the numbers for both,
//          side by side).
// Both never re-propose an evaluated (prior, candidate) pair (a defect of the paper's code, not a
// setting), unless asked (bo::RepeatRule::kAllow).
#include <string>

#include "mlei/bo/optimizer.hpp"

namespace mlei::experiments {

enum class Protocol { kPaper, kMlei };

/// "paper" / "mlei"; throws InputError on anything else.
Protocol parse_protocol(const std::string& name);
std::string to_string(Protocol protocol);


}  // namespace mlei::experiments
