// MAP-Elites ask/tell: call order, batches, dead and failed results, determinism for a seed.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "mlei/core/error.hpp"
#include "mlei/qd/local_evaluation.hpp"
#include "mlei/qd/map_elites.hpp"
#include "mlei/qd/run.hpp"
#include "mlei/tasks/arm_repertoire.hpp"

using namespace mlei;
using namespace mlei::qd;

namespace {

// Descriptor = first two genes, reward = minus the squared norm of the rest.
EvaluationResult toy(const Vector& g) {
  EvaluationResult r;
  r.descriptor = g.head(2);
  r.reward = -g.tail(g.size() - 2).squaredNorm();
  return r;
}

MapElitesOptions small_options() {
  MapElitesOptions o;
  o.initial = 50;
  o.batch = 20;
  return o;
}

std::vector<EvaluationResult> evaluate_all(const std::vector<Vector>& genomes) {
  std::vector<EvaluationResult> out;
  for (const Vector& g : genomes) out.push_back(toy(g));
  return out;
}

int hamming(const Vector& a, const Vector& b) { return static_cast<int>((a.array() != b.array()).count()); }

}  // namespace

TEST(MapElites, DefaultsAreThePapers) {
  MapElitesOptions o;
  EXPECT_EQ(o.initial, 200u);
  EXPECT_EQ(o.batch, 200u);
  EXPECT_EQ(o.variation.kind, MutationKind::kGrid);
  EXPECT_EQ(o.variation.rate, 0.05);
  EXPECT_EQ(o.variation.grid_steps, 20);
}

TEST(MapElites, TellWithoutAskOrTwiceIsAnError) {
  MapElites me(GridArchive(CellLayout::uniform(2, 10), 4), small_options(), 1);
  EXPECT_THROW(me.tell({}), Error);
  const auto& g = me.ask();
  EXPECT_THROW(me.ask(), Error);
  std::vector<EvaluationResult> results = evaluate_all(g);
  std::vector<EvaluationResult> short_results(results.begin(), results.end() - 1);
  EXPECT_THROW(me.tell(short_results), InputError);
  EXPECT_TRUE(me.pending());  // a wrong-size tell leaves the batch pending
  me.tell(results);
  EXPECT_THROW(me.tell(results), Error);
  EXPECT_EQ(me.batches(), 1u);
}

TEST(MapElites, FirstBatchRandomThenMutantsOfElites) {
  MapElites me(GridArchive(CellLayout::uniform(2, 10), 6), small_options(), 7);
  const auto& first = me.ask();
  EXPECT_EQ(first.size(), 50u);
  for (const Vector& g : first)
    for (double v : g) ASSERT_TRUE(on_grid(v, 20));
  me.tell(evaluate_all(first));
  std::vector<Vector> elites;
  for (const Elite* e : me.archive().elites()) elites.push_back(e->genome);
  const auto& second = me.ask();
  EXPECT_EQ(second.size(), 20u);
  int total_changes = 0;
  for (const Vector& g : second) {
    int closest = 1000;
    for (const Vector& e : elites) closest = std::min(closest, hamming(g, e));
    // At a 5 % rate, 6 genes rarely change more than 2: each child is next to an elite.
    EXPECT_LE(closest, 3);
    total_changes += closest;
  }
  EXPECT_LT(total_changes, 20);
}

TEST(MapElites, DeadAndFailedResultsAreCountedNotInserted) {
  MapElites me(GridArchive(CellLayout::uniform(2, 10), 4), small_options(), 3);
  const auto& g = me.ask();
  std::vector<EvaluationResult> results = evaluate_all(g);
  results[0] = EvaluationResult::dead();
  results[0].descriptor = g[0].head(2);
  results[0].reward = 100;  // a dead result must not enter even with a huge reward
  results[1] = EvaluationResult::failure("simulation diverged");
  results[2].reward = NAN;                 // alive but unusable: failed
  results[3].descriptor = Vector::Zero(3);  // wrong size: failed
  BatchSummary s = me.tell(results);
  EXPECT_EQ(s.dead, 1u);
  EXPECT_EQ(s.failed, 3u);
  EXPECT_EQ(s.alive, 46u);
  EXPECT_EQ(me.counters().evaluations, 50u);
  EXPECT_EQ(me.counters().failures.at("simulation diverged"), 1u);
  EXPECT_EQ(me.counters().failures.at("the reward is not finite"), 1u);
  for (const Elite* e : me.archive().elites()) EXPECT_LE(e->reward, 0.0);
  EXPECT_EQ(s.added + s.improved + (46 - s.added - s.improved), 46u);
}

