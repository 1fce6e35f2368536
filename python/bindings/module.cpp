// mlei._mlei: the library's bindings. The pure-Python package `mlei` (python/mlei) is the public
// face; this module holds what it wraps.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "mlei/core/error.hpp"
#include "mlei/core/random.hpp"

namespace mlei::python {

void check_signals() {
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

}  // namespace mlei::python

PYBIND11_MODULE(_mlei, m) {
  namespace py = pybind11;
  using namespace mlei::python;
  m.doc() = "The C++ core of mlei (use the package `mlei`, which wraps it).";

  // Translators are tried newest first: the general class is registered before the specific ones.
  // Bad input is a ValueError (what NumPy and scikit-learn raise); the others are mlei.Error.
  static py::exception<mlei::Error> error(m, "Error", PyExc_RuntimeError);
  error.doc() = "Base of mlei's errors other than bad input (NumericalError, Interrupted).";
  static py::exception<mlei::InputError> input_error(m, "InputError", PyExc_ValueError);
  input_error.doc() = "Bad input: a wrong shape, a NaN reward, an unknown option, a malformed file (a ValueError).";
  static py::exception<mlei::NumericalError> numerical_error(m, "NumericalError", error.ptr());
  numerical_error.doc() = "A numerical failure that survived the safeguards (a kernel matrix that stays singular).";
  static py::exception<mlei::Interrupted> interrupted(m, "Interrupted", error.ptr());
  interrupted.doc() = "A long job stopped early at the user's request, after saving its state.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const mlei::InputError& e) {
      input_error(e.what());
    } catch (const mlei::NumericalError& e) {
      numerical_error(e.what());
    } catch (const mlei::Interrupted& e) {
      interrupted(e.what());
    } catch (const mlei::Error& e) {
      error(e.what());
    }
  });

  m.def(
      "derive_seed",
      [](std::uint64_t seed, const std::vector<std::uint64_t>& path) { return mlei::derive_seed(seed, path); },
      py::arg("seed"), py::arg("path"),
      "The seed of the random stream (seed, path...), as the library derives its replicates' seeds.");

  bind_gp(m);
  bind_maps(m);  // before bo: MapPrior takes an Archive
  bind_bo(m);
  bind_map_elites(m);
  bind_arm(m);
#ifdef MLEI_PYTHON_HEXAPOD
  bind_hexapod(m);
  m.attr("has_hexapod") = true;
#else
  m.attr("has_hexapod") = false;
#endif
}
