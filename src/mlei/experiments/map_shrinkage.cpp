#include "mlei/experiments/map_shrinkage.hpp"

#include <cmath>
#include <string>

#include "mlei/core/error.hpp"

namespace mlei::experiments {

std::vector<qd::GridArchive> shrink_to_cell_mean(const std::vector<const qd::GridArchive*>& archives, double beta) {
  require(std::isfinite(beta) && beta >= 0 && beta <= 1,
          "shrinkage toward the cell mean: beta must be in [0, 1], got " + std::to_string(beta));
  require(!archives.empty(), "shrinkage toward the cell mean: no archive given");
  for (const qd::GridArchive* a : archives)
    require(a->shape() == archives.front()->shape(),
            "shrinkage toward the cell mean: the archives' grids differ (bins, range or binning)");
  std::vector<qd::GridArchive> out;
  for (const qd::GridArchive* a : archives) {
    qd::GridArchive shrunk(a->shape(), a->genome_size());
    for (const qd::Elite* e : a->elites()) {
      double sum = 0;
      int n = 0;
      for (const qd::GridArchive* b : archives)
        if (const qd::Elite* f = b->at(e->cell)) sum += f->reward, ++n;
      const double mean = sum / n;
      shrunk.insert(e->descriptor, mean + beta * (e->reward - mean), e->genome);
      require(shrunk.at(e->cell) != nullptr,
              "shrinkage toward the cell mean: an elite's descriptor lies outside its cell");
    }
    out.push_back(std::move(shrunk));
  }
  return out;
}

}  // namespace mlei::experiments
