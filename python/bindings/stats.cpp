// mlei._mlei.stats: the library's statistics (stats/statistics.hpp), so that Python scripts test
// their samples as the C++ experiments do, without SciPy.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "mlei/stats/statistics.hpp"

namespace mlei::python {

void bind_stats(py::module_& parent) {
  py::module_ m = parent.def_submodule("stats", "Quantiles, the Mann-Whitney U test and Spearman's rho, as SciPy's.");
  m.def(
      "mann_whitney_u",
      [](const std::vector<double>& x, const std::vector<double>& y) {
        const stats::MannWhitneyResult r = stats::mann_whitney_u(x, y);
        return py::make_tuple(r.u, r.p_value, r.exact);
      },
      py::arg("x"), py::arg("y"),
      "(U of x, two-sided p, exact): as scipy.stats.mannwhitneyu(x, y, alternative='two-sided', method='auto').");
  m.def("quantile", &stats::quantile, py::arg("sample"), py::arg("q"),
        "Quantile q in [0, 1], linear interpolation (numpy's default).");
  m.def("spearman_rho", &stats::spearman_rho, py::arg("x"), py::arg("y"), "Spearman's rank correlation.");
}

}  // namespace mlei::python
