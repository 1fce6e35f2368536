#include "mlei/core/random.hpp"

namespace mlei {
namespace {
std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
}  // namespace

std::uint64_t derive_seed(std::uint64_t seed, std::span<const std::uint64_t> path) {
  std::uint64_t s = splitmix64(seed);
  for (std::uint64_t id : path) s = splitmix64(s ^ splitmix64(id + 0x632be59bd9b4e019ULL));
  return s;
}

Vector Rng::uniform(const Vector& lower, const Vector& upper) {
  Vector x(lower.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = uniform(lower[i], upper[i]);
  return x;
}

}  // namespace mlei
