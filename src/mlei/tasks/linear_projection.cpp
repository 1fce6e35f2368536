#include "mlei/tasks/linear_projection.hpp"

#include <cmath>

#include "mlei/core/enum_names.hpp"
#include "mlei/core/error.hpp"

namespace mlei::tasks {
namespace {

constexpr double kDomain = 5.12;
constexpr double kShift = 0.4 * kDomain;  // the optimum, away from the centre

double raw(ProjectedFunction f, const Vector& x) {
  const Eigen::ArrayXd d = x.array() - kShift;
  if (f == ProjectedFunction::kSphere) return d.square().sum();
  return 10.0 * static_cast<double>(x.size()) + (d.square() - 10.0 * (2 * M_PI * d).cos()).sum();
}

double fold(double v) { return std::abs(v) <= kDomain ? v : kDomain / v; }

}  // namespace

constexpr NameTable<ProjectedFunction, 2> kProjectedFunctions{
    {{ProjectedFunction::kSphere, "sphere"}, {ProjectedFunction::kRastrigin, "rastrigin"}}};

std::string to_string(ProjectedFunction f) { return name_of(kProjectedFunctions, f); }
ProjectedFunction parse_projected_function(const std::string& name, const std::string& what) {
  return parse_name(kProjectedFunctions, name, "function", what);
}

void LinearProjectionOptions::validate() const {
  require(dims >= 2 && dims <= 100000 && dims % 2 == 0,
          "linear projection: the solution dimension must be even and in [2, 100000], got " + std::to_string(dims));
  require(bins >= 1 && bins <= 10000,
          "linear projection: bins per measure must be in [1, 10000], got " + std::to_string(bins));
}

LinearProjection::LinearProjection(LinearProjectionOptions options)
    : options_((options.validate(), options)),
      worst_(raw(options.function, Vector::Constant(options.dims, -kDomain))) {}

CellLayout LinearProjection::grid() const { return CellLayout::uniform(2, options_.bins, Binning::kFloor); }

Vector LinearProjection::solution(const Vector& genome) const {
  require(genome.size() == options_.dims, "linear projection: genome has " + std::to_string(genome.size()) +
                                              " values, the task " + std::to_string(options_.dims));
  require(genome.allFinite() && (genome.array() >= 0).all() && (genome.array() <= 1).all(),
          "linear projection: genome values must be in [0, 1]");
  return ((2.0 * genome.array() - 1.0) * kHalfRange).matrix();
}

double LinearProjection::objective(const Vector& x) const { return 100.0 * (1.0 - raw(options_.function, x) / worst_); }

Eigen::Vector2d LinearProjection::measures(const Vector& x) const {
  const Eigen::Index half = x.size() / 2;
  Eigen::Vector2d m(0, 0);
  for (Eigen::Index i = 0; i < x.size(); ++i) m[i < half ? 0 : 1] += fold(x[i]);
  return m;
}

qd::EvaluationResult LinearProjection::evaluate(const Vector& genome) const {
  const Vector x = solution(genome);
  qd::EvaluationResult r;
  r.reward = objective(x);
  const double bound = options_.dims / 2 * kDomain;
  const Eigen::Vector2d m = measures(x);
  r.descriptor.resize(2);
  for (int k = 0; k < 2; ++k) r.descriptor[k] = (m[k] + bound) / (2 * bound);
  return r;
}

std::string LinearProjection::describe() const {
  return "linear-projection function=" + to_string(options_.function) + " dims=" + std::to_string(options_.dims) +
         " bins=" + std::to_string(options_.bins);
}

}  // namespace mlei::tasks
