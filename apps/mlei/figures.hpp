#pragma once
// Every figure is drawn by a matplotlib script of python/ (one plotting path, PNG and SVG): the
// experiments' figures from the CSV files a job wrote, the map heat-map from a text map.
#include <filesystem>
#include <string>
#include <vector>

namespace mlei::cli {

struct PythonRun {
  int exit_code = 0;
  std::string command;  ///< as a shell would run it, for the user to rerun by hand
};

/// Runs python/<script> with these arguments (Debian's /usr/bin/python3 where it exists: it has
/// python3-matplotlib; a python3 of another installation may not).
PythonRun run_python(const std::string& script, const std::vector<std::string>& args);

/// Runs python/<script> on `dir`; prints where the figures are, or a warning with the command
/// to run by hand if python3 or matplotlib is missing (the results are kept either way).
void draw_figures(const std::string& script, const std::filesystem::path& dir, const std::vector<std::string>& names);

/// Where the python/ scripts are: $MLEI_PYTHON_DIR, else the installed share folder, else the
/// source tree this binary was built from.
std::filesystem::path python_dir();

}  // namespace mlei::cli
