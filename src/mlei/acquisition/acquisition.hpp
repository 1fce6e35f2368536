#pragma once
// What an inner optimiser maximises, for one prior p of a PriorChoice with log weight w_p:
//   EI:  w_p + log EI_p(x)   (MLEI when w_p is the prior's log-likelihood, plain EI when w_p = 0)
//   UCB: mu_p(x) + kappa sigma_p(x)   (single-prior selections only)
#include <string>

namespace mlei::acquisition {

enum class AcquisitionKind { kEi, kUcb };

/// "ei" / "ucb"; throws InputError on anything else.
AcquisitionKind parse_acquisition(const std::string& name);
std::string to_string(AcquisitionKind kind);

struct AcquisitionSpec {
  AcquisitionKind kind = AcquisitionKind::kEi;
  /// EI's exploration jitter xi (the paper uses 0).
  double ei_jitter = 0.0;
  double ucb_kappa = 2.0;
};

/// The acquisition of a Gaussian prediction N(mean, sigma^2) when the best observation is `best`:
/// log EI, or the UCB value (without any prior weight).
double acquisition_value(const AcquisitionSpec& spec, double mean, double sigma, double best);

}  // namespace mlei::acquisition
