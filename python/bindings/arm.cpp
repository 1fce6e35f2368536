// mlei._mlei.arm: the planar arm of the paper's first experiment and the arm repertoire task.
#include "mlei/tasks/arm.hpp"

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "convert.hpp"
#include "qd_task.hpp"
#include "mlei/bo/options_json.hpp"
#include "mlei/core/error.hpp"
#include "mlei/experiments/arm_options.hpp"
#include "mlei/tasks/arm_repertoire.hpp"

namespace mlei::python {

void bind_arm(py::module_& parent) {
  py::module_ m = parent.def_submodule("arm", "The planar arm of the paper's first experiment (section IV-A).");
  py::class_<tasks::PlanarArm>(m, "PlanarArm", "A planar arm of revolute joints (5 links of 1 m by default).")
      .def(py::init([](const py::handle& links) {
             if (links.is_none()) return tasks::PlanarArm();
             return tasks::PlanarArm(to_vector(links, "links"));
           }),
           py::arg("links") = py::none())
      .def_property_readonly("dofs", &tasks::PlanarArm::dofs)
      .def(
          "forward",
          [](const tasks::PlanarArm& arm, const py::handle& joints) {
            const Matrix q = to_points(joints, "joints", arm.dofs());
            Matrix out(2, q.cols());
            for (Eigen::Index i = 0; i < q.cols(); ++i) {
              const Eigen::Vector2d p = arm.forward(q.col(i));
              out(0, i) = p.x();
              out(1, i) = p.y();
            }
            return points_to_numpy(out);
          },
          py::arg("joints"), "End-effector positions of the rows of an (n, dofs) array: (n, 2).")
      .def(
          "reward",
          [](const tasks::PlanarArm& arm, const py::handle& joints, const py::handle& target) {
            const Matrix q = to_points(joints, "joints", arm.dofs());
            const Vector t = to_vector(target, "target", 2);
            Vector out(q.cols());
            for (Eigen::Index i = 0; i < q.cols(); ++i) out[i] = arm.reward(q.col(i), t);
            return to_numpy(out);
          },
          py::arg("joints"), py::arg("target"), "Minus the distance of each end effector to the target: (n,).");
  m.def(
      "paper_prior_targets",
      [](std::uint64_t targets_seed) {
        const experiments::ArmSetup s = experiments::ArmSetup::paper(targets_seed);
        Matrix t(2, static_cast<Eigen::Index>(s.prior_targets.size()));
        for (std::size_t k = 0; k < s.prior_targets.size(); ++k)
          t.col(static_cast<Eigen::Index>(k)) = s.prior_targets[k];
        return points_to_numpy(t);
      },
      py::arg("targets_seed") = experiments::ArmExperimentOptions{}.targets_seed,
      "The targets of the paper's priors 2..10, (9, 2): four fixed, five drawn from targets_seed (as `mlei arm`).");
  m.def(
      "bo_options",
      [](const std::string& protocol) {
        return options_dict(experiments::arm_options(experiments::parse_protocol(protocol)).bo);
      },
      py::arg("protocol") = "mlei", "The BO options `mlei arm --protocol` runs with, as a dict.");

  auto repertoire =
      py::class_<tasks::ArmRepertoire>(m, "ArmRepertoire",
                                       "The arm repertoire task of `mlei map-elites --task arm`: a genome of joint\n"
                                       "angles in [0, 1], descriptor = the end effector, reward = minus the joints' "
                                       "variance.")
          .def(py::init([](int dofs, int bins) { return tasks::ArmRepertoire({dofs, bins}); }), py::arg("dofs") = 5,
               py::arg("bins") = 50)
          .def_property_readonly("genome_size", &tasks::ArmRepertoire::genome_size)
          .def_property_readonly("task", &tasks::ArmRepertoire::describe, "How checkpoints name the task.");
  add_task_methods<tasks::ArmRepertoire>(repertoire);
}

}  // namespace mlei::python
