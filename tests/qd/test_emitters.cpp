// Emitters: the spec parser, the scheduler's split, each emitter's update against hand-computed
// steps, CMA-MAE's thresholds, and the run-level promises (determinism, resume) for each emitter.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "expect_input_error.hpp"
#include "mlei/core/error.hpp"
#include "mlei/core/hash.hpp"
#include "mlei/qd/checkpoint.hpp"
#include "mlei/qd/cma_emitter.hpp"
#include "mlei/qd/cma_es.hpp"
#include "mlei/qd/iso_line_emitter.hpp"
#include "mlei/qd/local_evaluation.hpp"
#include "mlei/qd/map_elites.hpp"
#include "mlei/qd/run.hpp"
#include "mlei/tasks/arm_repertoire.hpp"

using namespace mlei;
using namespace mlei::qd;

namespace {

using test::expect_input_error;

Outcome outcome(Outcome::Status s, double v) { return {s, v}; }

MapElitesOptions with_emitters(const std::string& spec, std::size_t batch) {
  MapElitesOptions o;
  o.initial = 40;
  o.batch = batch;
  o.emitters = parse_emitters(spec);
  o.archive_learning_rate = default_archive_learning_rate(o.emitters);
  o.threshold_min = tasks::ArmRepertoire::reward_lower_bound();
  return o;
}

}  // namespace

TEST(EmitterSpec, ListsAndCounts) {
  auto e = parse_emitters("cma-mae:15");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].kind, EmitterKind::kCmaMae);
  EXPECT_EQ(e[0].count, 15u);
  e = parse_emitters(" mutation , iso-line:2 ");
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].kind, EmitterKind::kMutation);
  EXPECT_EQ(e[0].count, 1u);
  EXPECT_EQ(e[1].kind, EmitterKind::kIsoLine);
  EXPECT_EQ(e[1].count, 2u);
}

TEST(EmitterSpec, JsonFormRoundTrips) {
  auto e = parse_emitters(R"([{"kind": "cma-me", "count": 3, "batch": 36, "sigma0": 0.05},
                              {"kind": "iso-line", "sigma_iso": 0.02, "sigma_line": 0.1}])");
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].batch, 36u);
  EXPECT_EQ(e[0].sigma0, 0.05);
  EXPECT_EQ(e[1].sigma_line, 0.1);
  EXPECT_EQ(parse_emitters(emitters_json(e)), e);
  EXPECT_EQ(parse_emitters(R"({"kind": "cma-mae"})")[0].kind, EmitterKind::kCmaMae);
  EXPECT_TRUE(parse_emitters(R"({"kind": "cma-mae", "es": "sep-cma-es"})")[0].separable);
  EXPECT_FALSE(parse_emitters(R"({"kind": "cma-mae", "es": "cma-es"})")[0].separable);
}

TEST(EmitterSpec, BadSpecsNameWhatIsWrong) {
  expect_input_error([] { parse_emitters("cma-es"); }, "unknown emitter 'cma-es'");
  expect_input_error([] { parse_emitters("cma-me:0"); }, "not a positive count");
  expect_input_error([] { parse_emitters("cma-me:x"); }, "not a positive count");
  expect_input_error([] { parse_emitters("mutation,,iso-line"); }, "empty emitter");
  expect_input_error([] { parse_emitters(""); }, "no emitter");
  expect_input_error([] { parse_emitters("[{\"kind\": \"cma-me\""); }, "not valid JSON");
  expect_input_error([] { parse_emitters(R"([{"kind": "cma-me", "sigma": 1}])"); }, "unknown emitter key \"sigma\"");
  expect_input_error([] { parse_emitters(R"([{"count": 2}])"); }, "needs a \"kind\"");
  expect_input_error([] { parse_emitters(R"([{"kind": "cma-me", "sigma0": -1}])"); }, "sigma0 must be positive");
  expect_input_error([] { parse_emitters(R"([{"kind": "cma-me", "x0": 2}])"); }, "x0 must be in [0, 1]");
  expect_input_error([] { parse_emitters(R"([{"kind": "cma-me", "count": -2}])"); }, "positive count");
  expect_input_error([] { parse_emitters(R"([{"kind": "cma-me", "es": "bipop"}])"); }, "\"es\" must be");
}

