// Episodes: physics sanity (standing, walking, stairs), damages, determinism across threads,
// descriptors, corridor stop, dead detection and refused inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "mlei/core/error.hpp"
#include "mlei/core/parallel.hpp"
#include "mlei/core/random.hpp"
#include "mlei/tasks/hexapod/controller.hpp"
#include "mlei/tasks/hexapod/descriptors.hpp"
#include "mlei/tasks/hexapod/episode.hpp"

using namespace mlei::tasks::hexapod;

namespace {

const Scenario& flat36() {
  static const Scenario s(Environment::kFlat, {}, ControllerKind::k36);
  return s;
}

void expect_identical(const EpisodeResult& a, const EpisodeResult& b) {
  EXPECT_EQ(a.reward, b.reward);
  EXPECT_EQ(a.distance, b.distance);
  EXPECT_EQ(a.alive, b.alive);
  EXPECT_EQ(a.time, b.time);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(a.orientation[i], b.orientation[i]);
    EXPECT_EQ(a.duty_cycle[i], b.duty_cycle[i]);
  }
}

}  // namespace

TEST(HexapodEpisode, StandingRobotStaysPutAndUpright) {
  EpisodeOptions o;
  o.record_trajectory = true;
  const EpisodeResult r = simulate(flat36(), mlei::Vector::Zero(36), o);
  EXPECT_TRUE(r.alive);
  EXPECT_EQ(r.end, EpisodeEnd::kCompleted);
  // Whole steps: the one nearest to 10 s ends the episode (667 steps of 0.015 s: 10.005 s).
  const double dt = ModelOptions{}.time_step;
  const long steps = std::lround(10.0 / dt);
  EXPECT_NEAR(r.time, steps * dt, 1e-9);
  EXPECT_LT(std::abs(r.reward), 0.005);
  const TrajectoryPoint& last = r.trajectory->back();
  EXPECT_LT(std::abs(last.y), 0.005);
  EXPECT_NEAR(last.z, r.trajectory->front().z, 0.005);
  EXPECT_LT(std::abs(last.roll) + std::abs(last.pitch) + std::abs(last.yaw), 0.01);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(r.orientation[i], 0.0) << i;  // never tilted by more than 0.005 pi
    EXPECT_EQ(r.duty_cycle[i], 1.0) << i;   // every foot always on the ground
  }
  EXPECT_EQ(r.trajectory->size(), static_cast<std::size_t>(steps) + 1);
}

TEST(HexapodEpisode, TripodWalksForward) {
  EpisodeOptions o;
  o.duration = 5;
  o.record_trajectory = true;
  const EpisodeResult r = simulate(flat36(), tripod_gait_36(), o);
  EXPECT_TRUE(r.alive);
  EXPECT_GT(r.reward, 0.5);
  EXPECT_EQ(r.reward, r.distance);
  EXPECT_NEAR(r.reward, r.trajectory->back().x - r.trajectory->front().x, 1e-12);
  // Each tripod is on the ground for a part of the period, never all of it.
  for (int i = 0; i < 6; ++i) {
    EXPECT_GT(r.duty_cycle[i], 0.05) << i;
    EXPECT_LT(r.duty_cycle[i], 0.95) << i;
  }
}

TEST(HexapodEpisode, HardStairsClimbAStepOrStopHonestly) {
  const Scenario stairs(Environment::kHardStairs, {}, ControllerKind::k36);
  EpisodeOptions o;
  o.record_trajectory = true;
  const EpisodeResult r = simulate(stairs, tripod_gait_36(), o);
  ASSERT_TRUE(std::isfinite(r.reward));
  double rise = 0;
  for (const TrajectoryPoint& p : *r.trajectory) rise = std::max(rise, p.z - r.trajectory->front().z);
  const bool climbed = r.alive && rise > 0.075 - 0.02 && r.distance > kStairsStartX;
  if (climbed) return;
  if (r.alive) {
    // Alive but not up a step: it must have stopped before the second step.
    EXPECT_LT(r.distance, kStairsStartX + 0.25) << "walked past the first step without climbing it";
  } else {
    // Dead on the stairs (e.g. turned over on a riser): the episode stopped there, and a robot
    // that turned over scores -1 (the paper's code), a failed simulation 0.
    EXPECT_EQ(r.reward, r.end == EpisodeEnd::kTurnedOver ? kTurnedOverReward : 0.0);
    EXPECT_LT(r.time, 10.0);
    EXPECT_NE(r.end, EpisodeEnd::kCompleted);
    EXPECT_NEAR(r.trajectory->back().t, r.time, 1e-9);
  }
}

