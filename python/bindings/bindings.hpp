#pragma once
// The parts of the extension module mlei._mlei, one per layer of the library, and what they share.
#include <pybind11/pybind11.h>

#include <atomic>
#include <memory>
#include <string>

#include "mlei/core/error.hpp"
#include "mlei/core/interrupt.hpp"
#include "mlei/qd/grid_archive.hpp"

namespace mlei::python {

namespace py = pybind11;

void bind_gp(py::module_& m);
void bind_bo(py::module_& m);
void bind_maps(py::module_& m);
void bind_map_elites(py::module_& m);
void bind_arm(py::module_& m);
void bind_qd_benchmarks(py::module_& m);
void bind_test_functions(py::module_& m);
void bind_stats(py::module_& m);
void bind_hexapod(py::module_& m);

/// A map as Python sees it: shared, so a prior or a MAP-Elites run built from it keeps it alive.
struct PyArchive {
  std::shared_ptr<qd::GridArchive> archive;
};

/// A library message with its options fields (ArchiveImportOptions::bins) spelt as Python's keywords.
std::string python_spelling(const std::string& message);

/// Raises KeyboardInterrupt (as a C++ exception) if Ctrl-C arrived; takes the GIL to look.
void check_signals();

/// Ctrl-C during a call that runs without the GIL. While a watch lives on Python's main thread
/// (made with the GIL held), SIGINT also sets a flag (then Python's own handler runs, as always);
/// the library's loops poll it through check_stop() (core/interrupt.hpp) and throw Interrupted
/// within a fraction of a second. Elsewhere (another thread, SIGINT ignored or left to its default
/// action) it does nothing and flag() is null: Python raises KeyboardInterrupt in the main thread only.
class SigintWatch {
 public:
  SigintWatch();
  ~SigintWatch();
  SigintWatch(const SigintWatch&) = delete;
  SigintWatch& operator=(const SigintWatch&) = delete;
  const std::atomic<bool>* flag() const;
  void rearm();  ///< clears the flag

 private:
  bool active_ = false, installed_ = false;
};

/// Runs f() without the GIL, stopping it on Ctrl-C: Python's handler then decides (KeyboardInterrupt
/// by default, raised here as error_already_set); a handler that returns lets f() run again. For
/// calls that change nothing when they throw (Optimizer.ask), so that the user's state is as before.
template <class F>
auto interruptible(F&& f) {
  SigintWatch watch;
  for (;;) {
    try {
      StopScope stop(watch.flag());
      py::gil_scoped_release nogil;
      return f();
    } catch (const Interrupted&) {
      if (!watch.flag()) throw;
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      watch.rearm();
    }
  }
}

}  // namespace mlei::python
