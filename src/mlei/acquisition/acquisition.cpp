#include "mlei/acquisition/acquisition.hpp"

#include "mlei/acquisition/expected_improvement.hpp"
#include "mlei/core/enum_names.hpp"
#include "mlei/core/error.hpp"

namespace mlei::acquisition {

constexpr NameTable<AcquisitionKind, 2> kKinds{{{AcquisitionKind::kEi, "ei"}, {AcquisitionKind::kUcb, "ucb"}}};

AcquisitionKind parse_acquisition(const std::string& name) { return parse_name(kKinds, name, "acquisition"); }
std::string to_string(AcquisitionKind kind) { return name_of(kKinds, kind); }

double acquisition_value(const AcquisitionSpec& spec, double mean, double sigma, double best) {
  return spec.kind == AcquisitionKind::kUcb ? upper_confidence_bound(mean, sigma, spec.ucb_kappa)
                                           : log_expected_improvement(mean, sigma, best, spec.ei_jitter);
}

}  // namespace mlei::acquisition
