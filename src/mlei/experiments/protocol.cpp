#include "mlei/experiments/protocol.hpp"

#include "mlei/core/error.hpp"

namespace mlei::experiments {

Protocol parse_protocol(const std::string& name) {
  if (name == "paper") return Protocol::kPaper;
  if (name == "mlei") return Protocol::kMlei;
  throw InputError("unknown protocol '" + name + "' (expected paper or mlei)");
}

std::string to_string(Protocol protocol) { return protocol == Protocol::kPaper ? "paper" : "mlei"; }

nlohmann::json bo_settings_json(const bo::Options& o) {
  return {{"kernel", gp::to_string(o.kernel)},
          {"noise_variance", o.noise_variance},
          {"prior_scale_std", o.prior_scaling.scale_std},
          {"prior_offset_std", o.prior_scaling.offset_std},
          {"fit_hyperparameters", o.fit_hyperparameters},
          {"share_hyperparameters", o.share_hyperparameters},
          {"fit_iterations", o.fit.iterations},
          {"fit_signal_variance", o.fit.fit_signal_variance},
          {"warm_start", o.fit.warm_start},
          {"restart_from_initial", o.fit.restart_from_initial},
          {"initial_length_scale", o.fit.initial_length_scale},
          {"initial_signal_std", o.fit.initial_signal_std},
          {"signal_scale", bo::to_string(o.signal_scale)},
          {"reward_unit", bo::to_string(o.reward_unit)},
          {"repeats", bo::to_string(o.repeats)},
          {"likelihood_weight", o.likelihood_weight},
          {"box_search", search::to_string(o.box_search.strategy)},
          {"random_candidates", o.box_search.random_candidates},
          {"local_candidates", o.box_search.local_candidates},
          {"local_scale", o.box_search.local_scale},
          {"ei_jitter", o.acquisition.ei_jitter}};
}

}  // namespace mlei::experiments
