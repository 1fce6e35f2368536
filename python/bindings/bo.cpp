// Priors and the optimiser: mlei.Prior and its kinds, mlei.Optimizer's core, the BO options.
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <memory>

#include "bindings.hpp"
#include "convert.hpp"
#include "mlei/bo/optimizer.hpp"
#include "mlei/bo/options_json.hpp"
#include "mlei/core/error.hpp"
#include "mlei/prior/density.hpp"
#include "mlei/prior/map_prior.hpp"
#include "mlei/qd/map_priors.hpp"
#include "mlei/selection/combine.hpp"
#include "mlei/selection/registry.hpp"

namespace mlei::python {
namespace {

/// A prior written in Python. Vectorised (the default): f receives an (n, d) array and returns n
/// values, so a simulator can batch; otherwise f receives one point (a (d,) array) and returns a
/// number. The library may call it from its worker threads: each call takes the GIL.
class PythonPrior final : public prior::Prior {
 public:
  PythonPrior(py::object f, std::string name, bool vectorized)
      : f_(std::make_unique<py::object>(std::move(f))), name_(std::move(name)), vectorized_(vectorized) {
    require(PyCallable_Check(f_->ptr()), "FunctionPrior '" + name_ + "': f is not callable");
  }
  ~PythonPrior() override {
    py::gil_scoped_acquire gil;
    f_.reset();
  }
  double operator()(const Vector& x) const override { return evaluate(Matrix(x))[0]; }
  // Every call takes the GIL; a vectorised f computes a batch in one Python call.
  bool prefers_batches() const override { return vectorized_; }
  Vector evaluate(const Matrix& X) const override {
    check_stop();
    py::gil_scoped_acquire gil;
    // Python runs its signal handlers between bytecodes of the main thread only: a long C++ call
    // that calls back here is where Ctrl-C can be seen (PyErr_CheckSignals does nothing elsewhere).
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (vectorized_) return values((*f_)(points_to_numpy(X)), X);
    Vector out(X.cols());
    for (Eigen::Index i = 0; i < X.cols(); ++i) out[i] = values((*f_)(to_numpy(X.col(i))), X.col(i))[0];
    return out;
  }
  std::string name() const override { return name_; }
  bool vectorized() const { return vectorized_; }

 private:
  // What f returned for the columns of X: one number per point. Whoever asked checks that they
  // are finite (prior::require_finite_values), saying where they were used.
  Vector values(const py::object& result, const Matrix& X) const {
    return to_vector(result, "prior '" + name_ + "'", static_cast<long>(X.cols()));
  }
  std::unique_ptr<py::object> f_;
  std::string name_;
  bool vectorized_;
};

using PriorHolder = std::shared_ptr<prior::Prior>;
using DensityHolder = std::shared_ptr<prior::Density>;

/// A log density written in Python, vectorised: f receives an (n, d) array and returns n values
/// (-inf where the density is 0). The search calls it from its worker threads: each call takes the GIL.
class PythonDensity final : public prior::Density {
 public:
  PythonDensity(py::object f, std::string name, int dim)
      : f_(std::make_unique<py::object>(std::move(f))), name_(std::move(name)), dim_(dim) {
    require(PyCallable_Check(f_->ptr()), "FunctionDensity '" + name_ + "': f is not callable");
    require(dim_ >= 1, "FunctionDensity '" + name_ + "': dim must be >= 1");
  }
  ~PythonDensity() override {
    py::gil_scoped_acquire gil;
    f_.reset();
  }
  int dim() const override { return dim_; }
  double log_density(const Vector& x) const override { return log_densities(Matrix(x))[0]; }
  Vector log_densities(const Matrix& X) const override {
    check_stop();
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    const Vector v = to_vector((*f_)(points_to_numpy(X)), "density '" + name_ + "'", static_cast<long>(X.cols()));
    prior::require_log_densities(*this, X, v);
    return v;
  }
  std::string name() const override { return name_; }

