// `mlei map-elites`: bad options give exit code 2 and an error naming the option; output files.
#include <gtest/gtest.h>

#include "mlei/io/map_file.hpp"
#include "run_mlei.hpp"

namespace fs = std::filesystem;
using namespace mlei;

namespace {

struct Outcome {
  int code;
  std::string log;
};

Outcome mlei_run(const fs::path& dir, std::vector<std::string> args) {
  args.insert(args.begin(), "map-elites");
  int code = test::run_mlei(args, dir / "log.txt");
  return {code, test::read_text(dir / "log.txt")};
}

}  // namespace

TEST(MapElitesCli, BadOptionsAreUsageErrorsNamingTheOption) {
  fs::path dir = test::fresh_dir("mlei_me_cli");
  std::string out = (dir / "m.bin").string(), ck = (dir / "ck.bin").string();
  struct Case {
    std::vector<std::string> args;
    std::string fragment;
  };
  std::vector<Case> cases = {
      {{"--task", "nope", "--out", out}, "--task"},
      {{"--out", (dir / "m.xyz").string()}, "--out"},
      {{"--out", out, "--resume"}, "--resume needs --checkpoint"},
      {{"--out", out, "--resume", "--checkpoint", ck}, "does not exist"},
      {{"--out", out, "--batch", "0"}, "'batch' must be >= 1"},
      {{"--out", out, "--mutation", "gaussian"}, "'mutation'"},
      {{"--out", out, "--mutation-rate", "2"}, "'mutation_rate' must be in [0, 1]"},
      {{"--out", out, "--arm-dofs", "0"}, "--arm-dofs"},
      {{"--out", out, "--checkpoint-every", "0"}, "--checkpoint-every"},
      {{"--out", out, "--evaluations", "0"}, "--evaluations"},
      {{"--out", out, "--cvt", "-1"}, "--cvt"},
      {{"--out", out, "--cvt", "many"}, "--cvt"},
      {{"--out", out, "--cvt", "100", "--cvt-samples", "50"}, "--cvt-samples"},
      {{"--out", out, "--cvt-samples", "0"}, "--cvt-samples"},
      {{"--out", out, "--emitters", "cma"},
       "'emitters': emitters: unknown emitter 'cma' (expected mutation, iso-line, cma-me or cma-mae)"},
      {{"--out", out, "--emitters", "cma-me:15", "--batch", "10"}, "cannot be shared among 15 emitters"},
      {{"--out", out, "--emitters", "[{\"kind\": \"iso-line\", \"sigma\": 1}]"}, "unknown emitter key"},
      {{"--out", out, "--emitters", "cma-mae", "--archive-learning-rate", "1.5"},
       "'archive_learning_rate' must be in (0, 1]"},
      {{"--out", out, "--task", "sphere", "--projection-dims", "7"}, "must be even"},
  };
  for (const Case& c : cases) {
    Outcome o = mlei_run(dir, c.args);
    EXPECT_EQ(o.code, 2) << c.fragment << ": " << o.log;
    EXPECT_NE(o.log.find(c.fragment), std::string::npos) << o.log;
  }
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

TEST(MapElitesCli, WritesMapStatsAndCheckpointAndRefusesToOverwriteACheckpoint) {
  fs::path dir = test::fresh_dir("mlei_me_cli_files");
  std::string out = (dir / "m.txt").string(), ck = (dir / "ck.bin").string(), stats = (dir / "s.csv").string();
  std::vector<std::string> args = {"--evaluations", "1000", "--batch", "100", "--arm-bins", "10", "--out", out,
                                   "--checkpoint",  ck,     "--stats", stats, "--quiet"};
  Outcome o = mlei_run(dir, args);
  ASSERT_EQ(o.code, 0) << o.log;
  qd::GridArchive map = io::load_map(out);
  EXPECT_EQ(map.cells(), 100u);
  EXPECT_EQ(map.genome_size(), 5);
  EXPECT_GT(map.size(), 10u);
  std::string csv = test::read_text(stats);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "batch,evaluations,alive,dead,failed,added,improved,cells_filled,coverage,qd_score,best_reward,elapsed_s,"
            "evaluation_s");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 9);  // batch 0 of 200, then 8 of 100
  EXPECT_NE(o.log.find("1000 evaluations"), std::string::npos) << o.log;
  // Running again without --resume would destroy the saved run.
  Outcome again = mlei_run(dir, args);
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.log.find("already exists"), std::string::npos) << again.log;
  fs::remove_all(dir);
}

// --cvt K: the arm's end-effector box cut into K Voronoi cells; a resume needs the same K and
// ends with the map of the uninterrupted run.
TEST(MapElitesCli, CvtBuildsAMapOfKCellsAndResumesOnlyWithTheSameK) {
  fs::path dir = test::fresh_dir("mlei_me_cli_cvt");
  const std::string out = (dir / "m.bin").string(), ck = (dir / "ck.bin").string();
  auto args = [&](const std::string& evaluations, const std::string& cvt, const std::string& map) {
    // clang-format off
    return std::vector<std::string>{"--evaluations", evaluations, "--batch", "100", "--cvt", cvt,
                                    "--cvt-samples", "5000", "--seed", "3", "--out", map, "--quiet"};
    // clang-format on
  };
  Outcome whole = mlei_run(dir, args("800", "50", out));
  ASSERT_EQ(whole.code, 0) << whole.log;
  qd::GridArchive map = io::load_map(out);
  EXPECT_TRUE(map.shape().is_cvt());
  EXPECT_EQ(map.cells(), 50u);
  EXPECT_EQ(map.dims(), 2);
  EXPECT_GT(map.size(), 10u);
  EXPECT_NE(whole.log.find("of 50 (coverage"), std::string::npos) << whole.log;

  const std::string part = (dir / "part.bin").string();
  std::vector<std::string> first = args("400", "50", part);
  first.insert(first.end(), {"--checkpoint", ck});
  Outcome o = mlei_run(dir, first);
  ASSERT_EQ(o.code, 0) << o.log;
  std::vector<std::string> other_k = args("800", "40", part);
  other_k.insert(other_k.end(), {"--checkpoint", ck, "--resume"});
  Outcome refused = mlei_run(dir, other_k);
  EXPECT_EQ(refused.code, 2) << refused.log;
  EXPECT_NE(refused.log.find("cvt=50"), std::string::npos) << refused.log;
  std::vector<std::string> same_k = args("800", "50", part);
  same_k.insert(same_k.end(), {"--checkpoint", ck, "--resume"});
  Outcome resumed = mlei_run(dir, same_k);
  ASSERT_EQ(resumed.code, 0) << resumed.log;
  EXPECT_EQ(test::read_text(part), test::read_text(out));
  fs::remove_all(dir);
}
