#include "mlei/tasks/hexapod/reality.hpp"

#include <sstream>

#include "mlei/core/error.hpp"

namespace mlei::tasks::hexapod {

ModelOptions reality_model(std::string_view name) {
  ModelOptions m;
  if (name == "simulator") return m;
  if (name == "default") {
    m.time_step = 0.002;
    m.servo_kp *= 2.0;
    m.servo_force_limit *= 0.85;
    m.speed_limit *= 0.85;
    m.friction = 0.7;
    m.torso_mass_scale = 1.10;
    m.leg_mass_scale = 1.05;
    return m;
  }
  std::string known;
  for (const std::string& n : reality_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("reality '" + std::string(name) + "' is unknown (known: " + known + ")");
}

std::vector<std::string> reality_names() { return {"simulator", "default"}; }

std::string describe_reality(const ModelOptions& r) {
  const ModelOptions sim;
  std::ostringstream out;
  auto differs = [&](const char* name, double value, double model) {
    if (value != model) out << (out.tellp() > 0 ? ", " : "") << name << ' ' << value;
  };
  differs("dt", r.time_step, sim.time_step);
  differs("servo_kp", r.servo_kp, sim.servo_kp);
  differs("servo_force_limit", r.servo_force_limit, sim.servo_force_limit);
  differs("speed_limit", r.speed_limit, sim.speed_limit);
  differs("reference_gain", r.reference_gain, sim.reference_gain);
  differs("friction", r.friction, sim.friction);
  differs("torso_mass_scale", r.torso_mass_scale, sim.torso_mass_scale);
  differs("leg_mass_scale", r.leg_mass_scale, sim.leg_mass_scale);
  differs("joint_damping", r.joint_damping, sim.joint_damping);
  if (r.solver != sim.solver) out << (out.tellp() > 0 ? ", " : "") << "solver " << r.solver;
  differs("solver_iterations", r.solver_iterations, sim.solver_iterations);
  return out.tellp() > 0 ? out.str() : "the map simulator";
}

}  // namespace mlei::tasks::hexapod
