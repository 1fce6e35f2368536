// mlei._mlei.test_functions: the standard test functions of Bayesian optimisation
// (tasks/test_functions.hpp), one definition for mlei's own runs and for the other libraries' runs
// of the benchmark suite (bench/bo/).
#include "mlei/tasks/test_functions.hpp"

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "convert.hpp"

namespace mlei::python {

void bind_test_functions(py::module_& parent) {
  py::module_ m = parent.def_submodule(
      "test_functions", "The standard test functions of Bayesian optimisation, to minimise (docs/bo-benchmarks.md).");
  py::class_<tasks::TestFunction>(m, "TestFunction",
                                  "A test function with its domain, its global minimum and the noise of the suite's "
                                  "noisy variant; f(x) for a point x of the domain's dimension.")
      .def_property_readonly("name", &tasks::TestFunction::name)
      .def_property_readonly("dim", &tasks::TestFunction::dim)
      .def_property_readonly("lower", [](const tasks::TestFunction& f) { return to_numpy(f.domain().lower()); })
      .def_property_readonly("upper", [](const tasks::TestFunction& f) { return to_numpy(f.domain().upper()); })
      .def_property_readonly(
          "bounds",
          [](const tasks::TestFunction& f) {
            std::vector<std::pair<double, double>> out;
            for (int i = 0; i < f.dim(); ++i) out.emplace_back(f.domain().lower()[i], f.domain().upper()[i]);
            return out;
          },
          "[(lower, upper)] per coordinate, as mlei.Optimizer's bounds.")
      .def_property_readonly("minimum", &tasks::TestFunction::minimum, "The global minimum's value.")
      .def_property_readonly(
          "minimizers",
          [](const tasks::TestFunction& f) {
            std::vector<py::array_t<double>> out;
            for (const Vector& x : f.minimizers()) out.push_back(to_numpy(x));
            return out;
          },
          "Every global minimiser.")
      .def_property_readonly("noise_std", &tasks::TestFunction::noise_std, "The noisy variant's noise sd.")
      .def(
          "__call__", [](const tasks::TestFunction& f, const py::handle& x) { return f(to_vector(x, "x", f.dim())); },
          py::arg("x"), "f(x) at one point (a 1-D array of the function's dimension).")
      .def("__repr__", [](const tasks::TestFunction& f) { return "<mlei.test_functions." + f.name() + ">"; });
  m.def(
      "names",
      [] {
        std::vector<std::string> out;
        for (const tasks::TestFunction& f : tasks::test_functions()) out.push_back(f.name());
        return out;
      },
      "The suite's functions, in its order.");
  m.def(
      "get", [](const std::string& name) { return tasks::test_function(name); }, py::arg("name"),
      "One function by name (ValueError listing the names otherwise).");
}

}  // namespace mlei::python
