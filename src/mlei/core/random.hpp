#pragma once
// Seeded random streams. A stream is derived from a root seed and a path of integers (for
// instance variant and replicate), so results never depend on thread count or order.
#include <cstdint>
#include <initializer_list>
#include <random>
#include <span>
#include <string_view>

#include "mlei/core/types.hpp"

namespace mlei {

/// Mixes a seed with a path of stream identifiers (SplitMix64 finaliser at each step).
std::uint64_t derive_seed(std::uint64_t seed, std::span<const std::uint64_t> path);
inline std::uint64_t derive_seed(std::uint64_t seed, std::initializer_list<std::uint64_t> path) {
  return derive_seed(seed, std::span<const std::uint64_t>(path.begin(), path.size()));
}

/// A readable tag for a random stream, for derive_seed paths: the bytes of a short name, e.g.
/// stream_tag("maps") = 0x6d617073. Names of up to 8 characters give distinct tags.
constexpr std::uint64_t stream_tag(std::string_view name) {
  std::uint64_t tag = 0;
  for (char c : name) tag = (tag << 8) | static_cast<unsigned char>(c);
  return tag;
}

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  Rng(std::uint64_t seed, std::initializer_list<std::uint64_t> path) : engine_(derive_seed(seed, path)) {}

  /// Uniform in [0, 1).
  double uniform() { return std::uniform_real_distribution<double>(0.0, 1.0)(engine_); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  double normal() { return std::normal_distribution<double>(0.0, 1.0)(engine_); }
  /// Uniform integer in [0, n).
  std::size_t index(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(engine_); }
  /// Uniform point in the box [lower, upper].
  Vector uniform(const Vector& lower, const Vector& upper);

  std::mt19937_64& engine() { return engine_; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace mlei
