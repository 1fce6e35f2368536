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
      {{"--out", out, "--batch", "0"}, "--batch"},
      {{"--out", out, "--mutation", "gaussian"}, "--mutation"},
      {{"--out", out, "--mutation-rate", "2"}, "mutation rate"},
      {{"--out", out, "--arm-dofs", "0"}, "--arm-dofs"},
      {{"--out", out, "--checkpoint-every", "0"}, "--checkpoint-every"},
      {{"--out", out, "--evaluations", "0"}, "--evaluations"},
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
                                   "--checkpoint", ck, "--stats", stats, "--quiet"};
  Outcome o = mlei_run(dir, args);
  ASSERT_EQ(o.code, 0) << o.log;
  qd::GridArchive map = io::load_map(out);
  EXPECT_EQ(map.cells(), 100u);
  EXPECT_EQ(map.genome_size(), 5);
  EXPECT_GT(map.size(), 10u);
  std::string csv = test::read_text(stats);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "batch,evaluations,alive,dead,failed,added,improved,cells_filled,coverage,qd_score,best_reward,elapsed_s");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 9);  // batch 0 of 200, then 8 of 100
  EXPECT_NE(o.log.find("1000 evaluations"), std::string::npos) << o.log;
  // Running again without --resume would destroy the saved run.
  Outcome again = mlei_run(dir, args);
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.log.find("already exists"), std::string::npos) << again.log;
  fs::remove_all(dir);
}
