// The generated robot and terrain: masses, dimensions and joints as in hexapod.md, damages built
// into the model, the stairs where they should be.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <utility>

#include "mlei/core/error.hpp"
#include "mlei/tasks/hexapod/reality.hpp"
#include "mlei/tasks/hexapod/world.hpp"

using namespace mlei::tasks::hexapod;
constexpr double kPi = std::numbers::pi;

namespace {

// Foot centre in the torso frame with every joint at zero: the hip, then coxa + femur outward
// along the rest direction, then the tibia straight down.
void expected_foot(int leg, double tibia, double out[3]) {
  const double xs[] = {-0.13, -0.01, 0.11, 0.11, -0.01, -0.13};
  const double ys[] = {0.04, 0.08, 0.04, -0.04, -0.08, -0.04};
  const double yaw[] = {0.3, 0.0, -0.3, 0.3, 0.0, -0.3};
  const bool left = leg < 3;
  // Left legs extend along +y, right ones along -y, each turned by its rest yaw.
  const double dir_x = left ? -std::sin(yaw[leg]) : std::sin(yaw[leg]);
  const double dir_y = left ? std::cos(yaw[leg]) : -std::cos(yaw[leg]);
  out[0] = xs[leg] + 0.145 * dir_x;
  out[1] = ys[leg] + 0.145 * dir_y;
  out[2] = -tibia;
}

// Runs kinematics at the model's reference pose and returns a foot's centre relative to the torso.
std::array<double, 3> foot_in_torso(const World& w, int leg) {
  const mjModel* m = &w.model();
  DataPtr d(mj_makeData(m));
  mj_forward(m, d.get());
  const int g = w.foot_geoms()[leg];
  const int t = w.torso_body();
  return {d->geom_xpos[3 * g] - d->xpos[3 * t], d->geom_xpos[3 * g + 1] - d->xpos[3 * t + 1],
          d->geom_xpos[3 * g + 2] - d->xpos[3 * t + 2]};
}

}  // namespace

TEST(HexapodModel, MassesAndBodiesOfTheIntactRobot) {
  const World w(Environment::kFlat, {}, {});
  const mjModel* m = &w.model();
  EXPECT_EQ(m->nbody, 1 + 1 + 18);  // world, torso, 3 segments per leg
  EXPECT_EQ(m->nu, 18);
  EXPECT_EQ(m->njnt, 1 + 18);
  EXPECT_NEAR(m->body_mass[w.torso_body()], 1.031, 1e-12);
  for (int leg = 0; leg < 6; ++leg) {
    EXPECT_NEAR(m->body_mass[mj_name2id(m, mjOBJ_BODY, leg_body_name(leg, 0).c_str())], 0.02, 1e-12);
    EXPECT_NEAR(m->body_mass[mj_name2id(m, mjOBJ_BODY, leg_body_name(leg, 1).c_str())], 0.184, 1e-12);
    EXPECT_NEAR(m->body_mass[mj_name2id(m, mjOBJ_BODY, leg_body_name(leg, 2).c_str())], 0.04, 1e-12);
  }
  EXPECT_NEAR(mj_getTotalmass(m), 1.031 + 6 * (0.02 + 0.184 + 0.04), 1e-9);
  // The torso box is 0.24 x 0.20 x 0.04 and starts at z = 0.2.
  const int torso_geom = mj_name2id(m, mjOBJ_GEOM, "torso");
  EXPECT_NEAR(m->geom_size[3 * torso_geom + 0], 0.12, 1e-12);
  EXPECT_NEAR(m->geom_size[3 * torso_geom + 1], 0.10, 1e-12);
  EXPECT_NEAR(m->geom_size[3 * torso_geom + 2], 0.02, 1e-12);
  EXPECT_NEAR(m->body_pos[3 * w.torso_body() + 2], 0.2, 1e-12);
}

TEST(HexapodModel, JointLimitsAndFeet) {
  const World w(Environment::kFlat, {}, {});
  const mjModel* m = &w.model();
  for (int leg = 0; leg < 6; ++leg) {
    for (int j = 0; j < 3; ++j) {
      const int id = mj_name2id(m, mjOBJ_JOINT, joint_name(leg, j).c_str());
      ASSERT_GE(id, 0);
      const double limit = j == 0 ? kPi / 2 : kPi / 4;
      EXPECT_NEAR(m->jnt_range[2 * id], -limit, 1e-6);
      EXPECT_NEAR(m->jnt_range[2 * id + 1], limit, 1e-6);
    }
    EXPECT_NEAR(m->geom_size[3 * w.foot_geoms()[leg]], 0.025, 1e-12);
    double want[3];
    expected_foot(leg, 0.1275, want);
    const auto got = foot_in_torso(w, leg);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 1e-9) << "leg " << leg << " axis " << k;
  }
}

