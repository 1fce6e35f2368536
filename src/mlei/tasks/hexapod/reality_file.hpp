#pragma once
// A reality as a JSON file: an object of factor: value (tasks/hexapod/reality_factors.hpp), e.g.
//   {"dt": 0.002, "servo_kp": 20, "friction": 0.7, "joint_offset": [0.03, 0, -0.02, ...18],
//    "leg_strength": 0.9}
// A per-joint or per-leg factor takes one number for all or an array of 18 (leg-major: hip, knee 1,
// knee 2 of legs 0..5) or 6 values; a factor the file does not give is the map simulator's.
#include <filesystem>
#include <string>

#include "mlei/tasks/hexapod/robot_model.hpp"

namespace mlei::tasks::hexapod {

/// Parses the text of a reality file; `where` names it in messages. Throws InputError for
/// malformed JSON, anything but an object, an unknown key (listing the known ones), a value that
/// is not a number, an array of the wrong length, or a value outside its factor's allowed range
/// (naming the key and the range).
ModelOptions parse_reality_json(const std::string& text, const std::string& where);
/// Reads and parses a file; InputError if it cannot be read.
ModelOptions load_reality_file(const std::filesystem::path& path);
/// Every factor of the model as a reality file's text (arrays in full, numbers exact), which
/// parse_reality_json reads back to the same factors: e.g. to keep and edit a random:SEED.
std::string reality_json(const ModelOptions& model);

}  // namespace mlei::tasks::hexapod