TEST(EmitterSlots, TheBatchIsSharedAndAddsUp) {
  auto slots = emitter_slots(parse_emitters("mutation,iso-line:2"), 200);
  ASSERT_EQ(slots.size(), 3u);
  EXPECT_EQ(slots[0].batch, 67u);
  EXPECT_EQ(slots[1].batch, 67u);
  EXPECT_EQ(slots[2].batch, 66u);
  slots = emitter_slots(parse_emitters(R"([{"kind": "cma-me", "count": 2, "batch": 36}, {"kind": "mutation"}])"), 50);
  ASSERT_EQ(slots.size(), 3u);
  EXPECT_EQ(slots[0].batch, 36u);
  EXPECT_EQ(slots[1].batch, 36u);
  EXPECT_EQ(slots[2].batch, 50u);
  expect_input_error([] { emitter_slots(parse_emitters("cma-me:15"), 10); }, "cannot be shared among 15 emitters");

  MapElites me(GridArchive(CellLayout::uniform(2, 10), 3), with_emitters("mutation,iso-line:2", 200), 1);
  EXPECT_EQ(me.next_batch_size(), 40u);  // the random first batch
  const std::vector<Vector>& first = me.ask();
  std::vector<EvaluationResult> r(40);
  for (std::size_t i = 0; i < 40; ++i) r[i].descriptor = first[i].head(2);
  me.tell(r);
  EXPECT_EQ(me.next_batch_size(), 200u);
}

TEST(IsoLine, OneEliteGivesIsotropicNoiseAroundIt) {
  GridArchive a(CellLayout::uniform(2, 4), 3);
  Vector x(3);
  x << 0.3, 0.5, 0.7;
  a.insert(Vector::Constant(2, 0.1), 1.0, x);
  IsoLineEmitter e(0.01, 0.2, 0.5, 3);
  Rng rng(5);
  std::vector<Vector> children;
  e.ask(a, 4000, rng, children);
  Vector mean = Vector::Zero(3), sq = Vector::Zero(3);
  for (const Vector& c : children) {
    mean += c;
    sq += (c - x).cwiseAbs2();
  }
  mean /= 4000.0;
  const Vector sd = (sq / 4000.0).cwiseSqrt();
  for (int g = 0; g < 3; ++g) {
    EXPECT_NEAR(mean[g], x[g], 4 * 0.01 / std::sqrt(4000.0));
    EXPECT_NEAR(sd[g], 0.01, 0.0006);  // 5 standard errors of a standard deviation
  }
}

TEST(IsoLine, WithoutIsotropicNoiseChildrenLieOnTheLineOfTwoElites) {
  GridArchive a(CellLayout::uniform(2, 4), 2);
  Vector x(2), y(2);
  x << 0.45, 0.48;  // close enough that no child is clipped
  y << 0.55, 0.52;
  a.insert(Vector::Constant(2, 0.1), 1.0, x);
  a.insert(Vector::Constant(2, 0.9), 1.0, y);
  IsoLineEmitter e(0.0, 0.5, 0.5, 2);
  Rng rng(8);
  int off_parent = 0;
  std::vector<Vector> children;
  e.ask(a, 500, rng, children);
  for (const Vector& c : children) {
    const Vector d = c - x;
    const Vector line = y - x;
    EXPECT_NEAR(d[0] * line[1] - d[1] * line[0], 0.0, 1e-12);  // collinear with x and y
    EXPECT_TRUE((c.array() >= 0).all() && (c.array() <= 1).all());
    off_parent += (c - x).norm() > 1e-12 && (c - y).norm() > 1e-12;
  }
  EXPECT_GT(off_parent, 200);  // pairs of two different elites move along the line
}

TEST(CmaEs, FirstUpdateMatchesHansensFormulas) {
  // n = 2, mean (0.5, 0.5), sigma 0.1, two parents out of four; the expected numbers come from an
  // independent NumPy computation of the tutorial's equations (Hansen 2016, table 1 and eqs. 39-47).
  CmaEs es(2, 0.1, Vector::Constant(2, 0.5));
  Matrix parents(2, 2);
  parents << 0.55, 0.48, 0.45, 0.60;
  es.tell(parents, 4);
  EXPECT_NEAR(es.mean()[0], 0.536291400195291, 1e-14);
  EXPECT_NEAR(es.mean()[1], 0.47937557101009054, 1e-14);
  EXPECT_NEAR(es.covariance()(0, 0), 0.8518966291546902, 1e-13);
  EXPECT_NEAR(es.covariance()(0, 1), -0.01930998279724323, 1e-13);
  EXPECT_NEAR(es.covariance()(1, 0), -0.01930998279724323, 1e-13);
  EXPECT_NEAR(es.covariance()(1, 1), 0.8367580578356117, 1e-13);
  EXPECT_NEAR(es.sigma(), 0.08219181106561309, 1e-15);
  EXPECT_EQ(es.generation(), 1u);
}

