#pragma once
// A compiled MuJoCo model of the robot in its terrain, with the state it settles to at rest.
// Built once per (environment, damage, options) and then shared read-only by every episode and
// thread (each episode makes its own mjData).
#include <array>
#include <memory>
#include <vector>

#include <mujoco/mujoco.h>

#include "mlei/tasks/hexapod/controller.hpp"
#include "mlei/tasks/hexapod/damage.hpp"
#include "mlei/tasks/hexapod/environment.hpp"
#include "mlei/tasks/hexapod/robot_model.hpp"

namespace mlei::tasks::hexapod {

/// Owns an mjData; the deleter frees it.
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

class World {
 public:
  /// Generates the MJCF, compiles it and settles the robot (dropped from start_height with all
  /// joint targets at zero for settle_time). Throws InputError on bad options, Error if MuJoCo
  /// refuses the model.
  World(Environment env, const Damage& damage, const ModelOptions& options);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const mjModel& model() const { return *model_; }
  Environment environment() const { return env_; }
  const Damage& damage() const { return damage_; }
  const ModelOptions& options() const { return options_; }
  int torso_body() const { return torso_body_; }
  /// Geom id of each leg's foot, -1 for a removed leg.
  const std::array<int, kLegs>& foot_geoms() const { return foot_geoms_; }
  /// Actuator (and ctrl) index of each joint (leg-major, hip/knee1/knee2), -1 for a removed leg.
  const std::array<int, kJoints>& actuators() const { return actuators_; }
  /// qpos address of each joint, -1 for a removed leg.
  const std::array<int, kJoints>& joint_qpos() const { return joint_qpos_; }

  /// A fresh mjData in the settled state, with time 0.
  DataPtr make_settled_data() const;
  /// Terrain height (m) under a point of the ground plane.
  double terrain_height(double x, double y) const;

 private:
  void find_indices();
  void settle();

  Environment env_;
  Damage damage_;
  ModelOptions options_;
  mjModel* model_ = nullptr;
  int torso_body_ = -1;
  std::array<int, kLegs> foot_geoms_{};
  std::array<int, kJoints> actuators_{};
  std::array<int, kJoints> joint_qpos_{};
  std::vector<mjtNum> settled_qpos_, settled_qvel_, settled_warmstart_;
  std::vector<StepBox> steps_;
};

}  // namespace mlei::tasks::hexapod
