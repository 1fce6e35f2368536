#pragma once
// The paper's emitter: each genome a mutation of an elite drawn uniformly (random genomes while
// the archive is empty). Stateless.
#include "mlei/qd/emitter.hpp"

namespace mlei::qd {

class MutationEmitter : public Emitter {
 public:
  MutationEmitter(VariationOptions variation, int genome_size);
  void ask(const GridArchive& archive, std::size_t n, Rng& rng, std::vector<Vector>& out) override;

 private:
  VariationOptions variation_;
  int genome_size_;
};

}  // namespace mlei::qd
