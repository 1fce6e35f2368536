#pragma once
// The hexapod as a MAP-Elites task (the paper's behavior-performance maps, section IV-B-3): which
// descriptor, the grid it is binned on, and how an episode becomes an archive entry. The one place
// that knows these, for `mlei map-elites --task hexapod` and the adaptation experiments' maps.
#include <memory>
#include <string>
#include <string_view>

#include "mlei/core/cell_layout.hpp"
#include "mlei/qd/evaluation.hpp"
#include "mlei/tasks/hexapod/episode.hpp"
#include "mlei/tasks/hexapod/scenario.hpp"

namespace mlei::tasks::hexapod {

enum class DescriptorKind {
  kBodyOrientation,  ///< the paper's 6-D body orientation, values {0, 0.2, ..., 0.8}
  kDutyCycle,        ///< Nature 2015's 6-D duty cycle, values in [0, 1]
};

/// "body-orientation" or "duty-cycle"; throws InputError naming the value otherwise.
DescriptorKind parse_descriptor(std::string_view name);
std::string to_string(DescriptorKind kind);

/// The grid of a descriptor: 5 bins per dimension, 5^6 = 15625 cells. Body orientation takes the
/// values {0, 0.2, ..., 0.8} (already binned by the episode), so Floor bins give each value its
/// own cell; duty cycles lie in [0, 1] and Round bins centred on {0, 0.25, ..., 1} are how the
/// Sferes2 maps of Intelligent Trial & Error binned them.
CellLayout descriptor_grid(DescriptorKind kind);

/// A lower bound of the reward, the QD-score offset: no gait walks 10 m backwards in 10 s.
inline constexpr double kRewardLowerBound = -10.0;

/// The archive entry of an episode: reward and descriptor. A robot that turned over is stored
/// with the reward -1 (the paper's code: the map then says "this behavior falls"); a failed
/// simulation (thrown, unstable) is dead and never stored.
qd::EvaluationResult to_evaluation(const EpisodeResult& episode, DescriptorKind kind);

/// Evaluates genomes (gaits) in a scenario; thread-safe.
qd::Evaluator make_evaluator(std::shared_ptr<const Scenario> scenario, DescriptorKind kind);

}  // namespace mlei::tasks::hexapod
