#include "mlei/qd/variation.hpp"

#include <algorithm>
#include <cmath>

#include "mlei/core/enum_names.hpp"
#include "mlei/core/error.hpp"

namespace mlei::qd {
namespace {

int random_grid_index(int steps, Rng& rng) { return static_cast<int>(rng.index(static_cast<std::size_t>(steps) + 1)); }

// One bounded polynomial step of a gene in [0, 1] (Deb & Agrawal 1995, the variant that
// shrinks the step near a bound so the result stays inside).
double polynomial_step(double y, double eta, Rng& rng) {
  double r = rng.uniform();
  double power = 1.0 / (eta + 1.0);
  double delta_q;
  if (r < 0.5) {
    double xy = 1.0 - y;
    double val = 2.0 * r + (1.0 - 2.0 * r) * std::pow(xy, eta + 1.0);
    delta_q = std::pow(val, power) - 1.0;
  } else {
    double xy = y;
    double val = 2.0 * (1.0 - r) + 2.0 * (r - 0.5) * std::pow(xy, eta + 1.0);
    delta_q = 1.0 - std::pow(val, power);
  }
  return std::clamp(y + delta_q, 0.0, 1.0);
}

}  // namespace

constexpr NameTable<MutationKind, 2> kMutations{
    {{MutationKind::kGrid, "grid"}, {MutationKind::kPolynomial, "polynomial"}}};

std::string to_string(MutationKind kind) { return name_of(kMutations, kind); }
MutationKind parse_mutation_kind(const std::string& name, const std::string& what) {
  return parse_name(kMutations, name, "mutation operator", what);
}

void VariationOptions::validate() const {
  require(std::isfinite(rate) && rate >= 0 && rate <= 1,
          "mutation rate must be in [0, 1], got " + std::to_string(rate));
  require(grid_steps >= 1, "mutation grid steps must be at least 1, got " + std::to_string(grid_steps));
  require(std::isfinite(eta) && eta > 0, "polynomial mutation eta must be positive, got " + std::to_string(eta));
}

double grid_value(int k, int steps) { return static_cast<double>(k) / static_cast<double>(steps); }

bool on_grid(double v, int steps) {
  if (!(v >= 0 && v <= 1)) return false;
  int k = static_cast<int>(std::lround(v * steps));
  return grid_value(k, steps) == v;
}

void fill_random_genome(Vector& g, const VariationOptions& options, Rng& rng) {
  for (Eigen::Index i = 0; i < g.size(); ++i)
    g[i] = options.kind == MutationKind::kGrid
               ? grid_value(random_grid_index(options.grid_steps, rng), options.grid_steps)
               : rng.uniform();
}

Vector random_genome(int size, const VariationOptions& options, Rng& rng) {
  Vector g(size);
  fill_random_genome(g, options, rng);
  return g;
}

void mutate_in_place(Vector& child, const VariationOptions& options, Rng& rng) {
  for (Eigen::Index i = 0; i < child.size(); ++i) {
    if (!(rng.uniform() < options.rate)) continue;
    child[i] = options.kind == MutationKind::kGrid
                   ? grid_value(random_grid_index(options.grid_steps, rng), options.grid_steps)
                   : polynomial_step(std::clamp(child[i], 0.0, 1.0), options.eta, rng);
  }
}

Vector mutate(const Vector& parent, const VariationOptions& options, Rng& rng) {
  Vector child = parent;
  mutate_in_place(child, options, rng);
  return child;
}

}  // namespace mlei::qd