TEST(HexapodModel, PositiveKnee1LiftsTheFootOnBothSides) {
  const World w(Environment::kFlat, {}, {});
  const mjModel* m = &w.model();
  DataPtr d(mj_makeData(m));
  for (int leg : {1, 4}) d->qpos[w.joint_qpos()[leg * 3 + 1]] = 0.3;
  mj_forward(m, d.get());
  for (int leg : {1, 4}) {
    const double rel = d->geom_xpos[3 * w.foot_geoms()[leg] + 2] - d->xpos[3 * w.torso_body() + 2];
    EXPECT_GT(rel, -0.1275 + 0.02) << leg;
  }
}

TEST(HexapodModel, OnlyFeetCollideWithTheTerrain) {
  // Contacts come only from the predefined pairs: every foot against the ground and each of the
  // 5 hard steps, and no geom takes part in dynamic (broadphase) collisions.
  const World w(Environment::kHardStairs, parse_damage("remove:2"), {});
  const mjModel* m = &w.model();
  EXPECT_EQ(m->opt.collision, mjCOL_PAIR);
  for (int g = 0; g < m->ngeom; ++g) {
    EXPECT_EQ(m->geom_contype[g], 0) << g;
    EXPECT_EQ(m->geom_conaffinity[g], 0) << g;
  }
  ASSERT_EQ(m->npair, 5 * (1 + 5));
  std::set<std::pair<int, int>> pairs;
  for (int p = 0; p < m->npair; ++p) {
    // MuJoCo's compiler may swap the two geoms of a pair.
    const bool terrain_first = m->geom_bodyid[m->pair_geom1[p]] == 0;
    const int foot = terrain_first ? m->pair_geom2[p] : m->pair_geom1[p];
    const int terrain = terrain_first ? m->pair_geom1[p] : m->pair_geom2[p];
    EXPECT_NE(std::find(w.foot_geoms().begin(), w.foot_geoms().end(), foot), w.foot_geoms().end()) << p;
    EXPECT_EQ(m->geom_bodyid[terrain], 0) << p;
    EXPECT_EQ(m->pair_dim[p], 3) << p;
    EXPECT_DOUBLE_EQ(m->pair_friction[5 * p], 1.0) << p;
    pairs.insert({foot, terrain});
  }
  EXPECT_EQ(pairs.size(), static_cast<std::size_t>(m->npair));
}

TEST(HexapodModel, RemovedLegsAreGone) {
  const World w(Environment::kFlat, parse_damage("remove:1,remove:4"), {});
  const mjModel* m = &w.model();
  EXPECT_EQ(m->nbody, 2 + 12);
  EXPECT_EQ(m->nu, 12);
  EXPECT_LT(mj_name2id(m, mjOBJ_BODY, leg_body_name(1, 0).c_str()), 0);
  EXPECT_LT(mj_name2id(m, mjOBJ_JOINT, joint_name(4, 2).c_str()), 0);
  EXPECT_EQ(w.foot_geoms()[1], -1);
  EXPECT_EQ(w.actuators()[4 * 3], -1);
  EXPECT_GE(w.foot_geoms()[0], 0);
  EXPECT_NEAR(mj_getTotalmass(m), 1.031 + 4 * (0.02 + 0.184 + 0.04), 1e-9);
}

TEST(HexapodModel, ShortenedLegHasAHalfTibia) {
  const World w(Environment::kFlat, parse_damage("shorten:3,shorten:1"), {});
  for (int leg = 0; leg < 6; ++leg) {
    const bool short_leg = leg == 3 || leg == 1;
    double want[3];
    expected_foot(leg, short_leg ? 0.1275 * 0.5 : 0.1275, want);
    const auto got = foot_in_torso(w, leg);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 1e-9) << "leg " << leg << " axis " << k;
  }
}

