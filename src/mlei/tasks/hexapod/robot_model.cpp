#include "mlei/tasks/hexapod/robot_model.hpp"

#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "mlei/core/error.hpp"

namespace mlei::tasks::hexapod {
namespace {

constexpr double kPi = std::numbers::pi;

void write_leg(std::ostream& o, int leg, bool shortened, double mass_scale) {
  const auto& h = dims::kHips[leg];
  // The leg frame's +x points outward along the leg's rest direction, so the same local knee axis
  // (-y) lifts the femur on both sides (the mirrored axis of hexapod.md, seen in world frame).
  const double outward_yaw = (h.left ? kPi / 2 : -kPi / 2) + h.rest_yaw;
  const double tibia = dims::kTibiaFootOffset * (shortened ? kShortenedTibiaFactor : 1.0);
  const double tibia_mass = mass_scale * dims::kTibiaMass * (shortened ? kShortenedTibiaFactor : 1.0);
  const std::string range1 = std::to_string(-kPi / 2) + " " + std::to_string(kPi / 2);
  const std::string range2 = std::to_string(-kPi / 4) + " " + std::to_string(kPi / 4);
  o << "    <body name=\"" << leg_body_name(leg, 0) << "\" pos=\"" << h.x << " " << h.y << " 0\" euler=\"0 0 "
    << outward_yaw << "\">\n"
    << "      <joint name=\"" << joint_name(leg, 0) << "\" axis=\"0 0 1\" range=\"" << range1 << "\"/>\n"
    << "      <geom type=\"box\" pos=\"" << dims::kCoxaLength / 2 << " 0 0\" size=\"" << dims::kCoxaLength / 2 << " "
    << dims::kCoxaThick / 2 << " " << dims::kCoxaThick / 2 << "\" mass=\"" << mass_scale * dims::kCoxaMass << "\"/>\n"
    << "      <body name=\"" << leg_body_name(leg, 1) << "\" pos=\"" << dims::kCoxaLength << " 0 0\">\n"
    << "        <joint name=\"" << joint_name(leg, 1) << "\" axis=\"0 -1 0\" range=\"" << range2 << "\"/>\n"
    << "        <geom type=\"box\" pos=\"" << dims::kFemurLength / 2 << " 0 0\" size=\"" << dims::kFemurLength / 2
    << " " << dims::kFemurThick / 2 << " " << dims::kFemurThick / 2 << "\" mass=\"" << mass_scale * dims::kFemurMass
    << "\"/>\n"
    << "        <body name=\"" << leg_body_name(leg, 2) << "\" pos=\"" << dims::kFemurLength << " 0 0\">\n"
    << "          <joint name=\"" << joint_name(leg, 2) << "\" axis=\"0 -1 0\" range=\"" << range2 << "\"/>\n"
    << "          <geom type=\"capsule\" fromto=\"0 0 0 0 0 " << -tibia << "\" size=\"" << dims::kTibiaRadius
    << "\" mass=\"" << tibia_mass << "\" rgba=\"0.3 0.3 0.35 1\"/>\n"
    << "          <geom name=\"" << foot_geom_name(leg) << "\" type=\"sphere\" pos=\"0 0 " << -tibia << "\" size=\""
    << dims::kFootRadius << "\" mass=\"0\" rgba=\"0.1 0.1 0.1 1\"/>\n"
    << "        </body>\n      </body>\n    </body>\n";
}

std::string terrain_geom_name(int step) { return step < 0 ? "ground" : "step" + std::to_string(step); }

void write_terrain(std::ostream& o, Environment env) {
  o << "    <geom name=\"ground\" type=\"plane\" size=\"0 0 1\" material=\"grid\"/>\n";
  int k = 0;
  for (const StepBox& s : stair_boxes(env)) {
    o << "    <geom name=\"" << terrain_geom_name(k++) << "\" type=\"box\" pos=\"" << (s.x_begin + s.x_end) / 2 << " 0 "
      << s.top / 2 << "\" size=\"" << (s.x_end - s.x_begin) / 2 << " " << s.width / 2 << " " << s.top / 2
      << "\" rgba=\"0.75 0.6 0.45 1\"/>\n";
  }
}

// Contacts: only these explicit pairs, each foot against the ground and every step, are ever
// tested (option collision="predefined"; every geom has contype = conaffinity = 0). MuJoCo then
// skips its broadphase over all bodies (principal axes, sort and sweep), a sixth of the step
// time; a sphere-plane or bounding-sphere-rejected sphere-box test is far cheaper, even for the
// 20 steps of the medium stairs.
void write_contact_pairs(std::ostream& o, Environment env, const Damage& damage, const ModelOptions& opt) {
  const int steps = static_cast<int>(stair_boxes(env).size());
  o << "  <contact>\n";
  for (int leg = 0; leg < 6; ++leg) {
    if (damage.removed[leg]) continue;
    for (int k = -1; k < steps; ++k) {
      o << "    <pair geom1=\"" << foot_geom_name(leg) << "\" geom2=\"" << terrain_geom_name(k)
        << "\" condim=\"3\" friction=\"" << opt.friction << " " << opt.friction << " 0.005 0.0001 0.0001\" solref=\""
        << opt.contact_time_constant << " 1\"/>\n";
    }
  }
  o << "  </contact>\n";
}

// A position servo with a velocity term, force = clamp(kp (ctrl + offset - q) - damping qdot):
// MuJoCo's <position> actuator written out as <general>, since 2.2 has no kv attribute. The
// joint's zero offset is the bias's constant term kp offset, so the servo holds it from the
// settling on; a leg's strength scales its servos' kp and torque limit. An offset of 0 and a
// strength of 1 write the simulator's numbers exactly (kp * 1 = kp, kp * 0 = 0).
void write_actuators(std::ostream& o, const Damage& damage, const ModelOptions& opt) {
  o << "  <actuator>\n";
  for (int leg = 0; leg < 6; ++leg) {
    if (damage.removed[leg]) continue;
    const double kp = opt.servo_kp * opt.leg_strength[leg], limit = opt.servo_force_limit * opt.leg_strength[leg];
    for (int j = 0; j < 3; ++j) {
      const double offset = opt.joint_offset[leg * kJointsPerLeg + j];
      o << "    <general name=\"" << joint_name(leg, j) << "\" joint=\"" << joint_name(leg, j)
        << "\" gaintype=\"fixed\" gainprm=\"" << kp << "\" biastype=\"affine\" biasprm=\"" << kp * offset << " " << -kp
        << " " << -opt.joint_damping << "\" forcelimited=\"true\" forcerange=\"" << -limit << " " << limit << "\"/>\n";
    }
  }
  o << "  </actuator>\n";
}

}  // namespace

void ModelOptions::validate() const {
  const auto positive = [](double v, const char* name) {
    require(std::isfinite(v) && v > 0, std::string("hexapod model option ") + name + " must be > 0, got " +
                                           std::to_string(v));
  };
  positive(time_step, "time_step");
  positive(servo_kp, "servo_kp");
  positive(servo_force_limit, "servo_force_limit");
  positive(reference_gain, "reference_gain");
  positive(speed_limit, "speed_limit");
  positive(friction, "friction");
  positive(torso_mass_scale, "torso_mass_scale");
  positive(leg_mass_scale, "leg_mass_scale");
  // A joint's range is +-pi/4 (knees): an offset beyond it is no calibration error.
  for (double v : joint_offset)
    require(std::isfinite(v) && std::abs(v) <= kPi / 4,
            "hexapod model option joint_offset must be within +-pi/4 rad, got " + std::to_string(v));
  for (double v : leg_strength) positive(v, "leg_strength");
  positive(solver_tolerance, "solver_tolerance");
  positive(contact_time_constant, "contact_time_constant");
  require(std::isfinite(joint_armature) && joint_armature >= 0, "hexapod model option joint_armature must be >= 0");
  positive(start_height, "start_height");
  require(std::isfinite(joint_damping) && joint_damping >= 0, "hexapod model option joint_damping must be >= 0");
  require(std::isfinite(settle_time) && settle_time >= 0, "hexapod model option settle_time must be >= 0");
  require(solver == "PGS" || solver == "Newton" || solver == "CG",
          "hexapod model option solver must be PGS, Newton or CG, got '" + solver + "'");
  require(solver_iterations >= 1, "hexapod model option solver_iterations must be >= 1");
  require(render_width >= 16 && render_height >= 16, "hexapod model option render size must be >= 16 pixels");
}

std::string leg_body_name(int leg, int segment) {
  static constexpr const char* kSegments[] = {"coxa", "femur", "tibia"};
  return std::string(kSegments[segment]) + std::to_string(leg);
}

std::string joint_name(int leg, int joint) {
  static constexpr const char* kJointNames[] = {"hip", "knee1_", "knee2_"};
  return std::string(kJointNames[joint]) + std::to_string(leg);
}

std::string foot_geom_name(int leg) { return "foot" + std::to_string(leg); }

std::string robot_mjcf(Environment env, const Damage& damage, const ModelOptions& opt) {
  opt.validate();
  std::ostringstream o;
  o << std::setprecision(17);
  o << "<mujoco model=\"hexapod\">\n"
    << "  <compiler angle=\"radian\" inertiafromgeom=\"true\"/>\n"
    << "  <option timestep=\"" << opt.time_step << "\" integrator=\"Euler\" solver=\"" << opt.solver << "\" iterations=\""
    << opt.solver_iterations << "\" tolerance=\"" << opt.solver_tolerance << "\" cone=\"pyramidal\" collision=\"predefined\"/>\n"
    << "  <size njmax=\"120\" nconmax=\"40\"/>\n"
    << "  <visual><global offwidth=\"" << opt.render_width << "\" offheight=\"" << opt.render_height
    << "\"/><quality shadowsize=\"1024\"/></visual>\n"
    << "  <asset>\n"
    << "    <texture name=\"grid\" type=\"2d\" builtin=\"checker\" rgb1=\"0.85 0.85 0.85\" rgb2=\"0.65 0.65 0.7\""
       " width=\"256\" height=\"256\"/>\n"
    << "    <material name=\"grid\" texture=\"grid\" texrepeat=\"8 8\" texuniform=\"true\"/>\n"
    << "  </asset>\n"
    << "  <default>\n"
    << "    <geom contype=\"0\" conaffinity=\"0\" condim=\"3\" friction=\"" << opt.friction
    << " 0.005 0.0001\" solref=\"" << opt.contact_time_constant << " 1\" rgba=\"0.55 0.6 0.7 1\"/>\n"
    << "    <joint type=\"hinge\" limited=\"true\" armature=\""
    << opt.joint_armature << "\"/>\n"
    << "  </default>\n"
    << "  <worldbody>\n"
    << "    <light directional=\"true\" pos=\"0 0 3\" dir=\"-0.3 0.2 -1\" diffuse=\"0.8 0.8 0.8\"/>\n";
  write_terrain(o, env);
  o << "    <body name=\"torso\" pos=\"0 0 " << opt.start_height << "\">\n"
    << "    <freejoint name=\"root\"/>\n"
    << "    <geom name=\"torso\" type=\"box\" size=\"" << dims::kTorsoLength / 2 << " " << dims::kTorsoWidth / 2 << " "
    << dims::kTorsoHeight / 2 << "\" mass=\"" << opt.torso_mass_scale * dims::kTorsoMass << "\" rgba=\"0.2 0.45 0.8 1\"/>\n";
  for (int leg = 0; leg < 6; ++leg) {
    if (!damage.removed[leg]) write_leg(o, leg, damage.shortened[leg], opt.leg_mass_scale);
  }
  o << "    </body>\n  </worldbody>\n";
  write_contact_pairs(o, env, damage, opt);
  write_actuators(o, damage, opt);
  o << "</mujoco>\n";
  return o.str();
}

}  // namespace mlei::tasks::hexapod
