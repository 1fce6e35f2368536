#pragma once
// A "reality" for the hexapod: a simulator that differs from the one the maps were built in, the
// way a real robot differs from its model, so the reality gap (the paper's experiment 3, section
// IV-B) can be studied without a robot. A reality is a ModelOptions whose factors
// (tasks/hexapod/reality_factors.hpp) differ from the map simulator's; docs/hexapod-experiments.md
// ("The reality gap") gives each factor's reason and the gap it makes.
#include <string>
#include <string_view>
#include <vector>

#include "mlei/tasks/hexapod/robot_model.hpp"

namespace mlei::tasks::hexapod {

/// The reality a spec names, one of:
///   a preset   simulator  the map simulator itself (ModelOptions' defaults): no gap;
///              default    a finer physics step (0.002 s: what the coarse 0.015 s step gets wrong), a
///                         servo twice as stiff, 15 % less torque and speed than the model assumes, a
///                         slipperier floor (friction 0.7), a torso 10 % and legs 5 % heavier;
///   random:SEED           every factor drawn from its documented range around the simulator
///                         (random_reality; SEED an unsigned integer);
///   a file               a JSON object of factor: value (tasks/hexapod/reality_file.hpp).
/// Throws InputError for anything else, a bad seed or a bad file, naming the key and its range.
ModelOptions reality_model(std::string_view spec);
/// The presets' names.
std::vector<std::string> reality_names();

/// The specs of a list, in order: comma-separated specs, and random:A..B for random:A to random:B
/// (A <= B, at most 1000). Each spec is checked by reality_model later, not here; InputError for an
/// empty list or item, or a bad range.
std::vector<std::string> expand_reality_list(std::string_view list);

/// One line naming every factor that differs from the map simulator, e.g. "dt 0.002, servo_kp 20,
/// joint_offset rms 0.031 rad, max 0.049 (knee1_3), leg_strength 0.9 1 1 1 1 1"; "the map simulator"
/// when nothing does.
std::string describe_reality(const ModelOptions& reality);

}  // namespace mlei::tasks::hexapod
