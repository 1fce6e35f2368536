#pragma once
// What an inner optimiser maximises, for one prior p of a PriorChoice with log weight w_p:
//   EI:  w_p + log EI_p(x)   (MLEI when w_p is the prior's log-likelihood, plain EI when w_p = 0)
//   UCB: mu_p(x) + kappa sigma_p(x)   (single-prior selections only)
#include <string>

namespace mlei::search {

enum class AcquisitionKind { Ei, Ucb };

/// "ei" / "ucb"; throws InputError on anything else.
AcquisitionKind parse_acquisition(const std::string& name);
std::string to_string(AcquisitionKind kind);

struct AcquisitionSpec {
  AcquisitionKind kind = AcquisitionKind::Ei;
  /// EI's exploration jitter xi (the paper uses 0).
  double ei_jitter = 0.0;
  double ucb_kappa = 2.0;
};

/// The point an inner optimiser found.
struct SearchResult {
  int prior = -1;               ///< index of the prior (into the list of all priors)
  long candidate = -1;          ///< index in the candidate set, or -1 for a continuous search
  double score = 0;             ///< w_p + log EI (or the UCB value)
  double acquisition = 0;       ///< log EI (or UCB) without the weight
};

}  // namespace mlei::search
