// The realities (tasks/hexapod/reality*.hpp): the presets pinned to the episodes they gave before
// realities became data; files, random:SEED and lists parsed and refused as documented; the joint
// offsets and leg strengths in the physics.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "mlei/core/error.hpp"
#include "mlei/core/random.hpp"
#include "mlei/tasks/hexapod/episode.hpp"
#include "mlei/tasks/hexapod/reality.hpp"
#include "mlei/tasks/hexapod/reality_factors.hpp"
#include "mlei/tasks/hexapod/reality_file.hpp"
#include "mlei/tasks/hexapod/world.hpp"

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

namespace {

// A file in this test program's own folder, removed when the program ends.
std::filesystem::path write_file(const std::string& name, const std::string& text) {
  static const struct Folder {
    std::filesystem::path path = std::filesystem::temp_directory_path() / ("mlei_reality_" + std::to_string(getpid()));
    ~Folder() { std::filesystem::remove_all(path); }
  } folder;
  const std::filesystem::path& dir = folder.path;
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

// The InputError message of reality_model(spec), "" if it does not throw one.
std::string refusal(const std::string& spec) {
  try {
    reality_model(spec);
  } catch (const mlei::InputError& e) {
    return e.what();
  }
  return "";
}

std::string refusal_of_file(const std::string& text) { return refusal(write_file("bad.json", text).string()); }

EpisodeResult tripod(const ModelOptions& model, bool trajectory = false) {
  EpisodeOptions o;
  o.duration = 2.0;
  o.record_trajectory = trajectory;
  return simulate(Scenario(Environment::kFlat, {}, ControllerKind::k36, model), tripod_gait_36(), o);
}

}  // namespace

// Neutral factors write the simulator's servos to the character (the text of the actuators before
// the factors existed), and a file of them runs the simulator's episode bit for bit.
TEST(HexapodReality, NeutralFactorsAreTheSimulator) {
  const std::string mjcf = robot_mjcf(Environment::kFlat, {}, ModelOptions{});
  EXPECT_NE(mjcf.find("gainprm=\"10\" biastype=\"affine\" biasprm=\"0 -10 -0.10000000000000001\" forcelimited=\"true\" "
                      "forcerange=\"-5 5\""),
            std::string::npos);
  const ModelOptions neutral = reality_model(write_file("neutral.json", R"({"joint_offset": 0, "leg_strength": 1})").string());
  EXPECT_EQ(robot_mjcf(Environment::kFlat, {}, neutral), mjcf);
  EXPECT_EQ(describe_reality(neutral), "the map simulator");
  const EpisodeResult a = tripod(neutral), b = tripod(ModelOptions{});
  EXPECT_EQ(a.reward, b.reward);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(a.duty_cycle[i], b.duty_cycle[i]);
}

TEST(HexapodReality, AFileGivesItsFactorsAndTheSimulatorsForTheRest) {
  const auto path = write_file("good.json", R"({"dt": 0.002, "servo_kp": 20, "friction": 0.7, "leg_strength": [1, 0.9, 1, 1, 1, 0.8],
      "joint_offset": [0.1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -0.05]})");
  const ModelOptions m = reality_model(path.string());
  const ModelOptions sim;
  EXPECT_EQ(m.time_step, 0.002);
  EXPECT_EQ(m.servo_kp, 20);
  EXPECT_EQ(m.friction, 0.7);
  EXPECT_EQ(m.servo_force_limit, sim.servo_force_limit);
  EXPECT_EQ(m.torso_mass_scale, 1.0);
  EXPECT_EQ(m.joint_offset[0], 0.1);
  EXPECT_EQ(m.joint_offset[17], -0.05);
  EXPECT_EQ(m.joint_offset[1], 0.0);
  EXPECT_EQ(m.leg_strength[1], 0.9);
  EXPECT_EQ(m.leg_strength[5], 0.8);
  // rms of 0.1 and -0.05 over 18 joints: sqrt(0.0125 / 18) = 0.026.
  EXPECT_EQ(describe_reality(m),
            "dt 0.002, servo_kp 20, friction 0.7, joint_offset rms 0.026 rad, max 0.1 (hip0), leg_strength 1 0.9 1 1 1 0.8");
  // A scalar is every joint's or every leg's value.
  const ModelOptions all = reality_model(write_file("all.json", R"({"joint_offset": -0.02, "leg_strength": 0.9})").string());
  for (double v : all.joint_offset) EXPECT_EQ(v, -0.02);
  for (double v : all.leg_strength) EXPECT_EQ(v, 0.9);
  EXPECT_EQ(reality_model(write_file("empty.json", "{}").string()).servo_kp, sim.servo_kp);
}