TEST(CmaEs, MinimisesAnEllipsoidInsideTheUnitBox) {
  Vector target(5);
  target << 0.3, 0.7, 0.45, 0.2, 0.6;
  auto f = [&](const Vector& x) {
    double s = 0;
    for (int i = 0; i < 5; ++i) s += std::pow(10.0, i) * (x[i] - target[i]) * (x[i] - target[i]);
    return s;
  };
  CmaEs es(5, 0.2, Vector::Constant(5, 0.5));
  Rng rng(3);
  for (int g = 0; g < 400; ++g) {
    Matrix x = es.ask(12, rng);
    std::vector<int> order(12);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return f(x.col(a)) < f(x.col(b)); });
    Matrix parents(5, 6);
    for (int k = 0; k < 6; ++k) parents.col(k) = x.col(order[k]);
    es.tell(parents, 12);
    ASSERT_TRUE(es.covariance().allFinite());
  }
  EXPECT_LT((es.mean() - target).norm(), 1e-5);
  EXPECT_LT(f(es.mean()), 1e-9);
}

TEST(CmaEs, SeparableVariantMinimisesAnAxisAlignedEllipsoid) {
  Vector target(8);
  target << 0.3, 0.7, 0.45, 0.2, 0.6, 0.5, 0.35, 0.65;
  auto f = [&](const Vector& x) {
    double s = 0;
    for (int i = 0; i < 8; ++i) s += std::pow(10.0, i % 4) * (x[i] - target[i]) * (x[i] - target[i]);
    return s;
  };
  CmaEs es(8, 0.2, Vector::Constant(8, 0.5), true);
  Rng rng(6);
  for (int g = 0; g < 500; ++g) {
    Matrix x = es.ask(12, rng);
    std::vector<int> order(12);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return f(x.col(a)) < f(x.col(b)); });
    Matrix parents(8, 6);
    for (int k = 0; k < 6; ++k) parents.col(k) = x.col(order[k]);
    es.tell(parents, 12);
  }
  EXPECT_LT((es.mean() - target).norm(), 1e-5);
  const Matrix c = es.covariance();
  EXPECT_EQ((c - Matrix(c.diagonal().asDiagonal())).norm(), 0.0);  // stays diagonal
}

TEST(CmaEs, SamplesStayInTheBoxAndStateRoundTrips) {
  CmaEs es(3, 0.8, Vector::Constant(3, 0.9));  // a wide step near a bound
  Rng rng(4);
  Matrix x = es.ask(200, rng);
  EXPECT_TRUE((x.array() >= 0).all() && (x.array() <= 1).all());
  es.tell(x.leftCols(10), 200);
  CmaEs copy(3, 0.1, Vector::Constant(3, 0.5));
  copy.restore(es.state());
  Rng r1(9), r2(9);
  EXPECT_EQ(es.ask(5, r1), copy.ask(5, r2));
  std::vector<double> bad = es.state();
  bad.pop_back();
  expect_input_error([&] { copy.restore(bad); }, "CMA-ES state of");
  bad = es.state();
  bad[0] = NAN;
  expect_input_error([&] { copy.restore(bad); }, "non-finite");
}

TEST(CmaEmitter, CmaMeRanksNewCellsThenImprovementsAndKeepsThoseAsParents) {
  EmitterOptions o;
  o.kind = EmitterKind::kCmaMe;
  CmaEmitter e(o, 2);
  using S = Outcome::Status;
  std::vector<Outcome> out = {outcome(S::kRejected, -0.1), outcome(S::kImproved, 0.2),
                              outcome(S::kNew, 0.5),       outcome(S::kNotViable, -INFINITY),
                              outcome(S::kNew, 3.0),       outcome(S::kImproved, 0.9)};
  std::size_t parents = 0;
  EXPECT_EQ(e.ranking(out, parents), (std::vector<std::size_t>{4, 2, 5, 1, 0, 3}));
  EXPECT_EQ(parents, 4u);
}

