#include "mlei/qd/iso_line_emitter.hpp"

namespace mlei::qd {

IsoLineEmitter::IsoLineEmitter(double sigma_iso, double sigma_line, int genome_size)
    : sigma_iso_(sigma_iso), sigma_line_(sigma_line), genome_size_(genome_size) {}

std::vector<Vector> IsoLineEmitter::ask(const GridArchive& archive, std::size_t n, Rng& rng) {
  const std::vector<const Elite*> elites = archive.elites();
  std::vector<Vector> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    Vector child(genome_size_);
    if (elites.empty()) {
      for (int g = 0; g < genome_size_; ++g) child[g] = rng.uniform();
    } else {
      const Vector& x = elites[rng.index(elites.size())]->genome;
      const Vector& y = elites[rng.index(elites.size())]->genome;
      for (int g = 0; g < genome_size_; ++g) child[g] = x[g] + sigma_iso_ * rng.normal();
      child += (sigma_line_ * rng.normal()) * (y - x);
      child = child.cwiseMax(0.0).cwiseMin(1.0);
    }
    out.push_back(std::move(child));
  }
  return out;
}

}  // namespace mlei::qd
