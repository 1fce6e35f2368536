#include "mlei/tasks/hexapod/reality_file.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "mlei/core/error.hpp"
#include "mlei/tasks/hexapod/reality_factors.hpp"

namespace mlei::tasks::hexapod {
namespace {

using nlohmann::json;

std::string known_keys() {
  std::string known;
  for (const RealityFactor& f : reality_factors()) known += (known.empty() ? "" : ", ") + std::string(f.name);
  return known;
}

// One factor's value: a number, or for a per-joint or per-leg factor also an array of one number
// per joint or leg. Ranges are checked afterwards, for every factor at once.
void read_factor(const RealityFactor& f, const json& value, ModelOptions& model, const std::string& where) {
  const std::span<double> target = f.values(model);
  const std::string key = where + ": \"" + f.name + "\"";
  const std::string what = "a number in " + allowed_range(f);
  if (value.is_number()) {
    for (double& v : target) v = value.get<double>();
    return;
  }
  if (target.size() == 1 || !value.is_array())
    throw InputError(key + " must be " + what + (target.size() == 1 ? "" : ", or an array of them") + ", got " +
                     value.dump());
  if (value.size() != target.size())
    throw InputError(key + " has " + std::to_string(value.size()) + " values: give one number for all, or " +
                     std::to_string(target.size()) +
                     (target.size() == static_cast<std::size_t>(kJoints)
                          ? " (one per joint, leg-major: hip, knee 1, knee 2 of legs 0..5)"
                          : " (one per leg, 0..5)"));
  for (std::size_t k = 0; k < target.size(); ++k) {
    if (!value[k].is_number())
      throw InputError(key + "[" + std::to_string(k) + "] must be " + what + ", got " + value[k].dump());
    target[k] = value[k].get<double>();
  }
}

}  // namespace

ModelOptions parse_reality_json(const std::string& text, const std::string& where) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(where + " is not valid JSON: " + e.what());
  }
  if (!doc.is_object())
    throw InputError(where + " must be a JSON object of factor: value (keys " + known_keys() + ")");
  ModelOptions model;
  for (const auto& [key, value] : doc.items()) {
    const auto& factors = reality_factors();
    const auto f = std::find_if(factors.begin(), factors.end(), [&](const RealityFactor& x) { return key == x.name; });
    if (f == factors.end()) throw InputError(where + ": unknown key \"" + key + "\" (known: " + known_keys() + ")");
    read_factor(*f, value, model, where);
  }
  check_factor_ranges(model, where);
  return model;
}

ModelOptions load_reality_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read the reality file '" + path.string() + "'");
  std::stringstream text;
  text << in.rdbuf();
  return parse_reality_json(text.str(), "reality file " + path.string());
}

std::string reality_json(const ModelOptions& model) {
  nlohmann::ordered_json doc = nlohmann::ordered_json::object();  // in the table's order
  for (const RealityFactor& f : reality_factors()) {
    const std::vector<double> v = factor_values(f, model);
    doc[f.name] = v.size() == 1 ? nlohmann::ordered_json(v[0]) : nlohmann::ordered_json(v);
  }
  return doc.dump();
}

}  // namespace mlei::tasks::hexapod
