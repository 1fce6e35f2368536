#include "mlei/qd/cma_emitter.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "mlei/core/error.hpp"

namespace mlei::qd {

CmaEmitter::CmaEmitter(const EmitterOptions& options, int genome_size)
    : kind_(options.kind), sigma0_(options.sigma0), es_(genome_size, options.sigma0, Vector::Constant(genome_size, options.x0), options.separable) {
  require(uses_cma(kind_), "CmaEmitter: not a CMA emitter kind");
}

void CmaEmitter::ask(const GridArchive&, std::size_t n, Rng& rng, std::vector<Vector>& out) {
  const Matrix x = es_.ask(n, rng);
  out.resize(n);
  for (std::size_t k = 0; k < n; ++k) out[k] = x.col(static_cast<Eigen::Index>(k));
}

std::vector<std::size_t> CmaEmitter::ranking(const std::vector<Outcome>& outcomes, std::size_t& parents) const {
  std::vector<std::size_t> order(outcomes.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  auto viable = [&](std::size_t i) { return outcomes[i].status != Outcome::Status::kNotViable; };
  if (kind_ == EmitterKind::kCmaMe) {
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      if (outcomes[a].status != outcomes[b].status) return outcomes[a].status > outcomes[b].status;
      return outcomes[a].value > outcomes[b].value;
    });
    parents = static_cast<std::size_t>(std::count_if(outcomes.begin(), outcomes.end(), [](const Outcome& o) {
      return o.status == Outcome::Status::kNew || o.status == Outcome::Status::kImproved;
    }));
  } else {
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      if (viable(a) != viable(b)) return viable(a);
      return outcomes[a].value > outcomes[b].value;
    });
    const auto alive = static_cast<std::size_t>(std::count_if(order.begin(), order.end(), viable));
    parents = std::min(outcomes.size() / 2, alive);
    if (parents == 0 && alive > 0) parents = 1;  // a batch of 1
  }
  return order;
}

void CmaEmitter::tell(const std::vector<Vector>& genomes, const std::vector<Outcome>& outcomes,
                      const GridArchive& archive, Rng& rng) {
  require(genomes.size() == outcomes.size(), "CmaEmitter::tell: one outcome per genome");
  if (genomes.empty()) return;
  std::size_t parents = 0;
  const std::vector<std::size_t> order = ranking(outcomes, parents);
  Matrix chosen(es_.dims(), static_cast<Eigen::Index>(parents));
  for (std::size_t k = 0; k < parents; ++k) chosen.col(static_cast<Eigen::Index>(k)) = genomes[order[k]];
  es_.tell(chosen, genomes.size());

  bool flat = true;
  for (const Outcome& o : outcomes) flat = flat && std::abs(o.value - outcomes.front().value) < 1e-12;
  const bool stuck = parents == 0;  // CMA-ME: nothing entered the archive; CMA-MAE: nothing was viable
  if (!(stuck || (outcomes.size() > 1 && flat) || es_.converged())) return;
  const std::vector<const Elite*> elites = archive.elites();
  Vector start = elites.empty() ? Vector(es_.mean()) : Vector(elites[rng.index(elites.size())]->genome);
  es_.reset(std::move(start), sigma0_);
  ++restarts_;
}

std::vector<double> CmaEmitter::state() const {
  std::vector<double> s = es_.state();
  s.push_back(static_cast<double>(restarts_));
  return s;
}

void CmaEmitter::restore(const std::vector<double>& state) {
  if (state.empty()) throw InputError("CMA emitter: the checkpoint holds no state for it");
  es_.restore(std::vector<double>(state.begin(), state.end() - 1));
  restarts_ = static_cast<std::uint64_t>(state.back());
}

}  // namespace mlei::qd
