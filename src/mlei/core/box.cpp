#include "mlei/core/box.hpp"

#include <cmath>
#include <string>

#include "mlei/core/error.hpp"

namespace mlei {

Box::Box(Vector lower, Vector upper) : lower_(std::move(lower)), upper_(std::move(upper)) {
  require(lower_.size() == upper_.size(), "box: lower bound has " + std::to_string(lower_.size()) +
                                              " dimensions, upper bound " + std::to_string(upper_.size()));
  require(lower_.size() > 0, "box: dimension must be at least 1");
  for (Eigen::Index i = 0; i < lower_.size(); ++i) {
    require(std::isfinite(lower_[i]) && std::isfinite(upper_[i]),
            "box: bound of dimension " + std::to_string(i) + " is not finite");
    require(lower_[i] < upper_[i], "box: lower bound of dimension " + std::to_string(i) +
                                       " is not below its upper bound");
  }
}

Box Box::unit(int dim) {
  require(dim > 0, "box: dimension must be at least 1");
  return Box(Vector::Zero(dim), Vector::Ones(dim));
}

bool Box::contains(const Vector& x) const {
  return x.size() == lower_.size() && (x.array() >= lower_.array()).all() && (x.array() <= upper_.array()).all();
}

Vector Box::to_unit(const Vector& x) const {
  return ((x - lower_).array() / (upper_ - lower_).array()).matrix();
}

Vector Box::from_unit(const Vector& u) const {
  return (lower_.array() + u.array() * (upper_ - lower_).array()).matrix();
}

}  // namespace mlei
