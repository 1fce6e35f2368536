#pragma once
// Runs the `mlei` binary of this build as a child process, without a shell: the one way the tests
// of the command line start it.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace mlei::test {

inline const std::string kMlei = std::string(MLEI_BINARY_DIR) + "/mlei";

/// Starts `mlei args...` with stdout and stderr going to `log`.
inline pid_t spawn_mlei(const std::vector<std::string>& args, const std::filesystem::path& log) {
  pid_t pid = fork();
  if (pid == 0) {
    int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
    }
    std::vector<char*> argv{const_cast<char*>(kMlei.c_str())};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(kMlei.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

/// Runs `mlei args...` to the end; its exit code (-1 if killed by a signal).
inline int run_mlei(const std::vector<std::string>& args, const std::filesystem::path& log) {
  int status = 0;
  waitpid(spawn_mlei(args, log), &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct CliResult {
  int code;         ///< exit code, -1 if killed by a signal
  std::string out;  ///< stdout and stderr, interleaved as written
};

/// Runs `mlei args...` to the end and keeps what it printed.
inline CliResult run_mlei(const std::vector<std::string>& args) {
  static int calls = 0;
  const std::filesystem::path log = std::filesystem::temp_directory_path() /
                                    ("mlei_cli_" + std::to_string(getpid()) + "_" + std::to_string(++calls) + ".log");
  CliResult r{run_mlei(args, log), read_text(log)};
  std::filesystem::remove(log);
  return r;
}

/// The same with the arguments in one string, split at spaces (no quoting: for paths without spaces).
inline CliResult run_mlei(const std::string& args) {
  std::vector<std::string> split;
  std::istringstream in(args);
  for (std::string a; in >> a;) split.push_back(a);
  return run_mlei(split);
}

/// A fresh empty folder for one test.
inline std::filesystem::path fresh_dir(const std::string& name) {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / (name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace mlei::test