 private:
  std::unique_ptr<py::object> f_;
  std::string name_;
  int dim_;
};

/// A callable's __name__, or `fallback` (a lambda's is "<lambda>", a functools.partial has none).
std::string callable_name(const py::handle& f, const std::string& fallback) {
  return py::hasattr(f, "__name__") ? py::str(f.attr("__name__")).cast<std::string>() : fallback;
}

/// An item of Optimizer's `densities`: an mlei.Density, or a vectorised callable log density.
prior::DensityPtr to_density(const py::handle& item, std::size_t index, int dim) {
  if (py::isinstance<prior::Density>(item)) return item.cast<DensityHolder>();
  if (PyCallable_Check(item.ptr()))
    return std::make_shared<PythonDensity>(py::reinterpret_borrow<py::object>(item),
                                           callable_name(item, "density " + std::to_string(index)), dim);
  throw InputError("densities[" + std::to_string(index) + "]: expected an mlei.Density or a callable, got " +
                   std::string(py::str(py::type::handle_of(item).attr("__name__"))));
}

/// An item of Optimizer's `priors`: an mlei.Prior, a callable (a vectorised FunctionPrior) or a number.
prior::PriorPtr to_prior(const py::handle& item, std::size_t index) {
  if (py::isinstance<prior::Prior>(item)) return item.cast<PriorHolder>();
  if (PyCallable_Check(item.ptr()))
    return std::make_shared<PythonPrior>(py::reinterpret_borrow<py::object>(item),
                                         callable_name(item, "prior " + std::to_string(index)), true);
  if (PyFloat_Check(item.ptr()) || PyLong_Check(item.ptr()))
    return std::make_shared<prior::ConstantPrior>(item.cast<double>());
  throw InputError("priors[" + std::to_string(index) + "]: expected an mlei.Prior, a callable or a number, got " +
                   std::string(py::str(py::type::handle_of(item).attr("__name__"))));
}

bo::Options to_options(const py::dict& options) {
  return bo::options_from_json(to_json(options, "options"), bo::Options{});
}

Box to_box(const py::handle& bounds) {
  const Matrix b = to_points(bounds, "bounds", 2);  // 2 x d: row 0 the lower bounds, row 1 the upper
  return Box(b.row(0).transpose(), b.row(1).transpose());
}

class PyOptimizer {
 public:
  PyOptimizer(const py::handle& bounds, const py::handle& priors, const py::handle& candidates, const py::dict& options,
              const py::handle& densities) {
    Box space = to_box(bounds);
    std::vector<prior::PriorPtr> list;
    require(py::isinstance<py::sequence>(priors) && !py::isinstance<py::str>(priors),
            "priors: expected a list of priors");
    std::size_t k = 0;
    for (py::handle item : priors) list.push_back(to_prior(item, k++));
    std::vector<prior::DensityPtr> beliefs;
    if (!densities.is_none()) {
      require(py::isinstance<py::sequence>(densities) && !py::isinstance<py::str>(densities),
              "densities: expected a list of densities");
      k = 0;
      for (py::handle item : densities) beliefs.push_back(to_density(item, k++, space.dim()));
    }
    bo::Options o = to_options(options);
    if (candidates.is_none()) {
      opt_ = interruptible([&] { return std::make_unique<bo::Optimizer>(space, list, o, beliefs); });
    } else {
      const Matrix c = to_points(candidates, "candidates", space.dim());
      opt_ = interruptible([&] { return std::make_unique<bo::Optimizer>(space, c, list, o, beliefs); });
    }
  }
  // Ctrl-C stops it within a fraction of a second (check_stop() in the fits and searches) and
  // leaves the optimiser as before the call, as does any exception of a prior (bo::Optimizer::ask).
  bo::Suggestion ask() {
    return interruptible([&] { return opt_->ask(); });
  }
  void tell(const py::handle& x, double reward, const py::handle& predictions) {
    const Vector v = to_vector(x, "x", opt_->space().dim());
    // None (all of it, or per prior) or NaN where a prior has no prediction.
    std::vector<double> told(predictions.is_none() ? opt_->priors().size() : 0,
                             std::numeric_limits<double>::quiet_NaN());
    if (!predictions.is_none()) {
      // the C++ tell checks the count and values
      require(py::isinstance<py::iterable>(predictions) && !py::isinstance<py::str>(predictions),
              "tell: predictions must be a sequence with one number (or None) per prior");
      for (const py::handle& p : predictions) {
        if (p.is_none()) {
          told.push_back(std::numeric_limits<double>::quiet_NaN());
          continue;
        }
        try {
          told.push_back(p.cast<double>());
        } catch (const py::cast_error&) {
          throw InputError("tell: a prediction is not a number or None: " + py::repr(p).cast<std::string>());
        }
      }
    }
    py::gil_scoped_release nogil;
    opt_->tell(v, reward, told);
  }
  bo::Optimizer& get() { return *opt_; }