TEST(CmaEmitter, CmaMaeRanksByImprovementAndKeepsTheBestHalf) {
  EmitterOptions o;
  o.kind = EmitterKind::kCmaMae;
  CmaEmitter e(o, 2);
  using S = Outcome::Status;
  std::vector<Outcome> out = {outcome(S::kRejected, -0.1), outcome(S::kImproved, 0.2),
                              outcome(S::kNew, 0.5),       outcome(S::kNotViable, -INFINITY),
                              outcome(S::kRejected, 3.0),  outcome(S::kImproved, 0.9)};
  std::size_t parents = 0;
  EXPECT_EQ(e.ranking(out, parents), (std::vector<std::size_t>{4, 5, 2, 1, 0, 3}));
  EXPECT_EQ(parents, 3u);
}

TEST(CmaEmitter, CmaMeRestartsFromAnEliteWhenNothingEnteredTheArchive) {
  EmitterOptions o;
  o.kind = EmitterKind::kCmaMe;
  o.sigma0 = 0.05;
  CmaEmitter e(o, 2);
  GridArchive a(CellLayout::uniform(2, 4), 2);
  a.insert(Vector::Constant(2, 0.1), 1.0, Vector::Constant(2, 0.25));
  Rng rng(1);
  std::vector<Vector> genomes;
  e.ask(a, 4, rng, genomes);
  e.tell(genomes, std::vector<Outcome>(4, outcome(Outcome::Status::kRejected, -1)), a, rng);
  EXPECT_EQ(e.restarts(), 1u);
  EXPECT_EQ(e.es().mean(), Vector::Constant(2, 0.25));
  EXPECT_EQ(e.es().sigma(), 0.05);
  EXPECT_EQ(e.es().generation(), 0u);
}

TEST(Thresholds, CmaMaeThresholdsMoveByTheLearningRateAndElitesStayTheBest) {
  MapElitesOptions o;
  o.initial = 3;
  o.batch = 2;
  o.emitters = parse_emitters("cma-mae");
  o.archive_learning_rate = 0.5;
  o.threshold_min = 0;
  MapElites me(GridArchive(CellLayout::uniform(1, 2), 2), o, 1);
  auto tell = [&](std::vector<double> rewards) {
    me.ask();
    std::vector<EvaluationResult> r(rewards.size());
    for (std::size_t i = 0; i < r.size(); ++i) {
      r[i].descriptor = Vector::Constant(1, 0.1);  // all in cell 0
      r[i].reward = rewards[i];
    }
    return me.tell(r);
  };
  // Three rewards beat the threshold 0 of the empty cell: t = 0.5^3 0 + (1 - 0.5^3) 0.8 = 0.7.
  BatchSummary s = tell({1.0, 0.8, 0.6});
  EXPECT_EQ(s.added, 1u);
  EXPECT_EQ(s.improved, 0u);  // the elites are the best found: 1 stays
  ASSERT_EQ(me.state().thresholds.size(), 2u);
  EXPECT_DOUBLE_EQ(me.state().thresholds[0], 0.7);
  EXPECT_EQ(me.state().thresholds[1], 0.0);
  // 0.75 beats 0.7, 0.6 does not: t = 0.5 0.7 + 0.5 0.75.
  tell({0.75, 0.6});
  EXPECT_DOUBLE_EQ(me.state().thresholds[0], 0.725);
  EXPECT_EQ(me.archive().at(0)->reward, 1.0);
  EXPECT_EQ(default_archive_learning_rate(parse_emitters("mutation,cma-mae:2")), 0.01);
  EXPECT_EQ(default_archive_learning_rate(parse_emitters("cma-me:2")), 1.0);
}

// Every emitter keeps the library's promises: a seed's run is the same whatever the threads, a
// resumed run (state through a checkpoint's bytes) is the uninterrupted one, and the batch cut by
// a budget is a prefix of the full one.
class EveryEmitter : public testing::TestWithParam<const char*> {};

