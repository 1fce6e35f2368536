#pragma once
// A BO session that survives crashes, for a robot driven from any language (`mlei session`,
// docs/session.md). Requests and responses are JSON objects, one per line:
//   {"op": "ask"}                          -> the next trial: id, x, prior (and, over maps, cell and genome)
//   {"op": "tell", "id": 3, "reward": 1.2} -> accepted once it is on disk; an optional
//     "predictions": [p_0, null, ...] gives, per prior, its prediction of the trial's policy
//     (e.g. that gait simulated in each map's situation), its exact value there (bo::Optimizer::tell)
//   {"op": "status"} / {"op": "best"}      -> the trials so far / the best one
// Every response has "ok": true, or "ok": false and "error". A bad request never ends the session.
//
// The folder holds session.json (the configuration), journal.jsonl (one line per accepted tell,
// fsync'ed before the response) and session.lock (flock'ed by the one process running it).
// Resuming replays the journal through the same optimiser, which is deterministic for its seed, so
// a session killed at any point and resumed gives exactly the trials of an uninterrupted one; the
// trial pending at the crash is proposed again.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "mlei/core/types.hpp"
#include "mlei/io/map_file.hpp"

namespace mlei::session {

struct SessionConfig {
  /// Map files (any format mlei reads): one prior per map, the candidates are the cells they fill.
  /// Empty: a continuous box, lower..upper.
  std::vector<std::filesystem::path> maps;
  /// How maps that store no cells (Sferes .dat, pyribs .csv) are read: their layout, grid and range
  /// (io::ArchiveImportOptions; its centroids are ignored here, see `centroids`).
  io::ArchiveImportOptions import;
  /// A CVT archive's centroids file (io::load_centroids), for such maps; empty: none.
  std::filesystem::path centroids;
  Vector lower, upper;
  /// The box's prior: "zero" or "constant" (of value constant_prior).
  std::string prior = "zero";
  double constant_prior = 0;
  /// Without maps: beliefs of where the optimum lies, for rules that weigh the search by them
  /// (`selection` "pibo", docs/bo-benchmarks.md): each an independent normal per coordinate,
  /// truncated to the box (prior::GaussianDensity). Empty: none.
  struct Belief {
    Vector mean, std;
  };
  std::vector<Belief> densities;
  std::string selection = "mlei";  ///< a prior-selection rule (selection/registry.hpp)
  int fixed_prior = 0;
  /// Random trials first; -1: none over maps (the first trial is the maps' best cell), 3 in a box.
  int initial_samples = -1;
  std::string kernel = "se";
  std::uint64_t seed = 1;
  /// Any other bo::Options fields, as bo::options_from_json reads them (e.g. {"likelihood_groups":
  /// [0, 0, 1], "warm_start": true}); applied after the fields above, so its keys win. Over maps,
  /// without gap_stds / gap_weights here (and with EI, not the prior combination), create() adds
  /// the learned gap prior (bo::GapPrior::learned()) to the configuration it writes.
  nlohmann::json bo = nlohmann::json::object();

  /// Throws InputError naming the first bad field.
  void validate() const;
};

class Session {
 public:
  /// Starts a session in `dir` (created if needed); refuses a folder that holds one already. The
  /// folder is locked for the Session's life: another process (or Session) on it is refused,
  /// naming the holder's pid (FolderLock).
  static Session create(const std::filesystem::path& dir, const SessionConfig& config);
  /// Continues the session of `dir`: its configuration, then its journal replayed (the folder
  /// locked as by create). A last journal line cut by a crash was never acknowledged and is
  /// dropped; a whole last entry that only lacks its newline is kept; resume_notes() says which.
  /// Any other bad line is an error naming the file and line.
  static Session resume(const std::filesystem::path& dir);

  Session(Session&&) noexcept;
  Session& operator=(Session&&) noexcept;
  ~Session();

  /// One request line in, one response line out (JSON, without the newline). Never throws: any
  /// bytes get a response, a bad request's being its error (parse_request, session/request.hpp).
  std::string handle(std::string_view request);

  /// What resume() repaired in the journal, one sentence each (file:line, what was dropped or
  /// kept), for the caller to show: the library prints nothing itself.
  const std::vector<std::string>& resume_notes() const;

  /// Trials told so far.
  int trials() const;
  const SessionConfig& config() const;

 private:
  struct State;
  explicit Session(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace mlei::session
