// The open-loop controller against hand-computed samples of the filtered square wave, and the
// parsers of controller, environment and damage names.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "mlei/core/error.hpp"
#include "mlei/tasks/hexapod/controller.hpp"
#include "mlei/tasks/hexapod/damage.hpp"
#include "mlei/tasks/hexapod/environment.hpp"

using namespace mlei::tasks::hexapod;
constexpr double kPi = std::numbers::pi;

namespace {
// Gaussian weight of offset j (sigma 3, half-width 10), normalised over the 21 taps.
double weight(int j) {
  double z = 0;
  for (int i = -10; i <= 10; ++i) z += std::exp(-(i * i) / 18.0);
  return std::exp(-(j * j) / 18.0) / z;
}
}  // namespace

TEST(HexapodSignal, FilteredSquareWaveSamples) {
  const auto s = periodic_signal(1.0, 0.0, 0.5);
  EXPECT_NEAR(s[25], 1.0, 1e-12);  // more than 10 samples from either edge
  EXPECT_NEAR(s[75], -1.0, 1e-12);
  // At a rising edge, 11 taps see +1 and 10 see -1: the sum is the centre weight.
  EXPECT_NEAR(s[0], weight(0), 1e-12);
  EXPECT_NEAR(s[49], weight(0), 1e-12);
  EXPECT_NEAR(s[50], -weight(0), 1e-12);
  // Five samples after the rising edge, the taps -10..-6 still see -1.
  double low = 0;
  for (int j = 6; j <= 10; ++j) low += weight(j);
  EXPECT_NEAR(s[5], 1.0 - 2 * low, 1e-12);
}

TEST(HexapodSignal, AmplitudeDutyAndPhase) {
  const auto s = periodic_signal(0.5, 0.0, 0.3);  // high for floor(30) samples
  EXPECT_NEAR(s[15], 0.5, 1e-12);
  EXPECT_NEAR(s[29], 0.5 * weight(0), 1e-12);
  EXPECT_NEAR(s[30], -0.5 * weight(0), 1e-12);
  EXPECT_NEAR(s[65], -0.5, 1e-12);
  const auto shifted = periodic_signal(0.5, 0.25, 0.3);  // out[i] = s[(i + 25) mod 100]
  for (int i = 0; i < 100; ++i) EXPECT_DOUBLE_EQ(shifted[i], s[(i + 25) % 100]) << i;
  const auto zero = periodic_signal(0.0, 0.7, 0.4);
  for (double v : zero) EXPECT_EQ(v, 0.0);
  const auto full = periodic_signal(1.0, 0.0, 1.0);
  for (double v : full) EXPECT_NEAR(v, 1.0, 1e-12);
}

TEST(HexapodController, Targets36FollowTheConventions) {
  mlei::Vector p = mlei::Vector::Zero(36);
  // Leg 2: hip signal (1, 0, 0.5), knee signal (0.5, 0.25, 0.5).
  p.segment(12, 6) << 1, 0, 0.5, 0.5, 0.25, 0.5;
  const OpenLoopController c(ControllerKind::k36, p);
  const auto s1 = periodic_signal(1, 0, 0.5);
  const auto s2 = periodic_signal(0.5, 0.25, 0.5);
  for (int k : {0, 7, 25, 50, 99}) {
    const auto q = c.targets(k * 0.01);
    EXPECT_DOUBLE_EQ(q[6], -(kPi / 8) * s1[k]) << k;
    EXPECT_DOUBLE_EQ(q[7], (kPi / 4) * s2[k]) << k;
    EXPECT_DOUBLE_EQ(q[8], -q[7]) << k;
    for (int j = 0; j < 18; ++j) {
      if (j < 6 || j > 8) {
        EXPECT_EQ(q[j], 0.0);
      }
    }
  }
  // Periodic with a period of one second; t = 1.255 is sample 25.
  const auto a = c.targets(1.255), b = c.targets(0.25);
  for (int j = 0; j < 18; ++j) EXPECT_EQ(a[j], b[j]);
}

TEST(HexapodController, Knee2Of54StaysInThePapersInterval) {
  mlei::Vector p = mlei::Vector::Constant(54, 0.5);
  p[5 * 9 + 6] = 0.0;  // leg 5: knee-2 signal of zero amplitude, s3 = 0
  const OpenLoopController c(ControllerKind::k54, p);
  for (int k = 0; k < 100; ++k) {
    const auto q = c.targets_at_sample(k);
    for (int leg = 0; leg < 6; ++leg) {
      const double knee1 = q[leg * 3 + 1], knee2 = q[leg * 3 + 2];
      EXPECT_GE(knee2, -knee1 - 1e-12);
      EXPECT_LE(knee2, -knee1 + kPi / 4 + 1e-12);
    }
    EXPECT_NEAR(q[17], -q[16], 1e-12);  // s3 = 0: the tibia is vertical
  }
  mlei::Vector hi = mlei::Vector::Zero(54);
  hi.segment(6, 3) << 1, 0, 1;  // leg 0's s3 = +1 always: the far end of the interval
  const auto q = OpenLoopController(ControllerKind::k54, hi).targets(0.3);
  EXPECT_NEAR(q[2], -q[1] + kPi / 4, 1e-12);
}

