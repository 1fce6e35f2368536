#pragma once
// Small archives with awkward doubles (negative zero, subnormals, 0.1) for the round-trip tests.
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "mlei/qd/grid_archive.hpp"

namespace mlei::io::testing {

inline qd::GridArchive sample_archive(int dims, int bins, int genome, qd::Binning binning, unsigned seed,
                                      int insertions = 40) {
  qd::CellLayout shape = qd::CellLayout::uniform(dims, bins, binning);
  shape.lower[0] = -1.5;  // a range other than [0, 1] must survive too
  shape.upper[0] = 2.25;
  qd::GridArchive archive(shape, genome);
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < insertions; ++i) {
    Vector d(dims), g(genome);
    for (int k = 0; k < dims; ++k) d[k] = shape.lower[k] + u(gen) * (shape.upper[k] - shape.lower[k]);
    for (int k = 0; k < genome; ++k) g[k] = u(gen);
    double reward = std::log(u(gen)) * 3.7;
    if (i == 0) g[0] = -0.0, reward = 0.1;
    if (i == 1) g[0] = std::numeric_limits<double>::denorm_min(), reward = -1e300;
    archive.insert(d, reward, g);
  }
  return archive;
}

inline bool bit_identical(const qd::GridArchive& a, const qd::GridArchive& b) {
  if (!(a == b)) return false;
  auto ea = a.elites(), eb = b.elites();
  for (std::size_t i = 0; i < ea.size(); ++i) {
    if (ea[i]->cell != eb[i]->cell || std::signbit(ea[i]->reward) != std::signbit(eb[i]->reward)) return false;
    for (Eigen::Index k = 0; k < ea[i]->genome.size(); ++k)
      if (std::signbit(ea[i]->genome[k]) != std::signbit(eb[i]->genome[k])) return false;
  }
  return true;
}

}  // namespace mlei::io::testing