TEST(MapElites, ExceptionsInEvaluationsBecomeFailures) {
  std::vector<Vector> genomes(8, Vector::Constant(4, 0.5));
  genomes[3][0] = 0.9;
  Evaluator eval = [](const Vector& g) -> EvaluationResult {
    if (g[0] > 0.8) throw std::runtime_error("boom");
    return toy(g);
  };
  for (int threads : {1, 2}) {
    auto results = evaluate_batch(genomes, eval, threads);
    ASSERT_EQ(results.size(), 8u);
    EXPECT_TRUE(results[3].failed());
    EXPECT_EQ(results[3].error, "boom");
    EXPECT_FALSE(results[2].failed());
  }
}

TEST(MapElites, AllDeadKeepsDrawingRandomGenomes) {
  MapElites me(GridArchive(CellLayout::uniform(2, 10), 4), small_options(), 5);
  me.ask();
  me.tell(std::vector<EvaluationResult>(50, EvaluationResult::dead()));
  const auto& g = me.ask();
  EXPECT_EQ(g.size(), 20u);
  me.tell(evaluate_all(g));
  EXPECT_GT(me.archive().size(), 0u);
  EXPECT_EQ(me.counters().dead, 50u);
}

TEST(MapElites, CutBatchIsAPrefixOfTheFullBatch) {
  MapElites a(GridArchive(CellLayout::uniform(2, 10), 4), small_options(), 9);
  MapElites b = a;
  std::vector<Vector> full = a.ask();
  std::vector<Vector> cut = b.ask(7);
  ASSERT_EQ(cut.size(), 7u);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(cut[i], full[i]);
}

TEST(MapElites, RunIsDeterminedBySeedWhateverTheThreads) {
  tasks::ArmRepertoire arm({.dofs = 6, .bins = 20});
  Evaluator eval = [&](const Vector& g) { return arm.evaluate(g); };
  RunOptions ro;
  ro.evaluations = 3000;
  auto run = [&](int threads, std::uint64_t seed) {
    MapElites me(GridArchive(arm.grid(), arm.genome_size()), small_options(), seed);
    run_map_elites(me, [&](const std::vector<Vector>& g) { return evaluate_batch(g, eval, threads); }, ro);
    return me;
  };
  MapElites one = run(1, 42), two = run(2, 42), four = run(4, 42), other = run(2, 43);
  EXPECT_EQ(one.counters().evaluations, 3000u);
  EXPECT_EQ(one.batches(), 1u + (3000u - 50u + 19u) / 20u);
  EXPECT_TRUE(one.archive() == two.archive());
  EXPECT_TRUE(one.archive() == four.archive());
  EXPECT_FALSE(one.archive() == other.archive());
  EXPECT_GT(one.archive().coverage(), 0.3);
}

TEST(MapElites, ImprovesOverRandomSearch) {
  // MAP-Elites on the arm fills more cells with better rewards than its own random first batch.
  tasks::ArmRepertoire arm({.dofs = 8, .bins = 20});
  MapElitesOptions o;
  o.initial = 200;
  o.batch = 200;
  MapElites me(GridArchive(arm.grid(), arm.genome_size()), o, 11);
  Evaluator eval = [&](const Vector& g) { return arm.evaluate(g); };
  auto batch = [&](const std::vector<Vector>& g) { return evaluate_batch(g, eval, 1); };
  RunOptions ro;
  ro.evaluations = 200;
  run_map_elites(me, batch, ro);
  double score_random = me.archive().qd_score(tasks::ArmRepertoire::reward_lower_bound());
  std::size_t cells_random = me.archive().size();
  ro.evaluations = 10000;
  run_map_elites(me, batch, ro);
  EXPECT_GT(me.archive().size(), cells_random + 50);
  EXPECT_GT(me.archive().qd_score(tasks::ArmRepertoire::reward_lower_bound()), 2 * score_random);
}

TEST(MapElites, ResumingFromStateEqualsUninterrupted) {
  tasks::ArmRepertoire arm({.dofs = 5, .bins = 15});
  Evaluator eval = [&](const Vector& g) { return arm.evaluate(g); };
  auto batch = [&](const std::vector<Vector>& g) { return evaluate_batch(g, eval, 2); };
  RunOptions ro;
  ro.evaluations = 2000;
  MapElites whole(GridArchive(arm.grid(), arm.genome_size()), small_options(), 5);
  run_map_elites(whole, batch, ro);
  MapElites part(GridArchive(arm.grid(), arm.genome_size()), small_options(), 5);
  ro.evaluations = 930;
  run_map_elites(part, batch, ro);
  MapElites resumed(part.state());
  ro.evaluations = 2000;
  run_map_elites(resumed, batch, ro);
  EXPECT_TRUE(whole.archive() == resumed.archive());
  EXPECT_EQ(whole.counters(), resumed.counters());
}

TEST(MapElites, BadOptions) {
  MapElitesOptions o;
  o.batch = 0;
  EXPECT_THROW(MapElites(GridArchive(CellLayout::uniform(2, 10), 4), o, 1), InputError);
}
