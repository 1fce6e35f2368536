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
#include "mlei/tasks/hexapod/scenario.hpp"

namespace mlei::python {
namespace {

namespace hx = tasks::hexapod;

struct EpisodeRequest {
  std::string env, damage, ctrl, reality;
  double duration;
};

/// Scenarios are compiled once per (terrain, damage, controller, reality) and shared: a world is
/// read-only once built, and simulate() is thread-safe on it.
hx::Scenario scenario_for(const EpisodeRequest& r) {
  static std::mutex mutex;
  static std::map<std::string, hx::Scenario> cache;
  const std::string key = r.env + "|" + r.damage + "|" + r.ctrl + "|" + r.reality;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(key);
  if (it == cache.end())
    it = cache.emplace(key, hx::Scenario::parse(r.env, r.damage, r.ctrl, hx::reality_model(r.reality))).first;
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
  const auto n = static_cast<py::ssize_t>(t.size());
  py::array_t<double> time(n), x(n), y(n), z(n), roll(n), pitch(n), yaw(n);
  py::array_t<bool> contact({n, static_cast<py::ssize_t>(6)});
  for (py::ssize_t i = 0; i < n; ++i) {
    const hx::TrajectoryPoint& p = t[static_cast<std::size_t>(i)];
    time.mutable_at(i) = p.t;
    x.mutable_at(i) = p.x;
    y.mutable_at(i) = p.y;
    z.mutable_at(i) = p.z;
    roll.mutable_at(i) = p.roll;
    pitch.mutable_at(i) = p.pitch;
    yaw.mutable_at(i) = p.yaw;
    for (int k = 0; k < 6; ++k) contact.mutable_at(i, k) = p.contact[static_cast<std::size_t>(k)];
  }
  py::dict out;
  out["t"] = time;
  out["x"] = x;
  out["y"] = y;
  out["z"] = z;
  out["roll"] = roll;
  out["pitch"] = pitch;
  out["yaw"] = yaw;
  out["contact"] = contact;
  return out;
}

py::dict result_dict(const hx::EpisodeResult& r) {
  py::dict out;
  out["reward"] = r.reward;
  out["orientation"] = to_numpy(r.orientation);
  out["duty_cycle"] = to_numpy(r.duty_cycle);
  out["alive"] = r.alive;
  out["end"] = hx::to_string(r.end);
  out["time"] = r.time;
  out["distance"] = r.distance;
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
  const auto N = static_cast<py::ssize_t>(n);
  py::array_t<double> reward(N), time(N), distance(N), orientation({N, py::ssize_t{6}}), duty({N, py::ssize_t{6}});
  py::array_t<bool> alive(N);
  py::list end;
  for (py::ssize_t i = 0; i < N; ++i) {
    const hx::EpisodeResult& r = results[static_cast<std::size_t>(i)];
    reward.mutable_at(i) = r.reward;
    time.mutable_at(i) = r.time;
    distance.mutable_at(i) = r.distance;
    alive.mutable_at(i) = r.alive;
    for (int k = 0; k < 6; ++k) {
      orientation.mutable_at(i, k) = r.orientation.size() == 6 ? r.orientation[k] : 0.0;
      duty.mutable_at(i, k) = r.duty_cycle.size() == 6 ? r.duty_cycle[k] : 0.0;
    }
    end.append(hx::to_string(r.end));
  }
  py::dict out;
  out["reward"] = reward;
  out["orientation"] = orientation;
  out["duty_cycle"] = duty;
  out["alive"] = alive;
  out["end"] = end;
  out["time"] = time;
  out["distance"] = distance;
  return out;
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
}

}  // namespace mlei::python
