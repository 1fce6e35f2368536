#include "mlei/core/parallel.hpp"

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>

#include "mlei/core/error.hpp"
#include "mlei/core/interrupt.hpp"

namespace mlei {

int resolve_threads(int threads) {
  if (threads > 0) return threads;
  unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& body) {
  // No more threads than TBB may run: it would run no more, and say so on stderr ("TBB Warning:
  // The number of workers is currently limited to ..."), while the library prints nothing itself.
  const int allowed = static_cast<int>(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
  const int t = std::min(resolve_threads(threads), allowed);
  if (t == 1 || n <= 1) {
    for (std::size_t i = 0; i < n; ++i) {
      check_stop();
      body(i);
    }
    return;
  }
  // The caller's stop request (core/interrupt.hpp) holds in the workers too: a body started after
  // it does not run, and the bodies' own checks see it.
  const std::atomic<bool>* stop = current_stop_flag();
  // TBB rethrows the first exception it catches and drops the others. When a stop request and a
  // real failure race (Ctrl-C, which Python turns into KeyboardInterrupt inside a prior running on
  // the main thread while the workers see the stop flag), the failure must come out: it is the
  // one that says what happened, and the stop's cause may exist nowhere else.
  std::mutex failure_mutex;
  std::exception_ptr failure;
  std::size_t failure_index = n;
  tbb::task_arena arena(t);
  try {
    arena.execute([&] {
      tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) {
        StopScope scope(stop);
        try {
          check_stop();
          body(i);
        } catch (const Interrupted&) {
          throw;
        } catch (...) {
          std::lock_guard lock(failure_mutex);
          if (i < failure_index) {
            failure = std::current_exception();
            failure_index = i;
          }
          throw;
        }
      });
    });
  } catch (...) {
    if (failure) std::rethrow_exception(failure);
    throw;
  }
}

}  // namespace mlei
