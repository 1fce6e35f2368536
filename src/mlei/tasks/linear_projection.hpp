#pragma once
// The linear-projection benchmarks of quality diversity (Fontaine et al., GECCO 2020; the CMA-MAE
// paper's "sphere" and "Rastrigin", pyribs' examples/sphere.py): a 100-D solution x, an
// objective normalised to [0, 100] over [-5.12, 5.12]^n (100 at x_i = 2.048, 0 at x_i = -5.12),
// and two measures, the sums of the two halves of x with every component outside [-5.12, 5.12]
// folded to 5.12 / x_i. The archive is 100 x 100 over [-n/2 5.12, n/2 5.12]^2.
//
// The published benchmark has no solution bounds; mlei's genomes live in [0, 1], so here
// x = (2 g - 1) 10.24: twice the domain, so no elite the unbounded benchmark can find is cut off
// (every measure is reached inside [-5.12, 5.12] and the objective falls outside it). A step of
// sigma in the papers' solution units is sigma / 20.48 in genome units (genome_scale()).
#include <string>

#include "mlei/core/cell_layout.hpp"
#include "mlei/qd/evaluation.hpp"

namespace mlei::tasks {

enum class ProjectedFunction { kSphere, kRastrigin };
/// "sphere" / "rastrigin", and back (InputError names `what` and the choices).
std::string to_string(ProjectedFunction f);
ProjectedFunction parse_projected_function(const std::string& name, const std::string& what);

struct LinearProjectionOptions {
  ProjectedFunction function = ProjectedFunction::kSphere;
  int dims = 100;  ///< of the solution (even, at least 2)
  int bins = 100;  ///< per measure
  void validate() const;  ///< InputError naming the option
};

class LinearProjection {
 public:
  /// Solution units per genome unit: x = (2 g - 1) kHalfRange.
  static constexpr double kHalfRange = 10.24;
  static constexpr double genome_scale() { return 2 * kHalfRange; }

  explicit LinearProjection(LinearProjectionOptions options = {});
  int genome_size() const { return options_.dims; }
  /// The measures' box scaled to [0, 1]^2, Floor binning (pyribs' GridArchive cells).
  CellLayout grid() const;
  Vector solution(const Vector& genome) const;
  /// The normalised objective of a solution (not clipped: far outside the domain it is negative).
  double objective(const Vector& x) const;
  /// The two measures of a solution, in solution units.
  Eigen::Vector2d measures(const Vector& x) const;
  /// reward = objective, descriptor = measures scaled to [0, 1]^2. InputError on a wrong size, a
  /// NaN or a gene outside [0, 1].
  qd::EvaluationResult evaluate(const Vector& genome) const;
  /// The QD-score offset: 0, as pyribs reports it (every elite inside the domain scores >= 0).
  static double reward_lower_bound() { return 0; }
  /// "linear-projection function=sphere dims=100 bins=100".
  std::string describe() const;

 private:
  LinearProjectionOptions options_;
  double worst_;  ///< the raw function at x_i = -5.12 for every i
};

}  // namespace mlei::tasks
