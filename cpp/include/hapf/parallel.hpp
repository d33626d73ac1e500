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

/// The contention window, seconds (default 0.02): once a loop finds the pool busy, every
/// loop runs on its caller's thread for this long. 0 turns the window off. Throws
/// std::invalid_argument on a negative or non-finite value.
void set_contention_window(double seconds);
/// The contention window, seconds.
double contention_window();
/// Ends the current contention window at once (tests start from a pool no caller met at).
void clear_contention();

/// Calls body(begin, end) on disjoint chunks covering [0, n), on up to num_threads threads.
void parallel_for(Index n, Index grain, const std::function<void(Index, Index)>& body);

/// Runs `first` on the calling thread and `second` beside it on a pool thread when one is free, else after `first` (not at all if `first` throws); returns when both are done, rethrowing first's error before second's.
void run_both(const std::function<void()>& first, const std::function<void()>& second);

}  // namespace hapf
