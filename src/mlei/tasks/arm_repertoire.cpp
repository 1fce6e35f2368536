#include "mlei/tasks/arm_repertoire.hpp"

#include <cmath>

#include "mlei/core/error.hpp"

namespace mlei::tasks {

void ArmRepertoireOptions::validate() const {
  require(dofs >= 1 && dofs <= 1000,
          "arm repertoire: the number of joints (dofs) must be in [1, 1000], got " + std::to_string(dofs));
  require(bins >= 1 && bins <= 10000,
          "arm repertoire: the bins per axis (bins) must be in [1, 10000], got " + std::to_string(bins));
}

ArmRepertoire::ArmRepertoire(ArmRepertoireOptions options)
    : options_((options.validate(), options)), arm_(Vector::Ones(options.dofs)) {}

CellLayout ArmRepertoire::grid() const { return CellLayout::uniform(2, options_.bins, Binning::kFloor); }

Vector ArmRepertoire::joint_angles(const Vector& genome) const {
  require(genome.size() == options_.dofs, "arm repertoire: genome has " + std::to_string(genome.size()) +
                                              " values, the arm " + std::to_string(options_.dofs) + " joints");
  require(genome.allFinite() && (genome.array() >= 0).all() && (genome.array() <= 1).all(),
          "arm repertoire: genome values must be in [0, 1]");
  return ((2.0 * genome.array() - 1.0) * M_PI).matrix();
}

qd::EvaluationResult ArmRepertoire::evaluate(const Vector& genome) const {
  Vector q = joint_angles(genome);
  qd::EvaluationResult r;
  r.reward = 0.0 - (q.array() - q.mean()).square().mean();  // 0.0 - x: a straight arm scores +0, not -0
  double reach = static_cast<double>(options_.dofs);
  Eigen::Vector2d tip = arm_.forward(q);
  r.descriptor.resize(2);
  r.descriptor << (tip.x() / reach + 1.0) / 2.0, (tip.y() / reach + 1.0) / 2.0;
  return r;
}

double ArmRepertoire::reward_lower_bound() { return -M_PI * M_PI; }

std::string ArmRepertoire::describe() const {
  return "arm dofs=" + std::to_string(options_.dofs) + " bins=" + std::to_string(options_.bins);
}

}  // namespace mlei::tasks
