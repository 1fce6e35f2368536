// `mlei hexapod run`: one episode of the hexapod simulator, with its reward, descriptors and
// optionally its trajectory (CSV) and a picture (GIF).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "mlei/core/error.hpp"
#include "mlei/io/text_numbers.hpp"
#include "mlei/tasks/hexapod/episode.hpp"
#include "mlei/tasks/hexapod/reality.hpp"
#include "mlei/tasks/hexapod/reality_factors.hpp"
#include "mlei/tasks/hexapod/render.hpp"
#include "mlei/tasks/hexapod/trajectory_csv.hpp"

namespace mlei::cli {
namespace {

struct HexapodRunArgs {
  std::string params_text, params_file;
  long line = 0;
  std::string env = "flat", damage = "none", ctrl = "54";
  double duration = 10.0;
  std::string trajectory, render;
  tasks::hexapod::ModelOptions model;  ///< the solver and the render size; the physics come from the reality
  tasks::hexapod::RenderOptions camera;
  std::string reality = "simulator";
  /// Factors of the reality, each overriding the preset's when given.
  std::optional<double> dt, servo_kp, force_limit, speed_limit, friction, torso_mass_scale, leg_mass_scale;
};

// The physics of the episode: the --reality preset, then each factor given on the command line.
tasks::hexapod::ModelOptions episode_model(const HexapodRunArgs& a) {
  tasks::hexapod::ModelOptions m = tasks::hexapod::reality_model(a.reality);
  m.solver = a.model.solver;
  m.solver_iterations = a.model.solver_iterations;
  m.render_width = a.model.render_width;
  m.render_height = a.model.render_height;
  // A flag is held to its factor's range, as a reality file is (tasks/hexapod/reality_factors.hpp).
  auto set = [](double& field, const std::optional<double>& given, const char* factor, const char* flag) {
    if (!given) return;
    tasks::hexapod::check_factor_value(tasks::hexapod::reality_factor(factor), *given, flag);
    field = *given;
  };
  set(m.time_step, a.dt, "dt", "--dt");
  set(m.servo_kp, a.servo_kp, "servo_kp", "--servo-kp");
  set(m.servo_force_limit, a.force_limit, "servo_force_limit", "--force-limit");
  set(m.speed_limit, a.speed_limit, "speed_limit", "--speed-limit");
  set(m.friction, a.friction, "friction", "--friction");
  set(m.torso_mass_scale, a.torso_mass_scale, "torso_mass_scale", "--torso-mass-scale");
  set(m.leg_mass_scale, a.leg_mass_scale, "leg_mass_scale", "--leg-mass-scale");
  return m;
}

std::vector<double> parse_numbers(const std::string& text, const std::string& where) {
  return io::detail::parse_finite_numbers(text, where, "number");
}

// A file of one gait (just its parameters), or with --line K the K-th line of a file such as a
// Sferes archive, whose last `count` numbers are the parameters.
std::vector<double> read_params_file(const std::string& path, long line, std::size_t count) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read the parameter file '" + path + "'");
  if (line <= 0) {
    std::stringstream all;
    all << in.rdbuf();
    return parse_numbers(all.str(), path);
  }
  std::string text;
  for (long k = 1; k <= line; ++k) {
    if (!std::getline(in, text)) throw InputError(path + " has fewer than " + std::to_string(line) + " lines");
  }
  const std::string where = path + ":" + std::to_string(line);
  std::vector<double> values = parse_numbers(text, where);
  if (values.size() < count)
    throw InputError(where + " has " + std::to_string(values.size()) + " numbers, fewer than the " +
                     std::to_string(count) + " parameters of the controller");
  return {values.end() - static_cast<long>(count), values.end()};
}

std::string join(const Vector& v) {
  std::ostringstream o;
  for (Eigen::Index i = 0; i < v.size(); ++i) o << (i ? " " : "") << v[i];
  return o.str();
}

void run(const HexapodRunArgs& a) {
  if (a.params_text.empty() == a.params_file.empty())
    throw InputError("give the gait with exactly one of --params or --params-file");
  if (a.line != 0 && a.params_file.empty()) throw InputError("--line needs --params-file");
  const tasks::hexapod::ModelOptions model = episode_model(a);
  const tasks::hexapod::Scenario scenario = tasks::hexapod::Scenario::parse(a.env, a.damage, a.ctrl, model);
  const std::vector<double> values = a.params_file.empty()
                                         ? parse_numbers(a.params_text, "--params")
                                         : read_params_file(a.params_file, a.line, scenario.parameter_count());
  const Vector params = Eigen::Map<const Vector>(values.data(), static_cast<Eigen::Index>(values.size()));
  tasks::hexapod::EpisodeOptions options;
  options.duration = a.duration;
  options.record_trajectory = !a.trajectory.empty();
  const tasks::hexapod::EpisodeResult r = a.render.empty()
                                       ? tasks::hexapod::simulate(scenario, params, options)
                                       : tasks::hexapod::simulate_and_render(scenario, params, options, a.camera, a.render);
  std::printf("scenario: %s\n", scenario.name().c_str());
  std::printf("reality: %s\n", a.reality.c_str());
  std::printf("physics: %s\n", tasks::hexapod::describe_reality(model).c_str());
  std::printf("reward: %.6g\n", r.reward);
  std::printf("alive: %s\n", r.alive ? "true" : "false");
  std::printf("end: %s after %.3g s (distance %.6g m)\n", tasks::hexapod::to_string(r.end).c_str(), r.time, r.distance);
  std::printf("orientation: %s\n", join(r.orientation).c_str());
  std::printf("duty_cycle: %s\n", join(r.duty_cycle).c_str());
  if (r.trajectory) {
    tasks::hexapod::write_trajectory_csv(a.trajectory, *r.trajectory);
    std::printf("trajectory: %s (%zu rows)\n", a.trajectory.c_str(), r.trajectory->size());
  }
  if (!a.render.empty()) std::printf("render: %s\n", a.render.c_str());
}

}  // namespace

