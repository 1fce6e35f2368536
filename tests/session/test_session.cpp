#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "mlei/bo/gap_prior.hpp"
#include "mlei/bo/optimizer.hpp"
#include "mlei/core/error.hpp"
#include "mlei/io/map_file.hpp"
#include "mlei/prior/density.hpp"
#include "mlei/session/session.hpp"
#include "run_mlei.hpp"
#include "session_process.hpp"

using namespace mlei;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

json call(session::Session& s, const json& request) { return json::parse(s.handle(request.dump())); }

// The robot: a smooth function of the trial's point.
double robot(const json& trial) {
  double r = 0;
  for (const json& v : trial.at("x")) r -= (v.get<double>() - 0.3) * (v.get<double>() - 0.3);
  return r;
}

session::SessionConfig box_config() {
  session::SessionConfig c;
  c.lower = Vector::Zero(2);
  c.upper = Vector::Ones(2);
  c.seed = 7;
  return c;
}

// Two 2-D maps of 5 x 5 cells, written as text maps in `dir`.
session::SessionConfig maps_config(const fs::path& dir) {
  session::SessionConfig c;
  for (int k = 0; k < 2; ++k) {
    qd::GridArchive a(CellLayout::uniform(2, 5), 3);
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j) {
        Vector d(2);
        d << (i + 0.5) / 5, (j + 0.5) / 5;
        const double reward = k == 0 ? -std::pow(d[0] - 0.3, 2) - std::pow(d[1] - 0.3, 2) : d[0] + d[1];
        a.insert(d, reward, Vector::Constant(3, 0.1 * k + 0.01 * i));
      }
    const fs::path file = dir / ("map" + std::to_string(k) + ".txt");
    io::save_map(file, a);
    c.maps.push_back(file);
  }
  return c;
}

// Runs `trials` tells; returns the trace of the status.
json run_to(session::Session& s, int trials) {
  while (s.trials() < trials) {
    const json trial = call(s, {{"op", "ask"}});
    EXPECT_TRUE(trial.at("ok").get<bool>()) << trial.dump();
    const json told = call(s, {{"op", "tell"}, {"id", trial.at("id")}, {"reward", robot(trial)}});
    EXPECT_TRUE(told.at("ok").get<bool>()) << told.dump();
  }
  return call(s, {{"op", "status"}}).at("trace");
}

}  // namespace

TEST(Session, AnExchangeAndItsErrors) {
  const fs::path dir = test::fresh_dir("mlei_session_exchange");
  session::Session s = session::Session::create(dir / "s", box_config());
  const json first = call(s, {{"op", "ask"}});
  ASSERT_TRUE(first.at("ok").get<bool>());
  EXPECT_EQ(first.at("id"), 1);
  EXPECT_EQ(call(s, {{"op", "ask"}}), first);            // asked again: the same trial
  EXPECT_EQ(call(s, {{"op", "best"}}).at("ok"), false);  // nothing told yet
  const json told = call(s, {{"op", "tell"}, {"id", 1}, {"reward", 0.5}});
  EXPECT_EQ(told.at("ok"), true);
  EXPECT_EQ(told.at("best"), 0.5);
  EXPECT_EQ(call(s, {{"op", "tell"}, {"id", 1}, {"reward", 0.5}}).at("duplicate"), true);  // a lost response
  auto error_of = [&](const std::string& request) {
    const json r = json::parse(s.handle(request));
    EXPECT_EQ(r.at("ok"), false) << request;
    return r.value("error", "");
  };
  EXPECT_NE(error_of(R"({"op":"tell","id":1,"reward":0.7})").find("told already"), std::string::npos);
  EXPECT_NE(error_of(R"({"op":"tell","id":5,"reward":1})").find("never asked (the next trial is 2)"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"op":"tell","id":2,"reward":NaN})").find("finite number"), std::string::npos);
  EXPECT_NE(error_of(R"({"op":"tell","id":2,"reward":"high"})").find("finite number"), std::string::npos);
  EXPECT_NE(error_of(R"({"op":"tell","id":2})").find("needs a \"reward\""), std::string::npos);
  EXPECT_NE(error_of(R"({"op":"tell","reward":1})").find("integer \"id\""), std::string::npos);
  EXPECT_NE(error_of(R"({"op":"fly"})").find("unknown op 'fly'"), std::string::npos);
  EXPECT_NE(error_of(R"([1, 2])").find("\"op\""), std::string::npos);
  EXPECT_NE(error_of("{oops").find("malformed JSON"), std::string::npos);
  EXPECT_EQ(s.trials(), 1);  // none of it changed the session
  const json status = call(s, {{"op", "status"}});
  EXPECT_EQ(status.at("trials"), 1);
  ASSERT_EQ(status.at("trace").size(), 1u);
  EXPECT_EQ(status.at("trace")[0].at("reward"), 0.5);
  EXPECT_EQ(call(s, {{"op", "best"}}).at("id"), 1);
  // A tell of the next trial without asking first is the pending trial's.
  EXPECT_EQ(call(s, {{"op", "tell"}, {"id", 2}, {"reward", 0.1}}).at("ok"), true);
  EXPECT_THROW(session::Session::create(dir / "s", box_config()), InputError);  // a session is there
}

