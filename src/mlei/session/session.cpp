#include "mlei/session/session.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "mlei/bo/optimizer.hpp"
#include "mlei/bo/options_json.hpp"
#include "mlei/core/atomic_file.hpp"
#include "mlei/core/error.hpp"
#include "mlei/core/hash.hpp"
#include "mlei/io/map_file.hpp"
#include "mlei/prior/density.hpp"
#include "mlei/qd/map_priors.hpp"
#include "mlei/selection/registry.hpp"
#include "mlei/session/folder_lock.hpp"
#include "mlei/session/request.hpp"

namespace mlei::session {

using nlohmann::json;

namespace {

constexpr const char* kConfigFile = "session.json";
constexpr const char* kJournalFile = "journal.jsonl";

std::vector<double> to_vector(const Vector& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

Vector from_json_vector(const json& j, const std::string& what) {
  require(j.is_array(), what + " must be an array of numbers");
  Vector v(static_cast<Eigen::Index>(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i) {
    require(j[i].is_number(), what + " must be an array of numbers");
    v[static_cast<Eigen::Index>(i)] = j[i].get<double>();
  }
  return v;
}

std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  require(static_cast<bool>(in), "session: cannot open map file " + path.string());
  std::ostringstream all;
  all << in.rdbuf();
  return all.str();
}

json import_json(const io::ArchiveImportOptions& o) {
  return {{"descriptor_dims", o.descriptor_dims}, {"reward_column", o.reward_column},
          {"bins", o.bins},                       {"binning", to_string(o.binning)},
          {"lower", o.lower},                     {"upper", o.upper},
          {"max_merged_fraction", o.max_merged_fraction}};
}

io::ArchiveImportOptions import_from_json(const json& j) {
  io::ArchiveImportOptions o;
  o.descriptor_dims = j.at("descriptor_dims").get<int>();
  o.reward_column = j.at("reward_column").get<int>();
  o.bins = j.at("bins").get<int>();
  o.binning = parse_binning(j.at("binning").get<std::string>(), "session: import binning");
  o.lower = j.at("lower").get<double>();
  o.upper = j.at("upper").get<double>();
  o.max_merged_fraction = j.at("max_merged_fraction").get<double>();
  return o;
}

// A session over maps (simulated priors meeting a robot) learns each prior's gap to the robot
// (bo::GapPrior::learned(), docs/trust.md) unless its BO options give a gap prior, or an
// acquisition the gap does not apply to (UCB, the prior combination). Written into the session's
// configuration when it starts, so a resume uses what the session started with, whatever the
// default of the mlei that resumes it.
void apply_default_gap(SessionConfig& c) {
  if (c.maps.empty() || c.bo.contains("gap_stds") || c.bo.contains("gap_weights")) return;
  const auto named = [&](const char* key, const std::string& fallback) {
    return c.bo.contains(key) && c.bo.at(key).is_string() ? c.bo.at(key).get<std::string>() : fallback;
  };
  if (named("acquisition", "ei") != "ei" || named("selection", c.selection) == "combine") return;
  const bo::GapPrior learned = bo::GapPrior::learned();
  c.bo["gap_stds"] = learned.stds;
  if (!learned.weights.empty()) c.bo["gap_weights"] = learned.weights;
}

json densities_json(const std::vector<SessionConfig::Belief>& beliefs) {
  json out = json::array();
  for (const SessionConfig::Belief& b : beliefs) out.push_back({{"mean", to_vector(b.mean)}, {"std", to_vector(b.std)}});
  return out;
}

std::vector<SessionConfig::Belief> densities_from_json(const json& j) {
  require(j.is_array(), "session: \"densities\" must be an array of {\"mean\": [...], \"std\": [...]}");
  std::vector<SessionConfig::Belief> out;
  for (const json& b : j) {
    require(b.is_object() && b.contains("mean") && b.contains("std"),
            "session: each density is an object {\"mean\": [...], \"std\": [...]}");
    out.push_back({from_json_vector(b.at("mean"), "densities' mean"), from_json_vector(b.at("std"), "densities' std")});
  }
  return out;
}

// `hashes`: the FNV-1a of each map file, then of the centroids file if any, as read when the
// session was built.
json config_json(const SessionConfig& c, const std::vector<std::uint64_t>& hashes) {
  json maps = json::array();
  for (std::size_t k = 0; k < c.maps.size(); ++k) maps.push_back({{"path", c.maps[k].string()}, {"fnv1a", hashes[k]}});
  json centroids = nullptr;
  if (!c.centroids.empty()) centroids = {{"path", c.centroids.string()}, {"fnv1a", hashes.back()}};
  return {{"format", "mlei-session 1"},
          {"maps", maps},
          {"import", import_json(c.import)},
          {"centroids", centroids},
          {"lower", to_vector(c.lower)},
          {"upper", to_vector(c.upper)},
          {"prior", c.prior},
          {"constant_prior", c.constant_prior},
          {"densities", densities_json(c.densities)},
          {"selection", c.selection},
          {"fixed_prior", c.fixed_prior},
          {"initial_samples", c.initial_samples},
          {"kernel", c.kernel},
          {"seed", c.seed},
          {"bo", c.bo}};
}

// The configuration, and in `map_hashes` the hash each map file (then the centroids file) had when
// the session started.
SessionConfig config_from_json(const json& j, const std::filesystem::path& file, std::vector<std::uint64_t>& map_hashes) {
  require(j.value("format", "") == "mlei-session 1", file.string() + ": not an mlei session (format 1)");
  SessionConfig c;
  for (const json& m : j.at("maps")) {
    c.maps.emplace_back(m.at("path").get<std::string>());
    map_hashes.push_back(m.at("fnv1a").get<std::uint64_t>());
  }
  // Sessions started before the import options were stored kept only descriptor_dims.
  if (j.contains("import")) c.import = import_from_json(j.at("import"));
  else c.import.descriptor_dims = j.at("descriptor_dims").get<int>();
  if (j.contains("centroids") && !j.at("centroids").is_null()) {
    c.centroids = j.at("centroids").at("path").get<std::string>();
    map_hashes.push_back(j.at("centroids").at("fnv1a").get<std::uint64_t>());
  }
  c.lower = from_json_vector(j.at("lower"), "lower");
  c.upper = from_json_vector(j.at("upper"), "upper");
  c.prior = j.at("prior").get<std::string>();
  c.constant_prior = j.at("constant_prior").get<double>();
  if (j.contains("densities")) c.densities = densities_from_json(j.at("densities"));  // none before 0.8.0
  c.selection = j.at("selection").get<std::string>();
  c.fixed_prior = j.at("fixed_prior").get<int>();
  c.initial_samples = j.at("initial_samples").get<int>();
  c.kernel = j.at("kernel").get<std::string>();
  c.seed = j.at("seed").get<std::uint64_t>();
  c.bo = j.value("bo", json::object());
  return c;
}

// Appends a line and waits until it is on disk: a tell is acknowledged only after this.
void append_durably(const std::filesystem::path& path, const std::string& line) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw Error("session: cannot open " + path.string() + ": " + std::strerror(errno));
  const std::string data = line + "\n";
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ::close(fd);
      throw Error("session: cannot write " + path.string() + ": " + std::strerror(errno));
    }
    done += static_cast<std::size_t>(n);
  }
  const bool synced = ::fsync(fd) == 0;
  ::close(fd);
  if (!synced) throw Error("session: cannot flush " + path.string() + " to disk: " + std::strerror(errno));
}

