#pragma once
// Stopping long jobs early.
//
// Graceful stops for a whole process: while an InterruptGuard lives, SIGINT and SIGTERM only raise a
// flag, which the job polls between units of work (a MAP-Elites batch) to save its state and
// return. A second signal kills the process at once, as the default handler would.
//
// Stops of one call: a StopScope ties a flag to the calling thread's job (and to the work it hands
// to parallel_for's threads); the library's long loops call check_stop() between chunks of work (an
// RPROP iteration, a batch of the acquisition search), which throws Interrupted once the flag is
// set. The Python binding sets it on Ctrl-C, so that a long ask() stops within a fraction of a second
// and leaves the optimiser as it was.
#include <atomic>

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

class StopScope {
 public:
  /// While it lives, check_stop() on this thread throws Interrupted once *flag is true (null: never;
  /// the scope then hides an outer one). Scopes nest; the innermost applies.
  explicit StopScope(const std::atomic<bool>* flag);
  ~StopScope();
  StopScope(const StopScope&) = delete;
  StopScope& operator=(const StopScope&) = delete;

 private:
  const std::atomic<bool>* outer_;
};

/// The flag of the calling thread's innermost StopScope, or null: what parallel_for hands on.
const std::atomic<bool>* current_stop_flag();

/// Throws Interrupted if the calling thread's job was asked to stop. One atomic load: loops may
/// call it often.
void check_stop();

}  // namespace mlei
