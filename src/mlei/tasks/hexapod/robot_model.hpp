#pragma once
// The robot and its world as MJCF text, generated from the dimensions of hexapod.md for a given
// damage and terrain (the model is built for the damage, never patched afterwards).
#include <array>
#include <string>

#include "mlei/tasks/hexapod/controller.hpp"
#include "mlei/tasks/hexapod/damage.hpp"
#include "mlei/tasks/hexapod/environment.hpp"

namespace mlei::tasks::hexapod {

/// Physics and servo settings. The defaults are the measured speed/fidelity choice documented in
/// docs/hexapod.md: a soft torque-limited position servo, stable at dt = 0.015 with Euler.
struct ModelOptions {
  /// s. The reference simulator's (DART) step and the paper's 15 ms descriptor period, so each
  /// step gives one body-orientation sample. 1.4x faster than 0.01, for a small loss of rank
  /// fidelity against dt = 0.002 (docs/hexapod.md); the reference's stiff servo needs <= 0.002.
  double time_step = 0.015;
  double servo_kp = 10.0;         ///< position servo stiffness, N m / rad
  double servo_force_limit = 5.0; ///< N m; the real servos give up to 30
  /// N m s / rad. The damping is the servo's velocity term (inside its force limit), not a
  /// MuJoCo joint damping: Euler integrates joint damping implicitly, at the price of a second
  /// mass-matrix factorisation per step (5 % of the step time); explicit is stable here since
  /// damping * dt / (armature + link inertia) < 0.5.
  double joint_damping = 0.1;
  /// The commanded position follows the controller's target like the reference's velocity servo:
  /// at reference_gain * error, clipped at speed_limit (the real servo's 7 rad/s).
  double reference_gain = 21.0;   ///< 1/s
  double speed_limit = 7.0;       ///< rad/s
  double friction = 1.0;          ///< sliding friction of feet on ground and stairs
  /// The torso's and the legs' masses relative to hexapod.md's (a reality with a battery or cables
  /// the model lacks, tasks/hexapod/reality.hpp).
  double torso_mass_scale = 1.0, leg_mass_scale = 1.0;
  /// rad per joint (leg-major: hip, knee 1, knee 2 of legs 0..5): the joint's zero is off by this
  /// much, so its servo holds target + offset, a robot's calibration error. 0 in the simulator.
  std::array<double, kJoints> joint_offset{};
  /// Per leg: multiplies the stiffness and the torque limit of its three servos (a weaker or worn
  /// motor). 1 in the simulator.
  std::array<double, kLegs> leg_strength{1, 1, 1, 1, 1, 1};
  /// Contact softness (MuJoCo solref time constant, s): 2 steps of the default dt, the stiffest
  /// contact it resolves. MuJoCo silently uses 2 dt for anything smaller (a stiffer contact makes a
  /// standing robot chatter and creep), so a finer dt with this same value simulates the same
  /// model: a tripod walks 2.415 m at dt 0.015 and 2.441 m at dt 0.002.
  double contact_time_constant = 0.03;
  /// kg m^2 of rotor inertia added to every joint: a geared servo's reflected rotor inertia is of
  /// this order, and without it the light legs oscillate under the servo at dt >= 0.01.
  double joint_armature = 0.002;
  /// MuJoCo's constraint solver: "PGS" (default: the fastest here, same gait distances within
  /// the dt effects), "Newton" or "CG" (see docs/hexapod.md for the measurements).
  std::string solver = "PGS";
  /// PGS sweeps per step: 10 or 20 change the gait distances by < 2 % and cost 10-20 % more.
  int solver_iterations = 5;
  double solver_tolerance = 1e-6;
  double settle_time = 1.0;       ///< s of standing still before an episode's clock starts
  double start_height = 0.2;      ///< torso z (m) at which the robot is dropped to settle
  int render_width = 640, render_height = 480;  ///< offscreen buffer for --render

  /// Throws InputError naming the first bad field.
  void validate() const;
};

/// Robot dimensions (m) and masses (kg) from hexapod.md.
namespace dims {
inline constexpr double kTorsoLength = 0.24, kTorsoWidth = 0.20, kTorsoHeight = 0.04, kTorsoMass = 1.031;
inline constexpr double kCoxaLength = 0.06, kCoxaThick = 0.02, kCoxaMass = 0.02;
inline constexpr double kFemurLength = 0.085, kFemurThick = 0.02, kFemurMass = 0.184;
inline constexpr double kTibiaFootOffset = 0.1275, kTibiaRadius = 0.0125, kTibiaMass = 0.04;
inline constexpr double kFootRadius = 0.025;
struct HipMount {
  double x, y, rest_yaw;
  bool left;
};
inline constexpr std::array<HipMount, 6> kHips{{{-0.13, 0.04, 0.3, true},
                                                {-0.01, 0.08, 0.0, true},
                                                {0.11, 0.04, -0.3, true},
                                                {0.11, -0.04, 0.3, false},
                                                {-0.01, -0.08, 0.0, false},
                                                {-0.13, -0.04, -0.3, false}}};
}  // namespace dims

/// Names used in the generated model, so code can look bodies, joints and geoms up.
std::string leg_body_name(int leg, int segment);  // segment 0 coxa, 1 femur, 2 tibia
std::string joint_name(int leg, int joint);       // joint 0 hip, 1 knee 1, 2 knee 2
std::string foot_geom_name(int leg);

/// The complete MJCF document (robot, terrain, actuators, options).
std::string robot_mjcf(Environment env, const Damage& damage, const ModelOptions& options);

}  // namespace mlei::tasks::hexapod
