#pragma once
// A progress bar with an ETA on stderr. On a terminal it redraws one line; otherwise (CI, a
// pipe) it prints a plain line at every 10 % so logs stay short.
#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace mlei {

class ProgressBar {
 public:
  ProgressBar(std::string label, std::size_t total, bool enabled = true);
  ~ProgressBar();
  /// Thread-safe: adds `n` completed units and redraws when needed.
  void advance(std::size_t n = 1);
  void finish();

 private:
  void draw(bool final);
  std::string label_;
  std::size_t total_, done_ = 0;
  bool enabled_, tty_, finished_ = false;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point start_, last_draw_;
  std::mutex mutex_;
};

}  // namespace mlei