// The reference's boxes (hexapod.md's stairs table): box i of length L_i centred on (cx_i, cz_i)
// with height h_box, i.e. x in [cx - L/2, cx + L/2] with its top at cz + h_box / 2.
TEST(HexapodModel, StairsAreWhereTheReferencePutsThem) {
  struct Case {
    Environment env;
    double length0, length_step, cx0, cx_step, box_height, rise;
  };
  for (const Case c : {Case{Environment::kEasyStairs, 2.8, 0.5, 1.9, 0.25, 0.08, 0.04},
                       Case{Environment::kMediumStairs, 2.6, 0.2, 1.8, 0.1, 0.10, 0.05},
                       Case{Environment::kHardStairs, 2.6, 0.25, 1.8, 0.125, 0.15, 0.075}}) {
    const World w(c.env, {}, {});
    const mjModel* m = &w.model();
    ASSERT_EQ(stair_boxes(c.env).size(), 5u);
    EXPECT_LT(mj_name2id(m, mjOBJ_GEOM, "step5"), 0);
    for (int i = 0; i < 5; ++i) {
      const double L = c.length0 - c.length_step * i, cx = c.cx0 + c.cx_step * i;
      const double top = c.rise * i + c.box_height / 2;
      const int g = mj_name2id(m, mjOBJ_GEOM, ("step" + std::to_string(i)).c_str());
      ASSERT_GE(g, 0);
      EXPECT_NEAR(m->geom_pos[3 * g] - m->geom_size[3 * g], cx - L / 2, 1e-9) << i;  // front edge
      EXPECT_NEAR(m->geom_pos[3 * g] + m->geom_size[3 * g], cx + L / 2, 1e-9) << i;  // back edge
      EXPECT_NEAR(2 * m->geom_size[3 * g + 1], 1.2, 1e-9);
      EXPECT_NEAR(m->geom_pos[3 * g + 2] + m->geom_size[3 * g + 2], top, 1e-9) << i;
      // On the step's tread (between its front edge and the next one) the terrain is its top.
      EXPECT_NEAR(w.terrain_height(cx - L / 2 + 0.05, 0.1), top, 1e-12) << i;
    }
    // The first step starts 0.5 m ahead; the plateau is the fifth step's top, up to its end.
    EXPECT_NEAR(stair_boxes(c.env).front().x_begin, 0.5, 1e-12);
    EXPECT_EQ(w.terrain_height(0.45, 0.0), 0.0);
    EXPECT_NEAR(w.terrain_height(3.0, 0.0), 5 * c.rise, 1e-12);
    EXPECT_EQ(w.terrain_height(1.0, 0.7), 0.0);  // beside the 1.2 m wide flight
  }
  const World flat(Environment::kFlat, {}, {});
  EXPECT_LT(mj_name2id(&flat.model(), mjOBJ_GEOM, "step0"), 0);
}

TEST(HexapodModel, SettlesAtRestFromTheStartHeight) {
  const World w(Environment::kFlat, {}, {});
  DataPtr d = w.make_settled_data();
  const double z = d->xpos[3 * w.torso_body() + 2];
  // Standing on vertical tibias: foot radius + tibia = 0.1525 below the hips, minus contact depth.
  EXPECT_NEAR(z, 0.1525, 0.01);
  for (int i = 0; i < w.model().nv; ++i) EXPECT_LT(std::abs(d->qvel[i]), 0.05) << i;
  EXPECT_EQ(d->time, 0.0);
}

TEST(HexapodModel, RefusesBadOptions) {
  ModelOptions o;
  o.time_step = 0;
  EXPECT_THROW(World(Environment::kFlat, {}, o), mlei::InputError);
  o = {};
  o.solver = "Gauss";
  EXPECT_THROW(World(Environment::kFlat, {}, o), mlei::InputError);
}

// The realities: "simulator" is the map simulator exactly; "default" changes the documented
// factors, among them the masses, which reach the compiled model.
TEST(HexapodModel, RealitiesAndTheirMasses) {
  const ModelOptions sim = reality_model("simulator");
  EXPECT_EQ(robot_mjcf(Environment::kFlat, {}, sim), robot_mjcf(Environment::kFlat, {}, ModelOptions{}));
  EXPECT_EQ(describe_reality(sim), "the map simulator");
  const ModelOptions real = reality_model("default");
  EXPECT_EQ(describe_reality(real),
            "dt 0.002, servo_kp 20, servo_force_limit 4.25, speed_limit 5.95, friction 0.7, torso_mass_scale 1.1, "
            "leg_mass_scale 1.05");
  const World w(Environment::kFlat, {}, real);
  const mjModel* m = &w.model();
  EXPECT_NEAR(m->body_mass[w.torso_body()], 1.1 * 1.031, 1e-12);
  EXPECT_NEAR(m->body_mass[mj_name2id(m, mjOBJ_BODY, leg_body_name(0, 1).c_str())], 1.05 * 0.184, 1e-12);
  EXPECT_NEAR(m->opt.timestep, 0.002, 1e-15);
  EXPECT_THROW(reality_model("mars"), mlei::InputError);
  ModelOptions o;
  o.leg_mass_scale = 0;
  EXPECT_THROW(World(Environment::kFlat, {}, o), mlei::InputError);
}
