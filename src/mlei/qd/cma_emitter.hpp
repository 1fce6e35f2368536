#pragma once
// CMA-ME and CMA-MAE emitters: a CMA-ES whose offspring are ranked by what they did to the archive.
//
// CMA-ME (Fontaine et al. 2020; pyribs' "2imp" ranker, "filter" selection, "no_improvement"
// restart): offspring are ranked new cells first, then improvements, then rejections, each group
// by its improvement value; the parents are the offspring that entered the archive; with none,
// the CMA-ES restarts from a random elite.
//
// CMA-MAE (Fontaine & Nikolaidis 2023; pyribs' "imp" ranker, "mu" selection, "basic" restart):
// offspring are ranked by their improvement over the cells' thresholds, which rise by the
// archive learning rate (MapElitesOptions::archive_learning_rate); the best half are the parents.
//
// Both also restart when the CMA-ES has converged (CmaEs::converged) or when every offspring had
// the same value (a flat landscape gives the ES no direction).
#include "mlei/qd/cma_es.hpp"
#include "mlei/qd/emitter.hpp"

namespace mlei::qd {

class CmaEmitter : public Emitter {
 public:
  CmaEmitter(const EmitterOptions& options, int genome_size);
  void ask(const GridArchive& archive, std::size_t n, Rng& rng, std::vector<Vector>& out) override;
  void tell(const std::vector<Vector>& genomes, const std::vector<Outcome>& outcomes, const GridArchive& archive,
            Rng& rng) override;
  /// The CMA-ES state and the number of restarts.
  std::vector<double> state() const override;
  void restore(const std::vector<double>& state) override;

  const CmaEs& es() const { return es_; }
  std::uint64_t restarts() const { return restarts_; }
  /// The order in which `outcomes` rank (best first) and how many of them are parents.
  std::vector<std::size_t> ranking(const std::vector<Outcome>& outcomes, std::size_t& parents) const;

 private:
  EmitterKind kind_;
  double sigma0_;
  CmaEs es_;
  std::uint64_t restarts_ = 0;
};

}  // namespace mlei::qd
