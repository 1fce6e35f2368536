#pragma once
// Standard normal numbers for the emitters, by the ziggurat method of Boost.Random: about six
// times faster than Rng::normal() (which keeps the streams of mlei 0.4 and earlier, and whose
// every call makes a fresh std::normal_distribution). A 100-D CMA-ES or iso+line offspring needs
// 100 of them, the bulk of its cost. Private to qd: the public headers do not include Boost.
#include <boost/random/normal_distribution.hpp>

#include "mlei/core/random.hpp"

namespace mlei::qd {

/// Fills `out` with independent N(0, 1) numbers drawn from `rng`.
inline void fill_normal(Rng& rng, double* out, std::size_t n) {
  boost::random::normal_distribution<double> normal;
  for (std::size_t i = 0; i < n; ++i) out[i] = normal(rng.engine());
}

}  // namespace mlei::qd