// The example of docs/hexapod-experiments.md: the reality "default" with a few joints off and a weak
// front-right leg.
TEST(HexapodReality, TheDocumentedExampleFile) {
  const ModelOptions m = reality_model(std::string(MLEI_EXAMPLES_DIR) + "/realities/worn_robot.json");
  EXPECT_EQ(describe_reality(m),
            describe_reality(reality_model("default")) +
                ", joint_offset rms 0.015 rad, max 0.04 (knee1_2), leg_strength 1 1 1 0.85 1 1");
}

TEST(HexapodReality, BadFilesAreRefusedNamingTheKeyAndTheRange) {
  const std::string unknown = refusal_of_file(R"({"servo_kp": 12, "stiffness": 3})");
  EXPECT_NE(unknown.find("unknown key \"stiffness\""), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("known: dt, servo_kp, servo_force_limit, speed_limit, friction, torso_mass_scale, "
                         "leg_mass_scale, joint_offset, leg_strength"),
            std::string::npos)
      << unknown;
  const std::string range = refusal_of_file(R"({"servo_kp": 500})");
  EXPECT_NE(range.find("servo_kp 500 is outside its allowed range [1, 100] N m/rad"), std::string::npos) << range;
  const std::string element = refusal_of_file(R"({"leg_strength": [1, 1, 1, 3, 1, 1]})");
  EXPECT_NE(element.find("leg_strength[3] (leg 3) 3 is outside its allowed range [0.1, 2]"), std::string::npos)
      << element;
  const std::string offset = refusal_of_file(R"({"joint_offset": 0.4})");
  EXPECT_NE(offset.find("joint_offset[0] (hip0) 0.4 is outside its allowed range [-0.3, 0.3] rad"), std::string::npos)
      << offset;
  const std::string length = refusal_of_file(R"({"joint_offset": [0.1, 0.2]})");
  EXPECT_NE(length.find("\"joint_offset\" has 2 values: give one number for all, or 18"), std::string::npos) << length;
  const std::string legs = refusal_of_file(R"({"leg_strength": [1, 1, 1]})");
  EXPECT_NE(legs.find("\"leg_strength\" has 3 values: give one number for all, or 6"), std::string::npos) << legs;
  const std::string type = refusal_of_file(R"({"friction": "slippery"})");
  EXPECT_NE(type.find("\"friction\" must be a number in [0.1, 2], got \"slippery\""), std::string::npos) << type;
  const std::string scalar_array = refusal_of_file(R"({"friction": [0.5]})");
  EXPECT_NE(scalar_array.find("\"friction\" must be a number in [0.1, 2]"), std::string::npos) << scalar_array;
  const std::string item = refusal_of_file(R"({"leg_strength": [1, 1, true, 1, 1, 1]})");
  EXPECT_NE(item.find("\"leg_strength\"[2] must be a number in [0.1, 2], got true"), std::string::npos) << item;
  const std::string malformed = refusal_of_file(R"({"friction": 0.7,)");
  EXPECT_NE(malformed.find("bad.json is not valid JSON"), std::string::npos) << malformed;
  const std::string array = refusal_of_file("[0.7]");
  EXPECT_NE(array.find("must be a JSON object of factor: value"), std::string::npos) << array;
  const std::string missing = refusal("/nonexistent/reality.json");
  EXPECT_NE(missing.find("cannot read the reality file '/nonexistent/reality.json'"), std::string::npos) << missing;
  const std::string name = refusal("mars");
  EXPECT_NE(name.find("reality 'mars' is unknown: give a preset (simulator, default), random:SEED or a JSON file"),
            std::string::npos)
      << name;
}

