#include "mlei/search/acquisition_spec.hpp"

#include "mlei/core/error.hpp"

namespace mlei::search {

AcquisitionKind parse_acquisition(const std::string& name) {
  if (name == "ei") return AcquisitionKind::Ei;
  if (name == "ucb") return AcquisitionKind::Ucb;
  throw InputError("unknown acquisition '" + name + "' (expected ei or ucb)");
}

std::string to_string(AcquisitionKind kind) { return kind == AcquisitionKind::Ei ? "ei" : "ucb"; }

}  // namespace mlei::search
