// A minimal fork-join loop for the grid passes (distance transform, field assembly).
#pragma once

#include "hapf/grid.hpp"

#include <functional>

namespace hapf {

/// Threads that grid passes use; 0 (the default) means one per hardware thread (a distance transform of a small map then runs serially: distance_transform.cpp).
void set_num_threads(int threads);
/// True while no thread count is set (set_num_threads(0), the default).
bool num_threads_automatic();
/// The threads a pass over `work` items of `grain` each may use (at least 1).
int num_threads(Index work, Index grain);

/// Calls body(begin, end) on disjoint chunks covering [0, n), on up to num_threads threads.
void parallel_for(Index n, Index grain, const std::function<void(Index, Index)>& body);

/// Runs `first` on the calling thread and `second` beside it on a pool thread when one is free, else after `first` (not at all if `first` throws); returns when both are done, rethrowing first's error before second's.
void run_both(const std::function<void()>& first, const std::function<void()>& second);

}  // namespace hapf