TEST(HexapodReality, RandomRealitiesAreSeededAndInsideTheirRanges) {
  EXPECT_EQ(reality_json(reality_model("random:3")), reality_json(reality_model("random:3")));
  EXPECT_EQ(reality_json(reality_model("random:3")), reality_json(random_reality(3)));
  std::set<std::string> distinct;
  // Per factor: the smallest and largest value drawn, to see the draws span the documented range.
  std::vector<double> low(reality_factors().size(), 1e300), high(reality_factors().size(), -1e300);
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const ModelOptions m = random_reality(seed);
    distinct.insert(reality_json(m));
    for (std::size_t f = 0; f < reality_factors().size(); ++f) {
      const RealityFactor& factor = reality_factors()[f];
      for (double v : factor_values(factor, m)) {
        EXPECT_GE(v, factor.random_min) << factor.name << " seed " << seed;
        EXPECT_LE(v, factor.random_max) << factor.name << " seed " << seed;
        low[f] = std::min(low[f], v);
        high[f] = std::max(high[f], v);
      }
    }
    // Everything else is the simulator's.
    EXPECT_EQ(m.reference_gain, ModelOptions{}.reference_gain);
    EXPECT_EQ(m.solver, ModelOptions{}.solver);
  }
  EXPECT_EQ(distinct.size(), 200u);
  for (std::size_t f = 0; f < reality_factors().size(); ++f) {
    const RealityFactor& factor = reality_factors()[f];
    const double width = factor.random_max - factor.random_min;
    EXPECT_LE(high[f] - low[f], width);
    EXPECT_GE(high[f] - low[f], 0.9 * width) << factor.name;  // 0 for the fixed step
    // Every random range is a robot a file may give.
    EXPECT_GE(factor.random_min, factor.min) << factor.name;
    EXPECT_LE(factor.random_max, factor.max) << factor.name;
  }
  // The documented ranges around the simulator (docs/hexapod-experiments.md).
  const ModelOptions sim;
  EXPECT_EQ(reality_factor("dt").random_min, 0.002);
  EXPECT_EQ(reality_factor("dt").random_max, 0.002);
  EXPECT_DOUBLE_EQ(reality_factor("servo_kp").random_min, 0.7 * sim.servo_kp);
  EXPECT_DOUBLE_EQ(reality_factor("servo_kp").random_max, 1.3 * sim.servo_kp);
  EXPECT_DOUBLE_EQ(reality_factor("servo_force_limit").random_min, 0.75 * sim.servo_force_limit);
  EXPECT_DOUBLE_EQ(reality_factor("speed_limit").random_max, 1.05 * sim.speed_limit);
  EXPECT_EQ(reality_factor("joint_offset").random_max, 0.05);
  EXPECT_EQ(reality_factor("leg_strength").random_min, 0.85);
  // Kept as a file, a random reality reads back to the same factors, to the bit.
  const ModelOptions drawn = random_reality(11);
  const ModelOptions back = reality_model(write_file("drawn.json", reality_json(drawn)).string());
  EXPECT_EQ(reality_json(back), reality_json(drawn));
  EXPECT_EQ(back.joint_offset, drawn.joint_offset);
  const std::string d = describe_reality(drawn);
  EXPECT_NE(d.find("dt 0.002, servo_kp "), std::string::npos) << d;
  EXPECT_NE(d.find("joint_offset rms "), std::string::npos) << d;
  EXPECT_NE(d.find("leg_strength "), std::string::npos) << d;
}

