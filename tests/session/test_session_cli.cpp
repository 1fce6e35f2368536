// `mlei session` as a client drives it: the real process, its stdin and stdout piped. What a robot
// owner's own client can send (any bytes, blank lines), a second process on a live session's
// folder, and a journal cut by a crash.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "run_mlei.hpp"
#include "session_process.hpp"

using namespace mlei;
using cli::SessionClient;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

#define EXPECT_CONTAINS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

std::vector<std::string> box_args(const fs::path& dir) {
  return {"--dir", dir.string(), "--lower", "0,0", "--upper", "1,1", "--seed", "3"};
}

double robot(const json& trial) {
  double r = 0;
  for (const json& v : trial.at("x")) r -= (v.get<double>() - 0.3) * (v.get<double>() - 0.3);
  return r;
}

// Asks and tells until `trials` were told; the last response.
json tell_up_to(SessionClient& p, int trials) {
  json told;
  for (int t = p.call({{"op", "status"}}).at("trials").get<int>(); t < trials; ++t) {
    const json trial = p.call({{"op", "ask"}});
    told = p.call({{"op", "tell"}, {"id", trial.at("id")}, {"reward", robot(trial)}});
    EXPECT_EQ(told.at("ok"), true) << told.dump();
  }
  return told;
}

std::string error_of(SessionClient& p, const std::string& line) {
  const json r = p.call_line(line);
  EXPECT_EQ(r.at("ok"), false) << line;
  return r.value("error", "");
}

}  // namespace

// Every line gets one JSON answer, and none of them ends or changes the session.
TEST(SessionCliInput, AnyBytesGetAJsonErrorAndTheSessionGoesOn) {
  const fs::path dir = test::fresh_dir("mlei_session_bytes");
  SessionClient p(test::kMlei, box_args(dir / "s"), dir / "stderr.txt");
  tell_up_to(p, 1);
  EXPECT_CONTAINS(error_of(p, "{\"op\":\"status\",\"k\":\"\xff\"}"), "field \"k\": the request is not UTF-8");
  EXPECT_CONTAINS(error_of(p, std::string("\xff\xfe\x00\x01", 4)), "not UTF-8: byte 0xFF at column 1");
  EXPECT_CONTAINS(error_of(p, ""), "empty request");  // a blank line is answered, not swallowed
  EXPECT_CONTAINS(error_of(p, "   \t"), "empty request");
  EXPECT_CONTAINS(error_of(p, "\r"), "empty request");
  EXPECT_CONTAINS(error_of(p, R"({"op":"status","k":NaN})"), "field \"k\": NaN is not a JSON number");
  EXPECT_CONTAINS(error_of(p, R"({"op":"tell","id":2,"reward":1e400})"), "field \"reward\": the number 1e400");
  EXPECT_CONTAINS(error_of(p, R"({"op":"tell","id":2,"reward":1,"predictions":[NaN]})"),
                  "field \"predictions[0]\": NaN is not a JSON number");
  EXPECT_CONTAINS(error_of(p, std::string("{\"op\":\"ask\"\0}", 13)), "malformed JSON");
  // Lines of random bytes (no newline in them): each one answered.
  std::mt19937 rng(23);
  for (int i = 0; i < 200; ++i) {
    std::string line(1 + rng() % 60, ' ');
    for (char& c : line) {
      do c = static_cast<char>(rng() & 0xFF);
      while (c == '\n');
    }
    if (i % 2) line = "{\"op\":\"tell\",\"id\":2,\"reward\":" + line;  // well-started, then garbage
    EXPECT_EQ(p.call_line(line).at("ok"), false) << i;
  }
  // Nothing was told by any of it, and the session works as before.
  const json status = p.call({{"op", "status"}});
  EXPECT_EQ(status.at("trials"), 1);
  EXPECT_EQ(tell_up_to(p, 2).at("id"), 2);
  EXPECT_EQ(p.finish(), 0);  // stdin closed: a clean exit
  EXPECT_EQ(test::read_text(dir / "stderr.txt"), "");
}

