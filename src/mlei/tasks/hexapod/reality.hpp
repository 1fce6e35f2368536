#pragma once
// A "reality" for the hexapod: a simulator that differs from the one the maps were built in, the
// way a real robot differs from its model, so the reality gap (the paper's experiment 3, section
// IV-B) can be studied without a robot. A reality is a ModelOptions; docs/hexapod-experiments.md
// ("The reality gap") gives each factor's reason and the gap it makes.
#include <string>
#include <string_view>
#include <vector>

#include "mlei/tasks/hexapod/robot_model.hpp"

namespace mlei::tasks::hexapod {

/// The realities by name:
///   simulator  the map simulator itself (ModelOptions' defaults): no gap;
///   default    a finer physics step (0.002 s: what the coarse 0.015 s step gets wrong), a servo twice
///              as stiff, 15 % less torque and speed than the model assumes, a slipperier floor
///              (friction 0.7), a torso 10 % and legs 5 % heavier (battery, cables, screws).
/// Throws InputError for another name, listing the known ones.
ModelOptions reality_model(std::string_view name);
std::vector<std::string> reality_names();

/// One line naming what differs from the map simulator, e.g. "dt 0.002, servo_kp 20, ...";
/// "the map simulator" when nothing does.
std::string describe_reality(const ModelOptions& reality);

}  // namespace mlei::tasks::hexapod
