// The hexapod as a MAP-Elites task: which episodes enter a map and with what reward and
// descriptor, and the grid of each descriptor.
#include <gtest/gtest.h>

#include "mlei/core/error.hpp"
#include "mlei/tasks/hexapod/repertoire.hpp"

using namespace mlei::tasks::hexapod;

namespace {

EpisodeResult episode(EpisodeEnd end, double reward) {
  EpisodeResult e;
  e.end = end;
  e.reward = reward;
  e.alive = end == EpisodeEnd::kCompleted || end == EpisodeEnd::kLeftCorridor || end == EpisodeEnd::kReachedEnd;
  e.orientation = mlei::Vector::Constant(6, 0.4);
  e.duty_cycle = mlei::Vector::Constant(6, 0.7);
  return e;
}

}  // namespace

TEST(HexapodRepertoire, TurnedOverGaitsAreStoredWithMinusOneAndFailedSimulationsAreNot) {
  for (EpisodeEnd end : {EpisodeEnd::kCompleted, EpisodeEnd::kLeftCorridor, EpisodeEnd::kReachedEnd}) {
    const auto r = to_evaluation(episode(end, 1.25), DescriptorKind::kBodyOrientation);
    EXPECT_TRUE(r.alive) << to_string(end);
    EXPECT_EQ(r.reward, 1.25);
    EXPECT_EQ(r.descriptor, mlei::Vector::Constant(6, 0.4));
  }
  // The paper's code stores a robot that turned over, with the reward -1: its cell then tells a
  // prior that this behavior falls.
  const auto over = to_evaluation(episode(EpisodeEnd::kTurnedOver, kTurnedOverReward), DescriptorKind::kDutyCycle);
  EXPECT_TRUE(over.alive);
  EXPECT_FALSE(over.failed());
  EXPECT_EQ(over.reward, -1.0);
  EXPECT_EQ(over.descriptor, mlei::Vector::Constant(6, 0.7));
  for (EpisodeEnd end : {EpisodeEnd::kThrown, EpisodeEnd::kUnstable}) {
    const auto r = to_evaluation(episode(end, 0.0), DescriptorKind::kBodyOrientation);
    EXPECT_FALSE(r.alive) << to_string(end);
  }
}

TEST(HexapodRepertoire, GridsAndNames) {
  const mlei::CellLayout orientation = descriptor_grid(DescriptorKind::kBodyOrientation);
  EXPECT_EQ(orientation.cells(), 15625u);
  // Each binned body-orientation value k / 5 has its own cell along a dimension.
  for (int k = 0; k < 5; ++k) {
    mlei::Vector d = mlei::Vector::Zero(6);
    d[5] = k / 5.0;
    EXPECT_EQ(orientation.cell_of(d), static_cast<std::size_t>(k));
  }
  EXPECT_EQ(descriptor_grid(DescriptorKind::kDutyCycle).binning, mlei::Binning::kRound);
  EXPECT_EQ(parse_descriptor("duty-cycle"), DescriptorKind::kDutyCycle);
  EXPECT_EQ(to_string(parse_descriptor("body-orientation")), "body-orientation");
  EXPECT_THROW(parse_descriptor("speed"), mlei::InputError);
  EXPECT_THROW(make_evaluator(nullptr, DescriptorKind::kDutyCycle), mlei::InputError);
}

TEST(HexapodRepertoire, EvaluatorRunsTheEpisode) {
  auto scenario = std::make_shared<const Scenario>(Environment::kFlat, Damage{}, ControllerKind::k36);
  const auto evaluate = make_evaluator(scenario, DescriptorKind::kBodyOrientation);
  const auto r = evaluate(tripod_gait_36());
  const EpisodeResult e = simulate(*scenario, tripod_gait_36());
  EXPECT_EQ(r.reward, e.reward);
  EXPECT_EQ(r.descriptor, e.orientation);
}
