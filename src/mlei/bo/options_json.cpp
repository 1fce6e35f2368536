#include "mlei/bo/options_json.hpp"

#include <functional>
#include <type_traits>

#include "mlei/core/error.hpp"

namespace mlei::bo {
namespace {

using nlohmann::json;

struct Field {
  const char* key;
  std::function<json(const Options&)> get;
  std::function<void(Options&, const json&)> set;
};

// A field of a JSON type T, read and written as is.
template <class T, class Member>
Field plain(const char* key, Member member) {
  return {key, [member](const Options& o) { return json(member(const_cast<Options&>(o))); },
          [member](Options& o, const json& v) {
            // nlohmann converts 2.5 to the int 2 and -1 to a huge unsigned: refuse both as wrong types.
            if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
              if (!v.is_number_integer() || (std::is_unsigned_v<T> && !v.is_number_unsigned()))
                throw json::type_error::create(302, "not an integer", &v);
            }
            if constexpr (std::is_same_v<T, std::vector<int>>) {
              if (!v.is_array()) throw json::type_error::create(302, "not an array", &v);
              for (const json& e : v)
                if (!e.is_number_integer()) throw json::type_error::create(302, "not an integer", &e);
            }
            member(o) = v.get<T>();
          }};
}

// An enum field, written with to_string and read with its parser.
template <class Member, class Parse>
Field named(const char* key, Member member, Parse parse) {
  return {key, [member](const Options& o) { return json(to_string(member(const_cast<Options&>(o)))); },
          [member, parse](Options& o, const json& v) { member(o) = parse(v.get<std::string>()); }};
}

const std::vector<Field>& fields() {
  static const std::vector<Field> table = {
      plain<int>("initial_samples", [](Options& o) -> int& { return o.initial_samples; }),
      named("selection", [](Options& o) -> auto& { return o.selection; },
            [](const std::string& s) { return acquisition::parse_prior_selection(s); }),
      plain<double>("likelihood_weight", [](Options& o) -> double& { return o.likelihood_weight; }),
      plain<std::vector<int>>("likelihood_groups", [](Options& o) -> std::vector<int>& { return o.likelihood_groups; }),
      plain<int>("fixed_prior", [](Options& o) -> int& { return o.fixed_prior; }),
      named("acquisition", [](Options& o) -> auto& { return o.acquisition.kind; },
            [](const std::string& s) { return acquisition::parse_acquisition(s); }),
      plain<double>("ei_jitter", [](Options& o) -> double& { return o.acquisition.ei_jitter; }),
      plain<double>("ucb_kappa", [](Options& o) -> double& { return o.acquisition.ucb_kappa; }),
      named("kernel", [](Options& o) -> auto& { return o.kernel; },
            [](const std::string& s) { return gp::parse_kernel_type(s); }),
      named("reward_unit", [](Options& o) -> auto& { return o.reward_unit; },
            [](const std::string& s) { return parse_reward_unit(s); }),
      plain<double>("noise_variance", [](Options& o) -> double& { return o.noise_variance; }),
      plain<double>("prior_scale_std", [](Options& o) -> double& { return o.prior_scaling.scale_std; }),
      plain<double>("prior_offset_std", [](Options& o) -> double& { return o.prior_scaling.offset_std; }),
      plain<bool>("fit_hyperparameters", [](Options& o) -> bool& { return o.fit_hyperparameters; }),
      plain<bool>("share_hyperparameters", [](Options& o) -> bool& { return o.share_hyperparameters; }),
      plain<int>("fit_iterations", [](Options& o) -> int& { return o.fit.iterations; }),
      plain<bool>("fit_signal_variance", [](Options& o) -> bool& { return o.fit.fit_signal_variance; }),
      plain<bool>("fit_noise", [](Options& o) -> bool& { return o.fit.fit_noise; }),
      plain<bool>("warm_start", [](Options& o) -> bool& { return o.fit.warm_start; }),
      plain<bool>("restart_from_initial", [](Options& o) -> bool& { return o.fit.restart_from_initial; }),
      plain<double>("initial_length_scale", [](Options& o) -> double& { return o.fit.initial_length_scale; }),
      plain<double>("initial_signal_std", [](Options& o) -> double& { return o.fit.initial_signal_std; }),
      named("signal_scale", [](Options& o) -> auto& { return o.signal_scale; },
            [](const std::string& s) { return parse_signal_scale(s); }),
      named("box_search", [](Options& o) -> auto& { return o.box_search.strategy; },
            [](const std::string& s) { return search::parse_box_strategy(s); }),
      plain<int>("global_evaluations", [](Options& o) -> int& { return o.box_search.global_evaluations; }),
      plain<int>("local_restarts", [](Options& o) -> int& { return o.box_search.local_restarts; }),
      plain<int>("local_evaluations", [](Options& o) -> int& { return o.box_search.local_evaluations; }),
      plain<int>("random_candidates", [](Options& o) -> int& { return o.box_search.random_candidates; }),
      plain<int>("local_candidates", [](Options& o) -> int& { return o.box_search.local_candidates; }),
      plain<double>("local_scale", [](Options& o) -> double& { return o.box_search.local_scale; }),
      named("repeats", [](Options& o) -> auto& { return o.repeats; },
            [](const std::string& s) { return parse_repeat_rule(s); }),
      plain<int>("threads", [](Options& o) -> int& { return o.threads; }),
      plain<std::uint64_t>("seed", [](Options& o) -> std::uint64_t& { return o.seed; }),
  };
  return table;
}

}  // namespace

std::vector<std::string> option_keys() {
  std::vector<std::string> keys;
  for (const Field& f : fields()) keys.emplace_back(f.key);
  return keys;
}

json options_to_json(const Options& options) {
  json out = json::object();
  for (const Field& f : fields()) out[f.key] = f.get(options);
  return out;
}

Options options_from_json(const json& config, Options base) {
  require(config.is_object(), "BO options: the configuration must be a JSON object of option: value");
  for (auto it = config.begin(); it != config.end(); ++it) {
    const Field* field = nullptr;
    for (const Field& f : fields())
      if (it.key() == f.key) field = &f;
    if (!field) {
      std::string known;
      for (const std::string& k : option_keys()) known += (known.empty() ? "" : ", ") + k;
      throw InputError("BO options: unknown option '" + it.key() + "' (known: " + known + ")");
    }
    try {
      field->set(base, it.value());
    } catch (const json::exception&) {
      throw InputError("BO options: '" + it.key() + "' has the wrong type (" + it.value().dump() + "; it is " +
                       field->get(Options{}).type_name() + ", e.g. " + field->get(Options{}).dump() + ")");
    } catch (const InputError& e) {
      throw InputError("BO options: '" + it.key() + "': " + e.what());
    }
  }
  return base;
}

}  // namespace mlei::bo
