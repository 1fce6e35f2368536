#pragma once
// Parallel loops on TBB with an explicit thread count (0 = all cores). Work is split by index,
// and every reduction in mlei combines per-index results in a fixed order, so results do not
// depend on the thread count.
#include <cstddef>
#include <functional>

namespace mlei {

/// Calls body(i) for i in [0, n) on up to `threads` threads (0 = all cores, 1 = inline), and never
/// more than TBB may run (tbb::global_control::max_allowed_parallelism, by default the cores).
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& body);

/// The number of threads `threads` stands for (0 = hardware concurrency).
int resolve_threads(int threads);

}  // namespace mlei
