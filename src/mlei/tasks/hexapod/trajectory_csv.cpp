#include "mlei/tasks/hexapod/trajectory_csv.hpp"

#include "mlei/core/atomic_file.hpp"
#include "mlei/core/csv.hpp"

namespace mlei::tasks::hexapod {

void write_trajectory_csv(std::ostream& out, const Trajectory& trajectory) {
  std::vector<std::string> header{"t", "x", "y", "z", "roll", "pitch", "yaw"};
  for (int leg = 0; leg < 6; ++leg) header.push_back("contact" + std::to_string(leg));
  CsvWriter csv(out, header);
  for (const TrajectoryPoint& p : trajectory) {
    std::vector<std::string> row{CsvWriter::number(p.t),    CsvWriter::number(p.x),     CsvWriter::number(p.y),
                                 CsvWriter::number(p.z),    CsvWriter::number(p.roll),  CsvWriter::number(p.pitch),
                                 CsvWriter::number(p.yaw)};
    for (bool c : p.contact) row.push_back(c ? "1" : "0");
    csv.row(row);
  }
}

void write_trajectory_csv(const std::filesystem::path& path, const Trajectory& trajectory) {
  write_file_atomically(path, [&](std::ostream& out) { write_trajectory_csv(out, trajectory); });
}

}  // namespace mlei::tasks::hexapod
