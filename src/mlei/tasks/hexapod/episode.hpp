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

namespace mlei::tasks::hexapod {

/// The torso pose and foot contacts at one simulation step.
struct TrajectoryPoint {
  double t = 0;                         ///< s since the episode started
  double x = 0, y = 0, z = 0;           ///< torso centre, m
  double roll = 0, pitch = 0, yaw = 0;  ///< relative to the start orientation, rad
  std::array<bool, 6> contact{};        ///< foot i touches the ground or the stairs
};
using Trajectory = std::vector<TrajectoryPoint>;

/// Called after every simulation step (e.g. to render frames); t is the episode time.
using StepObserver = std::function<void(const mjModel_& model, const mjData_& data, double t)>;

struct EpisodeOptions {
  double duration = 10.0;            ///< s of walking after settling
  double corridor_half_width = 0.5;  ///< the episode stops when |y| of the torso exceeds it (m)
  /// The episode stops once the robot has covered more than this along +x (m): the paper's code
  /// stops at 3 m, where a robot on the stairs has climbed them.
  double max_distance = 3.0;
  double descriptor_period = 0.015;  ///< s between body-orientation samples (the paper's 15 ms)
  /// The torso higher than this above the terrain under it means the robot was thrown: dead.
  double max_height_above_terrain = 0.6;
  /// Any joint or body speed above this (rad/s or m/s) means the simulation blew up: dead.
  double max_speed = 100.0;
  bool record_trajectory = false;
  StepObserver observer;  ///< optional

  /// Throws InputError naming the first bad field.
  void validate() const;
};

/// Why an episode ended.
enum class EpisodeEnd {
  kCompleted,     ///< ran the whole duration inside the corridor
  kLeftCorridor,  ///< |y| exceeded the half-width; the distance at that moment counts
  kReachedEnd,    ///< covered more than max_distance (the stairs climbed); the distance counts
  kTurnedOver,    ///< the torso's up axis pointed down: reward -1 (the paper's code), still a behavior
  kThrown,        ///< dead: the torso went too high above the terrain
  kUnstable,      ///< dead: NaN, a blow-up or a MuJoCo warning
};
std::string to_string(EpisodeEnd end);

/// The reward of a robot that turned over, as the paper's code gives it: below any gait that stays
/// up and does not walk backwards, so a map stores "this behavior falls" in its cell.
inline constexpr double kTurnedOverReward = -1.0;

struct EpisodeResult {
  /// Distance along +x (m); kTurnedOverReward if the robot turned over; 0 when the simulation
  /// failed (thrown or unstable).
  double reward = 0;
  Vector orientation;  ///< 6-D body orientation, values in {0, 0.2, 0.4, 0.6, 0.8}
  Vector duty_cycle;   ///< 6-D, proportion of steps each foot touched (0 for a removed leg)
  /// false when the robot turned over or the simulation failed.
  bool alive = true;
  EpisodeEnd end = EpisodeEnd::kCompleted;
  double time = 0;      ///< s simulated before the episode stopped
  double distance = 0;  ///< x travelled when it stopped, also when dead (for diagnosis)
  std::optional<Trajectory> trajectory;

  /// The physics, not the gait, went wrong (thrown, unstable): the result says nothing about the
  /// gait, and MAP-Elites does not store it. A turned-over robot is a real outcome of its gait.
  bool simulation_failed() const { return end == EpisodeEnd::kThrown || end == EpisodeEnd::kUnstable; }
};

/// Runs one episode. Throws InputError on bad parameters (count for the scenario's controller,
/// values outside [0, 1], NaN) or bad options; a physics failure is a dead result, never a throw.
EpisodeResult simulate(const Scenario& scenario, const Vector& params, const EpisodeOptions& options = {});

/// The entry point for MAP-Elites and Bayesian optimisation: simulate() with default options.
EpisodeResult evaluate(const Scenario& scenario, const Vector& params);

}  // namespace mlei::tasks::hexapod
