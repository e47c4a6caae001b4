#pragma once
// Deterministic parallel loops over independent work items (sweep positions, candidates).
// Work item i always writes result slot i, so the output does not depend on the thread count or
// the scheduling order: runs are reproducible bit for bit.
#include <cstddef>
#include <functional>

namespace vca::common {

/// Number of worker threads: VCA_THREADS if set, otherwise std::thread::hardware_concurrency().
unsigned default_thread_count();

/// Call body(i) for i in [0, n) on up to @p threads threads (0 = default_thread_count()).
/// Items are handed out dynamically; the first exception thrown by any item is rethrown after all
/// threads have stopped.
void parallel_for(std::size_t n, const std::function<void(std::size_t)>& body, unsigned threads = 0);

}  // namespace vca::common
