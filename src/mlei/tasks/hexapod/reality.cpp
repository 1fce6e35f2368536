#include "mlei/tasks/hexapod/reality.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "mlei/core/error.hpp"
#include "mlei/tasks/hexapod/controller.hpp"
#include "mlei/tasks/hexapod/reality_factors.hpp"
#include "mlei/tasks/hexapod/reality_file.hpp"

namespace mlei::tasks::hexapod {
namespace {

constexpr std::string_view kRandom = "random:";
constexpr std::size_t kMaxListed = 1000;  // realities in one list: a typo such as random:1..10000000 is refused

ModelOptions default_reality() {
  ModelOptions m;
  m.time_step = 0.002;
  m.servo_kp *= 2.0;
  m.servo_force_limit *= 0.85;
  m.speed_limit *= 0.85;
  m.friction = 0.7;
  m.torso_mass_scale = 1.10;
  m.leg_mass_scale = 1.05;
  return m;
}

std::string presets() {
  std::string known;
  for (const std::string& n : reality_names()) known += (known.empty() ? "" : ", ") + n;
  return known;
}

// The SEED of "random:SEED": decimal digits that fit in 64 bits, nothing else.
std::uint64_t parse_seed(std::string_view digits, std::string_view spec) {
  std::uint64_t seed = 0;
  const char* end = digits.data() + digits.size();
  const auto [ptr, ec] = std::from_chars(digits.data(), end, seed);
  if (digits.empty() || digits.front() == '-' || ec != std::errc() || ptr != end)
    throw InputError("reality '" + std::string(spec) +
                     "': SEED must be an unsigned integer (0 to 18446744073709551615), e.g. random:3");
  return seed;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

// random:A..B into its specs.
void expand_range(std::string_view item, std::size_t dots, std::vector<std::string>& out) {
  const std::uint64_t a = parse_seed(item.substr(kRandom.size(), dots - kRandom.size()), item);
  const std::uint64_t b = parse_seed(item.substr(dots + 2), item);
  if (b < a) throw InputError("reality range '" + std::string(item) + "': A must be <= B in random:A..B");
  if (b - a >= kMaxListed || out.size() + (b - a + 1) > kMaxListed)
    throw InputError("reality range '" + std::string(item) + "': at most " + std::to_string(kMaxListed) +
                     " realities in one list");
  for (std::uint64_t s = a;; ++s) {
    out.push_back(std::string(kRandom) + std::to_string(s));
    if (s == b) break;
  }
}

// "joint_offset rms 0.031 rad, max 0.049 (knee1_3)".
std::string offsets_summary(const ModelOptions& r) {
  double squares = 0;
  int worst = 0;
  for (int k = 0; k < kJoints; ++k) {
    squares += r.joint_offset[k] * r.joint_offset[k];
    if (std::abs(r.joint_offset[k]) > std::abs(r.joint_offset[worst])) worst = k;
  }
  std::ostringstream o;
  o << std::setprecision(2) << "joint_offset rms " << std::sqrt(squares / kJoints) << " rad, max "
    << r.joint_offset[worst] << " (" << joint_name(worst / kJointsPerLeg, worst % kJointsPerLeg) << ')';
  return o.str();
}

std::string strengths(const ModelOptions& r) {
  std::ostringstream o;
  o << std::setprecision(3) << "leg_strength";
  for (double s : r.leg_strength) o << ' ' << s;
  return o.str();
}

}  // namespace

ModelOptions reality_model(std::string_view spec) {
  if (spec == "simulator") return ModelOptions{};
  if (spec == "default") return default_reality();
  if (spec.starts_with(kRandom)) return random_reality(parse_seed(spec.substr(kRandom.size()), spec));
  const std::filesystem::path path{std::string(spec)};
  std::error_code ec;
  if (std::filesystem::exists(path, ec) || path.extension() == ".json") return load_reality_file(path);
  throw InputError("reality '" + std::string(spec) + "' is unknown: give a preset (" + presets() +
                   "), random:SEED or a JSON file of factors (there is no file of that name)");
}

std::vector<std::string> reality_names() { return {"simulator", "default"}; }

std::vector<std::string> expand_reality_list(std::string_view list) {
  std::vector<std::string> specs;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t comma = std::min(list.find(',', begin), list.size());
    const std::string_view item = trim(list.substr(begin, comma - begin));
    if (item.empty()) throw InputError("reality list '" + std::string(list) + "' has an empty item");
    const std::size_t dots = item.find("..");
    if (item.starts_with(kRandom) && dots != std::string_view::npos)
      expand_range(item, dots, specs);
    else if (specs.size() >= kMaxListed)
      throw InputError("reality list: at most " + std::to_string(kMaxListed) + " realities");
    else
      specs.emplace_back(item);
    if (comma == list.size()) return specs;
    begin = comma + 1;
  }
}

std::string describe_reality(const ModelOptions& r) {
  const ModelOptions sim;
  std::ostringstream out;
  auto add = [&](const std::string& text) { out << (out.tellp() > 0 ? ", " : "") << text; };
  auto differs = [&](const char* name, double value, double model) {
    if (value == model) return;
    std::ostringstream v;
    v << name << ' ' << value;
    add(v.str());
  };
  differs("dt", r.time_step, sim.time_step);
  differs("servo_kp", r.servo_kp, sim.servo_kp);
  differs("servo_force_limit", r.servo_force_limit, sim.servo_force_limit);
  differs("speed_limit", r.speed_limit, sim.speed_limit);
  differs("reference_gain", r.reference_gain, sim.reference_gain);
  differs("friction", r.friction, sim.friction);
  differs("torso_mass_scale", r.torso_mass_scale, sim.torso_mass_scale);
  differs("leg_mass_scale", r.leg_mass_scale, sim.leg_mass_scale);
  if (r.joint_offset != sim.joint_offset) add(offsets_summary(r));
  if (r.leg_strength != sim.leg_strength) add(strengths(r));
  differs("joint_damping", r.joint_damping, sim.joint_damping);
  if (r.solver != sim.solver) add("solver " + r.solver);
  differs("solver_iterations", r.solver_iterations, sim.solver_iterations);
  return out.tellp() > 0 ? out.str() : "the map simulator";
}

}  // namespace mlei::tasks::hexapod
