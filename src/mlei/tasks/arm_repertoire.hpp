#pragma once
// The arm repertoire, the classic MAP-Elites benchmark (Cully et al.; the pyribs tutorial): a
// planar arm whose behavior is where its end effector ends up and whose quality is how smooth
// the posture is: `mlei map-elites --task arm`, a task that runs in seconds beside the hexapod.
#include <string>

#include "mlei/core/cell_layout.hpp"
#include "mlei/qd/evaluation.hpp"
#include "mlei/tasks/arm.hpp"

namespace mlei::tasks {

struct ArmRepertoireOptions {
  /// Joints of the arm (links of 1 m each); 5 as in the paper's arm experiment.
  int dofs = 5;
  /// Bins per descriptor dimension (a bins x bins grid over the reachable square).
  int bins = 50;
  void validate() const;  ///< InputError naming the option
};

class ArmRepertoire {
 public:
  explicit ArmRepertoire(ArmRepertoireOptions options = {});

  int genome_size() const { return options_.dofs; }
  /// 2-D grid over [0, 1]^2, Floor binning.
  CellLayout grid() const;
  /// Joint angles: gene g in [0, 1] -> (2 g - 1) pi in [-pi, pi].
  Vector joint_angles(const Vector& genome) const;
  /// reward = minus the variance of the joint angles (0 for a straight arm, never below -pi^2);
  /// descriptor = end effector (x, y) in [-L, L]^2 (L = total length) scaled to [0, 1]^2.
  /// Throws InputError on a wrong genome size, a NaN or a gene outside [0, 1].
  qd::EvaluationResult evaluate(const Vector& genome) const;
  /// A lower bound of the reward (the QD-score offset): -pi^2.
  static double reward_lower_bound();
  /// Identifies the task in checkpoints: "arm dofs=5 bins=50".
  std::string describe() const;

 private:
  ArmRepertoireOptions options_;
  PlanarArm arm_;
};

}  // namespace mlei::tasks
