#include "mlei/search/prior_model.hpp"

namespace mlei::search {

std::vector<PriorModel> single_models(const std::vector<const gp::GaussianProcess*>& gps) {
  std::vector<PriorModel> models;
  for (const gp::GaussianProcess* g : gps) models.push_back({{g}, {0.0}});
  return models;
}

}  // namespace mlei::search
