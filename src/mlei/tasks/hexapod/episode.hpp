#pragma once
// One episode: the robot, settled at rest, runs an open-loop gait for a fixed duration in the
// paper's 1 m corridor. The result carries the reward, both behavior descriptors and whether the
// robot survived. Thread-safe and deterministic: the same scenario and parameters give
// bit-identical results on any thread.
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mlei/core/types.hpp"
#include "mlei/tasks/hexapod/scenario.hpp"

struct mjModel_;
struct mjData_;

namespace mlei::hexapod {

/// The torso pose and foot contacts at one simulation step.
struct TrajectoryPoint {
  double t = 0;                   ///< s since the episode started
  double x = 0, y = 0, z = 0;     ///< torso centre, m
  double roll = 0, pitch = 0, yaw = 0;  ///< relative to the start orientation, rad
  std::array<bool, 6> contact{};  ///< foot i touches the ground or the stairs
};
using Trajectory = std::vector<TrajectoryPoint>;

/// Called after every simulation step (e.g. to render frames); t is the episode time.
using StepObserver = std::function<void(const mjModel_& model, const mjData_& data, double t)>;

struct EpisodeOptions {
  double duration = 10.0;             ///< s of walking after settling
  double corridor_half_width = 0.5;   ///< the episode stops when |y| of the torso exceeds it (m)
  double descriptor_period = 0.015;   ///< s between body-orientation samples (the paper's 15 ms)
  /// The torso higher than this above the terrain under it means the robot was thrown: dead.
  double max_height_above_terrain = 0.6;
  /// Any joint or body speed above this (rad/s or m/s) means the simulation blew up: dead.
  double max_speed = 100.0;
  bool record_trajectory = false;
  StepObserver observer;              ///< optional

  /// Throws InputError naming the first bad field.
  void validate() const;
};

/// Why an episode ended.
enum class EpisodeEnd {
  kCompleted,      ///< ran the whole duration inside the corridor
  kLeftCorridor,   ///< |y| exceeded the half-width; the distance at that moment counts
  kTurnedOver,     ///< dead: the torso's up axis pointed down
  kThrown,         ///< dead: the torso went too high above the terrain
  kUnstable,       ///< dead: NaN, a blow-up or a MuJoCo warning
};
std::string_view episode_end_name(EpisodeEnd end);

struct EpisodeResult {
  double reward = 0;            ///< distance along +x (m); 0 when dead
  Vector orientation;           ///< 6-D body orientation, values in {0, 0.2, 0.4, 0.6, 0.8}
  Vector duty_cycle;            ///< 6-D, proportion of steps each foot touched (0 for a removed leg)
  bool alive = true;
  EpisodeEnd end = EpisodeEnd::kCompleted;
  double time = 0;              ///< s simulated before the episode stopped
  double distance = 0;          ///< x travelled when it stopped, also when dead (for diagnosis)
  std::optional<Trajectory> trajectory;
};

/// Runs one episode. Throws InputError on bad parameters (count for the scenario's controller,
/// values outside [0, 1], NaN) or bad options; a physics failure is a dead result, never a throw.
EpisodeResult simulate(const Scenario& scenario, const Vector& params, const EpisodeOptions& options = {});

/// The entry point for MAP-Elites and Bayesian optimisation: simulate() with default options.
EpisodeResult evaluate(const Scenario& scenario, const Vector& params);

}  // namespace mlei::hexapod