struct JournalEntry {
  int id;
  Vector x;
  double reward;
  std::vector<double> predictions;  // per prior, NaN where none; empty: none given
};

// A journal entry's "predictions" (one number or null per prior), NaN for null.
std::vector<double> journal_predictions(const json& j, const std::string& where) {
  require(j.is_array(), where + ": \"predictions\" must be an array");
  std::vector<double> out;
  for (const json& v : j) {
    require(v.is_null() || (v.is_number() && std::isfinite(v.get<double>())),
            where + ": a prediction must be a finite number or null");
    out.push_back(v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>());
  }
  return out;
}

json predictions_json(const std::vector<double>& predictions) {
  json j = json::array();
  for (double v : predictions) j.push_back(std::isnan(v) ? json(nullptr) : json(v));
  return j;
}

// One journal line as an entry; nullopt when it is not JSON at all (a write cut short), and an
// InputError naming the line when it is JSON but not an entry (a corrupt journal).
std::optional<JournalEntry> journal_entry(const std::string& line, const std::string& where) {
  const json j = json::parse(line, nullptr, false);
  if (j.is_discarded()) return std::nullopt;
  try {
    require(j.is_object() && j.contains("id") && j.contains("x") && j.contains("reward") &&
                j.at("id").is_number_integer() && j.at("reward").is_number(),
            where + ": not a journal entry");
    return JournalEntry{j.at("id").get<int>(), from_json_vector(j.at("x"), where + ": x"), j.at("reward").get<double>(),
                        j.contains("predictions") ? journal_predictions(j.at("predictions"), where)
                                                  : std::vector<double>{}};
  } catch (const json::exception& e) {
    throw InputError(where + ": not a journal entry (" + e.what() + ")");
  }
}

