#pragma once
// Iso+line variation (Vassiliades & Mouret, "Discovering the elite hypervolume by leveraging
// interspecies correlation", GECCO 2018): the elites of a map are correlated, so a step along
// the line between two of them is more likely to land on another elite than an isotropic one.
// Stateless.
#include "mlei/qd/emitter.hpp"

namespace mlei::qd {

class IsoLineEmitter : public Emitter {
 public:
  IsoLineEmitter(double sigma_iso, double sigma_line, int genome_size);
  /// x + sigma_iso N(0, I) + sigma_line N(0, 1) (y - x) for elites x, y drawn uniformly and
  /// independently (they may be the same), clipped to [0, 1]; uniform genomes while the archive
  /// is empty.
  std::vector<Vector> ask(const GridArchive& archive, std::size_t n, Rng& rng) override;

 private:
  double sigma_iso_, sigma_line_;
  int genome_size_;
};

}  // namespace mlei::qd
