// The budget of one planner run: a count of work units (steps or expansions) and a time
// limit. Every planner stops through this one type, so limits mean the same everywhere.
// The time comes from a Clock, the steady clock unless one is given: as OMPL's
// PlannerTerminationCondition separates when to stop from the planner, a test can then
// drive a time limit with a clock of its own instead of waiting on the real one.
#pragma once

#include "hapf/plan_status.hpp"

#include <chrono>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <utility>

namespace hapf {

/// A source of time for a Budget: the steady clock's now(), or a test's.
using Clock = std::function<std::chrono::steady_clock::time_point()>;

/// Limits on one run: at most a number of work units, and at most a number of seconds.
class Budget {
 public:
  /// A budget of steps (APF): max_iterations steps (0 allows none), time_limit seconds (0: none).
  static Budget steps(std::int64_t max_iterations, double time_limit, Clock clock = {}) {
    return Budget(max_iterations, PlanStatus::MAX_ITERATIONS, time_limit, 64, std::move(clock));
  }
  /// A budget of expansions (searches): max_expansions (0: no limit), time_limit seconds (0: none).
  static Budget expansions(std::int64_t max_expansions, double time_limit, Clock clock = {}) {
    return Budget(max_expansions > 0 ? max_expansions : kUnlimited, PlanStatus::EXPANSION_LIMIT,
                  time_limit, 1024, std::move(clock));
  }

  /// The status that ends the run before work unit number `work` (counted from 0), if any.
  /// Why the clock only every clock_period units: reading it costs as much as a step.
  std::optional<PlanStatus> exhausted(std::int64_t work) const {
    if (work >= max_work_) return work_status_;
    if (timed_ && (work & (clock_period_ - 1)) == 0 && now() > deadline_) {
      return PlanStatus::TIME_LIMIT;
    }
    return std::nullopt;
  }

  /// Seconds left before the time limit (at least 0); empty when the budget has none.
  std::optional<double> seconds_left() const {
    if (!timed_) return std::nullopt;
    const std::chrono::duration<double> left = deadline_ - now();
    return left.count() > 0.0 ? left.count() : 0.0;
  }

 private:
  static constexpr std::int64_t kUnlimited = std::numeric_limits<std::int64_t>::max();

  Budget(std::int64_t max_work, PlanStatus work_status, double time_limit,
         std::int64_t clock_period, Clock clock)
      : max_work_(max_work),
        work_status_(work_status),
        timed_(time_limit > 0.0),
        clock_period_(clock_period),
        clock_(std::move(clock)) {
    if (timed_) {
      deadline_ = now() +
                  std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                      std::chrono::duration<double>(time_limit));
    }
  }

  std::int64_t max_work_;
  PlanStatus work_status_;
  bool timed_;
  std::int64_t clock_period_;  // a power of two
  std::chrono::steady_clock::time_point deadline_{};
  Clock clock_;  // empty: the steady clock

  std::chrono::steady_clock::time_point now() const {
    return clock_ ? clock_() : std::chrono::steady_clock::now();
  }
};

}  // namespace hapf
