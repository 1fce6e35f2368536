// Checkpoint files: exact round trip, and every kind of damage gives an error naming the file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "mlei/core/error.hpp"
#include "mlei/qd/checkpoint.hpp"
#include "mlei/qd/local_evaluation.hpp"
#include "mlei/qd/run.hpp"
#include "mlei/tasks/arm_repertoire.hpp"

using namespace mlei;
using namespace mlei::qd;
namespace fs = std::filesystem;

namespace {

Checkpoint sample() {
  tasks::ArmRepertoire arm({.dofs = 4, .bins = 10});
  MapElitesOptions o;
  o.initial = 30;
  o.batch = 10;
  o.variation.kind = MutationKind::kPolynomial;
  o.variation.eta = 7.5;
  MapElites me(GridArchive(arm.grid(), arm.genome_size()), o, 99);
  Evaluator eval = [&](const Vector& g) -> EvaluationResult {
    if (g[0] > 0.9) throw std::runtime_error("too far");
    return arm.evaluate(g);
  };
  RunOptions ro;
  ro.evaluations = 200;
  run_map_elites(me, [&](const std::vector<Vector>& g) { return evaluate_batch(g, eval, 1); }, ro);
  return Checkpoint{me.state(), arm.describe(), 200, 12.5};
}

void expect_error(const std::string& bytes, const std::string& fragment) {
  try {
    parse_checkpoint(bytes, "ck.bin");
    FAIL() << "no error for " << fragment;
  } catch (const InputError& e) {
    std::string what = e.what();
    EXPECT_NE(what.find("ck.bin"), std::string::npos) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

}  // namespace

TEST(Checkpoint, RoundTripIsExact) {
  Checkpoint cp = sample();
  ASSERT_GT(cp.state.counters.failed, 0u);
  fs::path path = fs::path(testing::TempDir()) / "mlei_checkpoint_roundtrip.bin";
  write_checkpoint(path, cp);
  Checkpoint back = read_checkpoint(path);
  EXPECT_TRUE(back.state.archive == cp.state.archive);
  EXPECT_EQ(back.state.options, cp.state.options);
  EXPECT_EQ(back.state.seed, 99u);
  EXPECT_EQ(back.state.batches, cp.state.batches);
  EXPECT_EQ(back.state.counters, cp.state.counters);
  EXPECT_EQ(back.task, "arm dofs=4 bins=10");
  EXPECT_EQ(back.budget, 200u);
  EXPECT_EQ(back.elapsed_seconds, 12.5);
  fs::remove(path);
}

TEST(Checkpoint, DamagedFilesAreRefused) {
  std::string good = serialize_checkpoint(sample());
  expect_error("", "bad magic");
  expect_error("MLEICKPX" + good.substr(8), "bad magic");
  expect_error(good.substr(0, good.size() - 1), "truncated");
  expect_error(good + "x", "trailing");
  std::string flipped = good;
  flipped[good.size() / 2] ^= 0x10;
  expect_error(flipped, "checksum");
  std::string version = good;
  version[8] = 7;
  expect_error(version, "version 7");
  EXPECT_THROW(read_checkpoint("/nonexistent/ck.bin"), InputError);
}

TEST(Checkpoint, ResumeRefusesAnotherTaskOrOptions) {
  Checkpoint cp = sample();
  const MapElitesOptions& o = cp.state.options;
  const CellLayout& g = cp.state.archive.shape();
  EXPECT_NO_THROW(check_resumable(cp, "ck", cp.task, o, 99, g, 4));
  auto refused = [&](const std::string& task, const MapElitesOptions& opt, std::uint64_t seed, int genome,
                     const std::string& fragment) {
    try {
      check_resumable(cp, "ck", task, opt, seed, g, genome);
      ADD_FAILURE() << "accepted: " << fragment;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  refused("arm dofs=5 bins=10", o, 99, 4, "task 'arm dofs=4 bins=10'");
  refused(cp.task, o, 98, 4, "seed 99");
  MapElitesOptions other = o;
  other.batch = 11;
  refused(cp.task, other, 99, 4, "batches of 10");
  other = o;
  other.variation.rate = 0.1;
  refused(cp.task, other, 99, 4, "mutation");
  refused(cp.task, o, 99, 5, "genome size");
}

TEST(Checkpoint, TrimStatsKeepsRowsBeforeTheCheckpoint) {
  fs::path path = fs::path(testing::TempDir()) / "mlei_trim_stats.csv";
  {
    std::ofstream out(path);
    out << "batch,x\n0,a\n1,b\n2,c\n3,d\n4,cut-by-a-ki";
  }
  trim_stats_file(path, 3);
  std::ifstream in(path);
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(all, "batch,x\n0,a\n1,b\n2,c\n");
  fs::remove(path);
}

TEST(Checkpoint, FileRulesOfARun) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("mlei_ck_rules_" + std::to_string(::getpid()) + ".ckpt");
  std::filesystem::remove(path);
  EXPECT_NO_THROW(check_checkpoint_file(path, false));  // a new run, a new file
  try {
    check_checkpoint_file(path, true);
    ADD_FAILURE() << "resuming a missing checkpoint must fail";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "progress";
  EXPECT_NO_THROW(check_checkpoint_file(path, true));
  try {
    check_checkpoint_file(path, false);
    ADD_FAILURE() << "a new run must not overwrite a checkpoint";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("already exists"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}
