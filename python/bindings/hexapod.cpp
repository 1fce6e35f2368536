// mlei._mlei.hexapod: episodes of the simulated 18-DOF hexapod. Every call releases the GIL, so a
// thread pool (concurrent.futures) runs episodes in parallel; simulate_batch runs them on the
// library's own threads and stops at Ctrl-C between groups of episodes.
#include <pybind11/stl.h>

#include <map>
#include <mutex>

#include "bindings.hpp"
#include "convert.hpp"
#include "mlei/core/error.hpp"
#include "mlei/core/parallel.hpp"
#include "mlei/tasks/hexapod/episode.hpp"
#include "mlei/tasks/hexapod/reality.hpp"
#include "mlei/tasks/hexapod/reality_file.hpp"
#include "mlei/tasks/hexapod/scenario.hpp"

namespace mlei::python {
namespace {

namespace hx = tasks::hexapod;

struct EpisodeRequest {
  std::string env, damage, ctrl, reality;
  double duration;
};

constexpr std::size_t kCachedScenarios = 64;

/// Scenarios are compiled once per (terrain, damage, controller, reality) and shared: a world is
/// read-only once built, and simulate() is thread-safe on it. The key holds the reality's resolved
/// factors, not its spec: a reality file edited between two calls, or the same relative path
/// from another working directory, is another reality.
hx::Scenario scenario_for(const EpisodeRequest& r) {
  static std::mutex mutex;
  static std::map<std::string, hx::Scenario> cache;
  const hx::ModelOptions model = hx::reality_model(r.reality);
  const std::string key = r.env + "|" + r.damage + "|" + r.ctrl + "|" + hx::reality_json(model);
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(key);
  if (it == cache.end()) {
    // A study over random:1..1000 would otherwise keep a thousand compiled worlds; the episodes
    // running hold their own copies (shared), so forgetting them all is safe.
    if (cache.size() >= kCachedScenarios) cache.clear();
    it = cache.emplace(key, hx::Scenario::parse(r.env, r.damage, r.ctrl, model)).first;
  }
  return it->second;
}

hx::EpisodeOptions episode_options(const EpisodeRequest& r, bool trajectory) {
  hx::EpisodeOptions o;
  o.duration = r.duration;
  o.record_trajectory = trajectory;
  o.validate();
  return o;
}

py::dict trajectory_columns(const hx::Trajectory& t) {
  using namespace py::literals;
  const std::size_t n = t.size();
  return py::dict("t"_a = column<double>(n, [&](std::size_t i) { return t[i].t; }),
                  "x"_a = column<double>(n, [&](std::size_t i) { return t[i].x; }),
                  "y"_a = column<double>(n, [&](std::size_t i) { return t[i].y; }),
                  "z"_a = column<double>(n, [&](std::size_t i) { return t[i].z; }),
                  "roll"_a = column<double>(n, [&](std::size_t i) { return t[i].roll; }),
                  "pitch"_a = column<double>(n, [&](std::size_t i) { return t[i].pitch; }),
                  "yaw"_a = column<double>(n, [&](std::size_t i) { return t[i].yaw; }),
                  "contact"_a = table<bool>(n, 6, [&](std::size_t i, std::size_t k) { return t[i].contact[k]; }));
}

py::dict result_dict(const hx::EpisodeResult& r) {
  using namespace py::literals;
  py::dict out("reward"_a = r.reward, "orientation"_a = to_numpy(r.orientation),
               "duty_cycle"_a = to_numpy(r.duty_cycle), "alive"_a = r.alive, "end"_a = hx::to_string(r.end),
               "time"_a = r.time, "distance"_a = r.distance);
  if (r.trajectory) out["trajectory"] = trajectory_columns(*r.trajectory);
  return out;
}

py::dict simulate_one(const py::handle& params, const std::string& env, const std::string& damage,
                      const std::string& ctrl, double duration, const std::string& reality, bool trajectory) {
  const EpisodeRequest request{env, damage, ctrl, reality, duration};
  const Vector p = to_vector(params, "params");
  hx::EpisodeResult r;
  {
    py::gil_scoped_release nogil;
    r = hx::simulate(scenario_for(request), p, episode_options(request, trajectory));
  }
  return result_dict(r);
}

py::dict simulate_batch(const py::handle& params, const std::string& env, const std::string& damage,
                        const std::string& ctrl, double duration, const std::string& reality, int threads) {
  const EpisodeRequest request{env, damage, ctrl, reality, duration};
  const Matrix P = to_points(params, "params");
  const auto n = static_cast<std::size_t>(P.cols());
  std::vector<hx::EpisodeResult> results(n);
  {
    py::gil_scoped_release nogil;
    const hx::Scenario scenario = scenario_for(request);
    const hx::EpisodeOptions options = episode_options(request, false);
    // Groups of a few episodes per thread, with a look for Ctrl-C between them.
    const std::size_t group = 4 * static_cast<std::size_t>(resolve_threads(threads));
    for (std::size_t begin = 0; begin < n; begin += group) {
      const std::size_t count = std::min(group, n - begin);
      parallel_for(count, threads, [&](std::size_t i) {
        results[begin + i] = hx::simulate(scenario, P.col(static_cast<Eigen::Index>(begin + i)), options);
      });
      check_signals();
    }
  }
  const auto at = [](const Vector& v, std::size_t k) { return v[static_cast<Eigen::Index>(k)]; };  // 6-D, always
  py::list end;
  for (const hx::EpisodeResult& r : results) end.append(hx::to_string(r.end));
  using namespace py::literals;
  return py::dict(
      "reward"_a = column<double>(n, [&](std::size_t i) { return results[i].reward; }),
      "orientation"_a =
          table<double>(n, 6, [&](std::size_t i, std::size_t k) { return at(results[i].orientation, k); }),
      "duty_cycle"_a = table<double>(n, 6, [&](std::size_t i, std::size_t k) { return at(results[i].duty_cycle, k); }),
      "alive"_a = column<bool>(n, [&](std::size_t i) { return results[i].alive; }), "end"_a = end,
      "time"_a = column<double>(n, [&](std::size_t i) { return results[i].time; }),
      "distance"_a = column<double>(n, [&](std::size_t i) { return results[i].distance; }));
}

}  // namespace

void bind_hexapod(py::module_& parent) {
  py::module_ m = parent.def_submodule("hexapod", "The simulated 18-DOF hexapod (MuJoCo).");
  const double duration = hx::EpisodeOptions{}.duration;
  m.def("simulate", &simulate_one, py::arg("params"), py::arg("env") = "flat", py::arg("damage") = "none",
        py::arg("ctrl") = "54", py::arg("duration") = duration, py::arg("reality") = "simulator",
        py::arg("trajectory") = false);
  m.def("simulate_batch", &simulate_batch, py::arg("params"), py::arg("env") = "flat", py::arg("damage") = "none",
        py::arg("ctrl") = "54", py::arg("duration") = duration, py::arg("reality") = "simulator",
        py::arg("threads") = 0);
  m.def(
      "parameter_count", [](const std::string& ctrl) { return hx::parameter_count(hx::parse_controller(ctrl)); },
      py::arg("ctrl") = "54");
  m.def("environments", [] {
    std::vector<std::string> names;
    for (hx::Environment e : hx::all_environments()) names.emplace_back(hx::to_string(e));
    return names;
  });
  m.def("realities", &hx::reality_names);
  m.def(
      "reality_json", [](const std::string& spec) { return hx::reality_json(hx::reality_model(spec)); },
      py::arg("spec"));
  m.def(
      "describe_reality", [](const std::string& spec) { return hx::describe_reality(hx::reality_model(spec)); },
      py::arg("spec"));
}

}  // namespace mlei::python