TEST(HexapodEpisode, RemovedLegsParametersChangeNothing) {
  const Scenario damaged(Environment::kFlat, parse_damage("remove:1,shorten:3"), ControllerKind::k54);
  mlei::Rng rng(7);
  mlei::Vector a(54);
  for (auto& v : a) v = rng.uniform();
  mlei::Vector b = a;
  for (int k = 9; k < 18; ++k) b[k] = rng.uniform();  // leg 1's parameters
  EpisodeOptions o;
  o.duration = 3;
  const EpisodeResult ra = simulate(damaged, a, o), rb = simulate(damaged, b, o);
  expect_identical(ra, rb);
  EXPECT_EQ(ra.duty_cycle[1], 0.0);
  // Another leg's parameters do change the outcome (the check above is not vacuous).
  mlei::Vector c = a;
  for (int k = 0; k < 9; ++k) c[k] = rng.uniform();
  EXPECT_NE(simulate(damaged, c, o).distance, ra.distance);
}

TEST(HexapodEpisode, DeterministicAcrossThreads) {
  mlei::Rng rng(11);
  std::vector<mlei::Vector> params(8, mlei::Vector(36));
  for (auto& p : params)
    for (auto& v : p) v = rng.uniform();
  params[0] = tripod_gait_36();
  EpisodeOptions o;
  o.duration = 2;
  std::vector<EpisodeResult> serial, parallel(params.size());
  for (const auto& p : params) serial.push_back(simulate(flat36(), p, o));
  mlei::parallel_for(params.size(), 4, [&](std::size_t i) { parallel[i] = simulate(flat36(), params[i], o); });
  for (std::size_t i = 0; i < params.size(); ++i) expect_identical(serial[i], parallel[i]);
  // A copy of the scenario shares the world and gives the same result.
  const Scenario copy = flat36();
  expect_identical(simulate(copy, params[3], o), serial[3]);
}

TEST(HexapodEpisode, DescriptorsAreInTheirBins) {
  mlei::Rng rng(3);
  const Scenario s54(Environment::kFlat, {}, ControllerKind::k54);
  EpisodeOptions o;
  o.duration = 2;
  for (int trial = 0; trial < 6; ++trial) {
    mlei::Vector p(54);
    for (auto& v : p) v = rng.uniform();
    const EpisodeResult r = simulate(s54, p, o);
    ASSERT_EQ(r.orientation.size(), 6);
    ASSERT_EQ(r.duty_cycle.size(), 6);
    for (int i = 0; i < 6; ++i) {
      const double bins = r.orientation[i] * 5;
      EXPECT_NEAR(bins, std::round(bins), 1e-12);
      EXPECT_GE(r.orientation[i], 0.0);
      EXPECT_LE(r.orientation[i], 0.8 + 1e-12);
      EXPECT_GE(r.duty_cycle[i], 0.0);
      EXPECT_LE(r.duty_cycle[i], 1.0);
    }
  }
}

TEST(HexapodDescriptors, OrientationBinsAndAngles) {
  // round(5 p) capped at bin 4 (Sferes2): the edges 0.1, 0.3, 0.5, 0.7 round up, 0.9 and 1.0
  // fall in the last bin.
  EXPECT_EQ(orientation_bin(0.0), 0.0);
  EXPECT_EQ(orientation_bin(0.099), 0.0);
  EXPECT_EQ(orientation_bin(0.1), 0.2);
  EXPECT_EQ(orientation_bin(0.299), 0.2);
  EXPECT_EQ(orientation_bin(0.3), 0.4);
  EXPECT_EQ(orientation_bin(0.5), 0.6);
  EXPECT_EQ(orientation_bin(0.699), 0.6);
  EXPECT_EQ(orientation_bin(0.7), 0.8);
  EXPECT_EQ(orientation_bin(0.9), 0.8);
  EXPECT_EQ(orientation_bin(1.0), 0.8);
  OrientationDescriptor d;
  const double t = 0.005 * std::numbers::pi;
  d.add({0, 2 * t, 0});  // pitch up
  d.add({0, 2 * t, 0});
  d.add({-2 * t, 0, 0});   // roll negative
  d.add({0, 0, 0.5 * t});  // within the dead band
  const mlei::Vector p = d.proportions();
  EXPECT_DOUBLE_EQ(p[0], 0.5);  // pitch > t
  EXPECT_DOUBLE_EQ(p[1], 0.0);
  EXPECT_DOUBLE_EQ(p[2], 0.0);
  EXPECT_DOUBLE_EQ(p[3], 0.25);  // roll < -t
  EXPECT_DOUBLE_EQ(p[4], 0.0);
  EXPECT_DOUBLE_EQ(d.value()[0], 0.6);  // round(5 x 0.5) = 3
  EXPECT_DOUBLE_EQ(d.value()[3], 0.2);  // round(5 x 0.25) = 1
  // A rotation about z by 0.3 relative to a start already yawed by 1.0.
  const double q0[4] = {std::cos(0.5), 0, 0, std::sin(0.5)};
  const double q[4] = {std::cos(0.65), 0, 0, std::sin(0.65)};
  const RollPitchYaw a = relative_rpy(q0, q);
  EXPECT_NEAR(a.yaw, 0.3, 1e-12);
  EXPECT_NEAR(a.roll, 0.0, 1e-12);
  EXPECT_NEAR(a.pitch, 0.0, 1e-12);
}

