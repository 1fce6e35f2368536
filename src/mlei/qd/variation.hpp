#pragma once
// Variation operators of MAP-Elites: random genomes and mutations of an elite's genome.
// Genomes live in [0, 1]^n; the task maps them to its own parameters.
#include <string>

#include "mlei/core/random.hpp"
#include "mlei/core/types.hpp"

namespace mlei::qd {

enum class MutationKind {
  /// The default of the paper's code (Sferes2 `gen::Sampled` with 21 values): every gene takes
  /// one of the values k / grid_steps, k = 0..grid_steps ({0, 0.05, ..., 1} by default). Each
  /// gene is mutated independently with probability `rate`; a mutated gene gets a value drawn
  /// uniformly among all grid_steps + 1 values, which may be its current value, so a gene
  /// actually changes with probability rate * grid_steps / (grid_steps + 1) (4.76 % by default).
  kGrid,
  /// Bounded polynomial mutation (Deb & Agrawal): each gene, with probability `rate`, moves by
  /// a polynomially distributed step of index `eta` that never leaves [0, 1]. Genomes are
  /// continuous (random genomes are uniform in [0, 1]^n).
  kPolynomial,
};

/// "grid" / "polynomial", and back (throws InputError on anything else, naming `what`).
std::string to_string(MutationKind kind);
MutationKind parse_mutation_kind(const std::string& name, const std::string& what = "mutation");

struct VariationOptions {
  MutationKind kind = MutationKind::kGrid;
  /// Per-gene mutation probability.
  double rate = 0.05;
  /// Grid mutation: genes take the values k / grid_steps, k = 0..grid_steps.
  int grid_steps = 20;
  /// Polynomial mutation: distribution index; larger values give smaller steps.
  double eta = 15;

  /// Throws InputError (naming the option) on a rate outside [0, 1], fewer than 1 grid step or a
  /// non-positive eta.
  void validate() const;
  bool operator==(const VariationOptions&) const = default;
};

/// k / steps, exactly the value a grid gene takes.
double grid_value(int k, int steps);
/// Whether v is one of the grid values k / steps (bit for bit).
bool on_grid(double v, int steps);

/// A random genome: uniform grid values (Grid) or uniform in [0, 1] (Polynomial).
Vector random_genome(int size, const VariationOptions& options, Rng& rng);
/// A mutated copy of `parent` (which must lie in [0, 1]).
Vector mutate(const Vector& parent, const VariationOptions& options, Rng& rng);
/// The same two in place, with the same draws (no allocation).
void fill_random_genome(Vector& genome, const VariationOptions& options, Rng& rng);
void mutate_in_place(Vector& genome, const VariationOptions& options, Rng& rng);

}  // namespace mlei::qd
