#pragma once
// A session as its client sees it (docs/session.md): one JSON request, one JSON response. The same
// protocol reaches a session in this process (open_in_process: the library's Session, no process
// and no pipes) or a `mlei session` process driven over pipes (the command line's, apps/mlei), so
// a program that drives a robot through a Channel runs unchanged on either, with the same trials.
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>

#include "mlei/session/session.hpp"

namespace mlei::session {

class Channel {
 public:
  virtual ~Channel() = default;
  /// Sends one request and returns its response ({"ok": false, "error": ...} for a bad request).
  /// Throws Error when the session cannot answer at all (a process that is gone).
  virtual nlohmann::json call(const nlohmann::json& request) = 0;
  /// Ends the session; throws Error when it did not end well.
  virtual void close() = 0;
};

/// Starts a session in `dir` (Session::create) and talks to it in this process.
std::unique_ptr<Channel> open_in_process(const std::filesystem::path& dir, const SessionConfig& config);

/// How a program opens each of its sessions: open_in_process, or a `mlei session` process.
using ChannelOpener = std::function<std::unique_ptr<Channel>(const std::filesystem::path& dir, const SessionConfig&)>;

}  // namespace mlei::session
