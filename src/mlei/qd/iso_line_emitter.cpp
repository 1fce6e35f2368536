#include "mlei/qd/iso_line_emitter.hpp"

#include "mlei/qd/normal_draws.hpp"

namespace mlei::qd {

IsoLineEmitter::IsoLineEmitter(double sigma_iso, double sigma_line, double x0, int genome_size)
    : sigma_iso_(sigma_iso), sigma_line_(sigma_line), x0_(x0), genome_size_(genome_size) {}

std::vector<Vector> IsoLineEmitter::ask(const GridArchive& archive, std::size_t n, Rng& rng) {
  const std::vector<const Elite*> elites = archive.elites();
  const Vector start = Vector::Constant(genome_size_, x0_);
  std::vector<Vector> out;
  out.reserve(n);
  Vector noise(genome_size_ + 1);
  for (std::size_t i = 0; i < n; ++i) {
    const Vector& x = elites.empty() ? start : elites[rng.index(elites.size())]->genome;
    const Vector& y = elites.empty() ? start : elites[rng.index(elites.size())]->genome;
    fill_normal(rng, noise.data(), noise.size());
    const Vector child = x + sigma_iso_ * noise.head(genome_size_) + (sigma_line_ * noise[genome_size_]) * (y - x);
    out.push_back(child.cwiseMax(0.0).cwiseMin(1.0));
  }
  return out;
}

}  // namespace mlei::qd
