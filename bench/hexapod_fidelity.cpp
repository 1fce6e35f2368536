// How faithful a hexapod physics setting is: replays a sample of real gaits (the 50 best of a map
// and 50 others drawn with a fixed seed) under a candidate setting and under a fine reference
// (dt = 0.002 by default), and prints Spearman's rho between the two sets of distances, how often
// they agree on alive/dead, the tripod gait's distance under both, and the candidate's time per
// episode. docs/hexapod.md's fidelity tables come from this program:
//
//   build/release/bench/hexapod_fidelity --env easy_stairs --dt 0.015
//
// It is a measurement, not a Google Benchmark: its time per episode is the median over the sample
// (episodes run on --threads cores, one per core), only indicative of bench_hexapod's figures.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "mlei/core/error.hpp"
#include "mlei/core/parallel.hpp"
#include "mlei/core/random.hpp"
#include "mlei/stats/statistics.hpp"
#include "mlei/io/map_file.hpp"
#include "mlei/tasks/hexapod/controller.hpp"
#include "mlei/tasks/hexapod/episode.hpp"

using namespace mlei;

namespace {

struct Args {
  std::string map = std::string(MLEI_SHARED_DIR) + "/fixtures/ite_nature2015_archive0.dat";
  std::string env = "flat";
  int best = 50, others = 50;
  double duration = 10;
  int threads = 0;
  tasks::hexapod::ModelOptions candidate, reference;
};

std::vector<Vector> sample_gaits(const Args& a) {
  const qd::GridArchive map = io::load_map(a.map);
  std::vector<const qd::Elite*> elites = map.elites();
  require(map.genome_size() == 36, a.map + ": the fidelity sample replays 36-parameter gaits");
  require(static_cast<std::size_t>(a.best + a.others) <= elites.size(), a.map + " has too few elites");
  std::stable_sort(elites.begin(), elites.end(), [](auto* x, auto* y) { return x->reward > y->reward; });
  std::vector<Vector> gaits;
  for (int i = 0; i < a.best; ++i) gaits.push_back(elites[i]->genome);
  Rng rng(2015);
  const std::size_t rest = elites.size() - static_cast<std::size_t>(a.best);
  for (int i = 0; i < a.others; ++i) gaits.push_back(elites[a.best + rng.index(rest)]->genome);
  return gaits;
}

struct Replay {
  std::vector<double> distance, seconds;
  std::vector<tasks::hexapod::EpisodeResult> episodes;
  double tripod = 0;

  bool alive(std::size_t i) const { return episodes[i].alive; }
  // Episodes MuJoCo could not integrate: the step is too large for the gait.
  long unstable() const {
    return std::count_if(episodes.begin(), episodes.end(),
                         [](const auto& e) { return e.end == tasks::hexapod::EpisodeEnd::kUnstable; });
  }
};

Replay replay(const Args& a, const std::vector<Vector>& gaits, const tasks::hexapod::ModelOptions& model) {
  const auto scenario = tasks::hexapod::Scenario::parse(a.env, "none", "36", model);
  tasks::hexapod::EpisodeOptions episode;
  episode.duration = a.duration;
  Replay r;
  r.distance.resize(gaits.size());
  r.seconds.resize(gaits.size());
  r.episodes.resize(gaits.size());
  parallel_for(gaits.size(), a.threads, [&](std::size_t i) {
    const auto start = std::chrono::steady_clock::now();
    r.episodes[i] = tasks::hexapod::simulate(scenario, gaits[i], episode);
    r.seconds[i] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.distance[i] = r.episodes[i].distance;  // also for a dead robot: where it got to
  });
  r.tripod = tasks::hexapod::simulate(scenario, tasks::hexapod::tripod_gait_36(), episode).distance;
  return r;
}

void add_physics(CLI::App& app, tasks::hexapod::ModelOptions& o, const std::string& prefix) {
  app.add_option("--" + prefix + "dt", o.time_step, "time step (s)")->capture_default_str();
  app.add_option("--" + prefix + "solver", o.solver, "PGS, Newton or CG")->capture_default_str();
  app.add_option("--" + prefix + "iterations", o.solver_iterations, "constraint solver iterations")
      ->capture_default_str();
  app.add_option("--" + prefix + "contact-time-constant", o.contact_time_constant, "contact solref (s)")
      ->capture_default_str();
  app.add_option("--" + prefix + "armature", o.joint_armature, "joint armature (kg m^2)")->capture_default_str();
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  a.reference.time_step = 0.002;
  a.reference.solver_iterations = 10;
  CLI::App app("Rank fidelity of a hexapod physics setting against a fine reference");
  app.add_option("--map", a.map, "map of 36-parameter gaits (any format mlei reads)")->capture_default_str();
  app.add_option("--env", a.env, "flat, easy_stairs, medium_stairs or hard_stairs")->capture_default_str();
  app.add_option("--best", a.best, "gaits taken from the top of the map")->capture_default_str();
  app.add_option("--others", a.others, "gaits drawn from the rest (seed 2015)")->capture_default_str();
  app.add_option("--duration", a.duration, "episode length (s)")->capture_default_str();
  app.add_option("--threads", a.threads, "0 = all cores")->capture_default_str();
  add_physics(app, a.candidate, "");
  add_physics(app, a.reference, "ref-");
  CLI11_PARSE(app, argc, argv);
  try {
    const std::vector<Vector> gaits = sample_gaits(a);
    const Replay cand = replay(a, gaits, a.candidate), ref = replay(a, gaits, a.reference);
    std::size_t agree = 0;
    for (std::size_t i = 0; i < gaits.size(); ++i) agree += cand.alive(i) == ref.alive(i);
    std::printf("%s, %zu gaits, %.0f s: dt %g %s %d, solref %g, armature %g  vs  dt %g %s %d\n", a.env.c_str(),
                gaits.size(), a.duration, a.candidate.time_step, a.candidate.solver.c_str(),
                a.candidate.solver_iterations, a.candidate.contact_time_constant, a.candidate.joint_armature,
                a.reference.time_step, a.reference.solver.c_str(), a.reference.solver_iterations);
    std::printf(
        "spearman_rho %.3f  alive_agreement %.0f %%  unstable %ld (reference %ld)  tripod %.3f m "
        "(reference %.3f m)  median_episode %.2f ms\n",
        stats::spearman_rho(cand.distance, ref.distance), 100.0 * agree / gaits.size(), cand.unstable(),
        ref.unstable(), cand.tripod, ref.tripod, 1e3 * stats::quantile(cand.seconds, 0.5));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hexapod_fidelity: %s\n", e.what());
    return 2;
  }
  return 0;
}
