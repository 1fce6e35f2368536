#pragma once
// An axis-aligned search space. The GP works in the unit cube: length scales of 1 then mean
// "the whole range", as in Limbo, whatever the units of the real parameters.
#include "mlei/core/types.hpp"

namespace mlei {

class Box {
 public:
  Box() = default;
  /// Throws InputError if the sizes differ, a bound is not finite, or lower >= upper.
  Box(Vector lower, Vector upper);
  /// The unit cube [0, 1]^dim.
  static Box unit(int dim);

  int dim() const { return static_cast<int>(lower_.size()); }
  const Vector& lower() const { return lower_; }
  const Vector& upper() const { return upper_; }
  bool contains(const Vector& x) const;

  Vector to_unit(const Vector& x) const;
  Vector from_unit(const Vector& u) const;

 private:
  Vector lower_, upper_;
};

}  // namespace mlei
