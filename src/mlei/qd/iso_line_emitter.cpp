#include "mlei/qd/iso_line_emitter.hpp"

#include <algorithm>

#include "mlei/qd/normal_draws.hpp"

namespace mlei::qd {

IsoLineEmitter::IsoLineEmitter(double sigma_iso, double sigma_line, double x0, int genome_size)
    : sigma_iso_(sigma_iso), sigma_line_(sigma_line), x0_(x0), genome_size_(genome_size) {}

void IsoLineEmitter::ask(const GridArchive& archive, std::size_t n, Rng& rng, std::vector<Vector>& out) {
  const std::vector<const Elite*> elites = archive.elites();
  const Vector start = Vector::Constant(genome_size_, x0_);
  out.resize(n);
  Vector noise(genome_size_ + 1);
  for (Vector& child : out) {
    child.resize(genome_size_);
    const Vector& x = elites.empty() ? start : elites[rng.index(elites.size())]->genome;
    const Vector& y = elites.empty() ? start : elites[rng.index(elites.size())]->genome;
    fill_normal(rng, noise.data(), noise.size());
    const double line = sigma_line_ * noise[genome_size_];
    for (int g = 0; g < genome_size_; ++g)
      child[g] = std::clamp(x[g] + sigma_iso_ * noise[g] + line * (y[g] - x[g]), 0.0, 1.0);
  }
}

}  // namespace mlei::qd
