// mlei._mlei.qd_benchmarks: the linear-projection sphere and Rastrigin of quality diversity
// (`mlei map-elites --task sphere|rastrigin`), to run mlei.MapElites on them from Python.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "convert.hpp"
#include "qd_task.hpp"
#include "mlei/tasks/linear_projection.hpp"

namespace mlei::python {

void bind_qd_benchmarks(py::module_& parent) {
  py::module_ m = parent.def_submodule("qd_benchmarks", "The standard QD benchmarks (docs/qd-benchmarks.md).");
  auto projection =
      py::class_<tasks::LinearProjection>(
          m, "LinearProjection",
          "The linear-projection benchmark (Fontaine et al. 2020): genes g in [0, 1] give x = (2 g - 1) 10.24, the\n"
          "reward is the sphere or Rastrigin normalised to [0, 100], the descriptor the two folded half-sums of x\n"
          "scaled to [0, 1]^2. pyribs' sigma s is s / 20.48 in genome units (genome_scale).")
          .def(py::init([](const std::string& function, int dims, int bins) {
                 return tasks::LinearProjection({tasks::parse_projected_function(function, "function"), dims, bins});
               }),
               py::arg("function") = "sphere", py::arg("dims") = 100, py::arg("bins") = 100)
          .def_property_readonly("genome_size", &tasks::LinearProjection::genome_size)
          .def_property_readonly("task", &tasks::LinearProjection::describe, "How checkpoints name the task.")
          .def_property_readonly_static("genome_scale",
                                        [](const py::object&) { return tasks::LinearProjection::genome_scale(); });
  add_task_methods<tasks::LinearProjection>(projection);
}

}  // namespace mlei::python
