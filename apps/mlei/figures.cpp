#include "figures.hpp"

#include <cstdio>
#include <cstdlib>

namespace mlei::cli {

namespace {
std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

std::filesystem::path python_dir() {
  if (const char* env = std::getenv("MLEI_PYTHON_DIR")) return env;
  std::filesystem::path installed = std::filesystem::path(MLEI_INSTALL_DATADIR) / "python";
  if (std::filesystem::exists(installed / "plot_arm.py")) return installed;
  return std::filesystem::path(MLEI_SOURCE_DIR) / "python";
}

void draw_figures(const std::string& script, const std::filesystem::path& dir, const std::vector<std::string>& names) {
  std::filesystem::path path = python_dir() / script;
  // Debian's python3 has python3-matplotlib; a python3 of another installation may not.
  std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  std::string cmd = python + " " + quote(path.string()) + " " + quote(dir.string());
  int rc = std::system(cmd.c_str());
  if (rc != 0) {
    std::fprintf(stderr, "warning: the figures could not be drawn (%s exited with %d); the results are kept.\n"
                 "         Install python3-matplotlib and run: %s\n",
                 script.c_str(), rc, cmd.c_str());
    return;
  }
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n + ".{png,svg}";
  std::printf("figures: %s in %s\n", list.c_str(), dir.c_str());
}

}  // namespace mlei::cli
