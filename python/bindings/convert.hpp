#pragma once
// NumPy arrays and Python values to and from the library's types. Python's convention is one point
// per row ((n, d) arrays); the library's is one point per column (d x n): a C-ordered (n, d) array
// has exactly the bytes of the library's column-major d x n matrix, so points cross without a
// transpose. Every conversion refuses a wrong shape or a non-number with mlei::InputError (Python:
// ValueError) naming the argument.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mlei/bo/optimizer.hpp"
#include "mlei/core/types.hpp"

namespace mlei::python {

namespace py = pybind11;
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// A 1-D array of `size` numbers (any size when size < 0); a scalar counts as one number.
Vector to_vector(const py::handle& value, const std::string& what, long size = -1);
/// Points as rows: an (n, dim) array (any dim when dim < 0), returned as dim x n. A 1-D array of
/// dim numbers is one point.
Matrix to_points(const py::handle& value, const std::string& what, long dim = -1);
/// Booleans, one per entry.
std::vector<bool> to_bools(const py::handle& value, const std::string& what, std::size_t size);
/// Throws InputError naming `what` unless every value is finite.
void require_finite(const Vector& values, const std::string& what);

py::array_t<double> to_numpy(const Vector& v);

/// An (n,) array whose entry i is f(i): one column of a record (a trace, a trajectory, a batch).
template <class T, class F>
py::array_t<T> column(std::size_t n, F f) {
  py::array_t<T> out(static_cast<py::ssize_t>(n));
  auto a = out.template mutable_unchecked<1>();
  for (std::size_t i = 0; i < n; ++i) a(static_cast<py::ssize_t>(i)) = static_cast<T>(f(i));
  return out;
}
/// An (n, k) array whose entry (i, j) is f(i, j).
template <class T, class F>
py::array_t<T> table(std::size_t n, std::size_t k, F f) {
  py::array_t<T> out({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(k)});
  auto a = out.template mutable_unchecked<2>();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < k; ++j) a(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(j)) = f(i, j);
  return out;
}
/// A d x n matrix as an (n, d) array.
py::array_t<double> points_to_numpy(const Matrix& points);

/// A Python value (None, bool, int, float, str, list, dict, NumPy scalars and 1-D arrays) as JSON.
nlohmann::json to_json(const py::handle& value, const std::string& what);
py::object from_json(const nlohmann::json& value);
/// Every BO option with its value, in the order of bo::option_keys().
py::dict options_dict(const bo::Options& options);

}  // namespace mlei::python