TEST(Session, OverMapsATrialIsACellAndItsGait) {
  const fs::path dir = test::fresh_dir("mlei_session_maps");
  session::Session s = session::Session::create(dir / "s", maps_config(dir));
  const json first = call(s, {{"op", "ask"}});
  ASSERT_TRUE(first.at("ok").get<bool>()) << first.dump();
  EXPECT_EQ(first.at("random"), false);  // no random trial over maps: the maps' best cell
  EXPECT_EQ(first.at("prior"), "map1.txt");
  EXPECT_EQ(first.at("cell"), 24);
  EXPECT_EQ(first.at("genome").size(), 3u);
  EXPECT_DOUBLE_EQ(first.at("genome")[0].get<double>(), 0.1 + 0.04);
  EXPECT_DOUBLE_EQ(first.at("predicted").get<double>(), 1.8);
}

// Killed after any number of tells, between an ask and its tell or not, and resumed: the same
// trials as a session never interrupted.
TEST(Session, ResumedAfterAnyTellGivesTheUninterruptedTrials) {
  const fs::path dir = test::fresh_dir("mlei_session_resume");
  for (const bool maps : {false, true}) {
    const session::SessionConfig config = maps ? maps_config(dir) : box_config();
    const fs::path whole = dir / (maps ? "whole_maps" : "whole_box");
    json expected;
    {
      session::Session s = session::Session::create(whole, config);
      expected = run_to(s, 6);
    }
    for (int kill_at = 0; kill_at <= 6; ++kill_at) {
      const fs::path d = dir / ((maps ? "maps_" : "box_") + std::to_string(kill_at));
      {
        session::Session s = session::Session::create(d, config);
        run_to(s, kill_at);
        if (kill_at % 2) call(s, {{"op", "ask"}});  // killed with a trial pending
      }
      session::Session resumed = session::Session::resume(d);
      EXPECT_EQ(resumed.trials(), kill_at);
      EXPECT_EQ(run_to(resumed, 6), expected) << "killed after " << kill_at << " tells, maps " << maps;
    }
  }
}