// The journal's entries. Its last line may be what a crash left of an append: cut before its
// newline. If that part is a whole entry it is kept (and its newline added), since nothing of it
// is missing; otherwise it was never acknowledged and is dropped. Either repair is described in
// `notes`. Any other bad line is an error naming the file and line.
std::vector<JournalEntry> read_journal(const std::filesystem::path& path, std::vector<std::string>& notes) {
  std::vector<JournalEntry> entries;
  if (!std::filesystem::exists(path)) return entries;
  const std::string text = file_bytes(path);
  std::size_t start = 0;
  int line_number = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    const bool terminated = end != std::string::npos;
    const bool last = !terminated || end + 1 == text.size();
    const std::string line = text.substr(start, terminated ? end - start : std::string::npos);
    const std::string where = path.string() + ":" + std::to_string(++line_number);
    std::optional<JournalEntry> entry = journal_entry(line, where);
    if (!entry) {
      require(last, where + ": not a journal entry (not JSON)");
      write_file_atomically(path, std::string_view(text).substr(0, start));
      notes.push_back(where + ": dropped the last line, cut short by a crash (its tell was never acknowledged; the "
                              "trial is proposed again): '" + printable(line, 200) + "'");
      break;
    }
    require(entry->id == static_cast<int>(entries.size()) + 1, where + ": trial ids out of order (trial " +
                                                                   std::to_string(entry->id) + " after " +
                                                                   std::to_string(entries.size()) + ")");
    entries.push_back(std::move(*entry));
    if (!terminated) {
      append_durably(path, "");  // the newline, so that the next tell starts a line of its own
      notes.push_back(where + ": the last entry (trial " + std::to_string(entries.back().id) +
                      ") had no newline, the end of its write cut by a crash; it is whole, so it is kept and the "
                      "newline added");
      break;
    }
    start = end + 1;
  }
  return entries;
}

}  // namespace

void SessionConfig::validate() const {
  if (maps.empty()) {
    require(lower.size() > 0 && lower.size() == upper.size(),
            "session: a box needs lower and upper bounds of the same, non-zero size (or give maps)");
    Box check(lower, upper);
    require(prior == "zero" || prior == "constant", "session: unknown prior '" + prior + "' (zero or constant)");
    require(std::isfinite(constant_prior), "session: the constant prior must be finite");
    for (std::size_t k = 0; k < densities.size(); ++k) {
      try {
        prior::GaussianDensity(Box(lower, upper), densities[k].mean, densities[k].std);  // refuses a bad one
      } catch (const InputError& e) {
        throw InputError("session: density " + std::to_string(k) + ": " + e.what());
      }
    }
  } else {
    require(lower.size() == 0 && upper.size() == 0, "session: give maps or a box, not both");
    require(densities.empty(), "session: densities are beliefs over a box; over maps there are none");
  }
  require(import.descriptor_dims >= 0, "session: import.descriptor_dims must be >= 0");
  require(import.reward_column >= 0, "session: import.reward_column must be >= 0");
  require(centroids.empty() || !maps.empty(), "session: centroids are for maps; a box has none");
  selection::require_strategy(selection);
  gp::parse_kernel_type(kernel);
  require(initial_samples >= -1, "session: initial_samples must be >= 0 (or -1 for the default)");
  require(fixed_prior >= 0, "session: fixed_prior must be >= 0");
  bo::options_from_json(bo);  // an unknown key or a bad value names itself
}

