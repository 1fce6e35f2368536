#pragma once
// Progress of long computations (experiments, MAP-Elites runs). The library never prints: a
// computation reports to the sink its caller gives, and none is the default. The command line
// passes stderr_progress_bar().
#include <chrono>
#include <cstddef>
#include <functional>
#include <mutex>
#include <string>

namespace mlei {

struct ProgressEvent {
  const std::string& label;  ///< what runs, e.g. "arm", "MAP-Elites"
  std::size_t done, total;   ///< units (episodes, evaluations); done <= total, total >= 1
  double elapsed_seconds;
  bool finished;  ///< the last event of this computation
};

/// Receives every change of a computation's count. Calls are serialised (made under the
/// counter's lock), so a sink needs no locking even when worker threads report.
using ProgressSink = std::function<void(const ProgressEvent&)>;

/// The same events under another label (e.g. "prior map 3/15 of flat" for a MAP-Elites run).
/// An empty sink stays empty.
ProgressSink relabel(ProgressSink sink, std::string label);

/// A bar with an ETA on stderr: on a terminal one line redrawn at most 10 times a second;
/// otherwise (CI, a pipe) a plain line at every 10 %, so logs stay short.
ProgressSink stderr_progress_bar();

/// Counts the completed units of one computation and reports them to a sink (empty: nothing).
class Progress {
 public:
  Progress(std::string label, std::size_t total, ProgressSink sink);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  /// Thread-safe: adds `n` completed units.
  void advance(std::size_t n = 1);
  /// Reports the final event (once; the destructor calls it).
  void finish();

 private:
  void report(bool final);
  std::string label_;
  std::size_t total_, done_ = 0;
  ProgressSink sink_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
};

}  // namespace mlei
