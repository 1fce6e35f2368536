#pragma once
// A `mlei session` process driven over pipes, as a robot's program drives it (docs/session.md):
// one JSON request written to its stdin, one JSON response read from its stdout. `mlei hexapod
// reality-gap` runs its replicates through it (session_process_opener), so the experiment exercises
// the real interface end to end; the tests drive the command with it too.
#include <sys/types.h>

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "mlei/session/channel.hpp"

namespace mlei::cli {

class SessionClient {
 public:
  /// Starts `executable session ARGS...` (e.g. {"--dir", "run1", "--maps", "a.bin"}); its stderr goes
  /// to `stderr_file` (appended; the parent's stderr when empty). Safe to call from several threads:
  /// no descriptor of one session leaks into another's process. The first client makes this process
  /// ignore SIGPIPE (a dead session is then an Error, not the end of the process). Throws Error if
  /// it cannot start.
  SessionClient(const std::filesystem::path& executable, const std::vector<std::string>& args,
                const std::filesystem::path& stderr_file = {});
  SessionClient(const SessionClient&) = delete;
  SessionClient& operator=(const SessionClient&) = delete;
  /// Closes the session's stdin (it then exits) and waits for it.
  ~SessionClient();

  /// Sends one request and returns its response. Throws Error when the process is gone or answers
  /// with something that is not JSON (the session's stderr then says why).
  nlohmann::json call(const nlohmann::json& request);
  /// Sends `line` as it is (any bytes, no newline in it; the newline is added) and returns the
  /// response, as call() does: what a client that builds its own lines sends.
  nlohmann::json call_line(std::string_view line);
  /// The process id of the session (-1 once it ended).
  pid_t pid() const { return pid_; }
  /// Ends the session as a crash would (SIGKILL), and waits for it.
  void kill();
  /// Closes its stdin and returns its exit status (0 for a session that ended well).
  int finish();

 private:
  pid_t pid_ = -1;
  FILE* to_ = nullptr;
  FILE* from_ = nullptr;
};

/// Opens each session as a `executable session` process: its configuration's maps and BO options
/// (SessionConfig::maps and ::bo, the only fields it passes; any other must keep its default) as
/// `--maps` and `--bo-config DIR/bo.json`, its stderr in DIR/stderr.log. The same trials as
/// session::open_in_process for the same configuration.
session::ChannelOpener session_process_opener(std::filesystem::path executable);

}  // namespace mlei::cli