TEST(HexapodDescriptors, TurnedOver) {
  const double upright[4] = {1, 0, 0, 0};
  const double tilted80[4] = {std::cos(0.4 * 80 / 72.0 * 1.0), std::sin(0.4 * 80 / 72.0 * 1.0), 0, 0};
  const double upside_down[4] = {0, 1, 0, 0};
  const double on_back_pitch[4] = {std::cos(1.2), 0, std::sin(1.2), 0};  // pitch of 2.4 rad
  EXPECT_FALSE(turned_over(upright));
  EXPECT_FALSE(turned_over(tilted80));
  EXPECT_TRUE(turned_over(upside_down));
  EXPECT_TRUE(turned_over(on_back_pitch));
}

TEST(HexapodEpisode, LeavingTheCorridorStopsTheEpisode) {
  EpisodeOptions o;
  o.duration = 10;
  o.corridor_half_width = 0.003;
  o.record_trajectory = true;
  const EpisodeResult r = simulate(flat36(), tripod_gait_36(), o);
  EXPECT_EQ(r.end, EpisodeEnd::kLeftCorridor);
  EXPECT_TRUE(r.alive);
  EXPECT_LT(r.time, 10.0);
  const TrajectoryPoint& last = r.trajectory->back();
  EXPECT_GT(std::abs(last.y), 0.003);
  EXPECT_NEAR(last.t, r.time, 1e-9);
  // The distance at that moment counts.
  EXPECT_NEAR(r.reward, last.x - r.trajectory->front().x, 1e-12);
}

TEST(HexapodEpisode, BlowUpIsDeadNotACrash) {
  // The reference's stiff servo without rotor inertia at a large step is unstable (hexapod.md).
  ModelOptions stiff;
  stiff.time_step = 0.02;
  stiff.servo_kp = 300;
  stiff.servo_force_limit = 30;
  stiff.joint_armature = 0;
  stiff.joint_damping = 0;
  stiff.reference_gain = 1000;
  stiff.speed_limit = 1000;
  stiff.settle_time = 0;
  const Scenario s(Environment::kFlat, {}, ControllerKind::k36, stiff);
  mlei::Vector p = mlei::Vector::Ones(36);
  const EpisodeResult r = simulate(s, p);
  EXPECT_FALSE(r.alive);
  EXPECT_EQ(r.reward, r.end == EpisodeEnd::kTurnedOver ? kTurnedOverReward : 0.0);
  EXPECT_TRUE(r.end == EpisodeEnd::kUnstable || r.end == EpisodeEnd::kThrown || r.end == EpisodeEnd::kTurnedOver)
      << to_string(r.end);
  EXPECT_EQ(r.orientation.size(), 6);
}

TEST(HexapodEpisode, CoveringTheMaximumDistanceStopsTheEpisode) {
  EpisodeOptions o;
  o.max_distance = 0.3;  // the paper's code stops at 3 m; the tripod covers 0.3 m in a few s
  o.record_trajectory = true;
  const EpisodeResult r = simulate(flat36(), tripod_gait_36(), o);
  EXPECT_EQ(r.end, EpisodeEnd::kReachedEnd);
  EXPECT_TRUE(r.alive);
  EXPECT_LT(r.time, 10.0);
  EXPECT_GT(r.reward, 0.3);
  EXPECT_LT(r.reward, 0.31);  // it stopped at the first step past 0.3 m
  EXPECT_EQ(r.reward, r.distance);
  // The previous step was still within the distance.
  const auto& t = *r.trajectory;
  EXPECT_LE(t[t.size() - 2].x - t.front().x, 0.3);
  EXPECT_EQ(EpisodeOptions{}.max_distance, 3.0);
}

TEST(HexapodEpisode, RefusesBadInput) {
  EXPECT_THROW(simulate(flat36(), mlei::Vector::Zero(54)), mlei::InputError);
  mlei::Vector p = tripod_gait_36();
  p[10] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(evaluate(flat36(), p), mlei::InputError);
  p[10] = 2;
  EXPECT_THROW(evaluate(flat36(), p), mlei::InputError);
  EpisodeOptions o;
  o.duration = 0;
  EXPECT_THROW(simulate(flat36(), tripod_gait_36(), o), mlei::InputError);
  EXPECT_THROW(Scenario::parse("flat", "remove:9", "36"), mlei::InputError);
  EXPECT_THROW(Scenario::parse("moon", "", "36"), mlei::InputError);
  EXPECT_THROW(Scenario::parse("flat", "", "18"), mlei::InputError);
  const Scenario ok = Scenario::parse("medium_stairs", "remove:1,shorten:3", "54");
  EXPECT_EQ(ok.name(), "medium_stairs/remove:1,shorten:3/54");
  EXPECT_EQ(ok.parameter_count(), 54u);
}
