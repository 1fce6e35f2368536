#include "session_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "mlei/core/error.hpp"

extern char** environ;

namespace mlei::cli {

namespace {

// Both ends close on exec: the child gets its own ends by dup2, which clears the flag, and no
// other session's child inherits them (a leaked write end would keep a session's stdin open).
void cloexec_pipe(int fds[2]) {
  if (::pipe2(fds, O_CLOEXEC) != 0) throw Error(std::string("session client: pipe: ") + std::strerror(errno));
}

}  // namespace

SessionClient::SessionClient(const std::filesystem::path& executable, const std::vector<std::string>& args,
                             const std::filesystem::path& stderr_file) {
  // A request written to a session that died would raise SIGPIPE and end this process; ignored, the
  // write fails and call() says so.
  static const bool sigpipe_ignored = std::signal(SIGPIPE, SIG_IGN) != SIG_ERR;
  (void)sigpipe_ignored;
  int in[2], out[2];
  cloexec_pipe(in);
  cloexec_pipe(out);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], 0);
  posix_spawn_file_actions_adddup2(&actions, out[1], 1);
  if (!stderr_file.empty())
    posix_spawn_file_actions_addopen(&actions, 2, stderr_file.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  std::vector<std::string> argv_text{executable.string(), "session"};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int rc = posix_spawn(&pid_, executable.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(in[0]);
  ::close(out[1]);
  if (rc != 0) {
    ::close(in[1]);
    ::close(out[0]);
    pid_ = -1;
    throw Error("session client: cannot start " + executable.string() + ": " + std::strerror(rc));
  }
  to_ = ::fdopen(in[1], "w");
  from_ = ::fdopen(out[0], "r");
}

SessionClient::~SessionClient() { finish(); }

nlohmann::json SessionClient::call(const nlohmann::json& request) { return call_line(request.dump()); }

nlohmann::json SessionClient::call_line(std::string_view request) {
  if (pid_ < 0) throw Error("session client: the session has ended");
  const std::string line = std::string(request) + "\n";
  if (std::fwrite(line.data(), 1, line.size(), to_) != line.size() || std::fflush(to_) != 0)
    throw Error("session client: the session does not read its requests (did it exit?)");
  std::string response;
  for (int c; (c = std::fgetc(from_)) != EOF && c != '\n';) response += static_cast<char>(c);
  nlohmann::json j = nlohmann::json::parse(response, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    const nlohmann::json shown = std::string(request.substr(0, 200));
    throw Error("session client: the session answered '" + response + "' to " +
                shown.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) +
                " (it exited? its stderr says why)");
  }
  return j;
}

void SessionClient::kill() {
  if (pid_ < 0) return;
  ::kill(pid_, SIGKILL);
  finish();
}

int SessionClient::finish() {
  if (to_) std::fclose(to_);
  to_ = nullptr;
  int status = 0;
  if (pid_ > 0) {
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
  }
  if (from_) std::fclose(from_);
  from_ = nullptr;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

namespace {

class SessionProcess : public session::Channel {
 public:
  SessionProcess(const std::filesystem::path& executable, const std::vector<std::string>& args,
                 const std::filesystem::path& log)
      : client_(executable, args, log), log_(log) {}
  nlohmann::json call(const nlohmann::json& request) override { return client_.call(request); }
  void close() override {
    if (client_.finish() != 0) throw Error("session process: it did not end well (see " + log_.string() + ")");
  }

 private:
  SessionClient client_;
  std::filesystem::path log_;
};

}  // namespace

session::ChannelOpener session_process_opener(std::filesystem::path executable) {
  return [executable](const std::filesystem::path& dir, const session::SessionConfig& config) {
    const session::SessionConfig d;
    const bool only_maps_and_bo = config.lower.size() == 0 && config.upper.size() == 0 && config.densities.empty() &&
                                  config.centroids.empty() && config.selection == d.selection &&
                                  config.fixed_prior == d.fixed_prior && config.initial_samples == d.initial_samples &&
                                  config.kernel == d.kernel && config.seed == d.seed && config.prior == d.prior &&
                                  config.constant_prior == d.constant_prior;
    if (!only_maps_and_bo)  // a programming error: give the others in config.bo
      throw std::logic_error("session process: only the maps and the BO options of a SessionConfig are passed");
    std::filesystem::create_directories(dir);
    const std::filesystem::path bo = dir / "bo.json";
    std::ofstream(bo) << config.bo.dump(2) << "\n";
    std::vector<std::string> args{"--dir", dir.string(), "--bo-config", bo.string(), "--maps"};
    for (const auto& m : config.maps) args.push_back(m.string());
    return std::make_unique<SessionProcess>(executable, args, dir / "stderr.log");
  };
}

}  // namespace mlei::cli