// A tell's "predictions" (one per map; null where none) go into the models, into the journal, and
// through a resume; bad ones are refused with what is wrong.
TEST(Session, PredictionsAreToldJournaledAndReplayed) {
  const fs::path dir = test::fresh_dir("mlei_session_predictions");
  const session::SessionConfig config = maps_config(dir);
  // Map 1 (whose values are far from the robot's) is told it predicted each reward up to 0.01;
  // map 0 gets no prediction.
  auto run = [&](session::Session& s, int trials, bool predict) {
    while (s.trials() < trials) {
      const json trial = call(s, {{"op", "ask"}});
      json tell = {{"op", "tell"}, {"id", trial.at("id")}, {"reward", robot(trial)}};
      if (predict) tell["predictions"] = {nullptr, robot(trial) + 0.01};
      EXPECT_EQ(call(s, tell).at("ok"), true);
    }
    return call(s, {{"op", "status"}}).at("trace");
  };
  json with, without;
  {
    session::Session s = session::Session::create(dir / "with", config);
    with = run(s, 6, true);
    session::Session t = session::Session::create(dir / "without", config);
    without = run(t, 6, false);
  }
  EXPECT_NE(with, without);
  const std::string journal = test::read_text(dir / "with" / "journal.jsonl");
  EXPECT_NE(journal.find("\"predictions\":["), std::string::npos);
  EXPECT_NE(journal.find("[null,"), std::string::npos);
  {
    session::Session s = session::Session::create(dir / "killed", config);
    run(s, 3, true);
    call(s, {{"op", "ask"}});  // killed with a trial pending
  }
  session::Session resumed = session::Session::resume(dir / "killed");
  EXPECT_EQ(run(resumed, 6, true), with);

  auto error_of = [&](const json& request) {
    const json r = call(resumed, request);
    EXPECT_EQ(r.at("ok"), false) << request.dump();
    return r.value("error", "");
  };
  const json next = call(resumed, {{"op", "ask"}});
  const json tell = {{"op", "tell"}, {"id", next.at("id")}, {"reward", 0.0}};
  auto with_predictions = [&](const json& p) {
    json t = tell;
    t["predictions"] = p;
    return t;
  };
  EXPECT_NE(error_of(with_predictions({1.0})).find("array of 2 numbers or nulls"), std::string::npos);
  EXPECT_NE(error_of(with_predictions(1.0)).find("array of 2"), std::string::npos);
  EXPECT_NE(error_of(with_predictions({1.0, "x"})).find("finite number or null"), std::string::npos);
  EXPECT_EQ(resumed.trials(), 6);
  // A repeated tell must repeat its predictions too.
  const json last = with.back();
  const json repeat = {{"op", "tell"}, {"id", 6}, {"reward", last.at("reward")}};
  EXPECT_NE(error_of(repeat).find("other predictions"), std::string::npos);
  json same = repeat;
  same["predictions"] = {nullptr, last.at("reward").get<double>() + 0.01};
  EXPECT_EQ(call(resumed, same).at("duplicate"), true);
}

TEST(Session, ACutLastJournalLineIsDroppedAndAChangedMapRefused) {
  const fs::path dir = test::fresh_dir("mlei_session_journal");
  const session::SessionConfig config = maps_config(dir);
  {
    session::Session s = session::Session::create(dir / "s", config);
    run_to(s, 3);
  }
  std::ofstream(dir / "s" / "journal.jsonl", std::ios::app) << R"({"id":4,"x":[0.1,)";  // the crash cut it
  {
    session::Session resumed = session::Session::resume(dir / "s");
    EXPECT_EQ(resumed.trials(), 3);
    ASSERT_EQ(resumed.resume_notes().size(), 1u);
    EXPECT_NE(resumed.resume_notes()[0].find("journal.jsonl:4: dropped the last line"), std::string::npos)
        << resumed.resume_notes()[0];
    EXPECT_NE(resumed.resume_notes()[0].find(R"({"id":4,"x":[0.1,)"), std::string::npos);  // what was dropped
    EXPECT_EQ(test::read_text(dir / "s" / "journal.jsonl").back(), '\n');
  }
  EXPECT_TRUE(session::Session::resume(dir / "s").resume_notes().empty());  // repaired once, for good
  std::ofstream(dir / "s" / "journal.jsonl", std::ios::app) << "garbage\n{\"id\":4,\"x\":[0.5,0.5],\"reward\":1}\n";
  EXPECT_THROW(session::Session::resume(dir / "s"), InputError);  // not at the end: corrupt, not cut
  std::ofstream(config.maps[0], std::ios::app) << "# edited\n";
  try {
    session::Session::resume(dir / "s");
    FAIL() << "a changed map was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("changed since the session started"), std::string::npos) << e.what();
  }
  EXPECT_THROW(session::Session::resume(dir / "nothing"), InputError);
}

