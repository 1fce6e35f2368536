// mlei.GaussianProcess and mlei.Kernel: the GP with a prior mean (paper eq. 1-6) and its kernels.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "convert.hpp"
#include "mlei/core/error.hpp"
#include "mlei/gp/fit.hpp"
#include "mlei/gp/gaussian_process.hpp"

namespace mlei::python {
namespace {

/// n values given, or n zeros when `values` is None.
Vector optional_values(const py::handle& values, const std::string& what, long n) {
  return values.is_none() ? Vector::Zero(n) : to_vector(values, what, n);
}

py::dict summary_dict(const gp::FitSummary& s) {
  using namespace py::literals;
  return py::dict("initial_log_likelihood"_a = s.initial_log_likelihood,
                  "final_log_likelihood"_a = s.final_log_likelihood, "iterations"_a = s.iterations);
}

}  // namespace

void bind_gp(py::module_& m) {
  py::class_<gp::Kernel>(m, "Kernel",
                         "A stationary ARD kernel, hyper-parameters in log space: [log l_1..log l_d, log sigma_f].\n"
                         "kernel: 'se' (squared exponential, the paper's) or 'matern52'.")
      .def(py::init([](int dim, const std::string& kernel) {
             require(dim >= 1, "Kernel: dim must be at least 1, got " + std::to_string(dim));
             return gp::Kernel(gp::parse_kernel_type(kernel), dim);
           }),
           py::arg("dim"), py::arg("kernel") = "se")
      .def_property_readonly("type", [](const gp::Kernel& k) { return gp::to_string(k.type()); })
      .def_property_readonly("dim", &gp::Kernel::dim)
      .def_property(
          "log_params", [](const gp::Kernel& k) { return to_numpy(k.log_params()); },
          [](gp::Kernel& k, const py::handle& v) { k.set_log_params(to_vector(v, "log_params", k.num_params())); })
      .def_property_readonly("length_scales", [](const gp::Kernel& k) { return to_numpy(k.length_scales()); })
      .def_property_readonly("signal_variance", &gp::Kernel::signal_variance)
      .def(
          "__call__",
          [](const gp::Kernel& k, const py::handle& A, const py::handle& B) -> Matrix {
            const Matrix a = to_points(A, "A", k.dim()), b = to_points(B, "B", k.dim());
            return k.cross(a, b);
          },
          py::arg("A"), py::arg("B"), "The (n, m) covariance matrix between the rows of A and of B.");

  py::class_<gp::GaussianProcess>(
      m, "GaussianProcess",
      "A GP whose mean is a prior: it models the residuals y - P(x). Give the prior's value at every\n"
      "observation and prediction point (0, the default, is plain GP regression). Inputs are points of\n"
      "the unit cube in the optimiser; any scale works here.")
      .def(py::init([](int dim, const std::string& kernel, double noise_variance, double prior_scale_std,
                       double prior_offset_std) {
             require(dim >= 1, "GaussianProcess: dim must be at least 1, got " + std::to_string(dim));
             return gp::GaussianProcess(gp::Kernel(gp::parse_kernel_type(kernel), dim), noise_variance,
                                        gp::PriorScaling{prior_scale_std, prior_offset_std});
           }),
           py::arg("dim"), py::arg("kernel") = "se", py::arg("noise_variance") = 1e-5, py::arg("prior_scale_std") = 0.0,
           py::arg("prior_offset_std") = 0.0)
      .def_property_readonly("dim", &gp::GaussianProcess::dim)
      .def_property_readonly("size", &gp::GaussianProcess::size)
      .def("__len__", &gp::GaussianProcess::size)
      .def_property_readonly("kernel", &gp::GaussianProcess::kernel)
      .def_property_readonly("noise_variance", &gp::GaussianProcess::noise_variance)
      .def_property_readonly("log_params",
                             [](const gp::GaussianProcess& g) { return to_numpy(g.kernel().log_params()); })
      .def_property_readonly("jitter", &gp::GaussianProcess::jitter)
      .def_property_readonly("points", [](const gp::GaussianProcess& g) { return points_to_numpy(g.points()); })
      .def_property_readonly("rewards", [](const gp::GaussianProcess& g) { return to_numpy(g.rewards()); })
      .def_property_readonly("residuals", [](const gp::GaussianProcess& g) { return to_numpy(g.residuals()); })
      .def_property_readonly("prior_values", [](const gp::GaussianProcess& g) { return to_numpy(g.prior_values()); })
      .def_property_readonly("best_reward", &gp::GaussianProcess::best_reward)
      .def(
          "add",
          [](gp::GaussianProcess& g, const py::handle& X, const py::handle& rewards, const py::handle& prior_values,
             const py::handle& prior_variances) {
            const Matrix points = to_points(X, "X", g.dim());
            const long n = static_cast<long>(points.cols());
            const Vector y = to_vector(rewards, "rewards", n);
            const Vector p = optional_values(prior_values, "prior_values", n);
            const Vector v = optional_values(prior_variances, "prior_variances", n);
            py::gil_scoped_release nogil;
            gp::GaussianProcess next = g;  // all or nothing: a bad row leaves the GP as it was
            for (long i = 0; i < n; ++i) next.add(points.col(i), y[i], p[i], v[i]);
            g = std::move(next);
          },
          py::arg("X"), py::arg("rewards"), py::arg("prior_values") = py::none(),
          py::arg("prior_variances") = py::none(),
          "Adds observations: the rows of X (n, d), their rewards, the prior's values there (default 0) and\n"
          "the prior's uncertainty there (default 0). ValueError (and no change) on a bad value.")
      .def(
          "set_hyperparameters",
          [](gp::GaussianProcess& g, const py::handle& log_params, py::object noise_variance) {
            const Vector lp = to_vector(log_params, "log_params", g.kernel().num_params());
            const double noise = noise_variance.is_none() ? g.noise_variance() : noise_variance.cast<double>();
            py::gil_scoped_release nogil;
            g.set_hyperparameters(lp, noise);
          },
          py::arg("log_params"), py::arg("noise_variance") = py::none())
      .def(
          "fit",
          [](gp::GaussianProcess& g, int iterations, bool fit_signal_variance, bool fit_noise, bool warm_start,
             bool restart_from_initial, double initial_length_scale, double initial_signal_std) {
            gp::FitOptions o;
            o.iterations = iterations;
            o.fit_signal_variance = fit_signal_variance;
            o.fit_noise = fit_noise;
            o.warm_start = warm_start;
            o.restart_from_initial = restart_from_initial;
            o.initial_length_scale = initial_length_scale;
            o.initial_signal_std = initial_signal_std;
            require(iterations >= 0, "fit: iterations must be at least 0, got " + std::to_string(iterations));
            // A copy is fitted and kept only once done: Ctrl-C (which stops RPROP within an
            // iteration) leaves the GP as it was.
            gp::GaussianProcess fitted = g;
            const gp::FitSummary s = interruptible([&] { return gp::fit_hyperparameters(fitted, o); });
            g = std::move(fitted);
            return summary_dict(s);
          },
          py::arg("iterations") = gp::FitOptions{}.iterations,
          py::arg("fit_signal_variance") = gp::FitOptions{}.fit_signal_variance,
          py::arg("fit_noise") = gp::FitOptions{}.fit_noise, py::arg("warm_start") = gp::FitOptions{}.warm_start,
          py::arg("restart_from_initial") = gp::FitOptions{}.restart_from_initial,
          py::arg("initial_length_scale") = gp::FitOptions{}.initial_length_scale,
          py::arg("initial_signal_std") = gp::FitOptions{}.initial_signal_std,
          "Fits the hyper-parameters by RPROP on the log marginal likelihood (the paper's 300 iterations).\n"
          "Ctrl-C stops it at once and leaves the GP as it was.")
      .def(
          "predict",
          [](const gp::GaussianProcess& g, const py::handle& X, const py::handle& prior_values) {
            const Matrix points = to_points(X, "X", g.dim());
            const Vector p = optional_values(prior_values, "prior_values", static_cast<long>(points.cols()));
            Vector mean, variance;
            {
              py::gil_scoped_release nogil;
              g.predict(points, p, mean, variance);
            }
            return py::make_tuple(to_numpy(mean), to_numpy(variance));
          },
          py::arg("X"), py::arg("prior_values") = py::none(),
          "(mean, variance) at the rows of X: the posterior mean and the latent variance (no noise).")
      .def("log_likelihood", &gp::GaussianProcess::log_likelihood, "log p(y | X, P) (paper eq. 6).")
      .def(
          "log_likelihood_gradient", [](const gp::GaussianProcess& g) { return to_numpy(g.log_likelihood_gradient()); },
          "d log_likelihood / d(log_params..., log noise variance).");
}

}  // namespace mlei::python
