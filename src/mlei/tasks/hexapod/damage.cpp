#include "mlei/tasks/hexapod/damage.hpp"

#include "mlei/core/error.hpp"

namespace mlei::tasks::hexapod {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

void apply_item(std::string_view item, std::string_view spec, Damage& damage) {
  const auto bad = [&](const std::string& why) {
    return InputError("bad hexapod damage item '" + std::string(item) + "' in '" + std::string(spec) + "': " + why +
                      " (expected remove:LEG or shorten:LEG, LEG 0..5, comma-separated)");
  };
  const auto colon = item.find(':');
  if (colon == std::string_view::npos) throw bad("no ':'");
  const auto kind = trim(item.substr(0, colon));
  const auto leg_text = trim(item.substr(colon + 1));
  if (leg_text.size() != 1 || leg_text[0] < '0' || leg_text[0] > '5') throw bad("the leg must be 0..5");
  const int leg = leg_text[0] - '0';
  if (kind == "remove") {
    damage.removed[leg] = true;
  } else if (kind == "shorten") {
    damage.shortened[leg] = true;
  } else {
    throw bad("unknown kind '" + std::string(kind) + "'");
  }
}

}  // namespace

bool Damage::intact() const {
  for (int i = 0; i < 6; ++i)
    if (removed[i] || shortened[i]) return false;
  return true;
}

Damage parse_damage(std::string_view spec) {
  Damage damage;
  const auto whole = trim(spec);
  if (whole.empty() || whole == "none" || whole == "intact") return damage;
  std::string_view rest = whole;
  while (true) {
    const auto comma = rest.find(',');
    const auto item = trim(rest.substr(0, comma));
    if (item.empty()) throw InputError("empty item in hexapod damage '" + std::string(spec) + "'");
    apply_item(item, spec, damage);
    if (comma == std::string_view::npos) break;
    rest = rest.substr(comma + 1);
  }
  for (int i = 0; i < 6; ++i)
    if (damage.removed[i]) damage.shortened[i] = false;
  return damage;
}

std::string to_string(const Damage& damage) {
  std::string out;
  for (const auto& [kind, legs] : {std::pair{"remove", damage.removed}, std::pair{"shorten", damage.shortened}}) {
    for (int i = 0; i < 6; ++i) {
      if (!legs[i]) continue;
      if (!out.empty()) out += ',';
      out += std::string(kind) + ":" + std::to_string(i);
    }
  }
  return out.empty() ? "none" : out;
}

}  // namespace mlei::tasks::hexapod