struct Session::State {
  std::filesystem::path dir;
  SessionConfig config;
  std::vector<qd::GridArchive> maps;
  std::vector<std::uint64_t> map_hashes;  // FNV-1a of each map file, then of the centroids file, as read by build()
  std::vector<std::size_t> cells;  // the candidates, over maps
  std::vector<prior::PriorPtr> priors;
  std::optional<bo::Optimizer> optimizer;
  std::optional<bo::Suggestion> pending;
  std::vector<std::vector<double>> told_predictions;  // per trial told, its predictions (NaN: none)
  std::optional<FolderLock> lock;                     // held for the session's whole life
  std::vector<std::string> notes;                     // what resume() repaired in the journal

  int told() const { return optimizer->observations(); }
  std::filesystem::path journal() const { return dir / kJournalFile; }

  /// `started_with`: the maps' hashes when the session started (resume), or empty (create).
  void build(const std::vector<std::uint64_t>& started_with = {}) {
    config.validate();
    bo::Options o;
    o.selection = config.selection;
    o.selection_options["fixed_prior"] = config.fixed_prior;
    o.kernel = gp::parse_kernel_type(config.kernel);
    o.seed = config.seed;
    const json& extra = config.bo;
    if (config.maps.empty()) {
      priors.push_back(config.prior == "zero" ? prior::PriorPtr(std::make_shared<prior::ZeroPrior>())
                                              : std::make_shared<prior::ConstantPrior>(config.constant_prior));
      o.initial_samples = config.initial_samples < 0 ? 3 : config.initial_samples;
      o = bo::options_from_json(extra, o);
      o.validate(static_cast<int>(priors.size()));
      const Box box(config.lower, config.upper);
      std::vector<prior::DensityPtr> densities;
      for (std::size_t k = 0; k < config.densities.size(); ++k)
        densities.push_back(std::make_shared<prior::GaussianDensity>(box, config.densities[k].mean,
                                                                     config.densities[k].std,
                                                                     "belief " + std::to_string(k)));
      optimizer.emplace(box, priors, o, densities);
      return;
    }
    io::MapReadOptions read;
    read.archive = config.import;
    // Each file is read once, for its hash and its content, and must be the file the session started with.
    auto read_checked = [&](const std::filesystem::path& path, const char* what) {
      std::string bytes = file_bytes(path);
      map_hashes.push_back(fnv1a(bytes));
      require(started_with.empty() || map_hashes.back() == started_with[map_hashes.size() - 1],
              std::string("session: ") + what + " file " + path.string() + " changed since the session started");
      return bytes;
    };
    std::vector<std::string> contents;
    for (const auto& path : config.maps) contents.push_back(read_checked(path, "map"));
    if (!config.centroids.empty()) {
      std::istringstream in(read_checked(config.centroids, "centroids"));
      read.archive.centroids = io::read_centroids(in, config.centroids.string());
    }
    for (std::size_t k = 0; k < config.maps.size(); ++k)
      maps.push_back(io::read_map(contents[k], config.maps[k].string(), io::format_from_extension(config.maps[k]), read));
    std::vector<const qd::GridArchive*> archives;
    for (std::size_t k = 0; k < maps.size(); ++k) {
      archives.push_back(&maps[k]);
      priors.push_back(qd::archive_prior(maps[k], config.maps[k].filename().string()));
    }
    cells = qd::filled_cells(archives, qd::CellsFilled::kInAny);
    const CellLayout& grid = maps.front().shape();
    o.initial_samples = config.initial_samples < 0 ? 0 : config.initial_samples;
    o = bo::options_from_json(extra, o);
    o.validate(static_cast<int>(priors.size()));
    optimizer.emplace(Box(grid.lower, grid.upper), qd::cell_centers(grid, cells), priors, o);
  }

