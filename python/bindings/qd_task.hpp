#pragma once
// The methods every MAP-Elites task class shares in Python (the arm repertoire, the QD
// benchmarks): an empty archive on its grid, and evaluate over the rows of a genome array.
#include <memory>

#include "bindings.hpp"
#include "convert.hpp"
#include "mlei/qd/evaluation.hpp"
#include "mlei/qd/grid_archive.hpp"

namespace mlei::python {

/// Adds archive() and evaluate(genomes) to a task bound as `cls` (Task: grid(), genome_size(),
/// evaluate(Vector) -> qd::EvaluationResult with a 2-D descriptor).
template <class Task, class Class>
void add_task_methods(Class& cls) {
  cls.def(
         "archive",
         [](const Task& t) { return PyArchive{std::make_shared<qd::GridArchive>(t.grid(), t.genome_size())}; },
         "An empty archive on the task's grid.")
      .def(
          "evaluate",
          [](const Task& t, const py::handle& genomes) {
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
