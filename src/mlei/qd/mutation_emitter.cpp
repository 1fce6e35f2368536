#include "mlei/qd/mutation_emitter.hpp"

namespace mlei::qd {

MutationEmitter::MutationEmitter(VariationOptions variation, int genome_size)
    : variation_(std::move(variation)), genome_size_(genome_size) {}

std::vector<Vector> MutationEmitter::ask(const GridArchive& archive, std::size_t n, Rng& rng) {
  // The draws are those of mlei 0.4 and earlier, in the same order: a seed's maps stay the same.
  const std::vector<const Elite*> parents = archive.elites();
  std::vector<Vector> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (parents.empty())
      out.push_back(random_genome(genome_size_, variation_, rng));
    else
      out.push_back(mutate(parents[rng.index(parents.size())]->genome, variation_, rng));
  }
  return out;
}

}  // namespace mlei::qd
