#pragma once
// What an inner optimiser (candidate_search.hpp, box_search.hpp) found.

namespace mlei::search {

struct SearchResult {
  int prior = -1;          ///< index of the prior (into the list of all priors)
  long candidate = -1;     ///< index in the candidate set, or -1 for a continuous search
  double score = 0;        ///< w_p + log EI (or the UCB value)
  double acquisition = 0;  ///< log EI (or UCB) without the weight
};

}  // namespace mlei::search
