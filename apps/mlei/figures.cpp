#include "figures.hpp"

#include <sys/wait.h>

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

PythonRun run_python(const std::string& script, const std::vector<std::string>& args) {
  PythonRun run;
  run.command = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  run.command += " " + quote((python_dir() / script).string());
  for (const std::string& a : args) run.command += " " + quote(a);
  std::fflush(stdout);  // keep our lines before the script's
  const int status = std::system(run.command.c_str());
  run.exit_code = status == -1 ? -1 : (WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status));
  return run;
}

void draw_figures(const std::string& script, const std::filesystem::path& dir, const std::vector<std::string>& names) {
  const PythonRun run = run_python(script, {dir.string()});
  if (run.exit_code != 0) {
    std::fprintf(stderr,
                 "warning: the figures could not be drawn (%s exited with %d); the results are kept.\n"
                 "         Install python3-matplotlib and run: %s\n",
                 script.c_str(), run.exit_code, run.command.c_str());
    return;
  }
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n + ".{png,svg}";
  std::printf("figures: %s in %s\n", list.c_str(), dir.c_str());
}

}  // namespace mlei::cli
