#pragma once
// Vocabulary types shared by every layer.
#include <Eigen/Core>

namespace mlei {

using Vector = Eigen::VectorXd;
/// Points are stored as columns: a d x n matrix holds n points of dimension d.
using Matrix = Eigen::MatrixXd;

}  // namespace mlei
