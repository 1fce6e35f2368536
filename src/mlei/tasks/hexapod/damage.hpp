#pragma once
// Damages of the robot: any set of legs removed, any set of legs shortened. The robot model is
// generated for the damage (section IV-B-5 of the paper; hexapod.md "Damages").
#include <array>
#include <string>
#include <string_view>

namespace mlei::tasks::hexapod {

struct Damage {
  std::array<bool, 6> removed{};    ///< leg i has no joints and no bodies
  std::array<bool, 6> shortened{};  ///< leg i's tibia (and foot) is shortened to kShortenedTibiaFactor

  bool intact() const;
  bool operator==(const Damage&) const = default;
  auto operator<=>(const Damage&) const = default;
};

/// The paper gives no length for a shortened leg; ours is half the tibia.
inline constexpr double kShortenedTibiaFactor = 0.5;

/// Parses "remove:1,shorten:3" (comma-separated items KIND:LEG, KIND remove or shorten, LEG 0..5;
/// "", "none" or "intact" for no damage). A leg both removed and shortened is just removed.
/// Throws InputError naming the bad item.
Damage parse_damage(std::string_view spec);
/// The canonical spec ("none" or e.g. "remove:1,shorten:3"); parse_damage reads it back.
std::string to_string(const Damage& damage);

}  // namespace mlei::tasks::hexapod
