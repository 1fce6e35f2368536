#include "mlei/qd/mutation_emitter.hpp"

namespace mlei::qd {

MutationEmitter::MutationEmitter(VariationOptions variation, int genome_size)
    : variation_(std::move(variation)), genome_size_(genome_size) {}

void MutationEmitter::ask(const GridArchive& archive, std::size_t n, Rng& rng, std::vector<Vector>& out) {
  // The draws are those of mlei 0.4 and earlier, in the same order: a seed's maps stay the same.
  const std::vector<const Elite*> parents = archive.elites();
  out.resize(n);
  for (Vector& child : out) {
    if (parents.empty()) {
      child.resize(genome_size_);
      fill_random_genome(child, variation_, rng);
    } else {
      child = parents[rng.index(parents.size())]->genome;
      mutate_in_place(child, variation_, rng);
    }
  }
}

}  // namespace mlei::qd
