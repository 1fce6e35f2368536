// The real map: the best gaits of the Nature 2015 map (ite_nature2015_archive0.dat, built in
// another simulator) replayed in ours mostly walk forward, and our distances rank them roughly as
// the stored fitness does. The numbers it prints are the ones reported in docs/hexapod.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "mlei/core/parallel.hpp"
#include "mlei/core/random.hpp"
#include "mlei/stats/statistics.hpp"
#include "mlei/tasks/hexapod/episode.hpp"

using namespace mlei::tasks::hexapod;

namespace {

struct Gait {
  double fitness = 0;
  mlei::Vector params;
};

// Each line: 6 duty-cycle values, the fitness, then the 36 controller parameters.
std::vector<Gait> read_archive(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::vector<Gait> gaits;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::vector<double> v;
    double x = 0;
    while (fields >> x) v.push_back(x);
    if (v.empty()) continue;
    EXPECT_EQ(v.size(), 43u) << path << ":" << gaits.size() + 1;
    if (v.size() != 43u) continue;
    Gait g;
    g.fitness = v[6];
    g.params = Eigen::Map<const mlei::Vector>(v.data() + 7, 36);
    gaits.push_back(std::move(g));
  }
  return gaits;
}

double median(const std::vector<double>& v) { return mlei::stats::quantile(v, 0.5); }

}  // namespace

TEST(HexapodArchive, BestNatureGaitsWalkForward) {
  std::vector<Gait> gaits = read_archive(std::string(MLEI_SHARED_DIR) + "/fixtures/ite_nature2015_archive0.dat");
  ASSERT_EQ(gaits.size(), 13161u);
  std::stable_sort(gaits.begin(), gaits.end(), [](const Gait& a, const Gait& b) { return a.fitness > b.fitness; });
  // The 50 best, then 50 others drawn with a fixed seed from the rest.
  std::vector<Gait> sample(gaits.begin(), gaits.begin() + 50);
  mlei::Rng rng(2015);
  for (int i = 0; i < 50; ++i) sample.push_back(gaits[50 + rng.index(gaits.size() - 50)]);

  const Scenario flat(Environment::kFlat, {}, ControllerKind::k36);
  std::vector<double> at5(sample.size()), at10(sample.size());
  mlei::parallel_for(sample.size(), 0, [&](std::size_t i) {
    EpisodeOptions five;
    five.duration = 5;
    at5[i] = simulate(flat, sample[i].params, five).reward;
    at10[i] = evaluate(flat, sample[i].params).reward;
  });
  std::vector<double> fitness;
  for (const Gait& g : sample) fitness.push_back(g.fitness);
  const std::vector<double> top5(at5.begin(), at5.begin() + 50), top10(at10.begin(), at10.begin() + 50);
  const std::vector<double> rnd10(at10.begin() + 50, at10.end());
  const auto walking = std::count_if(top5.begin(), top5.end(), [](double d) { return d > 0.5; });
  const auto forward = std::count_if(top10.begin(), top10.end(), [](double d) { return d > 0.1; });
  const double rho5 = mlei::stats::spearman_rho(fitness, at5), rho10 = mlei::stats::spearman_rho(fitness, at10);
  std::printf("top 50: %ld walk > 0.5 m in 5 s, %ld go > 0.1 m forward in 10 s; median x %.3f m (5 s) / %.3f m (10 s)\n",
              static_cast<long>(walking), static_cast<long>(forward), median(top5), median(top10));
  std::printf("50 random: median x %.3f m (10 s); Spearman rho (stored fitness vs our distance, 100 gaits) "
              "%.3f (5 s) / %.3f (10 s)\n",
              median(rnd10), rho5, rho10);
  // Their map came from another simulator: ask only that most of the best gaits walk forward and
  // that the stored fitness carries information about our distances.
  EXPECT_GE(forward, 30);
  EXPECT_GT(median(top10), median(rnd10));
  EXPECT_GT(rho10, 0.0);
}