  const bo::Suggestion& ensure_pending() {
    if (!pending) pending = optimizer->ask();
    return *pending;
  }

  json trial_json(const bo::Suggestion& s, int id, std::optional<double> reward) const {
    json t = {{"id", id}, {"x", to_vector(s.x)}, {"random", s.random}};
    t["prior"] = s.prior >= 0 ? json(priors[static_cast<std::size_t>(s.prior)]->name()) : json(nullptr);
    t["prior_index"] = s.prior;
    // What the trials taught of the chosen prior's gap (bo::GapPrior): its posterior mean, in rewards.
    if (s.prior >= 0 && !s.gap_stds.empty())
      t["gap"] = s.gap_stds[static_cast<std::size_t>(s.prior)] * optimizer->reward_unit();
    if (!maps.empty() && s.candidate >= 0) {
      const std::size_t cell = cells[static_cast<std::size_t>(s.candidate)];
      t["cell"] = cell;
      // The gait to run: the chosen map's elite, or the first map that fills the cell (random trials).
      const qd::Elite* elite = s.prior >= 0 ? maps[static_cast<std::size_t>(s.prior)].at(cell) : nullptr;
      for (std::size_t k = 0; !elite && k < maps.size(); ++k) elite = maps[k].at(cell);
      if (elite) {
        t["genome"] = to_vector(elite->genome);
        t["predicted"] = elite->reward;
      }
      t["repeat"] = s.repeat;
    }
    if (reward) t["reward"] = *reward;
    return t;
  }

  json ask() {
    json r = trial_json(ensure_pending(), told() + 1, std::nullopt);
    r["ok"] = true;
    return r;
  }

  json tell(const Request& req) {
    const int id = req.id;
    const double reward = req.reward;
    const std::vector<double>& predictions = req.predictions;
    if (id >= 1 && id <= told()) {  // a tell repeated after a lost response: the same one is accepted again
      const double before = optimizer->trace()[static_cast<std::size_t>(id - 1)].reward;
      require(before == reward,
              "trial " + std::to_string(id) + " was told already, with reward " + json(before).dump());
      require(predictions_json(told_predictions[static_cast<std::size_t>(id - 1)]) == predictions_json(predictions),
              "trial " + std::to_string(id) + " was told already, with other predictions");
      return {{"ok", true}, {"id", id}, {"duplicate", true}};
    }
    require(id == told() + 1,
            "trial " + std::to_string(id) + " was never asked (the next trial is " + std::to_string(told() + 1) + ")");
    const bo::Suggestion& s = ensure_pending();
    bo::Optimizer updated = *optimizer;  // all or nothing: the journal and the model move together
    updated.tell(s.x, reward, predictions);
    json entry = {{"id", id}, {"x", to_vector(s.x)}, {"reward", reward}};
    if (std::any_of(predictions.begin(), predictions.end(), [](double v) { return !std::isnan(v); }))
      entry["predictions"] = predictions_json(predictions);
    append_durably(journal(), entry.dump());
    optimizer = std::move(updated);
    told_predictions.push_back(predictions);
    pending.reset();
    return {{"ok", true}, {"id", id}, {"best", optimizer->best_reward()}};
  }

  json status() const {
    json trace = json::array();
    int id = 0;
    for (const bo::TraceEntry& e : optimizer->trace()) trace.push_back(trial_json(e, ++id, e.reward));
    return {{"ok", true},
            {"trials", told()},
            {"pending", pending ? json(told() + 1) : json(nullptr)},
            {"priors", priors.size()},
            {"trace", trace}};
  }

