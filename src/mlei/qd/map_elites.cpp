#include "mlei/qd/map_elites.hpp"

#include <cmath>

#include "mlei/core/error.hpp"

namespace mlei::qd {

void MapElitesOptions::validate() const {
  require(initial >= 1, "MAP-Elites: the initial batch needs at least 1 genome (MapElitesOptions::initial)");
  require(batch >= 1, "MAP-Elites: batches need at least 1 genome (MapElitesOptions::batch)");
  variation.validate();
}

void Counters::count_failure(const std::string& message) {
  auto it = failures.find(message);
  if (it != failures.end())
    ++it->second;
  else if (failures.size() < kMaxMessages)
    failures.emplace(message, 1);
  else
    ++failures[kOtherMessages];
}

MapElites::MapElites(GridArchive archive, MapElitesOptions options, std::uint64_t seed)
    : MapElites(State{std::move(archive), std::move(options), seed, 0, {}}) {}

MapElites::MapElites(State state) : state_(std::move(state)) { state_.options.validate(); }

std::size_t MapElites::next_batch_size() const {
  return state_.batches == 0 ? state_.options.initial : state_.options.batch;
}

Vector MapElites::make_genome(const std::vector<const Elite*>& parents, Rng& rng) const {
  const VariationOptions& v = state_.options.variation;
  if (parents.empty()) return random_genome(state_.archive.genome_size(), v, rng);
  const Elite* parent = parents[rng.index(parents.size())];
  return mutate(parent->genome, v, rng);
}

const std::vector<Vector>& MapElites::ask(std::size_t max_size) {
  if (pending_) throw Error("MAP-Elites: ask() called twice; tell() the results of the previous batch first");
  std::size_t n = std::min(next_batch_size(), max_size);
  require(n >= 1, "MAP-Elites: ask() for an empty batch");
  // Batch 0 is random even over a pre-filled archive: the paper's run starts with G random policies.
  std::vector<const Elite*> parents;
  if (state_.batches > 0) parents = state_.archive.elites();
  Rng rng(state_.seed, {stream_tag("map"), state_.batches});
  asked_.clear();
  asked_.reserve(n);
  for (std::size_t i = 0; i < n; ++i) asked_.push_back(make_genome(parents, rng));
  pending_ = true;
  return asked_;
}

namespace {
// Why an alive result cannot enter the archive, or "" if it can.
std::string invalid_reason(const EvaluationResult& r, int dims) {
  if (!std::isfinite(r.reward)) return "the reward is not finite";
  if (r.descriptor.size() != dims)
    return "the descriptor has " + std::to_string(r.descriptor.size()) + " values, the grid " + std::to_string(dims);
  if (!r.descriptor.allFinite()) return "the descriptor is not finite";
  return "";
}
}  // namespace

BatchSummary MapElites::tell(const std::vector<EvaluationResult>& results) {
  if (!pending_) throw Error("MAP-Elites: tell() without a pending ask()");
  require(results.size() == asked_.size(), "MAP-Elites: tell() got " + std::to_string(results.size()) +
                                               " results for a batch of " + std::to_string(asked_.size()) +
                                               " genomes");
  BatchSummary s;
  s.batch = state_.batches;
  s.size = results.size();
  Counters& c = state_.counters;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const EvaluationResult& r = results[i];
    std::string why = r.failed() ? r.error : (r.alive ? invalid_reason(r, state_.archive.dims()) : "");
    if (!why.empty()) {
      ++s.failed;
      c.count_failure(why);
    } else if (!r.alive) {
      ++s.dead;
    } else {
      ++s.alive;
      Insertion ins = state_.archive.insert(r.descriptor, r.reward, asked_[i]);
      s.added += ins == Insertion::kNew;
      s.improved += ins == Insertion::kImproved;
    }
  }
  c.evaluations += s.size;
  c.alive += s.alive;
  c.dead += s.dead;
  c.failed += s.failed;
  c.added += s.added;
  c.improved += s.improved;
  ++state_.batches;
  pending_ = false;
  asked_.clear();
  return s;
}

}  // namespace mlei::qd