// A pymap_elites CVT archive (fitness centroid desc genome) with its centroids file: the session
// reads it with the centroids, keeps their path and hash, and refuses to resume once they change.
TEST(Session, OverACvtArchiveWithItsCentroidsFile) {
  const fs::path dir = test::fresh_dir("mlei_session_cvt");
  std::ofstream(dir / "centroids_4_2.dat") << "0.2 0.2\n0.8 0.2\n0.2 0.8\n0.8 0.8\n";
  std::ofstream(dir / "archive_100.dat") << "-0.5 0.2 0.2 0.25 0.15 0.1 0.2\n"
                                            "2.5 0.8 0.8 0.75 0.9 0.3 0.4\n"
                                            "1.5 0.2 0.8 0.1 0.7 0.5 0.6\n";
  session::SessionConfig config;
  config.maps = {dir / "archive_100.dat"};
  config.centroids = dir / "centroids_4_2.dat";
  {
    session::Session s = session::Session::create(dir / "s", config);
    const json first = call(s, {{"op", "ask"}});
    ASSERT_TRUE(first.at("ok").get<bool>()) << first.dump();
    EXPECT_EQ(first.at("cell"), 3);  // the best elite's centroid
    EXPECT_EQ(first.at("x"), json::array({0.8, 0.8}));
    EXPECT_EQ(first.at("genome"), json::array({0.3, 0.4}));
    EXPECT_TRUE(call(s, {{"op", "tell"}, {"id", 1}, {"reward", 2.0}}).at("ok").get<bool>());
  }
  const json saved = json::parse(test::read_text(dir / "s" / "session.json"));
  EXPECT_EQ(saved.at("centroids").at("path"), fs::absolute(config.centroids).string());
  EXPECT_EQ(session::Session::resume(dir / "s").trials(), 1);
  std::ofstream(config.centroids, std::ios::app) << "0.5 0.5\n";
  try {
    session::Session::resume(dir / "s");
    FAIL() << "changed centroids were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("centroids file"), std::string::npos) << e.what();
  }
  config.maps.clear();
  config.lower = Vector::Zero(2);
  config.upper = Vector::Ones(2);
  EXPECT_THROW(session::Session::create(dir / "box", config), InputError);
}

// Any bo::Options field through the session's "bo" configuration, kept for the resume; a bad one
// is refused when the session starts.
TEST(Session, BoOptionsFromItsConfigurationAreKeptAndChecked) {
  const fs::path dir = test::fresh_dir("mlei_session_bo");
  session::SessionConfig config = maps_config(dir);
  config.bo = {{"likelihood_groups", {0, 0}}, {"warm_start", true}, {"fit_signal_variance", false}};
  json expected;
  {
    session::Session s = session::Session::create(dir / "s", config);
    expected = run_to(s, 4);
  }
  // Over maps the learned gap prior is the default, written into the configuration with the rest.
  json written = config.bo;
  written["gap_stds"] = bo::GapPrior::learned().stds;
  EXPECT_EQ(json::parse(test::read_text(dir / "s" / "session.json")).at("bo"), written);
  session::Session resumed = session::Session::resume(dir / "s");
  EXPECT_EQ(call(resumed, {{"op", "status"}}).at("trace"), expected);
  // A gap prior given, or UCB (which has none), is kept as it is.
  config.selection = "fixed";  // UCB runs one prior
  for (const json& given : {json{{"gap_stds", {0}}}, json{{"acquisition", "ucb"}}}) {
    config.bo = given;
    const fs::path other = dir / ("kept" + std::to_string(given.size()) + given.begin().key());
    { session::Session s = session::Session::create(other, config); }
    EXPECT_EQ(json::parse(test::read_text(other / "session.json")).at("bo"), given);
  }
  config.selection = "mlei";
  config.bo = {{"likelihood_groups", {0}}};  // one group for two maps
  EXPECT_THROW(session::Session::create(dir / "bad", config), InputError);
  config.bo = {{"warm_strat", true}};
  try {
    session::Session::create(dir / "bad2", config);
    FAIL() << "an unknown BO option was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown option 'warm_strat'"), std::string::npos) << e.what();
  }
}

namespace {
// `mlei session` as a child process with its stdin and stdout piped to the test.
using cli::SessionClient;

json drive(SessionClient& p, int trials, int stop_after, bool* stopped) {
  for (int told = 0; told < trials;) {
    const json trial = p.call({{"op", "ask"}});
    if (stopped && told == stop_after) {  // SIGKILL with a trial asked and not told
      p.kill();
      *stopped = true;
      return {};
    }
    told = p.call({{"op", "tell"}, {"id", trial.at("id")}, {"reward", robot(trial)}}).at("id").get<int>();
  }
  return p.call({{"op", "status"}}).at("trace");
}
}  // namespace