 private:
  std::unique_ptr<bo::Optimizer> opt_;
};

py::dict trace_columns(const bo::Optimizer& opt) {
  using namespace py::literals;
  const bo::Trace& t = opt.trace();
  const std::size_t n = t.size(), d = static_cast<std::size_t>(opt.space().dim()), P = opt.priors().size();
  const auto log_likelihood = [&](std::size_t i, std::size_t p) {
    return t[i].log_likelihoods.empty() ? std::numeric_limits<double>::quiet_NaN() : t[i].log_likelihoods[p];
  };
  const auto gap_std = [&](std::size_t i, std::size_t p) {
    return t[i].gap_stds.empty() ? std::numeric_limits<double>::quiet_NaN() : t[i].gap_stds[p];
  };
  return py::dict("iteration"_a = column<long>(n, [&](std::size_t i) { return t[i].iteration; }),
                  "x"_a = table<double>(n, d, [&](std::size_t i, std::size_t k) { return t[i].x[k]; }),
                  "reward"_a = column<double>(n, [&](std::size_t i) { return t[i].reward; }),
                  "best_reward"_a = column<double>(n, [&](std::size_t i) { return t[i].best_reward; }),
                  "prior"_a = column<long>(n, [&](std::size_t i) { return t[i].prior; }),
                  "candidate"_a = column<long>(n, [&](std::size_t i) { return t[i].candidate; }),
                  "acquisition"_a = column<double>(n, [&](std::size_t i) { return t[i].acquisition; }),
                  "score"_a = column<double>(n, [&](std::size_t i) { return t[i].score; }),
                  "random"_a = column<bool>(n, [&](std::size_t i) { return t[i].random; }),
                  "repeat"_a = column<bool>(n, [&](std::size_t i) { return t[i].repeat; }),
                  "seconds"_a = column<double>(n, [&](std::size_t i) { return t[i].seconds; }),
                  "log_likelihoods"_a = table<double>(n, P, log_likelihood),
                  "gap_stds"_a = table<double>(n, P, gap_std));
}

void bind_priors(py::module_& m) {
  py::class_<prior::Prior, PriorHolder>(m, "Prior",
                                        "A prior mean of the GP (what a policy's reward is expected to be).")
      .def(
          "__call__",
          [](const prior::Prior& p, const py::handle& X) {
            const Matrix points = to_points(X, "X");
            Vector v;
            {
              py::gil_scoped_release nogil;
              v = p.evaluate(points);
            }
            prior::require_finite_values(p, points, v);
            return to_numpy(v);
          },
          py::arg("X"), "The prior's values at the rows of X (an (n, d) array): n values.")
      .def_property_readonly("name", &prior::Prior::name)
      .def("__repr__", [](const prior::Prior& p) { return "<mlei.Prior " + p.name() + ">"; });
  py::class_<prior::ZeroPrior, prior::Prior, std::shared_ptr<prior::ZeroPrior>>(m, "ZeroPrior", "m(x) = 0: plain BO.")
      .def(py::init<>());
  py::class_<prior::ConstantPrior, prior::Prior, std::shared_ptr<prior::ConstantPrior>>(m, "ConstantPrior",
                                                                                        "m(x) = value.")
      .def(py::init<double>(), py::arg("value"))
      .def_property_readonly("value", &prior::ConstantPrior::value);
  py::class_<PythonPrior, prior::Prior, std::shared_ptr<PythonPrior>>(
      m, "FunctionPrior",
      "A prior written in Python. vectorized=True: f(X) receives an (n, d) array and returns n values\n"
      "(the optimiser hands it many points at a time: a DIRECT iteration's, the local searches' next\n"
      "points, the candidates); vectorized=False: f(x) receives one point, a (d,) array, and returns a\n"
      "number. A value that is not finite is a ValueError naming the prior and the point; an exception\n"
      "f raises comes out of the call that used the prior as it was.")
      .def(py::init([](py::object f, std::string name, bool vectorized) {
             return std::make_shared<PythonPrior>(std::move(f), std::move(name), vectorized);
           }),
           py::arg("f"), py::arg("name") = "function", py::arg("vectorized") = true)
      .def_property_readonly("vectorized", &PythonPrior::vectorized);
  py::class_<prior::MapPrior, prior::Prior, std::shared_ptr<prior::MapPrior>>(
      m, "MapPrior",
      "A behavior-performance map as a prior: the reward stored in the cell of x. Empty cells answer by\n"
      "empty='nearest' (the mean of the nearest filled cells, with variance variance_scale x s^2 (1 - exp(-d^2)))\n"
      "or empty='constant' (value, known exactly).")
      .def(py::init(
               [](const PyArchive& a, std::string name, const std::string& empty, double variance_scale, double value) {
                 require(empty == "nearest" || empty == "constant",
                         "MapPrior: empty must be 'nearest' or 'constant', got '" + empty + "'");
                 const prior::EmptyCells rule = empty == "nearest" ? prior::EmptyCells::nearest(variance_scale)
                                                                   : prior::EmptyCells::constant(value);
                 auto p = qd::archive_prior(*a.archive, std::move(name), rule);
                 return std::const_pointer_cast<prior::MapPrior>(std::dynamic_pointer_cast<const prior::MapPrior>(p));
               }),
           py::arg("archive"), py::arg("name") = "map", py::arg("empty") = "nearest", py::arg("variance_scale") = 1.0,
           py::arg("value") = 0.0)
      .def(
          "value_at",
          [](const prior::MapPrior& p, const py::handle& x) {
            const prior::PriorValue v = p.value_at(to_vector(x, "x", p.grid().dims()));
            return py::make_tuple(v.value, v.variance, v.known);
          },
          py::arg("x"), "(value, variance, known) at a descriptor x.")
      .def_property_readonly("reward_variance", &prior::MapPrior::reward_variance);
}

void bind_densities(py::module_& m) {
  py::class_<prior::Density, DensityHolder>(m, "Density",
                                            "A belief of where the optimum lies: a density over the search space.")
      .def(
          "log_density",
          [](const prior::Density& d, const py::handle& X) {
            const Matrix points = to_points(X, "X", d.dim());
            Vector v;
            {
              py::gil_scoped_release nogil;
              v = d.log_densities(points);
            }
            return to_numpy(v);
          },
          py::arg("X"), "log pi at the rows of X (an (n, d) array): n values, -inf where pi is 0.")
      .def(
          "sample",
          [](const prior::Density& d, int n, std::uint64_t seed) {
            require(n >= 0, "sample: n must be >= 0");
            Rng rng(seed);
            Matrix X(d.dim(), n);
            for (int i = 0; i < n; ++i) X.col(i) = d.sample(rng);
            return points_to_numpy(X);
          },
          py::arg("n"), py::arg("seed") = 0, "n points drawn from the density: an (n, d) array.")
      .def_property_readonly("name", &prior::Density::name)
      .def_property_readonly("dim", &prior::Density::dim)
      .def("__repr__", [](const prior::Density& d) { return "<mlei.Density " + d.name() + ">"; });
  py::class_<prior::GaussianDensity, prior::Density, std::shared_ptr<prior::GaussianDensity>>(
      m, "GaussianDensity",
      "Independent normals per coordinate, truncated to bounds (a (d, 2) array of (low, high)) and normalised\n"
      "over them: piBO's usual belief that the optimum lies near `mean`, give or take `std` (the space's units).")
      .def(py::init([](const py::handle& bounds, const py::handle& mean, const py::handle& std, std::string name) {
             const Box box = to_box(bounds);
             return std::make_shared<prior::GaussianDensity>(box, to_vector(mean, "mean", box.dim()),
                                                             to_vector(std, "std", box.dim()), std::move(name));
           }),
           py::arg("bounds"), py::arg("mean"), py::arg("std"), py::arg("name") = "gaussian")
      .def_property_readonly("mean", [](const prior::GaussianDensity& d) { return to_numpy(d.mean()); })
      .def_property_readonly("std", [](const prior::GaussianDensity& d) { return to_numpy(d.std()); });
  py::class_<PythonDensity, prior::Density, std::shared_ptr<PythonDensity>>(
      m, "FunctionDensity",
      "A log density written in Python, vectorised: f(X) receives an (n, d) array and returns n values\n"
      "(-inf where the density is 0; it need not be normalised). It cannot be sampled: with it, piBO's\n"
      "initial design needs pibo_initial='uniform'.")
      .def(py::init([](py::object f, int dim, std::string name) {
             return std::make_shared<PythonDensity>(std::move(f), std::move(name), dim);
           }),
           py::arg("f"), py::arg("dim"), py::arg("name") = "function");
}

void bind_suggestion(py::module_& m) {
  py::class_<bo::Suggestion>(m, "Suggestion", "What ask() proposes.")
      .def_property_readonly(
          "x", [](const bo::Suggestion& s) { return to_numpy(s.x); }, "The point to evaluate, in the space's units.")
      .def_readonly("prior", &bo::Suggestion::prior, "The prior whose acquisition chose x; -1 for a random trial.")
      .def_readonly("candidate", &bo::Suggestion::candidate, "Row of the candidate set (finite searches), else -1.")
      .def_readonly("acquisition", &bo::Suggestion::acquisition, "log EI (or UCB) of x under that prior.")
      .def_readonly("score", &bo::Suggestion::score, "acquisition + the prior's log weight.")
      .def_property_readonly(
          "log_likelihoods",
          [](const bo::Suggestion& s) {
            return to_numpy(Eigen::Map<const Vector>(s.log_likelihoods.data(),
                                                     static_cast<Eigen::Index>(s.log_likelihoods.size())));
          },
          "Every prior's log-likelihood (empty for random trials).")
      .def_property_readonly(
          "gap_stds",
          [](const bo::Suggestion& s) {
            return to_numpy(Eigen::Map<const Vector>(s.gap_stds.data(), static_cast<Eigen::Index>(s.gap_stds.size())));
          },
          "With a gap prior (gap_stds of several values): every prior's posterior mean gap, in the models' unit "
          "(opt.reward_unit); empty otherwise and for random and first trials.")
      .def_readonly("random", &bo::Suggestion::random)
      .def_readonly("repeat", &bo::Suggestion::repeat,
                    "Every new (prior, candidate) pair was exhausted: an evaluated one was proposed again.")
      .def_readonly("seconds", &bo::Suggestion::seconds, "Wall time of ask().")
      .def("__repr__", [](const bo::Suggestion& s) {
        std::string x;
        for (Eigen::Index i = 0; i < s.x.size(); ++i) x += (i ? ", " : "") + std::to_string(s.x[i]);
        return "Suggestion(x=[" + x + "], prior=" + std::to_string(s.prior) +
               ", candidate=" + std::to_string(s.candidate) + ", random=" + (s.random ? "True" : "False") + ")";
      });
}

}  // namespace

void bind_bo(py::module_& m) {
  bind_priors(m);
  bind_densities(m);
  bind_suggestion(m);
  m.def(
      "default_options", [] { return options_dict(bo::Options{}); }, "Every BO option with its default, as a dict.");
  m.def("option_keys", &bo::option_keys, "The names of the BO options.");
  m.def("option_help", &bo::option_help, "(name, one-line description) of every BO option.");
  m.def(
      "option_kinds",
      [] {
        std::vector<std::pair<std::string, std::string>> out;
        const OptionTable<bo::Options> table = bo::option_table();  // built anew: keep it while iterating
        for (const auto& f : table.fields()) out.emplace_back(f.key, to_string(f.kind));
        return out;
      },
      "(name, kind) of every BO option, the kind one of bool, int, unsigned, number, text, ints, numbers, texts.");
  m.def(
      "rule_option_keys",
      [] {
        std::vector<std::string> out;
        for (const auto& rule : selection::strategies())
          for (const auto& o : rule.options) out.push_back(o.key);
        return out;
      },
      "The BO options that the prior-selection rules declare (selection/registry.hpp), in their order.");
  m.def(
      "check_options", [](const py::dict& options) { return options_dict(to_options(options)); }, py::arg("options"),
      "The options with the defaults filled in; ValueError naming a bad one.");

  py::class_<PyOptimizer>(m, "Optimizer")
      .def(py::init<const py::handle&, const py::handle&, const py::handle&, const py::dict&, const py::handle&>(),
           py::arg("bounds"), py::arg("priors"), py::arg("candidates") = py::none(), py::arg("options") = py::dict(),
           py::arg("densities") = py::none())
      .def("ask", &PyOptimizer::ask)
      .def("tell", &PyOptimizer::tell, py::arg("x"), py::arg("reward"), py::arg("predictions") = py::none())
      .def("_trace_columns", [](PyOptimizer& o) { return trace_columns(o.get()); })
      .def_property_readonly("observations", [](PyOptimizer& o) { return o.get().observations(); })
      .def_property_readonly("best_reward", [](PyOptimizer& o) { return o.get().best_reward(); })
      .def_property_readonly("best_x", [](PyOptimizer& o) { return to_numpy(o.get().best_x()); })
      .def_property_readonly("dim", [](PyOptimizer& o) { return o.get().space().dim(); })
      .def_property_readonly("finite", [](PyOptimizer& o) { return o.get().finite(); })
      .def_property_readonly("reward_unit", [](PyOptimizer& o) { return o.get().reward_unit(); })
      .def_property_readonly("options", [](PyOptimizer& o) { return options_dict(o.get().options()); })
      .def_property_readonly("prior_names",
                             [](PyOptimizer& o) {
                               std::vector<std::string> names;
                               for (const auto& p : o.get().priors()) names.push_back(p->name());
                               return names;
                             })
      .def_property_readonly("bounds",
                             [](PyOptimizer& o) {
                               Matrix b(2, o.get().space().dim());
                               b.row(0) = o.get().space().lower().transpose();
                               b.row(1) = o.get().space().upper().transpose();
                               return points_to_numpy(b);
                             })
      .def_property_readonly(
          "combination_weights",
          [](PyOptimizer& o) {
            const auto* combine = dynamic_cast<const selection::Combine*>(&o.get().strategy());
            return to_numpy(combine ? combine->weights() : Vector());
          },
          "selection='combine': each prior's weight in the mixture now, then the offset (empty otherwise)")
      .def(
          "model",
          [](PyOptimizer& o, int p) {
            require(p >= 0 && p < static_cast<int>(o.get().priors().size()),
                    "model: prior " + std::to_string(p) + " does not exist");
            return o.get().model(p);
          },
          py::arg("prior"));
}

}  // namespace mlei::python
