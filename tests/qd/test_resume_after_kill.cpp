// A run of the `mlei` binary killed with SIGKILL and resumed from its checkpoint ends with the
// same map and statistics as an uninterrupted run with the same seed and budget.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <functional>
#include <thread>

#include "mlei/io/map_file.hpp"
#include "mlei/qd/checkpoint.hpp"
#include "run_mlei.hpp"

namespace fs = std::filesystem;
using namespace mlei;
using test::kMlei;

namespace {

// The statistics without the two time columns (elapsed_s, evaluation_s), which differ between runs.
std::string without_times(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  while (std::getline(in, line)) {
    line = line.substr(0, line.rfind(','));
    out += line.substr(0, line.rfind(',')) + "\n";
  }
  return out;
}

// The emitters of the run: the paper's mutation by default; the CMA-MAE test sets three CMA-MAE
// emitters, whose CMA-ES states the checkpoint must carry across the kill.
std::string emitters = "mutation";

std::vector<std::string> common(const fs::path& dir, const std::string& budget, const std::string& name) {
  return {"map-elites", "--task", "arm", "--arm-bins", "30", "--batch", "100", "--initial", "150", "--seed", "11",
          "--threads", "2", "--quiet", "--evaluations", budget, "--out", (dir / (name + ".bin")).string(),
          "--stats", (dir / (name + ".csv")).string(), "--emitters", emitters};
}

// Starts a run with a budget it cannot finish, checkpointing every `every` batches.
pid_t spawn_endless_run(const fs::path& dir, const fs::path& ckpt, const char* every, const fs::path& log) {
  std::vector<std::string> args = common(dir, "2000000000", "run");
  for (const char* a : {"--checkpoint", ckpt.c_str(), "--checkpoint-every", every}) args.push_back(a);
  return test::spawn_mlei(args, log);
}

// Polls `done` every 5 ms, for at most two minutes.
void wait_until(const std::function<bool()>& done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!done() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

void kill_and_resume(const std::string& name) {
  ASSERT_TRUE(fs::exists(kMlei)) << kMlei;
  fs::path dir = test::fresh_dir(name);
  fs::path ckpt = dir / "run.ckpt";

  // Checkpointing every batch, killed once it has a few.
  pid_t pid = spawn_endless_run(dir, ckpt, "1", dir / "killed.log");
  wait_until([&] {  // the checkpoint is written atomically: never half written
    return fs::exists(ckpt) && qd::read_checkpoint(ckpt).state.batches >= 4;
  });
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << test::read_text(dir / "killed.log");
  ASSERT_FALSE(fs::exists(dir / "run.bin"));
  qd::Checkpoint cp = qd::read_checkpoint(ckpt);
  ASSERT_GE(cp.state.batches, 4u);

  // Resume to a budget some batches beyond the checkpoint, not a multiple of the batch size.
  std::string budget = std::to_string(cp.state.counters.evaluations + 1234);
  std::vector<std::string> resume = common(dir, budget, "run");
  for (const char* a : {"--checkpoint", ckpt.c_str(), "--resume"}) resume.push_back(a);
  ASSERT_EQ(test::run_mlei(resume, dir / "resume.log"), 0) << test::read_text(dir / "resume.log");
  ASSERT_EQ(test::run_mlei(common(dir, budget, "whole"), dir / "whole.log"), 0) << test::read_text(dir / "whole.log");

  qd::GridArchive resumed = io::load_map(dir / "run.bin"), whole = io::load_map(dir / "whole.bin");
  EXPECT_GT(whole.size(), 100u);
  EXPECT_TRUE(resumed == whole);
  EXPECT_EQ(without_times(test::read_text(dir / "run.csv")), without_times(test::read_text(dir / "whole.csv")));
  EXPECT_EQ(qd::read_checkpoint(ckpt).state.counters.evaluations, std::stoull(budget));

  // Another seed cannot resume this checkpoint.
  std::vector<std::string> wrong = common(dir, budget, "wrong");
  wrong[10] = "12";
  for (const char* a : {"--checkpoint", ckpt.c_str(), "--resume"}) wrong.push_back(a);
  EXPECT_EQ(test::run_mlei(wrong, dir / "wrong.log"), 2);
  EXPECT_NE(test::read_text(dir / "wrong.log").find("seed 11"), std::string::npos)
      << test::read_text(dir / "wrong.log");
  fs::remove_all(dir);
}

}  // namespace

TEST(ResumeAfterKill, EqualsUninterruptedRun) { kill_and_resume("mlei_resume"); }

TEST(ResumeAfterKill, CmaMaeEmittersResumeWithTheirState) {
  emitters = "cma-mae:3";
  kill_and_resume("mlei_resume_cma");
  emitters = "mutation";
}

// SIGTERM (and SIGINT) stop the run after the batch in progress: the checkpoint and the map so far
// are written, the exit code is 130, and --resume ends with the map of an uninterrupted run.
TEST(ResumeAfterKill, SigtermStopsGracefullyAndResumes) {
  fs::path dir = test::fresh_dir("mlei_sigterm");
  fs::path ckpt = dir / "run.ckpt";
  // Checkpoints only every 1000 batches: what the stop saves is the stop's own checkpoint.
  pid_t pid = spawn_endless_run(dir, ckpt, "1000", dir / "stopped.log");
  wait_until([&] { return fs::exists(dir / "run.csv"); });
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // a few batches
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  int status = 0;
  waitpid(pid, &status, 0);
  const std::string log = test::read_text(dir / "stopped.log");
  ASSERT_TRUE(WIFEXITED(status)) << log;
  EXPECT_EQ(WEXITSTATUS(status), 130) << log;
  EXPECT_NE(log.find("--resume"), std::string::npos) << log;
  ASSERT_TRUE(fs::exists(dir / "run.bin")) << log;  // the map so far
  const qd::Checkpoint cp = qd::read_checkpoint(ckpt);
  EXPECT_TRUE(io::load_map(dir / "run.bin") == cp.state.archive);

  const std::string budget = std::to_string(cp.state.counters.evaluations + 250);
  std::vector<std::string> resume = common(dir, budget, "run");
  for (const char* a : {"--checkpoint", ckpt.c_str(), "--resume"}) resume.push_back(a);
  ASSERT_EQ(test::run_mlei(resume, dir / "resume.log"), 0) << test::read_text(dir / "resume.log");
  ASSERT_EQ(test::run_mlei(common(dir, budget, "whole"), dir / "whole.log"), 0) << test::read_text(dir / "whole.log");
  EXPECT_TRUE(io::load_map(dir / "run.bin") == io::load_map(dir / "whole.bin"));
  fs::remove_all(dir);
}
