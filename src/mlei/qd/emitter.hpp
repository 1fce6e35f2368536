#pragma once
// Emitters: where MAP-Elites' offspring come from (the shape of pyribs). Each batch, every emitter
// asks for its share of the genomes; once they are evaluated and inserted, it is told what became
// of each one, in the order it asked. Stateless emitters (the paper's mutation, iso+line) ignore
// the news; CMA-ME and CMA-MAE move their search distribution with it.
//
// Genomes live in [0, 1]^n; every emitter keeps them there.
#include <cstddef>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mlei/core/random.hpp"
#include "mlei/core/types.hpp"
#include "mlei/qd/grid_archive.hpp"
#include "mlei/qd/variation.hpp"

namespace mlei::qd {

enum class EmitterKind {
  /// The paper's operator: a mutation (VariationOptions) of an elite drawn uniformly.
  kMutation,
  /// Iso+line variation (Vassiliades & Mouret, GECCO 2018): two elites x, y drawn uniformly give
  /// x + sigma_iso N(0, I) + sigma_line N(0, 1) (y - x), clipped to [0, 1].
  kIsoLine,
  /// CMA-ME (Fontaine et al., GECCO 2020): a CMA-ES whose offspring are ranked by improvement,
  /// new cells first; the parents are those that entered the archive; it restarts from a random
  /// elite when none did (or when the CMA-ES has converged).
  kCmaMe,
  /// CMA-MAE (Fontaine & Nikolaidis, ICLR 2023): a CMA-ES ranked by the improvement over each
  /// cell's threshold (MapElitesOptions::archive_learning_rate), the best half as parents; it
  /// restarts when the CMA-ES has converged.
  kCmaMae,
};

/// "mutation", "iso-line", "cma-me", "cma-mae", and back (InputError names `what` and the choices).
std::string to_string(EmitterKind kind);
EmitterKind parse_emitter_kind(const std::string& name, const std::string& what = "emitter");
bool uses_cma(EmitterKind kind);

struct EmitterOptions {
  EmitterKind kind = EmitterKind::kMutation;
  /// Copies of this emitter, each with its own state and random stream.
  std::size_t count = 1;
  /// Genomes each copy asks for per batch; 0: an equal share of MapElitesOptions::batch among
  /// the emitters that set none.
  std::size_t batch = 0;
  /// Iso+line: the isotropic and the line step, in genome units (the paper's 0.01 and 0.2, for
  /// genomes in [0, 1]).
  double sigma_iso = 0.01;
  double sigma_line = 0.2;
  /// CMA-ME / CMA-MAE: the CMA-ES's initial and restart step size, in genome units.
  double sigma0 = 0.1;
  /// Every gene of the starting point: CMA-ME / CMA-MAE's first mean (restarts start from a
  /// random elite), iso+line's parent while the archive is empty.
  double x0 = 0.5;
  /// CMA-ME / CMA-MAE: sep-CMA-ES (a diagonal covariance, O(n) per sample; pyribs' example's
  /// choice for CMA-MAE since 2025) instead of the full CMA-ES of the papers. JSON: "es":
  /// "sep-cma-es" (or "cma-es").
  bool separable = false;

  /// Throws InputError naming the option.
  void validate() const;
  bool operator==(const EmitterOptions&) const = default;
};

/// What became of one genome an emitter asked for.
struct Outcome {
  /// In ranking order: a new cell beats an improvement, which beats a rejection.
  enum class Status { kNotViable = 0, kRejected = 1, kImproved = 2, kNew = 3 };
  Status status = Status::kNotViable;
  /// The improvement: for a new cell, the reward minus the cell's threshold (the reward itself
  /// when the archive keeps no thresholds); otherwise the reward minus the cell's threshold or
  /// elite before the insertion (negative for a rejection). -inf when not viable.
  double value = 0;
};

class Emitter {
 public:
  virtual ~Emitter() = default;
  /// `n` genomes into `out` (resized to n), drawn from `rng` and the archive as it is before this
  /// batch. `out` holds the previous batch's genomes: writing over them reuses their storage, so
  /// a run does not allocate per offspring.
  virtual void ask(const GridArchive& archive, std::size_t n, Rng& rng, std::vector<Vector>& out) = 0;
  /// The outcomes of the last ask's genomes, in order (fewer than asked when a budget cut the
  /// batch short). `rng` is a stream of its own, for restarts.
  virtual void tell(const std::vector<Vector>& genomes, const std::vector<Outcome>& outcomes,
                    const GridArchive& archive, Rng& rng) {
    (void)genomes, (void)outcomes, (void)archive, (void)rng;
  }
  /// What carries from batch to batch, as numbers (empty when nothing does); checkpoints hold it.
  virtual std::vector<double> state() const { return {}; }
  /// Continues from state(); throws InputError when it does not fit this emitter.
  virtual void restore(const std::vector<double>& state);
};

/// One emitter of `options.kind` for genomes of `genome_size` genes; the mutation emitter uses
/// `variation`.
std::unique_ptr<Emitter> make_emitter(const EmitterOptions& options, const VariationOptions& variation,
                                      int genome_size);

/// One entry per emitter copy, in order: its options and its share of the batch. Throws
/// InputError when a share would be empty or there is no emitter.
struct EmitterSlot {
  EmitterOptions options;
  std::size_t batch = 0;
};
std::vector<EmitterSlot> emitter_slots(const std::vector<EmitterOptions>& emitters, std::size_t batch);

/// `--emitters` text: comma-separated KIND[:COUNT] (e.g. "iso-line", "cma-mae:15",
/// "mutation,iso-line:2"), or a JSON array of objects with the keys of EmitterOptions ("kind",
/// "count", "batch", "sigma_iso", "sigma_line", "sigma0", "x0", "es"). InputError names `what`.
std::vector<EmitterOptions> parse_emitters(const std::string& text, const std::string& what = "--emitters");
/// The JSON form of a list of emitters (what parse_emitters reads back), as text and as a value.
std::string emitters_json(const std::vector<EmitterOptions>& emitters);
nlohmann::json emitters_value(const std::vector<EmitterOptions>& emitters);
/// An option's JSON value for the emitters: the text parse_emitters reads, or an array as
/// emitters_value writes. InputError names `what`.
std::vector<EmitterOptions> emitters_from_value(const nlohmann::json& value, const std::string& what);

}  // namespace mlei::qd
