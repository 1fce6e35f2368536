#pragma once
// Graceful stops for long jobs: while an InterruptGuard lives, SIGINT and SIGTERM only raise a
// flag, which the job polls between units of work (a MAP-Elites batch) to save its state and
// return. A second signal kills the process at once, as the default handler would.
namespace mlei {

class InterruptGuard {
 public:
  /// Installs the handlers and clears the flag. Only one guard may live at a time.
  InterruptGuard();
  /// Restores the previous handlers.
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
};

/// True once SIGINT or SIGTERM arrived under a guard.
bool interrupt_requested();

}  // namespace mlei
