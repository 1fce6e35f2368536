#pragma once
// Checkpoints of a MAP-Elites run: everything needed to continue it after a crash or a kill -9
// (the archive, the batch counter, the counters, the options, the emitters' state, the seed and
// the task), in a
// versioned, checksummed, byte-order independent binary file written atomically. The format is
// described in docs/map-elites.md.
#include <cstdint>
#include <filesystem>
#include <string>

#include "mlei/qd/map_elites.hpp"

namespace mlei::qd {

struct Checkpoint {
  MapElites::State state;
  /// Which task the run evaluates ("arm dofs=5 bins=50", ...); a resume for another is refused.
  std::string task;
  /// The evaluation budget the run was started with (informational; a resume may change it).
  std::uint64_t budget = 0;
  /// Wall-clock seconds spent on the run up to this checkpoint, over all its sessions.
  double elapsed_seconds = 0;
};

/// Version 2 adds the emitters and their state, the archive learning rate and the thresholds;
/// version 1 files (one mutation emitter) are still read.
inline constexpr std::uint32_t kCheckpointVersion = 2;

/// Writes atomically: the previous checkpoint stays intact until the new one is complete.
void write_checkpoint(const std::filesystem::path& path, const Checkpoint& checkpoint);
/// Throws InputError naming the file if it is missing, not a checkpoint, of another version,
/// truncated or corrupt (checksum mismatch).
Checkpoint read_checkpoint(const std::filesystem::path& path);
/// The same, from memory (`source` names it in errors).
Checkpoint parse_checkpoint(const std::string& bytes, const std::string& source);
std::string serialize_checkpoint(const Checkpoint& checkpoint);

/// The rules of the checkpoint file of a run: to resume, it must exist; a new run must not
/// overwrite one (it holds an earlier run's progress). Throws InputError saying which.
void check_checkpoint_file(const std::filesystem::path& path, bool resume);

/// Throws InputError, naming the checkpoint and what differs, unless the checkpoint was made
/// for the same task, options, seed and grid as the run about to resume it.
void check_resumable(const Checkpoint& checkpoint, const std::string& source, const std::string& task,
                     const MapElitesOptions& options, std::uint64_t seed, const CellLayout& shape, int genome_size);

}  // namespace mlei::qd
