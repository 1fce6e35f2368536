#include "mlei/acquisition/acquisition.hpp"

#include "mlei/acquisition/expected_improvement.hpp"
#include "mlei/core/error.hpp"

namespace mlei::acquisition {

AcquisitionKind parse_acquisition(const std::string& name) {
  if (name == "ei") return AcquisitionKind::kEi;
  if (name == "ucb") return AcquisitionKind::kUcb;
  throw InputError("unknown acquisition '" + name + "' (expected ei or ucb)");
}

std::string to_string(AcquisitionKind kind) { return kind == AcquisitionKind::kEi ? "ei" : "ucb"; }

double acquisition_value(const AcquisitionSpec& spec, double mean, double sigma, double best) {
  return spec.kind == AcquisitionKind::kUcb ? upper_confidence_bound(mean, sigma, spec.ucb_kappa)
                                           : log_expected_improvement(mean, sigma, best, spec.ei_jitter);
}

}  // namespace mlei::acquisition
