// The realities (tasks/hexapod/reality*.hpp): the presets are pinned to the episodes they gave
// before realities became data.
#include <gtest/gtest.h>

#include "mlei/core/random.hpp"
#include "mlei/tasks/hexapod/episode.hpp"
#include "mlei/tasks/hexapod/reality.hpp"

using namespace mlei::tasks::hexapod;

namespace {

EpisodeResult run(const ModelOptions& model, Environment env, const Damage& damage, ControllerKind ctrl,
                  const mlei::Vector& gait, double duration) {
  EpisodeOptions o;
  o.duration = duration;
  return simulate(Scenario(env, damage, ctrl, model), gait, o);
}

mlei::Vector gait54() {
  mlei::Rng rng(7);
  mlei::Vector g(54);
  for (Eigen::Index i = 0; i < g.size(); ++i) g[i] = rng.uniform();
  return g;
}

}  // namespace

// The rewards and distances these episodes gave with the code before the realities' new factors
// (commit eb06aed), to the last bit: "simulator" and "default" must keep every map and every
// reported gap as it was.
TEST(HexapodReality, PresetsGiveTheEpisodesTheyGaveBefore) {
#ifndef MLEI_PINNED_ARITHMETIC
  GTEST_SKIP() << "pinned for the default build (-march=x86-64-v3, no sanitizers)";
#endif
  const ModelOptions sim = reality_model("simulator"), real = reality_model("default");
  const EpisodeResult a = run(sim, Environment::kFlat, {}, ControllerKind::k36, tripod_gait_36(), 3.0);
  const EpisodeResult b = run(real, Environment::kFlat, {}, ControllerKind::k36, tripod_gait_36(), 3.0);
  const EpisodeResult c = run(real, Environment::kEasyStairs, parse_damage("remove:1,shorten:3"), ControllerKind::k54,
                              gait54(), 2.0);
  const EpisodeResult d = run(sim, Environment::kEasyStairs, parse_damage("remove:1,shorten:3"), ControllerKind::k54,
                              gait54(), 2.0);
  // Hexadecimal literals: the exact doubles (0.70272364556370137, 0.73925282659652003, ...).
  EXPECT_EQ(a.reward, 0x1.67cb64c7a4dc4p-1);
  EXPECT_EQ(b.reward, 0x1.7a7f58b36a4c3p-1);
  EXPECT_EQ(c.distance, 0x1.848a9f109ef84p-5);
  EXPECT_EQ(d.distance, 0x1.7fd719b2ff4fap-5);
  EXPECT_EQ(c.duty_cycle[0], 0x1.0624dd2f1a9fcp-3);
  EXPECT_EQ(b.orientation[2], 0x1.999999999999ap-2);
}
