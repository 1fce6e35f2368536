#include "convert.hpp"

#include <cmath>
#include <cstring>

#include "mlei/bo/options_json.hpp"
#include "mlei/core/error.hpp"

namespace mlei::python {
namespace {

DoubleArray as_double_array(const py::handle& value, const std::string& what) {
  if (value.is_none()) throw InputError(what + ": expected an array of numbers, got None");
  if (py::isinstance<py::str>(value) || py::isinstance<py::bytes>(value))
    throw InputError(what + ": expected an array of numbers, got a string");
  DoubleArray array = DoubleArray::ensure(value);
  if (!array) {
    PyErr_Clear();
    throw InputError(what + ": expected an array of numbers, got " +
                     std::string(py::str(py::type::handle_of(value).attr("__name__"))));
  }
  return array;
}

std::string shape_of(const DoubleArray& a) {
  std::string s = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) s += (k ? ", " : "") + std::to_string(a.shape(k));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

}  // namespace

Vector to_vector(const py::handle& value, const std::string& what, long size) {
  DoubleArray a = as_double_array(value, what);
  require(a.ndim() <= 1, what + ": expected a 1-D array, got shape " + shape_of(a));
  const long n = a.ndim() == 0 ? 1 : static_cast<long>(a.shape(0));
  require(size < 0 || n == size, what + ": expected " + std::to_string(size) + " values, got " + std::to_string(n));
  Vector v(n);
  if (n > 0) std::memcpy(v.data(), a.data(), static_cast<std::size_t>(n) * sizeof(double));
  return v;
}

Matrix to_points(const py::handle& value, const std::string& what, long dim) {
  DoubleArray a = as_double_array(value, what);
  require(a.ndim() == 1 || a.ndim() == 2, what + ": expected an (n, d) array, got shape " + shape_of(a));
  const long n = a.ndim() == 1 ? 1 : static_cast<long>(a.shape(0));
  const long d = a.ndim() == 1 ? static_cast<long>(a.shape(0)) : static_cast<long>(a.shape(1));
  require(dim < 0 || d == dim, what + ": expected points of " + std::to_string(dim) + " values (shape (n, " +
                                   std::to_string(dim) + ")), got shape " + shape_of(a));
  Matrix m(d, n);
  if (m.size() > 0) std::memcpy(m.data(), a.data(), static_cast<std::size_t>(m.size()) * sizeof(double));
  return m;
}

std::vector<bool> to_bools(const py::handle& value, const std::string& what, std::size_t size) {
  py::array_t<bool, py::array::c_style | py::array::forcecast> a =
      py::array_t<bool, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!a) {
    PyErr_Clear();
    throw InputError(what + ": expected an array of booleans");
  }
  require(a.ndim() == 1 && static_cast<std::size_t>(a.shape(0)) == size,
          what + ": expected " + std::to_string(size) + " booleans");
  return std::vector<bool>(a.data(), a.data() + size);
}

void require_finite(const Vector& values, const std::string& what) {
  for (Eigen::Index i = 0; i < values.size(); ++i)
    require(std::isfinite(values[i]),
            what + ": value " + std::to_string(i) + " is not finite (" + std::to_string(values[i]) + ")");
}

py::array_t<double> to_numpy(const Vector& v) {
  py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
  if (v.size() > 0) std::memcpy(out.mutable_data(), v.data(), static_cast<std::size_t>(v.size()) * sizeof(double));
  return out;
}

py::array_t<double> points_to_numpy(const Matrix& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.cols()), static_cast<py::ssize_t>(points.rows())});
  if (points.size() > 0)
    std::memcpy(out.mutable_data(), points.data(), static_cast<std::size_t>(points.size()) * sizeof(double));
  return out;
}

nlohmann::json to_json(const py::handle& value, const std::string& what) {
  using nlohmann::json;
  if (value.is_none()) return nullptr;
  const py::module_ np = py::module_::import("numpy");
  // bool before int: Python's bool is an int, and NumPy's bool_ is neither.
  if (py::isinstance<py::bool_>(value) || py::isinstance(value, np.attr("bool_"))) return value.cast<bool>();
  if (PyLong_Check(value.ptr()) || py::isinstance(value, np.attr("integer"))) {
    const py::int_ i = py::reinterpret_steal<py::int_>(PyNumber_Index(value.ptr()));
    if (py::int_(0).attr("__le__")(i).cast<bool>()) return i.cast<std::uint64_t>();
    return i.cast<std::int64_t>();
  }
  if (PyFloat_Check(value.ptr()) || py::isinstance(value, np.attr("floating"))) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::dict>(value)) {
    json out = json::object();
    for (auto item : py::reinterpret_borrow<py::dict>(value))
      out[py::str(item.first).cast<std::string>()] = to_json(item.second, what);
    return out;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value) || py::isinstance<py::array>(value)) {
    json out = json::array();
    for (py::handle item : py::iter(value)) out.push_back(to_json(item, what));
    return out;
  }
  throw InputError(what + ": a value of type " + std::string(py::str(py::type::handle_of(value).attr("__name__"))) +
                   " is not an option value");
}

py::object from_json(const nlohmann::json& value) {
  using nlohmann::json;
  switch (value.type()) {
    case json::value_t::null:
      return py::none();
    case json::value_t::boolean:
      return py::bool_(value.get<bool>());
    case json::value_t::number_unsigned:
      return py::int_(value.get<std::uint64_t>());
    case json::value_t::number_integer:
      return py::int_(value.get<std::int64_t>());
    case json::value_t::number_float:
      return py::float_(value.get<double>());
    case json::value_t::string:
      return py::str(value.get<std::string>());
    case json::value_t::array: {
      py::list out;
      for (const json& e : value) out.append(from_json(e));
      return out;
    }
    case json::value_t::object: {
      py::dict out;
      for (auto it = value.begin(); it != value.end(); ++it) out[py::str(it.key())] = from_json(it.value());
      return out;
    }
    default:
      throw InputError("a JSON value of type " + std::string(value.type_name()) + " has no Python value");
  }
}

py::dict options_dict(const bo::Options& options) {
  const nlohmann::json j = bo::options_to_json(options);
  py::dict out;
  for (const std::string& key : bo::option_keys()) out[py::str(key)] = from_json(j.at(key));
  return out;
}

}  // namespace mlei::python