// The real process killed with SIGKILL at random points, then resumed with --resume.
TEST(SessionCli, KilledAtRandomPointsAndResumedGivesTheUninterruptedTrace) {
  const fs::path dir = test::fresh_dir("mlei_session_cli");
  const std::vector<std::string> box{"--lower", "0,0", "--upper", "1,1", "--seed", "3"};
  auto args = [&](const fs::path& d) {
    std::vector<std::string> a{"--dir", d.string()};
    a.insert(a.end(), box.begin(), box.end());
    return a;
  };
  json expected;
  {
    SessionClient p(test::kMlei, args(dir / "whole"));
    expected = drive(p, 5, -1, nullptr);
  }
  ASSERT_EQ(expected.size(), 5u);
  std::mt19937 rng(2026);
  for (int run = 0; run < 3; ++run) {
    const fs::path d = dir / ("killed" + std::to_string(run));
    bool stopped = false;
    {
      SessionClient p(test::kMlei, args(d));
      drive(p, 5, static_cast<int>(rng() % 5), &stopped);
    }
    ASSERT_TRUE(stopped);
    SessionClient resumed(test::kMlei, {"--dir", d.string(), "--resume"});
    EXPECT_EQ(drive(resumed, 5, -1, nullptr), expected) << "run " << run;
  }
  // Options belong to the session: --resume with one is refused, and so is a folder without a session.
  const test::CliResult refused =
      test::run_mlei(std::vector<std::string>{"session", "--dir", (dir / "whole").string(), "--resume", "--seed", "4"});
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.out.find("--seed is not for --resume"), std::string::npos) << refused.out;
  EXPECT_EQ(test::run_mlei(std::vector<std::string>{"session", "--dir", (dir / "none").string(), "--resume"}).code, 2);
}

// A box session with beliefs of where the optimum lies runs piBO as the library does in process,
// keeps the beliefs in session.json for --resume, and refuses bad ones by name.
TEST(Session, ABoxSessionRunsPiboOverItsBeliefs) {
  const fs::path dir = test::fresh_dir("mlei_session_pibo");
  session::SessionConfig config = box_config();
  config.selection = "pibo";
  Vector mean(2), std(2);
  mean << 0.3, 0.35;
  std << 0.05, 0.1;
  config.densities = {{mean, std}};
  json trace;
  {
    session::Session s = session::Session::create(dir / "s", config);
    trace = run_to(s, 6);
  }
  // The same optimiser in process: the same six trials.
  bo::Options o;
  o.selection = "pibo";
  o.selection_options["fixed_prior"] = 0;
  o.seed = config.seed;
  o.initial_samples = 3;
  const Box box(config.lower, config.upper);
  bo::Optimizer opt(box, {std::make_shared<prior::ZeroPrior>()}, o,
                    {std::make_shared<prior::GaussianDensity>(box, mean, std)});
  ASSERT_EQ(trace.size(), 6u);
  for (const json& t : trace) {
    const bo::Suggestion s = opt.ask();
    ASSERT_EQ(t.at("x").size(), 2u);
    for (int i = 0; i < 2; ++i) EXPECT_EQ(t.at("x")[i].get<double>(), s.x[i]);
    opt.tell(s.x, robot(t));
  }
  // The initial design is drawn from the belief: within 5 of its standard deviations.
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 2; ++i) EXPECT_LT(std::abs(trace[k].at("x")[i].get<double>() - mean[i]), 5 * std[i]) << k;
  session::Session resumed = session::Session::resume(dir / "s");
  EXPECT_EQ(call(resumed, {{"op", "status"}}).at("trace"), trace);
  EXPECT_EQ(json::parse(test::read_text(dir / "s" / "session.json")).at("densities")[0].at("std"), json({0.05, 0.1}));
  // Bad beliefs: the wrong size, a std of 0, over maps.
  const auto refused = [&](session::SessionConfig c, const std::string& fragment, const std::string& name) {
    try {
      session::Session::create(dir / name, c);
      ADD_FAILURE() << "accepted: " << fragment;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  session::SessionConfig wrong = config;
  wrong.densities[0].mean = Vector::Constant(3, 0.5);
  refused(wrong, "session: density 0:", "bad1");
  wrong = config;
  wrong.densities[0].std[1] = 0;
  refused(wrong, "session: density 0:", "bad2");
  session::SessionConfig over_maps = maps_config(dir);
  over_maps.densities = config.densities;
  refused(over_maps, "densities are beliefs over a box", "bad3");
  // piBO without a belief names the fix.
  wrong = config;
  wrong.densities.clear();
  refused(wrong, "densit", "bad4");
}