// The paper's code: s3 is a square wave between +a and 0 (not -a), and knee 2 = -(pi/4) s2 +
// (pi/4) s3. Values computed by hand from the filter's weights w_j = exp(-j^2 / 18) / Z.
TEST(HexapodController, Knee2Of54AgainstHandComputedValues) {
  double Z = 0;
  for (int j = -10; j <= 10; ++j) Z += std::exp(-(j * j) / 18.0);
  const double w0 = 1.0 / Z;
  mlei::Vector p = mlei::Vector::Zero(54);
  // Leg 1: s2 = (0.5, 0, 1): constant +0.5; s3 = (0.8, 0, 0.5): 0.8 on samples 0..49, 0 after.
  p.segment(9 + 3, 3) << 0.5, 0.0, 1.0;
  p.segment(9 + 6, 3) << 0.8, 0.0, 0.5;
  const OpenLoopController c(ControllerKind::k54, p);
  const double knee1 = (kPi / 4) * 0.5;
  auto knee2 = [&](int k) { return c.targets_at_sample(k)[1 * 3 + 2]; };
  EXPECT_NEAR(c.targets_at_sample(25)[1 * 3 + 1], knee1, 1e-12);
  EXPECT_NEAR(knee2(25), -knee1 + (kPi / 4) * 0.8, 1e-12);  // inside the high half
  EXPECT_NEAR(knee2(75), -knee1, 1e-12);                    // inside the low half: 0, not -a
  // At sample 0 the filter window sees samples 0..10 high and 90..99 low: s3 = 0.8 (1 + w0) / 2.
  EXPECT_NEAR(knee2(0), -knee1 + (kPi / 4) * 0.8 * (1 + w0) / 2, 1e-12);
  // Sample 50 sees 40..49 high: s3 = 0.8 (1 - w0) / 2.
  EXPECT_NEAR(knee2(50), -knee1 + (kPi / 4) * 0.8 * (1 - w0) / 2, 1e-12);
  // The plus-zero wave is the plus-minus one shifted up by a and halved.
  const auto pm = periodic_signal(0.8, 0.3, 0.4), pz = periodic_signal(0.8, 0.3, 0.4, SignalLevels::kPlusZero);
  for (int k = 0; k < 100; ++k) EXPECT_NEAR(pz[k], (pm[k] + 0.8) / 2, 1e-12) << k;
}

TEST(HexapodController, RefusesBadParameters) {
  EXPECT_THROW(OpenLoopController(ControllerKind::k36, mlei::Vector::Zero(35)), mlei::InputError);
  EXPECT_THROW(OpenLoopController(ControllerKind::k54, mlei::Vector::Zero(36)), mlei::InputError);
  mlei::Vector p = mlei::Vector::Constant(36, 0.5);
  p[3] = 1.5;
  EXPECT_THROW(OpenLoopController(ControllerKind::k36, p), mlei::InputError);
  p[3] = -0.01;
  EXPECT_THROW(OpenLoopController(ControllerKind::k36, p), mlei::InputError);
  p[3] = std::numeric_limits<double>::quiet_NaN();
  try {
    OpenLoopController(ControllerKind::k36, p);
    FAIL() << "NaN accepted";
  } catch (const mlei::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("parameter 3"), std::string::npos) << e.what();
  }
  p[3] = 1.0;
  EXPECT_NO_THROW(OpenLoopController(ControllerKind::k36, p));
}

TEST(HexapodNames, ControllerAndEnvironment) {
  EXPECT_EQ(parse_controller("36"), ControllerKind::k36);
  EXPECT_EQ(parse_controller("54"), ControllerKind::k54);
  EXPECT_THROW(parse_controller("48"), mlei::InputError);
  for (Environment e : all_environments()) EXPECT_EQ(parse_environment(to_string(e)), e);
  EXPECT_EQ(parse_environment("hard-stairs"), Environment::kHardStairs);
  EXPECT_THROW(parse_environment("stairs"), mlei::InputError);
  EXPECT_THROW(parse_environment(""), mlei::InputError);
}

TEST(HexapodDamage, ParsesCombinations) {
  EXPECT_TRUE(parse_damage("").intact());
  EXPECT_TRUE(parse_damage("none").intact());
  const Damage d = parse_damage("remove:1, remove:4,shorten:3");
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(d.removed[i], i == 1 || i == 4) << i;
    EXPECT_EQ(d.shortened[i], i == 3) << i;
  }
  EXPECT_EQ(to_string(d), "remove:1,remove:4,shorten:3");
  EXPECT_EQ(parse_damage(to_string(d)), d);
  EXPECT_EQ(to_string(Damage{}), "none");
}

TEST(HexapodDamage, RefusesBadItems) {
  for (const char* bad : {"remove:6", "remove:-1", "cut:1", "remove1", "remove:1,", ",shorten:2", "remove:12"}) {
    EXPECT_THROW(parse_damage(bad), mlei::InputError) << bad;
  }
}
