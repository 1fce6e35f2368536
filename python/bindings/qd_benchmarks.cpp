// mlei._mlei.qd_benchmarks: the linear-projection sphere and Rastrigin of quality diversity
// (`mlei map-elites --task sphere|rastrigin`), to run mlei.MapElites on them from Python.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "convert.hpp"
#include "mlei/tasks/linear_projection.hpp"

namespace mlei::python {

void bind_qd_benchmarks(py::module_& parent) {
  py::module_ m = parent.def_submodule("qd_benchmarks", "The standard QD benchmarks (docs/qd-benchmarks.md).");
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
                                    [](const py::object&) { return tasks::LinearProjection::genome_scale(); })
      .def(
          "archive",
          [](const tasks::LinearProjection& t) {
            return PyArchive{std::make_shared<qd::GridArchive>(t.grid(), t.genome_size())};
          },
          "An empty archive on the task's grid (bins x bins).")
      .def(
          "evaluate",
          [](const tasks::LinearProjection& t, const py::handle& genomes) {
            const Matrix g = to_points(genomes, "genomes", t.genome_size());
            Vector rewards(g.cols());
            Matrix descriptors(2, g.cols());
            for (Eigen::Index i = 0; i < g.cols(); ++i) {
              const qd::EvaluationResult e = t.evaluate(g.col(i));
              rewards[i] = e.reward;
              descriptors.col(i) = e.descriptor;
            }
            return py::make_tuple(to_numpy(rewards), points_to_numpy(descriptors));
          },
          py::arg("genomes"), "(rewards (n,), descriptors (n, 2)) of the rows of an (n, genome_size) array.");
}

}  // namespace mlei::python