TEST_P(EveryEmitter, DeterministicAcrossThreadsAndResumable) {
  tasks::ArmRepertoire arm({.dofs = 6, .bins = 12});
  Evaluator eval = [&](const Vector& g) { return arm.evaluate(g); };
  const MapElitesOptions o = with_emitters(GetParam(), 60);
  auto run = [&](MapElites& me, std::uint64_t evaluations, int threads) {
    RunOptions ro;
    ro.evaluations = evaluations;
    run_map_elites(
        me, [&](const std::vector<Vector>& g) { return evaluate_batch(g, eval, threads); }, ro);
  };
  MapElites one(GridArchive(arm.grid(), arm.genome_size()), o, 3), two = one;
  run(one, 3000, 1);
  run(two, 3000, 2);
  EXPECT_TRUE(one.archive() == two.archive());
  EXPECT_EQ(one.state().emitters, two.state().emitters);

  MapElites part(GridArchive(arm.grid(), arm.genome_size()), o, 3);
  run(part, 1360, 2);  // 40 + 22 x 60: a batch boundary, as a checkpoint is
  const std::string bytes = serialize_checkpoint(Checkpoint{part.state(), arm.describe(), 3000, 1.0});
  Checkpoint back = parse_checkpoint(bytes, "mem");
  EXPECT_EQ(back.state.emitters, part.state().emitters);
  EXPECT_EQ(back.state.thresholds, part.state().thresholds);
  MapElites resumed(std::move(back.state));
  run(resumed, 3000, 1);
  EXPECT_TRUE(resumed.archive() == one.archive());
  EXPECT_EQ(resumed.counters(), one.counters());
  EXPECT_EQ(resumed.state().emitters, one.state().emitters);

  MapElites a = one, b = one;
  const std::vector<Vector> full = a.ask();
  const std::vector<Vector> cut = b.ask(25);
  for (std::size_t i = 0; i < cut.size(); ++i) EXPECT_EQ(cut[i], full[i]);
  for (const Vector& g : full) EXPECT_TRUE((g.array() >= 0).all() && (g.array() <= 1).all());
}

TEST_P(EveryEmitter, FillsMoreOfTheArmThanRandomGenomes) {
  // 20 joints: random angles keep the hand near the middle, the emitters must reach out.
  tasks::ArmRepertoire arm({.dofs = 20, .bins = 20});
  Evaluator eval = [&](const Vector& g) { return arm.evaluate(g); };
  MapElitesOptions o = with_emitters(GetParam(), 100);
  MapElites me(GridArchive(arm.grid(), arm.genome_size()), o, 2);
  MapElitesOptions random = o;
  random.initial = 6000;
  MapElites rnd(GridArchive(arm.grid(), arm.genome_size()), random, 2);
  RunOptions ro;
  ro.evaluations = 6000;
  auto batch = [&](const std::vector<Vector>& g) { return evaluate_batch(g, eval, 2); };
  run_map_elites(me, batch, ro);
  run_map_elites(rnd, batch, ro);
  EXPECT_GT(me.archive().size(), rnd.archive().size() * 3 / 2) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Kinds, EveryEmitter,
                         testing::Values("mutation", "iso-line", "cma-me:3", "cma-mae:3", "mutation,cma-mae:2",
                                         R"([{"kind": "cma-mae", "count": 2, "es": "sep-cma-es"}])"),
                         [](const testing::TestParamInfo<const char*>& p) {
                           std::string n = p.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(Checkpoint, VersionOneFilesAreReadAsTheMutationEmitter) {
  // A version 1 checkpoint is a version 2 one without the emitter section at the payload's end.
  tasks::ArmRepertoire arm({.dofs = 3, .bins = 5});
  MapElitesOptions o;
  o.initial = 10;
  o.batch = 5;
  MapElites me(GridArchive(arm.grid(), arm.genome_size()), o, 4);
  RunOptions ro;
  ro.evaluations = 30;
  Evaluator eval = [&](const Vector& g) { return arm.evaluate(g); };
  run_map_elites(
      me, [&](const std::vector<Vector>& g) { return evaluate_batch(g, eval, 1); }, ro);
  std::string v2 = serialize_checkpoint(Checkpoint{me.state(), "arm", 30, 0});
  const std::size_t section = 8 + emitters_json(o.emitters).size() + 8 + 8 + 8 + 8 + 8;
  const std::size_t payload = v2.size() - 8 - 24;
  std::string body = v2.substr(24, payload - section);
  auto u64 = [](std::uint64_t v) {
    std::string s(8, '\0');
    for (int i = 0; i < 8; ++i) s[i] = static_cast<char>((v >> (8 * i)) & 0xff);
    return s;
  };
  const std::string v1 = v2.substr(0, 8) + u64(1) + u64(body.size()) + body + u64(fnv1a(body.data(), body.size()));
  Checkpoint back = parse_checkpoint(v1, "v1.ckpt");
  EXPECT_TRUE(back.state.archive == me.archive());
  EXPECT_EQ(back.state.options, me.state().options);
  EXPECT_EQ(back.state.batches, me.batches());
}
