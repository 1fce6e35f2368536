// `mlei hexapod run`, `reality-check` and `reality-gap` with realities as data, end to end: a file
// of factors runs what the library runs, several realities make one table, and a bad spec, file or
// factor is refused with exit code 2 before anything runs.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "mlei/tasks/hexapod/episode.hpp"
#include "mlei/tasks/hexapod/reality.hpp"
#include "run_mlei.hpp"

namespace fs = std::filesystem;
using mlei::test::CliResult;
using mlei::test::run_mlei;
namespace hx = mlei::tasks::hexapod;

namespace {

const std::string kFixture = std::string(MLEI_SHARED_DIR) + "/fixtures/ite_nature2015_archive0.dat";

std::string tripod_text() {
  const mlei::Vector g = hx::tripod_gait_36();
  std::string text;
  char number[32];
  for (Eigen::Index i = 0; i < g.size(); ++i) {
    std::snprintf(number, sizeof number, "%.17g", g[i]);
    text += (i ? " " : "") + std::string(number);
  }
  return text;
}

bool has(const CliResult& r, const std::string& text) { return r.out.find(text) != std::string::npos; }

}  // namespace

TEST(RealityCli, RunTakesAFileOfFactors) {
  const fs::path dir = mlei::test::fresh_dir("mlei_reality_cli_run");
  const std::string file = (dir / "robot.json").string();
  std::ofstream(file) << R"({"friction": 0.8, "joint_offset": [0.05, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0],
                            "leg_strength": 0.9})";
  const CliResult r =
      run_mlei({"hexapod", "run", "--ctrl", "36", "--params", tripod_text(), "--duration", "2", "--reality", file});
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(has(r, "reality: " + file + "\n")) << r.out;
  EXPECT_TRUE(has(r,
                  "physics: friction 0.8, joint_offset rms 0.012 rad, max 0.05 (hip0), leg_strength 0.9 0.9 0.9 "
                  "0.9 0.9 0.9\n"))
      << r.out;
  hx::EpisodeOptions o;
  o.duration = 2;
  const hx::EpisodeResult expected =
      hx::simulate(hx::Scenario(hx::Environment::kFlat, {}, hx::ControllerKind::k36, hx::reality_model(file)),
                   hx::tripod_gait_36(), o);
  char reward[64];
  std::snprintf(reward, sizeof reward, "reward: %.6g\n", expected.reward);
  EXPECT_TRUE(has(r, reward)) << reward << r.out;
  // A flag still overrides the file's factor.
  const CliResult flag = run_mlei({"hexapod", "run", "--ctrl", "36", "--params", tripod_text(), "--duration", "1",
                                   "--reality", file, "--friction", "0.6"});
  ASSERT_EQ(flag.code, 0) << flag.out;
  EXPECT_TRUE(has(flag, "physics: friction 0.6, joint_offset")) << flag.out;
  fs::remove_all(dir);
}

TEST(RealityCli, BadSpecsFilesAndFactorsAreUsageErrors) {
  const fs::path dir = mlei::test::fresh_dir("mlei_reality_cli_bad");
  const std::string file = (dir / "bad.json").string();
  std::ofstream(file) << R"({"servo_kp": 12, "leg_strength": [1, 1, 1]})";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"random:x", "reality 'random:x': SEED must be an unsigned integer"},
      {"martian", "reality 'martian' is unknown: give a preset (simulator, default), random:SEED or a JSON file"},
      {file, "\"leg_strength\" has 3 values: give one number for all, or 6 (one per leg, 0..5)"},
  };
  for (const auto& [spec, message] : cases) {
    const CliResult r = run_mlei({"hexapod", "run", "--ctrl", "36", "--params", tripod_text(), "--reality", spec});
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_TRUE(has(r, message)) << r.out;
    EXPECT_FALSE(has(r, "reward:")) << r.out;
  }
  const CliResult flag = run_mlei({"hexapod", "run", "--ctrl", "36", "--params", tripod_text(), "--servo-kp", "0.5"});
  EXPECT_EQ(flag.code, 2) << flag.out;
  EXPECT_TRUE(has(flag, "--servo-kp 0.5 is outside its allowed range [1, 100] N m/rad")) << flag.out;
  // reality-check resolves every reality before it reads the map (none here) or runs a gait.
  const CliResult check =
      run_mlei({"hexapod", "reality-check", "--map", (dir / "none.bin").string(), "--reality", "default,random:2..1"});
  EXPECT_EQ(check.code, 2) << check.out;
  EXPECT_TRUE(has(check, "random:2..1': A must be <= B")) << check.out;
  // reality-gap refuses it before it builds a single map.
  const CliResult gap = run_mlei({"hexapod", "reality-gap", "--maps", (dir / "maps").string(), "--out",
                                  (dir / "out").string(), "--reality", file, "--quiet"});
  EXPECT_EQ(gap.code, 2) << gap.out;
  EXPECT_TRUE(has(gap, "leg_strength")) << gap.out;
  EXPECT_FALSE(fs::exists(dir / "maps") && !fs::is_empty(dir / "maps"));
  fs::remove_all(dir);
}