// A second process on a live session's folder is refused at start, naming the folder and the pid;
// once the holder is dead (SIGKILL, no cleanup), its lock does not block the resume.
TEST(SessionCliLock, ASecondProcessIsRefusedAndADeadOnesLockIsNot) {
  const fs::path dir = test::fresh_dir("mlei_session_lock");
  const fs::path d = dir / "s";
  auto live = std::make_unique<SessionClient>(test::kMlei, box_args(d));
  tell_up_to(*live, 2);
  const std::string pid = std::to_string(live->pid());
  for (const std::vector<std::string>& second :
       {std::vector<std::string>{"session", "--dir", d.string(), "--resume"},
        std::vector<std::string>{"session", "--dir", d.string(), "--lower", "0,0", "--upper", "1,1"}}) {
    const test::CliResult refused = test::run_mlei(second);
    EXPECT_EQ(refused.code, 2) << refused.out;
    EXPECT_CONTAINS(refused.out, d.string() + " is in use by another mlei session (pid " + pid + ")");
  }
  // The refused processes changed nothing: the live session goes on, its journal intact.
  EXPECT_EQ(tell_up_to(*live, 3).at("id"), 3);
  live->kill();
  live.reset();
  ASSERT_TRUE(fs::exists(d / "session.lock"));  // left behind by the killed process, with its pid
  SessionClient resumed(test::kMlei, {"--dir", d.string(), "--resume"});
  EXPECT_EQ(resumed.call({{"op", "status"}}).at("trials"), 3);
  EXPECT_EQ(tell_up_to(resumed, 4).at("id"), 4);
}

// The journal's last line cut by a crash: dropped, and said on stderr with the line and what was
// dropped; a whole last entry that only lacks its newline is kept.
TEST(SessionCliJournal, ATornTailIsDroppedAndSaidAWholeLastEntryIsKept) {
  const fs::path dir = test::fresh_dir("mlei_session_torn");
  json expected;
  {
    SessionClient p(test::kMlei, box_args(dir / "whole"));
    tell_up_to(p, 6);
    expected = p.call({{"op", "status"}}).at("trace");
  }
  const fs::path d = dir / "s";
  {
    SessionClient p(test::kMlei, box_args(d));
    tell_up_to(p, 4);
    p.kill();
  }
  const fs::path journal = d / "journal.jsonl";
  const std::string four = test::read_text(journal);
  ASSERT_EQ(four.back(), '\n');
  // 1. A whole entry without its newline (the write cut right before it): kept.
  {
    std::ofstream(journal, std::ios::trunc) << four.substr(0, four.size() - 1);
    const fs::path log = dir / "resume1.txt";
    SessionClient p(test::kMlei, {"--dir", d.string(), "--resume"}, log);
    EXPECT_EQ(p.call({{"op", "status"}}).at("trials"), 4);
    EXPECT_EQ(test::read_text(journal), four);  // the newline is back
    EXPECT_CONTAINS(test::read_text(log), "journal.jsonl:4: the last entry (trial 4) had no newline");
    EXPECT_CONTAINS(test::read_text(log), "kept");
    tell_up_to(p, 5);
    p.kill();
  }
  // 2. A line cut in the middle: dropped, and the resume says which line and what it held.
  const std::string five = test::read_text(journal);
  const std::size_t start = five.rfind('\n', five.size() - 2) + 1;
  const std::string cut = five.substr(start, 20);
  std::ofstream(journal, std::ios::trunc) << five.substr(0, start) + cut;
  {
    const fs::path log = dir / "resume2.txt";
    SessionClient p(test::kMlei, {"--dir", d.string(), "--resume"}, log);
    EXPECT_EQ(p.call({{"op", "status"}}).at("trials"), 4);
    const std::string said = test::read_text(log);
    EXPECT_CONTAINS(said, "mlei session: ");
    EXPECT_CONTAINS(said, "journal.jsonl:5: dropped the last line, cut short by a crash");
    EXPECT_CONTAINS(said, "'" + cut + "'");
    EXPECT_EQ(test::read_text(journal), four);
    // The trial dropped is proposed again, and the run ends where an uninterrupted one does.
    tell_up_to(p, 6);
    EXPECT_EQ(p.call({{"op", "status"}}).at("trace"), expected);
  }
  // 3. A bad line that is not the last is corruption, not a crash: refused, naming the line.
  const std::size_t line4 = four.rfind('\n', four.size() - 2) + 1;
  std::ofstream(journal, std::ios::trunc) << four.substr(0, line4) << "{\"id\":\n" << four.substr(line4);
  const test::CliResult refused = test::run_mlei(std::vector<std::string>{"session", "--dir", d.string(), "--resume"});
  EXPECT_EQ(refused.code, 2);
  EXPECT_CONTAINS(refused.out, "journal.jsonl:4: not a journal entry");
}
