#pragma once
// Iso+line variation (Vassiliades & Mouret, "Discovering the elite hypervolume by leveraging
// interspecies correlation", GECCO 2018): the elites of a map are correlated, so a step along
// the line between two of them is more likely to land on another elite than an isotropic one.
// Stateless.
#include "mlei/qd/emitter.hpp"

namespace mlei::qd {

class IsoLineEmitter : public Emitter {
 public:
  IsoLineEmitter(double sigma_iso, double sigma_line, double x0, int genome_size);
  /// x + sigma_iso N(0, I) + sigma_line N(0, 1) (y - x) for elites x, y drawn uniformly and
  /// independently (they may be the same), clipped to [0, 1]; while the archive is empty, x = y =
  /// the point whose genes are all x0 (as pyribs). With sigma_line = 0 this is pyribs'
  /// GaussianEmitter, the MAP-Elites of its examples.
  void ask(const GridArchive& archive, std::size_t n, Rng& rng, std::vector<Vector>& out) override;

 private:
  double sigma_iso_, sigma_line_, x0_;
  int genome_size_;
};

}  // namespace mlei::qd
