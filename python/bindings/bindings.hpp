#pragma once
// The parts of the extension module mlei._mlei, one per layer of the library, and what they share.
#include <pybind11/pybind11.h>

#include <memory>

#include "mlei/qd/grid_archive.hpp"

namespace mlei::python {

namespace py = pybind11;

void bind_gp(py::module_& m);
void bind_bo(py::module_& m);
void bind_maps(py::module_& m);
void bind_map_elites(py::module_& m);
void bind_arm(py::module_& m);
void bind_hexapod(py::module_& m);

/// A map as Python sees it: shared, so a prior or a MAP-Elites run built from it keeps it alive.
struct PyArchive {
  std::shared_ptr<qd::GridArchive> archive;
};

/// Raises KeyboardInterrupt (as a C++ exception) if Ctrl-C arrived; takes the GIL to look.
void check_signals();

}  // namespace mlei::python
