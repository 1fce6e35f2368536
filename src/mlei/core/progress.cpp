#include "mlei/core/progress.hpp"

#include <unistd.h>

#include <cstdio>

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
}  // namespace

ProgressBar::ProgressBar(std::string label, std::size_t total, bool enabled)
    : label_(std::move(label)), total_(total == 0 ? 1 : total), enabled_(enabled), tty_(::isatty(2) != 0),
      start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::advance(std::size_t n) {
  std::lock_guard lock(mutex_);
  done_ += n;
  if (done_ > total_) done_ = total_;
  draw(false);
}

void ProgressBar::finish() {
  std::lock_guard lock(mutex_);
  if (finished_) return;
  finished_ = true;
  draw(true);
}

void ProgressBar::draw(bool final) {
  if (!enabled_) return;
  auto now = std::chrono::steady_clock::now();
  double elapsed = std::chrono::duration<double>(now - start_).count();
  double fraction = static_cast<double>(done_) / static_cast<double>(total_);
  if (tty_) {
    if (!final && now - last_draw_ < std::chrono::milliseconds(100)) return;
    last_draw_ = now;
    constexpr int width = 30;
    int filled = static_cast<int>(fraction * width);
    std::string bar(filled, '#');
    bar.resize(width, '.');
    double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
    std::fprintf(stderr, "\r%s [%s] %zu/%zu %3.0f%% elapsed %s ETA %s   ", label_.c_str(), bar.c_str(), done_,
                 total_, 100 * fraction, format_seconds(elapsed).c_str(), format_seconds(eta).c_str());
    if (final) std::fputc('\n', stderr);
  } else {
    int decile = static_cast<int>(fraction * 10);
    if (decile == last_decile_ && !final) return;
    if (final && decile == last_decile_) return;
    last_decile_ = decile;
    std::fprintf(stderr, "%s: %zu/%zu (%.0f%%) elapsed %s\n", label_.c_str(), done_, total_, 100 * fraction,
                 format_seconds(elapsed).c_str());
  }
  std::fflush(stderr);
}

}  // namespace mlei
