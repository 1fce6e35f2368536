#include "mlei/core/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <memory>

namespace mlei {
namespace {

std::string format_seconds(double s) {
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s / 3600), static_cast<int>(s / 60) % 60);
  else if (s >= 60)
    std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s / 60), static_cast<int>(s) % 60);
  else
    std::snprintf(buf, sizeof buf, "%.1fs", s);
  return buf;
}

// What the bar last drew, so it redraws only when something visible changed.
struct BarState {
  bool tty = ::isatty(2) != 0;
  std::string label;
  int last_decile = -1;
  std::chrono::steady_clock::time_point last_draw{};
};

void draw(BarState& st, const ProgressEvent& e) {
  if (e.label != st.label) {  // a new computation
    st.label = e.label;
    st.last_decile = -1;
    st.last_draw = {};
  }
  const double fraction = static_cast<double>(e.done) / static_cast<double>(e.total);
  if (st.tty) {
    const auto now = std::chrono::steady_clock::now();
    if (!e.finished && now - st.last_draw < std::chrono::milliseconds(100)) return;
    st.last_draw = now;
    constexpr int width = 30;
    std::string bar(static_cast<std::size_t>(fraction * width), '#');
    bar.resize(width, '.');
    const double eta = fraction > 0 ? e.elapsed_seconds * (1 - fraction) / fraction : 0;
    std::fprintf(stderr, "\r%s [%s] %zu/%zu %3.0f%% elapsed %s ETA %s   ", e.label.c_str(), bar.c_str(), e.done,
                 e.total, 100 * fraction, format_seconds(e.elapsed_seconds).c_str(), format_seconds(eta).c_str());
    if (e.finished) std::fputc('\n', stderr);
  } else {
    const int decile = static_cast<int>(fraction * 10);
    if (decile == st.last_decile) return;
    st.last_decile = decile;
    std::fprintf(stderr, "%s: %zu/%zu (%.0f%%) elapsed %s\n", e.label.c_str(), e.done, e.total, 100 * fraction,
                 format_seconds(e.elapsed_seconds).c_str());
  }
  std::fflush(stderr);
}

}  // namespace

ProgressSink relabel(ProgressSink sink, std::string label) {
  if (!sink) return sink;
  return [sink = std::move(sink), label = std::move(label)](const ProgressEvent& e) {
    sink(ProgressEvent{label, e.done, e.total, e.elapsed_seconds, e.finished});
  };
}

ProgressSink stderr_progress_bar() {
  auto state = std::make_shared<BarState>();
  return [state](const ProgressEvent& e) { draw(*state, e); };
}

Progress::Progress(std::string label, std::size_t total, ProgressSink sink)
    : label_(std::move(label)),
      total_(total == 0 ? 1 : total),
      sink_(std::move(sink)),
      start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() { finish(); }

void Progress::advance(std::size_t n) {
  std::lock_guard lock(mutex_);
  done_ = std::min(total_, done_ + n);
  report(false);
}

void Progress::finish() {
  std::lock_guard lock(mutex_);
  if (finished_) return;
  finished_ = true;
  report(true);
}

void Progress::report(bool final) {
  if (!sink_) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  sink_(ProgressEvent{label_, done_, total_, elapsed, final});
}

}  // namespace mlei