TEST(RealityCli, RealityCheckOfSeveralRealitiesIsOneTable) {
  const fs::path dir = mlei::test::fresh_dir("mlei_reality_cli_check");
  const std::string csv = (dir / "gaps.csv").string();
  const CliResult many =
      run_mlei({"hexapod", "reality-check", "--map", kFixture, "--ctrl", "36", "--gaits", "4", "--quiet", "--reality",
                "simulator,random:1..2", "--reality", "default", "--out", csv});
  ASSERT_EQ(many.code, 0) << many.out;
  EXPECT_TRUE(has(many, "4 gaits of " + kFixture + " (flat, none, 36 controller) in 4 realities")) << many.out;
  EXPECT_TRUE(has(many,
                  "reality    Spearman rho  median distance (m)  median loss (m)  fell only in reality  best tenth "
                  "kept\n"))
      << many.out;
  // The simulator against itself: no gap, whatever the gaits.
  EXPECT_TRUE(has(many, "\nsimulator         1.000")) << many.out;
  for (const char* row : {"\nrandom:1   ", "\nrandom:2   ", "\ndefault    "}) EXPECT_TRUE(has(many, row)) << row;
  EXPECT_TRUE(has(many, "\nrandom:2   dt 0.002, servo_kp ")) << many.out;  // what each reality is
  EXPECT_EQ(mlei::test::read_text(csv).substr(0, 32), "reality,cell,simulator,distance\n");
  // One reality: the output it always had.
  const CliResult one =
      run_mlei({"hexapod", "reality-check", "--map", kFixture, "--ctrl", "36", "--gaits", "4", "--quiet"});
  ASSERT_EQ(one.code, 0) << one.out;
  EXPECT_TRUE(has(one, "reality 'default': dt 0.002, servo_kp 20,")) << one.out;
  EXPECT_TRUE(has(one, "Spearman rho between the two: ")) << one.out;
  EXPECT_TRUE(has(one, "fell only in the reality: ")) << one.out;
  fs::remove_all(dir);
}

// A tiny reality gap (its sessions `mlei session` processes), then the same run from its setup.json
// with the sessions in the command's own process (--in-process): the same trials; a bad file is
// refused.
TEST(RealityCli, RealityGapRunsAgainFromItsSetup) {
  const fs::path dir = mlei::test::fresh_dir("mlei_reality_cli_gap");
  const std::vector<std::string> tiny = {"--maps-per-situation", "3",
                                         "--map-evaluations",    "40",
                                         "--maps-per-replicate", "2",
                                         "--replicates",         "2",
                                         "--iterations",         "2",
                                         "--test-iterations",    "2",
                                         "--variants",           "ei-intact,mlei",
                                         "--no-plots",           "--quiet"};
  std::vector<std::string> first = {"hexapod", "reality-gap",           "--maps", (dir / "maps").string(),
                                    "--out",   (dir / "first").string()};
  first.insert(first.end(), tiny.begin(), tiny.end());
  const CliResult run = run_mlei(first);
  ASSERT_EQ(run.code, 0) << run.out;
  fs::copy_file(dir / "first" / "setup.json", dir / "setup.json");
  const CliResult again =
      run_mlei({"hexapod", "reality-gap", "--config", (dir / "setup.json").string(), "--maps", (dir / "maps").string(),
                "--out", (dir / "again").string(), "--in-process", "--no-plots", "--quiet"});
  ASSERT_EQ(again.code, 0) << again.out;
  EXPECT_TRUE(fs::exists(dir / "first" / "sessions" / "default" / "rear-leg-removed" / "mlei" / "replicate-0" /
                         "stderr.log"));  // a process ran it
  EXPECT_FALSE(fs::exists(dir / "again" / "sessions" / "default" / "rear-leg-removed" / "mlei" / "replicate-0" /
                          "stderr.log"));
  EXPECT_EQ(mlei::test::read_text(dir / "again" / "trials.csv"), mlei::test::read_text(dir / "first" / "trials.csv"));
  const std::string setup = mlei::test::read_text(dir / "again" / "setup.json");
  EXPECT_NE(setup.find("\"replicates\": 2,"), std::string::npos) << setup;
  std::ofstream(dir / "bad.json") << "{\"realities\": [\"random:2..1\"]}";
  const CliResult bad = run_mlei({"hexapod", "reality-gap", "--config", (dir / "bad.json").string(), "--maps",
                                  (dir / "maps").string(), "--out", (dir / "bad").string(), "--quiet"});
  EXPECT_EQ(bad.code, 2) << bad.out;
  EXPECT_TRUE(has(bad, "reality gap options: 'realities':")) << bad.out;
  fs::remove_all(dir);
}
