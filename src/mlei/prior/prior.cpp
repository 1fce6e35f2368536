#include "mlei/prior/prior.hpp"

#include <cmath>
#include <cstdio>

#include "mlei/core/error.hpp"

namespace mlei::prior {

Vector Prior::evaluate(const Matrix& X) const {
  Vector out(X.cols());
  for (Eigen::Index i = 0; i < X.cols(); ++i) out[i] = (*this)(X.col(i));
  return out;
}

ConstantPrior::ConstantPrior(double value) : value_(value) {
  require(std::isfinite(value), "constant prior: value must be finite");
}

std::string ConstantPrior::name() const {
  char buf[64];
  std::snprintf(buf, sizeof buf, "constant(%g)", value_);
  return buf;
}

FunctionPrior::FunctionPrior(std::string name, std::function<double(const Vector&)> f)
    : name_(std::move(name)), f_(std::move(f)) {
  require(static_cast<bool>(f_), "function prior '" + name_ + "': no function given");
}

double FunctionPrior::operator()(const Vector& x) const {
  double v = f_(x);
  if (!std::isfinite(v)) throw InputError("prior '" + name_ + "' returned a non-finite value");
  return v;
}

}  // namespace mlei::prior
