#pragma once
// The trajectory of an episode as CSV: one row per simulation step, columns
// t,x,y,z,roll,pitch,yaw,contact0..contact5 (contacts 0/1, legs numbered as in hexapod.md).
#include <filesystem>
#include <ostream>

#include "mlei/tasks/hexapod/episode.hpp"

namespace mlei::tasks::hexapod {

void write_trajectory_csv(std::ostream& out, const Trajectory& trajectory);
/// Written atomically; throws Error naming the path if it cannot be written.
void write_trajectory_csv(const std::filesystem::path& path, const Trajectory& trajectory);

}  // namespace mlei::tasks::hexapod
