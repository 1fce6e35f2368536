#pragma once
// Figures are drawn by the matplotlib scripts of python/ from the CSV files a job wrote.
#include <filesystem>
#include <string>
#include <vector>

namespace mlei::cli {

/// Runs python/<script> on `dir`; prints where the figures are, or a warning with the command
/// to run by hand if python3 or matplotlib is missing (the results are kept either way).
void draw_figures(const std::string& script, const std::filesystem::path& dir, const std::vector<std::string>& names);

/// Where the python/ scripts are: $MLEI_PYTHON_DIR, else the installed share folder, else the
/// source tree this binary was built from.
std::filesystem::path python_dir();

}  // namespace mlei::cli
