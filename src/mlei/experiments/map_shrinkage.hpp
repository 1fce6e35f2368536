#pragma once
// A heuristic of the hexapod experiments (`mlei hexapod adapt --shrinkage`, off by default): the
// maps of one situation shrunk toward what they agree on, before MLEI takes its maximum over them.
#include <vector>

#include "mlei/qd/grid_archive.hpp"

namespace mlei::experiments {

/// Copies of the archives with each elite's reward r shrunk toward m, the mean reward of the
/// archives that fill its cell: m + beta (r - m), beta in [0, 1] (1: unchanged; a cell only one
/// archive fills is unchanged). For maps of one situation, m is what they agree on for that
/// behavior and r - m the gait's own share: a maximum over many maps of r picks that share's lucky
/// draws, which beta discounts (docs/hexapod-experiments.md).
/// Throws InputError when beta is outside [0, 1], no archive is given or their grids differ.
std::vector<qd::GridArchive> shrink_to_cell_mean(const std::vector<const qd::GridArchive*>& archives, double beta);

}  // namespace mlei::experiments
