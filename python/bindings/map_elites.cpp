// mlei.MapElites' core: MAP-Elites as ask/tell, with checkpoints, so a Python simulator illuminates
// its own descriptor space.
#include "mlei/qd/map_elites.hpp"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>

#include "bindings.hpp"
#include "convert.hpp"
#include "mlei/core/error.hpp"
#include "mlei/qd/checkpoint.hpp"

namespace mlei::python {
namespace {

class PyMapElites {
 public:
  PyMapElites(const PyArchive& archive, std::uint64_t seed, std::size_t initial, std::size_t batch,
              const std::string& mutation, double rate, int grid_steps, double eta, const py::object& emitters,
              std::optional<double> archive_learning_rate, double threshold_min) {
    qd::MapElitesOptions o;
    // A list of dicts is the JSON form; a string is either form.
    const std::string spec = py::isinstance<py::str>(emitters)
                                 ? emitters.cast<std::string>()
                                 : py::module_::import("json").attr("dumps")(emitters).cast<std::string>();
    o.emitters = qd::parse_emitters(spec, "emitters");
    o.archive_learning_rate = archive_learning_rate.value_or(qd::default_archive_learning_rate(o.emitters));
    o.threshold_min = threshold_min;
    o.initial = initial;
    o.batch = batch;
    o.variation.kind = qd::parse_mutation_kind(mutation);
    o.variation.rate = rate;
    o.variation.grid_steps = grid_steps;
    o.variation.eta = eta;
    me_ = std::make_unique<qd::MapElites>(*archive.archive, o, seed);
  }
  explicit PyMapElites(qd::Checkpoint c) : me_(std::make_unique<qd::MapElites>(std::move(c.state))), task_(c.task) {}

  py::array_t<double> ask(std::optional<std::size_t> max_size) {
    const std::vector<Vector>& g = me_->ask(max_size.value_or(std::numeric_limits<std::size_t>::max()));
    Matrix m(me_->archive().genome_size(), static_cast<Eigen::Index>(g.size()));
    for (std::size_t i = 0; i < g.size(); ++i) m.col(static_cast<Eigen::Index>(i)) = g[i];
    asked_ = m;
    return points_to_numpy(m);
  }

  py::dict tell(const py::handle& batch, const py::handle& rewards, const py::handle& descriptors,
                const py::handle& alive) {
    require(me_->pending(), "MapElites.tell: no batch was asked for (call ask() first)");
    const long n = static_cast<long>(asked_.cols());
    const Matrix b = to_points(batch, "batch", asked_.rows());
    require(b.cols() == n && b == asked_,
            "MapElites.tell: batch is not the batch ask() gave (" + std::to_string(n) + " genomes)");
    const Vector r = to_vector(rewards, "rewards", n);
    const Matrix d = to_points(descriptors, "descriptors", me_->archive().dims());
    require(d.cols() == n, "descriptors: expected " + std::to_string(n) + " rows, got " + std::to_string(d.cols()));
    const std::vector<bool> a = alive.is_none() ? std::vector<bool>(static_cast<std::size_t>(n), true)
                                                : to_bools(alive, "alive", static_cast<std::size_t>(n));
    std::vector<qd::EvaluationResult> results(static_cast<std::size_t>(n));
    for (long i = 0; i < n; ++i) {
      qd::EvaluationResult& e = results[static_cast<std::size_t>(i)];
      e.reward = r[i];
      e.descriptor = d.col(i);
      e.alive = a[static_cast<std::size_t>(i)];
    }
    const qd::BatchSummary s = me_->tell(results);
    using namespace py::literals;
    return py::dict("batch"_a = s.batch, "size"_a = s.size, "alive"_a = s.alive, "dead"_a = s.dead,
                    "failed"_a = s.failed, "added"_a = s.added, "improved"_a = s.improved);
  }

  void save(const std::filesystem::path& path, const std::string& task, double elapsed_seconds) {
    const qd::Checkpoint c{me_->state(), task.empty() ? task_ : task, 0, elapsed_seconds};
    qd::write_checkpoint(path, c);
  }

  qd::MapElites& get() { return *me_; }
  const std::string& task() const { return task_; }

 private:
  std::unique_ptr<qd::MapElites> me_;
  Matrix asked_;
  std::string task_ = "python";
};

py::dict counters_dict(const qd::Counters& c) {
  using namespace py::literals;
  return py::dict("evaluations"_a = c.evaluations, "alive"_a = c.alive, "dead"_a = c.dead, "failed"_a = c.failed,
                  "added"_a = c.added, "improved"_a = c.improved, "failures"_a = c.failures);
}

}  // namespace

void bind_map_elites(py::module_& m) {
  const qd::MapElitesOptions d;
  py::class_<PyMapElites>(m, "MapElites")
      .def(py::init<const PyArchive&, std::uint64_t, std::size_t, std::size_t, const std::string&, double, int,
                    double, const py::object&, std::optional<double>, double>(),
           py::arg("archive"), py::arg("seed") = 0, py::arg("initial") = d.initial, py::arg("batch") = d.batch,
           py::arg("mutation") = to_string(d.variation.kind), py::arg("rate") = d.variation.rate,
           py::arg("grid_steps") = d.variation.grid_steps, py::arg("eta") = d.variation.eta,
           py::arg("emitters") = py::str("mutation"), py::arg("archive_learning_rate") = py::none(),
           py::arg("threshold_min") = d.threshold_min)
      .def(py::init([](const std::filesystem::path& checkpoint, const std::string& task) {
             qd::Checkpoint c = qd::read_checkpoint(checkpoint);
             require(
                 task.empty() || c.task == task,
                 "MapElites: " + checkpoint.string() + " is a checkpoint of task '" + c.task + "', not '" + task + "'");
             return PyMapElites(std::move(c));
           }),
           py::kw_only(), py::arg("checkpoint"), py::arg("task") = "")
      .def("ask", &PyMapElites::ask, py::arg("max_size") = py::none())
      .def("tell", &PyMapElites::tell, py::arg("batch"), py::arg("rewards"), py::arg("descriptors"),
           py::arg("alive") = py::none())
      .def("save", &PyMapElites::save, py::arg("path"), py::arg("task") = "", py::arg("elapsed_seconds") = 0.0)
      .def_property_readonly("task", &PyMapElites::task)
      .def_property_readonly(
          "archive", [](PyMapElites& me) { return PyArchive{std::make_shared<qd::GridArchive>(me.get().archive())}; })
      .def_property_readonly("counters", [](PyMapElites& me) { return counters_dict(me.get().counters()); })
      .def_property_readonly("batches", [](PyMapElites& me) { return me.get().batches(); })
      .def_property_readonly("pending", [](PyMapElites& me) { return me.get().pending(); })
      .def_property_readonly("seed", [](PyMapElites& me) { return me.get().state().seed; })
      .def_property_readonly("next_batch_size", [](PyMapElites& me) { return me.get().next_batch_size(); })
      .def_property_readonly("emitters",
                             [](PyMapElites& me) {
                               return py::module_::import("json").attr("loads")(
                                   qd::emitters_json(me.get().state().options.emitters));
                             })
      .def_property_readonly("archive_learning_rate",
                             [](PyMapElites& me) { return me.get().state().options.archive_learning_rate; });
}

}  // namespace mlei::python