TEST(HexapodReality, SeedsAndListsAreParsedStrictly) {
  EXPECT_NO_THROW(reality_model("random:0"));
  EXPECT_NO_THROW(reality_model("random:18446744073709551615"));
  for (const char* bad : {"random:", "random:-1", "random:1.5", "random:x", "random:3 ", "random:1..3",
                          "random:18446744073709551616"}) {
    const std::string m = refusal(bad);
    EXPECT_NE(m.find("SEED must be an unsigned integer"), std::string::npos) << bad << ": " << m;
  }
  EXPECT_EQ(expand_reality_list("default, random:2..4,simulator"),
            (std::vector<std::string>{"default", "random:2", "random:3", "random:4", "simulator"}));
  EXPECT_EQ(expand_reality_list("random:7..7"), std::vector<std::string>{"random:7"});
  EXPECT_THROW(expand_reality_list("random:4..2"), mlei::InputError);
  EXPECT_THROW(expand_reality_list("default,,random:1"), mlei::InputError);
  EXPECT_THROW(expand_reality_list(""), mlei::InputError);
  EXPECT_THROW(expand_reality_list("random:1..5000"), mlei::InputError);
  EXPECT_THROW(expand_reality_list("random:a..3"), mlei::InputError);
}

TEST(HexapodReality, RangesOfSingleFactors) {
  EXPECT_NO_THROW(check_factor_value(reality_factor("friction"), 0.1, "--friction"));
  try {
    check_factor_value(reality_factor("dt"), 0.05, "--dt");
    ADD_FAILURE();
  } catch (const mlei::InputError& e) {
    EXPECT_STREQ(e.what(), "--dt 0.05 is outside its allowed range [0.0005, 0.02] s");
  }
  EXPECT_THROW(check_factor_value(reality_factor("friction"), std::nan(""), "--friction"), mlei::InputError);
}

// The new factors reach the physics: the compiled servos, the settled pose, the walk.
TEST(HexapodReality, OffsetsAndStrengthsChangeThePhysics) {
  ModelOptions m;
  m.joint_offset[3 * 4 + 0] = 0.1;  // leg 4's hip
  m.leg_strength[2] = 0.5;
  const World w(Environment::kFlat, {}, m);
  const mjModel& model = w.model();
  const int hip4 = w.actuators()[12], knee2 = w.actuators()[7], hip0 = w.actuators()[0];
  EXPECT_DOUBLE_EQ(model.actuator_biasprm[mjNBIAS * hip4], 10 * 0.1);  // kp offset
  EXPECT_EQ(model.actuator_biasprm[mjNBIAS * hip0], 0.0);
  EXPECT_DOUBLE_EQ(model.actuator_gainprm[mjNGAIN * knee2], 5.0);  // leg 2: half the stiffness
  EXPECT_DOUBLE_EQ(model.actuator_forcerange[2 * knee2 + 1], 2.5);  // and half the torque
  EXPECT_DOUBLE_EQ(model.actuator_gainprm[mjNGAIN * hip4], 10.0);
  // The servo holds the offset from the start: the settled hip (no gravity load about its
  // vertical axis) stands at 0.1 rad instead of 0.
  DataPtr d = w.make_settled_data();
  EXPECT_NEAR(d->qpos[w.joint_qpos()[12]], 0.1, 0.01);
  EXPECT_NEAR(d->qpos[w.joint_qpos()[0]], 0.0, 0.01);

  ModelOptions offset_only;
  offset_only.joint_offset[3 * 4 + 0] = 0.1;
  const EpisodeResult sim = tripod(ModelOptions{}, true), off = tripod(offset_only, true);
  ASSERT_EQ(sim.trajectory->size(), off.trajectory->size());
  double apart = 0;  // the largest distance between the two torsos' paths
  for (std::size_t i = 0; i < sim.trajectory->size(); ++i)
    apart = std::max(apart, std::hypot((*sim.trajectory)[i].x - (*off.trajectory)[i].x,
                                       (*sim.trajectory)[i].y - (*off.trajectory)[i].y));
  EXPECT_GT(apart, 0.005);
  ModelOptions weak;
  weak.leg_strength = {0.5, 0.5, 0.5, 1, 1, 1};  // the left legs
  EXPECT_NE(tripod(weak).reward, sim.reward);
}
