#include "mlei/qd/map_elites.hpp"

#include <cmath>
#include <limits>
#include <map>

#include "mlei/core/error.hpp"
#include "mlei/qd/map_elites_options.hpp"

namespace mlei::qd {

void MapElitesOptions::validate() const {
  map_elites_option_table().check_ranges(*this);  // each number's range (map_elites_options.cpp)
  variation.validate();
  require(!emitters.empty(), "MAP-Elites: at least one emitter (MapElitesOptions::emitters)");
  for (const EmitterOptions& e : emitters) e.validate();
  emitter_slots(emitters, batch);  // throws when a share would be empty
}

double default_archive_learning_rate(const std::vector<EmitterOptions>& emitters) {
  for (const EmitterOptions& e : emitters)
    if (e.kind == EmitterKind::kCmaMae) return 0.01;
  return 1;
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
    : MapElites(State{std::move(archive), std::move(options), seed, 0, {}, {}, {}}) {}

MapElites::MapElites(State state) : state_(std::move(state)) {
  const MapElitesOptions& o = state_.options;
  o.validate();
  slots_ = emitter_slots(o.emitters, o.batch);
  shares_.resize(slots_.size());
  for (const EmitterSlot& slot : slots_)
    emitters_.push_back(make_emitter(slot.options, o.variation, state_.archive.genome_size()));
  const bool fresh = state_.batches == 0;
  if (!state_.emitters.empty()) {
    require(state_.emitters.size() == slots_.size(),
            "MAP-Elites: the state holds " + std::to_string(state_.emitters.size()) + " emitter states for " +
                std::to_string(slots_.size()) + " emitters");
    for (std::size_t e = 0; e < slots_.size(); ++e) emitters_[e]->restore(state_.emitters[e]);
  } else if (!fresh) {
    for (const EmitterSlot& slot : slots_)
      require(!uses_cma(slot.options.kind), "MAP-Elites: a run under way needs its CMA emitters' state");
  }
  state_.emitters.assign(emitters_.size(), {});  // state() fills them in when asked
  if (o.archive_learning_rate < 1) {
    if (state_.thresholds.empty()) {
      require(fresh || state_.archive.empty(), "MAP-Elites: a run under way needs its cell thresholds");
      state_.thresholds.assign(state_.archive.cells(), o.threshold_min);
    }
    require(state_.thresholds.size() == state_.archive.cells(), "MAP-Elites: one threshold per cell");
  } else {
    require(state_.thresholds.empty(), "MAP-Elites: thresholds without an archive learning rate below 1");
  }
}

const MapElites::State& MapElites::state() const {
  for (std::size_t e = 0; e < emitters_.size(); ++e) state_.emitters[e] = emitters_[e]->state();
  return state_;
}

MapElites::MapElites(const MapElites& other) : MapElites(other.state()) {
  shares_ = other.shares_;
  asked_ = other.asked_;
  pending_ = other.pending_;
}

MapElites& MapElites::operator=(const MapElites& other) {
  if (this != &other) *this = MapElites(other);
  return *this;
}

MapElites::MapElites(MapElites&&) noexcept = default;
MapElites& MapElites::operator=(MapElites&&) noexcept = default;
MapElites::~MapElites() = default;

bool MapElites::random_batch() const { return state_.batches == 0 && state_.options.initial > 0; }

std::size_t MapElites::next_batch_size() const {
  if (random_batch()) return state_.options.initial;
  std::size_t n = 0;
  for (const EmitterSlot& slot : slots_) n += slot.batch;
  return n;
}

// Emitter 0 draws from (seed, b) as mlei 0.4 and earlier did, so the paper's runs are unchanged.
static Rng emitter_stream(std::uint64_t seed, std::uint64_t batch, std::size_t emitter) {
  return emitter == 0 ? Rng(seed, {stream_tag("map"), batch}) : Rng(seed, {stream_tag("map"), batch, emitter});
}

const std::vector<Vector>& MapElites::ask(std::size_t max_size) {
  if (pending_) throw Error("MAP-Elites: ask() called twice; tell() the results of the previous batch first");
  std::size_t n = std::min(next_batch_size(), max_size);
  require(n >= 1, "MAP-Elites: ask() for an empty batch");
  asked_.resize(n);
  if (random_batch()) {
    // Even over a pre-filled archive: the paper's run starts with G random policies.
    Rng rng(state_.seed, {stream_tag("map"), state_.batches});
    for (Vector& g : asked_) {
      g.resize(state_.archive.genome_size());
      fill_random_genome(g, state_.options.variation, rng);
    }
  } else {
    std::size_t filled = 0;
    for (std::size_t e = 0; e < slots_.size() && filled < n; ++e) {
      // The whole share, then as much as the budget leaves: a cut batch is a prefix of the full one
      // whatever the order in which an emitter draws.
      Rng rng = emitter_stream(state_.seed, state_.batches, e);
      emitters_[e]->ask(state_.archive, slots_[e].batch, rng, shares_[e]);
      for (std::size_t i = 0; i < shares_[e].size() && filled < n; ++i) asked_[filled++] = shares_[e][i];
    }
  }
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

// What one result finds in the archive before its batch: emitters are told what each genome did
// against the archive they drew from, as pyribs' batch insertion does, whatever the order
// within the batch.
struct MapElites::Before {
  bool viable = false;
  std::size_t cell = 0;
  bool empty = true;
  double elite = 0;
  double threshold = 0;
};

MapElites::Before MapElites::look_up(const EvaluationResult& r, BatchSummary& s) {
  const std::string why = r.failed() ? r.error : (r.alive ? invalid_reason(r, state_.archive.dims()) : "");
  Before b;
  if (!why.empty()) {
    ++s.failed;
    state_.counters.count_failure(why);
    return b;
  }
  if (!r.alive) {
    ++s.dead;
    return b;
  }
  ++s.alive;
  b.viable = true;
  b.cell = state_.archive.cell_of(r.descriptor);
  const Elite* e = state_.archive.at(b.cell);
  b.empty = e == nullptr;
  b.elite = e ? e->reward : 0;
  if (!state_.thresholds.empty()) b.threshold = state_.thresholds[b.cell];
  return b;
}

Outcome MapElites::outcome(const EvaluationResult& r, const Before& b) const {
  using S = Outcome::Status;
  if (!b.viable) return {S::kNotViable, -std::numeric_limits<double>::infinity()};
  if (state_.thresholds.empty()) {
    if (b.empty) return {S::kNew, r.reward};
    return {r.reward > b.elite ? S::kImproved : S::kRejected, r.reward - b.elite};
  }
  const S status = !(r.reward > b.threshold) ? S::kRejected : b.empty ? S::kNew : S::kImproved;
  return {status, r.reward - b.threshold};
}

// CMA-MAE's thresholds after a batch (Fontaine & Nikolaidis 2023, the batch form pyribs uses):
// a cell that k rewards of mean f beat moves to (1 - alpha)^k t + (1 - (1 - alpha)^k) f.
void MapElites::update_thresholds(const std::vector<EvaluationResult>& results, const std::vector<Before>& before) {
  if (state_.thresholds.empty()) return;
  std::map<std::size_t, std::pair<int, double>> beaten;  // cell -> (k, sum of rewards)
  for (std::size_t i = 0; i < results.size(); ++i)
    if (before[i].viable && results[i].reward > before[i].threshold) {
      auto& [k, sum] = beaten[before[i].cell];
      ++k;
      sum += results[i].reward;
    }
  const double keep = 1 - state_.options.archive_learning_rate;
  for (const auto& [cell, ks] : beaten) {
    const double kept = std::pow(keep, ks.first);
    double& t = state_.thresholds[cell];
    t = kept * t + (1 - kept) * (ks.second / ks.first);
  }
}

BatchSummary MapElites::tell(const std::vector<EvaluationResult>& results) {
  if (!pending_) throw Error("MAP-Elites: tell() without a pending ask()");
  require(results.size() == asked_.size(), "MAP-Elites: tell() got " + std::to_string(results.size()) +
                                               " results for a batch of " + std::to_string(asked_.size()) + " genomes");
  BatchSummary s;
  s.batch = state_.batches;
  s.size = results.size();
  std::vector<Before> before;
  std::vector<Outcome> outcomes;
  before.reserve(results.size());
  outcomes.reserve(results.size());
  for (const EvaluationResult& r : results) {
    before.push_back(look_up(r, s));
    outcomes.push_back(outcome(r, before.back()));
  }
  for (std::size_t i = 0; i < results.size(); ++i) {
    if (!before[i].viable) continue;
    const Insertion ins = state_.archive.insert(results[i].descriptor, results[i].reward, asked_[i]);
    s.added += ins == Insertion::kNew;
    s.improved += ins == Insertion::kImproved;
  }
  update_thresholds(results, before);
  if (!random_batch()) {
    std::size_t begin = 0;
    for (std::size_t e = 0; e < slots_.size() && begin < asked_.size(); ++e) {
      const std::size_t end = std::min(begin + slots_[e].batch, asked_.size());
      shares_[e].resize(end - begin);  // what a budget cut left of the share
      const std::vector<Outcome> own(outcomes.begin() + begin, outcomes.begin() + end);
      Rng rng(state_.seed, {stream_tag("restart"), state_.batches, e});
      emitters_[e]->tell(shares_[e], own, state_.archive, rng);
      begin = end;
    }
  }
  Counters& c = state_.counters;
  c.evaluations += s.size;
  c.alive += s.alive;
  c.dead += s.dead;
  c.failed += s.failed;
  c.added += s.added;
  c.improved += s.improved;
  ++state_.batches;
  pending_ = false;
  return s;
}

}  // namespace mlei::qd
