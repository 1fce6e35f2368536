#include "mlei/acquisition/prior_selection.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "mlei/core/enum_names.hpp"
#include "mlei/core/error.hpp"

namespace mlei::acquisition {

constexpr NameTable<GroupPooling, 2> kPoolings{{{GroupPooling::kSum, "sum"}, {GroupPooling::kMean, "mean"}}};

GroupPooling parse_group_pooling(const std::string& name) { return parse_name(kPoolings, name, "group pooling"); }
std::string to_string(GroupPooling pooling) { return name_of(kPoolings, pooling); }

std::vector<double> pool_log_likelihoods(const std::vector<double>& log_likelihoods, const std::vector<int>& groups,
                                         GroupPooling pooling) {
  if (groups.empty()) return log_likelihoods;
  require(groups.size() == log_likelihoods.size(), "prior selection: one group per prior is needed");
  std::map<int, double> sums;
  std::map<int, int> counts;
  for (std::size_t p = 0; p < groups.size(); ++p) sums[groups[p]] += log_likelihoods[p], ++counts[groups[p]];
  std::vector<double> pooled(groups.size());
  for (std::size_t p = 0; p < groups.size(); ++p)
    pooled[p] = pooling == GroupPooling::kSum ? sums[groups[p]] : sums[groups[p]] / counts[groups[p]];
  return pooled;
}

}  // namespace mlei::acquisition
