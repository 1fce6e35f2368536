// mlei._mlei: the library's bindings. The pure-Python package `mlei` (python/mlei) is the public
// face; this module holds what it wraps.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <csignal>

#include "bindings.hpp"
#include "mlei/core/error.hpp"
#include "mlei/core/random.hpp"

namespace mlei::python {

void check_signals() {
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

namespace {

// SigintWatch's state: a flag for the library, and the handler to call after raising it (Python's).
// Watches are made and destroyed with the GIL held, which serialises them.
std::atomic<bool> g_sigint{false};
struct sigaction g_python_handler;
int g_watches = 0;

extern "C" void on_sigint(int sig, siginfo_t* info, void* context) {
  g_sigint.store(true);
  if (g_python_handler.sa_flags & SA_SIGINFO) {
    if (g_python_handler.sa_sigaction) g_python_handler.sa_sigaction(sig, info, context);
  } else if (g_python_handler.sa_handler != SIG_DFL && g_python_handler.sa_handler != SIG_IGN) {
    g_python_handler.sa_handler(sig);  // records the signal for the interpreter (async-signal-safe)
  }
}

bool on_main_thread() {
  const py::module_ threading = py::module_::import("threading");
  return threading.attr("current_thread")().is(threading.attr("main_thread")());
}

}  // namespace

SigintWatch::SigintWatch() {
  if (!on_main_thread()) return;
  if (g_watches > 0) {  // an outer watch (a nested call) is on: share its flag
    ++g_watches;
    active_ = true;
    return;
  }
  struct sigaction current {};
  sigaction(SIGINT, nullptr, &current);
  const bool handled =
      (current.sa_flags & SA_SIGINFO) || (current.sa_handler != SIG_DFL && current.sa_handler != SIG_IGN);
  if (!handled) return;  // ignored, or the default (the process ends): nothing to stop gracefully
  g_sigint.store(false);
  struct sigaction mine {};
  mine.sa_sigaction = on_sigint;
  mine.sa_flags = SA_SIGINFO | SA_ONSTACK;
  sigemptyset(&mine.sa_mask);
  sigaction(SIGINT, &mine, &g_python_handler);
  ++g_watches;
  active_ = installed_ = true;
}

SigintWatch::~SigintWatch() {
  if (installed_) sigaction(SIGINT, &g_python_handler, nullptr);
  if (active_) --g_watches;
}

const std::atomic<bool>* SigintWatch::flag() const { return active_ ? &g_sigint : nullptr; }

void SigintWatch::rearm() { g_sigint.store(false); }

std::string python_spelling(const std::string& message) {
  // The library's messages name its options fields (for C++ callers); here they are keywords
  // (mlei.read_map's, mlei.Optimizer's).
  static const std::vector<std::pair<std::string, std::string>> kKeywords = {
      {"ArchiveImportOptions::lower and ArchiveImportOptions::upper", "lower and upper"},
      {"ArchiveImportOptions::descriptor_dims", "descriptor_dims"},
      {"ArchiveImportOptions::reward_column", "reward_column"},
      {"ArchiveImportOptions::max_merged_fraction", "max_merged_fraction"},
      {"ArchiveImportOptions::centroids", "centroids"},
      {"ArchiveImportOptions::bins", "bins"},
      {"ArchiveImportOptions::binning", "binning"},
      {"ArchiveImportOptions::lower", "lower"},
      {"ArchiveImportOptions::upper", "upper"},
  };
  return respell(message, kKeywords);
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
      input_error(python_spelling(e.what()).c_str());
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
  bind_qd_benchmarks(m);
  bind_test_functions(m);
  bind_stats(m);
#ifdef MLEI_PYTHON_HEXAPOD
  bind_hexapod(m);
  m.attr("has_hexapod") = true;
#else
  m.attr("has_hexapod") = false;
#endif
}
