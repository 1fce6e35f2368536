#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#include "mlei/core/progress.hpp"

using namespace mlei;

namespace {
struct Seen {
  std::string label;
  std::size_t done, total;
  bool finished;
};
ProgressSink recorder(std::vector<Seen>& seen) {
  return [&seen](const ProgressEvent& e) { seen.push_back({e.label, e.done, e.total, e.finished}); };
}
}  // namespace

TEST(Progress, ReportsEveryChangeThenOneFinalEvent) {
  std::vector<Seen> seen;
  {
    Progress p("job", 3, recorder(seen));
    p.advance();
    p.advance(5);  // capped at the total
    p.finish();
    p.finish();  // once only, and not again from the destructor
  }
  ASSERT_EQ(seen.size(), 3u);
  EXPECT_EQ(seen[0].done, 1u);
  EXPECT_EQ(seen[1].done, 3u);
  EXPECT_FALSE(seen[1].finished);
  EXPECT_TRUE(seen[2].finished);
  for (const Seen& s : seen) {
    EXPECT_EQ(s.label, "job");
    EXPECT_EQ(s.total, 3u);
  }
}

TEST(Progress, NoSinkIsSilentAndRelabelKeepsTheCounts) {
  Progress quiet("job", 2, nullptr);
  quiet.advance();
  EXPECT_FALSE(relabel(nullptr, "x"));
  std::vector<Seen> seen;
  Progress p("MAP-Elites", 4, relabel(recorder(seen), "prior map 1/2 of flat"));
  p.advance(2);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].label, "prior map 1/2 of flat");
  EXPECT_EQ(seen[0].done, 2u);
  EXPECT_EQ(seen[0].total, 4u);
}

// The sink is called under the counter's lock: an unsynchronised sink sees every unit once.
TEST(Progress, WorkersReportThroughOneSerialisedSink) {
  std::size_t calls = 0, last = 0;
  bool increasing = true;
  Progress p("job", 4000, [&](const ProgressEvent& e) {
    ++calls;
    increasing = increasing && e.done >= last;
    last = e.done;
  });
  std::vector<std::thread> workers;
  for (int t = 0; t < 4; ++t)
    workers.emplace_back([&p] {
      for (int i = 0; i < 1000; ++i) p.advance();
    });
  for (std::thread& w : workers) w.join();
  EXPECT_EQ(calls, 4000u);
  EXPECT_EQ(last, 4000u);
  EXPECT_TRUE(increasing);
}
