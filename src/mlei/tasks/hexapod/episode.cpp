#include "mlei/tasks/hexapod/episode.hpp"

#include <algorithm>
#include <cmath>

#include "mlei/core/error.hpp"
#include "mlei/tasks/hexapod/controller.hpp"
#include "mlei/tasks/hexapod/descriptors.hpp"
#include "mlei/tasks/hexapod/world.hpp"

namespace mlei::tasks::hexapod {
namespace {

// The commanded position of each servo follows the controller's target the way the reference's
// velocity servo moves the joint: at gain * error, never faster than the speed limit.
class ServoReference {
 public:
  explicit ServoReference(const ModelOptions& o) : gain_(o.reference_gain), vmax_(o.speed_limit), dt_(o.time_step) {}
  void track(const JointTargets& target) {
    for (int k = 0; k < kJoints; ++k) {
      const double v = std::clamp(gain_ * (target[k] - ref_[k]), -vmax_, vmax_);
      ref_[k] += v * dt_;
    }
  }
  const JointTargets& value() const { return ref_; }

 private:
  double gain_, vmax_, dt_;
  JointTargets ref_{};  // the settled pose: every joint at 0
};

std::array<bool, 6> foot_contacts(const World& world, const mjData& d) {
  std::array<bool, 6> touch{};
  const auto& feet = world.foot_geoms();
  for (int c = 0; c < d.ncon; ++c) {
    for (int leg = 0; leg < kLegs; ++leg) {
      if (feet[leg] >= 0 && (d.contact[c].geom1 == feet[leg] || d.contact[c].geom2 == feet[leg])) touch[leg] = true;
    }
  }
  return touch;
}

bool unstable(const mjModel& m, const mjData& d, double max_speed) {
  for (int i = 0; i < m.nq; ++i)
    if (!std::isfinite(d.qpos[i])) return true;
  for (int i = 0; i < m.nv; ++i)
    if (!(std::abs(d.qvel[i]) <= max_speed)) return true;
  // MuJoCo resets the state itself after a bad acceleration and counts it as a warning.
  for (int w = 0; w < mjNWARNING; ++w)
    if (d.warning[w].number > 0) return true;
  return false;
}

TrajectoryPoint pose(const World& world, const mjData& d, const double q0[4], double t,
                     const std::array<bool, 6>& contact) {
  const int b = world.torso_body();
  TrajectoryPoint p;
  p.t = t;
  p.x = d.xpos[3 * b];
  p.y = d.xpos[3 * b + 1];
  p.z = d.xpos[3 * b + 2];
  const RollPitchYaw a = relative_rpy(q0, d.xquat + 4 * b);
  p.roll = a.roll;
  p.pitch = a.pitch;
  p.yaw = a.yaw;
  p.contact = contact;
  return p;
}

}  // namespace

void EpisodeOptions::validate() const {
  require(std::isfinite(duration) && duration > 0, "hexapod episode duration must be > 0 s");
  require(std::isfinite(corridor_half_width) && corridor_half_width > 0, "hexapod corridor half-width must be > 0 m");
  require(max_distance > 0, "hexapod max_distance must be > 0 m (infinity: never stop for distance)");
  require(std::isfinite(descriptor_period) && descriptor_period > 0, "hexapod descriptor period must be > 0 s");
  require(max_height_above_terrain > 0, "hexapod max_height_above_terrain must be > 0 m");
  require(max_speed > 0, "hexapod max_speed must be > 0");
}

std::string to_string(EpisodeEnd end) {
  switch (end) {
    case EpisodeEnd::kCompleted:
      return "completed";
    case EpisodeEnd::kLeftCorridor:
      return "left_corridor";
    case EpisodeEnd::kReachedEnd:
      return "reached_end";
    case EpisodeEnd::kTurnedOver:
      return "turned_over";
    case EpisodeEnd::kThrown:
      return "thrown";
    case EpisodeEnd::kUnstable:
      return "unstable";
  }
  return "completed";
}

EpisodeResult simulate(const Scenario& scenario, const Vector& params, const EpisodeOptions& options) {
  options.validate();
  const OpenLoopController controller(scenario.controller(), params);
  const World& world = scenario.world();
  const mjModel& m = world.model();
  DataPtr data = world.make_settled_data();
  mjData& d = *data;

  const int torso = world.torso_body();
  const double dt = m.opt.timestep;
  const long steps = std::max(1L, std::lround(options.duration / dt));
  double q0[4];
  std::copy(d.xquat + 4 * torso, d.xquat + 4 * torso + 4, q0);
  const double x0 = d.xpos[3 * torso];

  EpisodeResult r;
  if (options.record_trajectory) {
    r.trajectory.emplace();
    r.trajectory->reserve(static_cast<std::size_t>(steps) + 1);
    r.trajectory->push_back(pose(world, d, q0, 0.0, foot_contacts(world, d)));
  }
  if (options.observer) options.observer(m, d, 0.0);
  ServoReference reference(world.options());
  OrientationDescriptor orientation;
  std::array<long, 6> touching{};
  long done = 0;
  long samples_due = 0;
  // mj_step1 + mj_step2 is mj_step for the Euler integrator; splitting it makes the kinematics
  // and contacts seen after each step those of the new state, at its own time.
  mj_step1(&m, &d);
  for (long step = 0; step < steps; ++step) {
    reference.track(controller.targets(step * dt));
    const auto& ref = reference.value();
    for (int k = 0; k < kJoints; ++k)
      if (world.actuators()[k] >= 0) d.ctrl[world.actuators()[k]] = ref[k];
    mj_step2(&m, &d);
    ++done;
    const double t = done * dt;
    if (unstable(m, d, options.max_speed)) {
      r.end = EpisodeEnd::kUnstable;
      break;
    }
    mj_step1(&m, &d);
    if (options.observer) options.observer(m, d, t);
    const auto contact = foot_contacts(world, d);
    for (int leg = 0; leg < kLegs; ++leg) touching[leg] += contact[leg];
    if (r.trajectory) r.trajectory->push_back(pose(world, d, q0, t, contact));
    // One orientation sample each time the clock passes a multiple of the period; the angles
    // (two atan2 and an asin) are computed only then.
    const long due = static_cast<long>(std::floor(t / options.descriptor_period + 1e-9));
    if (samples_due < due) {
      const RollPitchYaw a = relative_rpy(q0, d.xquat + 4 * torso);
      for (; samples_due < due; ++samples_due) orientation.add(a);
    }
    const double* x = d.xpos + 3 * torso;
    r.distance = x[0] - x0;
    if (turned_over(d.xquat + 4 * torso)) {
      r.end = EpisodeEnd::kTurnedOver;
      break;
    }
    if (x[2] - world.terrain_height(x[0], x[1]) > options.max_height_above_terrain) {
      r.end = EpisodeEnd::kThrown;
      break;
    }
    if (std::abs(x[1]) > options.corridor_half_width) {
      r.end = EpisodeEnd::kLeftCorridor;
      break;
    }
    if (r.distance > options.max_distance) {
      r.end = EpisodeEnd::kReachedEnd;
      break;
    }
  }
  r.time = done * dt;
  r.alive = r.end == EpisodeEnd::kCompleted || r.end == EpisodeEnd::kLeftCorridor || r.end == EpisodeEnd::kReachedEnd;
  r.reward = r.alive ? r.distance : r.end == EpisodeEnd::kTurnedOver ? kTurnedOverReward : 0.0;
  r.orientation = orientation.value();
  r.duty_cycle = Vector::Zero(6);
  for (int leg = 0; leg < kLegs; ++leg) r.duty_cycle[leg] = static_cast<double>(touching[leg]) / done;
  return r;
}

EpisodeResult evaluate(const Scenario& scenario, const Vector& params) { return simulate(scenario, params); }

}  // namespace mlei::tasks::hexapod