  json best() const {
    require(told() > 0, "no trial has been told yet");
    const bo::Trace& trace = optimizer->trace();
    std::size_t b = 0;
    for (std::size_t i = 1; i < trace.size(); ++i)
      if (trace[i].reward > trace[b].reward) b = i;
    json r = trial_json(trace[b], static_cast<int>(b) + 1, trace[b].reward);
    r["ok"] = true;
    return r;
  }

  void replay() {
    for (const JournalEntry& e : read_journal(journal(), notes)) {
      const bo::Suggestion& s = ensure_pending();
      require(s.x.size() == e.x.size() && s.x == e.x,
              journal().string() + ": trial " + std::to_string(e.id) +
                  " is not what this session proposes (were its maps or options changed?)");
      require(e.predictions.empty() || e.predictions.size() == priors.size(),
              journal().string() + ": trial " + std::to_string(e.id) + " has " + std::to_string(e.predictions.size()) +
                  " predictions for " + std::to_string(priors.size()) + " priors");
      const std::vector<double> predictions =
          e.predictions.empty() ? std::vector<double>(priors.size(), std::numeric_limits<double>::quiet_NaN())
                                : e.predictions;
      optimizer->tell(s.x, e.reward, predictions);
      told_predictions.push_back(predictions);
      pending.reset();
    }
  }
};

Session::Session(std::unique_ptr<State> state) : state_(std::move(state)) {}
Session::Session(Session&&) noexcept = default;
Session& Session::operator=(Session&&) noexcept = default;
Session::~Session() = default;

Session Session::create(const std::filesystem::path& dir, const SessionConfig& config) {
  config.validate();
  auto state = std::make_unique<State>();
  state->dir = dir;
  state->config = config;
  apply_default_gap(state->config);
  for (auto& m : state->config.maps) m = std::filesystem::absolute(m);
  if (!state->config.centroids.empty()) state->config.centroids = std::filesystem::absolute(state->config.centroids);
  state->build();  // before the folder exists: bad maps or options leave nothing behind
  std::filesystem::create_directories(dir);
  state->lock.emplace(dir);  // a live session there is refused here, naming its pid
  require(!std::filesystem::exists(dir / kConfigFile),
          "session: " + dir.string() + " holds a session already (continue it with resume)");
  write_file_atomically(dir / kConfigFile, config_json(state->config, state->map_hashes).dump(2) + "\n");
  return Session(std::move(state));
}

Session Session::resume(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / kConfigFile;
  require(std::filesystem::exists(file),
          "session: no session in " + dir.string() + " (" + file.string() + " is missing)");
  auto state = std::make_unique<State>();
  state->dir = dir;
  state->lock.emplace(dir);  // before anything is read or repaired
  const json j = json::parse(file_bytes(file), nullptr, false);
  require(!j.is_discarded(), file.string() + ": not JSON");
  std::vector<std::uint64_t> started_with;
  try {
    state->config = config_from_json(j, file, started_with);
  } catch (const json::exception& e) {
    throw InputError(file.string() + ": " + e.what());
  }
  state->build(started_with);
  state->replay();
  return Session(std::move(state));
}

std::string Session::handle(std::string_view line) {
  json response;
  try {
    const Request req = parse_request(line, state_->priors.size());
    switch (req.op) {
      case Op::kAsk:
        response = state_->ask();
        break;
      case Op::kTell:
        response = state_->tell(req);
        break;
      case Op::kStatus:
        response = state_->status();
        break;
      case Op::kBest:
        response = state_->best();
        break;
    }
  } catch (const std::exception& e) {
    response = {{"ok", false}, {"error", printable(e.what(), 2000)}};
  }
  // Replacing what is not UTF-8 cannot be needed (printable() escaped it) but makes dump() unable to throw.
  return response.dump(-1, ' ', false, json::error_handler_t::replace);
}

int Session::trials() const { return state_->told(); }
const std::vector<std::string>& Session::resume_notes() const { return state_->notes; }
const SessionConfig& Session::config() const { return state_->config; }

}  // namespace mlei::session
