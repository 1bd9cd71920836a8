#pragma once
/// Parallel loops that occupy all cores (both, on the reference machine).
#include <cstddef>
#include <functional>

namespace isense::core {

/// Threads used when a caller passes 0: $ISENSE_THREADS if set, else the hardware count.
unsigned default_threads();

/// Runs body(i) for i in [0, n) on `threads` workers (0 = default_threads()), dynamic
/// scheduling. The first exception thrown by any body is rethrown on the caller's thread
/// after all workers stop; remaining indices are skipped.
void parallel_for(std::size_t n, const std::function<void(std::size_t)>& body,
                  unsigned threads = 0);

}  // namespace isense::core
