#include "mlei/core/interrupt.hpp"

#include <atomic>
#include <csignal>

#include "mlei/core/error.hpp"

namespace mlei {
namespace {

std::atomic<bool> g_requested{false};
std::atomic<bool> g_guarded{false};
struct sigaction g_old_int, g_old_term;

extern "C" void on_signal(int) { g_requested.store(true); }

thread_local const std::atomic<bool>* t_stop = nullptr;

}  // namespace

InterruptGuard::InterruptGuard() {
  if (g_guarded.exchange(true)) throw Error("InterruptGuard: a guard is already installed");
  g_requested.store(false);
  struct sigaction action {};
  action.sa_handler = on_signal;
  // One delivery only: the next signal gets the default action, so a user who insists is not
  // kept waiting.
  action.sa_flags = SA_RESETHAND;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &g_old_int);
  sigaction(SIGTERM, &action, &g_old_term);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
  g_guarded.store(false);
}

bool interrupt_requested() { return g_requested.load(); }

StopScope::StopScope(const std::atomic<bool>* flag) : outer_(t_stop) { t_stop = flag; }
StopScope::~StopScope() { t_stop = outer_; }

const std::atomic<bool>* current_stop_flag() { return t_stop; }

void check_stop() {
  if (t_stop && t_stop->load(std::memory_order_relaxed))
    throw Interrupted("interrupted: the call was abandoned and nothing it would have changed was changed");
}

}  // namespace mlei