void add_hexapod_command(CLI::App& app) {
  auto* hex = app.add_subcommand(
      "hexapod", "The 6-legged robot (MuJoCo): run a gait and see what it does; the paper's adaptation experiments");
  hex->require_subcommand(1);
  auto args = std::make_shared<HexapodRunArgs>();
  auto* run_cmd = hex->add_subcommand(
      "run",
      "Simulate one episode of an open-loop gait and print its reward (distance walked along +x in a 1 m wide\n"
      "corridor), its two behavior descriptors (body orientation, duty cycle) and whether the robot survived.");
  run_cmd->add_option("--params", args->params_text,
                      "The gait: 36 or 54 numbers in [0, 1] (see --ctrl), separated by spaces, in quotes");
  run_cmd->add_option("--params-file", args->params_file, "Read the gait's numbers from this file instead");
  run_cmd->add_option("--line", args->line,
                      "With --params-file: take line K (1 = first) and use its last 36/54 numbers, e.g. to replay\n"
                      "gait K of a Sferes archive_*.dat map");
  run_cmd->add_option("--env", args->env, "Terrain: flat, easy_stairs, medium_stairs or hard_stairs")
      ->capture_default_str();
  run_cmd->add_option("--damage", args->damage,
                      "Damage: none, or comma-separated remove:LEG / shorten:LEG items, LEG 0..5 (0 rear-left,\n"
                      "1 middle-left, 2 front-left, 3 front-right, 4 middle-right, 5 rear-right), e.g. remove:1,shorten:3")
      ->capture_default_str();
  run_cmd->add_option("--ctrl", args->ctrl,
                      "Controller: 36 (Nature 2015 maps, knee 2 follows knee 1) or 54 (the paper's, knee 2 free)")
      ->capture_default_str();
  run_cmd->add_option("--duration", args->duration, "Seconds of walking")->capture_default_str();
  run_cmd->add_option("--trajectory", args->trajectory,
                      "Write the torso pose and foot contacts of every time step to this CSV file");
  run_cmd->add_option("--render", args->render, "Write an animated GIF of the episode (offscreen, no display needed)");
  run_cmd->add_option("--fps", args->camera.fps, "Frames per second of the GIF")->capture_default_str();
  run_cmd->add_option("--width", args->model.render_width, "GIF width in pixels")->capture_default_str();
  run_cmd->add_option("--height", args->model.render_height, "GIF height in pixels")->capture_default_str();
  run_cmd->add_option("--azimuth", args->camera.azimuth, "Camera azimuth in degrees (90: left side, 180: behind)")
      ->capture_default_str();
  run_cmd->add_option("--reality", args->reality,
                      "The physics: simulator (the one the maps are built in), default (a reality that differs\n"
                      "from it as a real robot would: dt 0.002, a stiffer servo, 15 % less torque and speed,\n"
                      "friction 0.7, a heavier torso and legs), random:SEED (every factor drawn around the\n"
                      "simulator, as a carefully built robot; SEED an unsigned integer) or a JSON file of factors\n"
                      "(dt, servo_kp, servo_force_limit, speed_limit, friction, torso_mass_scale, leg_mass_scale,\n"
                      "joint_offset: 1 or 18 values, leg_strength: 1 or 6; docs/hexapod-experiments.md). The\n"
                      "flags below override its factors")
      ->capture_default_str();
  run_cmd->add_option("--dt", args->dt,
                      "Physics time step in seconds (the simulator's 0.015 is DART's reference step; 0.002 for a\n"
                      "fidelity check)");
  run_cmd->add_option("--servo-kp", args->servo_kp, "Servo stiffness, N m / rad (simulator: 10)");
  run_cmd->add_option("--force-limit", args->force_limit, "Servo torque limit, N m (simulator: 5)");
  run_cmd->add_option("--speed-limit", args->speed_limit, "Servo speed limit, rad/s (simulator: 7)");
  run_cmd->add_option("--friction", args->friction, "Sliding friction of the feet (simulator: 1)");
  run_cmd->add_option("--torso-mass-scale", args->torso_mass_scale, "The torso's mass relative to the model's (1)");
  run_cmd->add_option("--leg-mass-scale", args->leg_mass_scale, "The legs' masses relative to the model's (1)");
  run_cmd->add_option("--solver", args->model.solver, "MuJoCo constraint solver: PGS, Newton or CG")
      ->capture_default_str();
  run_cmd->add_option("--solver-iterations", args->model.solver_iterations, "Constraint solver iterations per step")
      ->capture_default_str();
  run_cmd->callback([args] { run(*args); });
  add_hexapod_adapt_command(*hex);
  add_hexapod_reality_commands(*hex);
}

}  // namespace mlei::cli
