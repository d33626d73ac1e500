#include "hapf/parallel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

namespace hapf {
namespace {

TEST(ParallelFor, CoversTheRangeOnceForEveryThreadCount) {
  for (int threads : {0, 1, 2, 3, 7}) {
    set_num_threads(threads);
    for (Index n : {0, 1, 5, 1000}) {
      std::vector<std::atomic<int>> hits(static_cast<size_t>(n));
      parallel_for(n, 1, [&](Index b, Index e) {
        for (Index i = b; i < e; ++i) ++hits[static_cast<size_t>(i)];
      });
      for (auto& h : hits) EXPECT_EQ(h.load(), 1);
    }
  }
  set_num_threads(0);
}

// More chunks than threads (up to 4 a thread), each of at least the grain but the last,
// disjoint and covering the range; with as many threads as the range allows, one each.
TEST(ParallelFor, SplitsIntoChunksOfAtLeastTheGrain) {
  clear_contention();  // start from a pool no caller met at
  set_num_threads(2);
  // (n, grain, chunks): 4 a thread where the grain allows, else n / grain, at least 2.
  for (const auto& [n, grain, want] :
       std::vector<std::tuple<Index, Index, size_t>>{{1000, 1, 8}, {1000, 300, 3}, {7, 3, 2}, {64, 8, 8}}) {
    std::mutex mutex;
    std::vector<std::pair<Index, Index>> chunks;
    parallel_for(n, grain, [&](Index b, Index e) {
      const std::lock_guard<std::mutex> lock(mutex);
      chunks.emplace_back(b, e);
    });
    std::sort(chunks.begin(), chunks.end());
    ASSERT_FALSE(chunks.empty());
    EXPECT_EQ(chunks.front().first, 0);
    EXPECT_EQ(chunks.back().second, n);
    for (size_t i = 0; i < chunks.size(); ++i) {
      if (i + 1 < chunks.size()) {
        EXPECT_EQ(chunks[i].second, chunks[i + 1].first) << n << " " << grain;
        EXPECT_GE(chunks[i].second - chunks[i].first, grain) << n << " " << grain;
      }
    }
    EXPECT_EQ(chunks.size(), want) << n << " " << grain;
  }
  set_num_threads(0);
}

TEST(ParallelFor, PropagatesExceptions) {
  set_num_threads(2);
  EXPECT_THROW(parallel_for(100, 1,
                            [](Index b, Index) {
                              if (b > 0) throw std::runtime_error("worker");
                            }),
               std::runtime_error);
  // The pool still works afterwards.
  std::atomic<Index> sum{0};
  parallel_for(100, 1, [&](Index b, Index e) { sum += e - b; });
  EXPECT_EQ(sum.load(), 100);
  set_num_threads(0);
  EXPECT_THROW(set_num_threads(-1), std::invalid_argument);
}

TEST(ParallelFor, ConcurrentCallersBothFinish) {
  std::atomic<Index> total{0};
  std::vector<std::thread> callers;
  for (int t = 0; t < 4; ++t) {
    callers.emplace_back([&] {
      for (int k = 0; k < 50; ++k) parallel_for(64, 1, [&](Index b, Index e) { total += e - b; });
    });
  }
  for (auto& c : callers) c.join();
  EXPECT_EQ(total.load(), 4 * 50 * 64);
}

// Waits until `flag` is set, for at most 5 s: long enough for a sleeping worker to wake
// on a loaded machine, short enough that a broken pool fails the test instead of hanging.
void wait_for(const std::atomic<bool>& flag) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!flag.load() && std::chrono::steady_clock::now() < until) std::this_thread::yield();
}

// The thread ids that a pass of two chunks ran on (set_num_threads(2): two chunks, two
// threads). Chunk 0, the caller's, waits for chunk 1 to start, so that a worker takes
// it: else the caller would take it itself once chunk 0 is done.
std::vector<std::thread::id> chunk_threads() {
  std::vector<std::thread::id> ids(2);
  std::atomic<bool> second_started{false};
  parallel_for(2, 1, [&](Index b, Index e) {
    if (b == 1) second_started = true;
    if (b == 0 && e == 1) wait_for(second_started);
    for (Index i = b; i < e; ++i) ids[static_cast<size_t>(i)] = std::this_thread::get_id();
  });
  return ids;
}

// The chunks a loop of n items ran as, when another thread holds the pool or not.
size_t chunks_of(Index n) {
  std::atomic<size_t> chunks{0};
  parallel_for(n, 1, [&](Index, Index) { ++chunks; });
  return chunks.load();
}

TEST(ParallelFor, TheContentionWindowIsSettableAndClearable) {
  set_num_threads(2);
  clear_contention();
  const double before = contention_window();
  EXPECT_DOUBLE_EQ(before, 0.02);
  // Another thread holds the pool with a loop that waits: this loop finds it busy, runs
  // on this thread in one piece and opens the window.
  const auto contend = [] {
    std::atomic<bool> holding{false}, release{false};
    std::thread other([&] {
      parallel_for(2, 1, [&](Index b, Index) {
        if (b == 0) {
          holding = true;
          wait_for(release);
        }
      });
    });
    wait_for(holding);
    const size_t met = chunks_of(1000);
    release = true;
    other.join();
    return met;
  };
  set_contention_window(3600.0);
  EXPECT_EQ(contend(), 1u);
  // An hour's window: every loop after it runs in one piece on its caller...
  EXPECT_EQ(chunks_of(1000), 1u);
  EXPECT_EQ(chunks_of(1000), 1u);
  // ...until it is cleared: the pool's chunks again (4 a thread).
  clear_contention();
  EXPECT_EQ(chunks_of(1000), 8u);
  // A window of 0: contention leaves the next loop on the pool.
  set_contention_window(0.0);
  EXPECT_EQ(contend(), 1u);
  EXPECT_EQ(chunks_of(1000), 8u);
  EXPECT_THROW(set_contention_window(-1.0), std::invalid_argument);
  EXPECT_THROW(set_contention_window(std::nan("")), std::invalid_argument);
  EXPECT_DOUBLE_EQ(contention_window(), 0.0);  // unchanged by the refusals
  set_contention_window(before);
  set_num_threads(0);
}

TEST(RunBoth, RunsBothBesideEachOtherOrInTurn) {
  clear_contention();  // start from a pool no caller met at
  set_num_threads(2);
  std::thread::id first_on;
  std::thread::id second_on;
  std::atomic<bool> second_started{false};
  // The first waits for the second to start: a worker, once awake, takes it.
  run_both(
      [&] {
        first_on = std::this_thread::get_id();
        wait_for(second_started);
      },
      [&] {
        second_on = std::this_thread::get_id();
        second_started = true;
      });
  EXPECT_EQ(first_on, std::this_thread::get_id());  // the caller runs the first
  EXPECT_NE(second_on, std::this_thread::get_id());  // a worker the second
  // Without waiting, both run, the first on the caller (the second wherever it was taken).
  second_on = std::thread::id();
  run_both([&] { first_on = std::this_thread::get_id(); },
           [&] { second_on = std::this_thread::get_id(); });
  EXPECT_EQ(first_on, std::this_thread::get_id());
  EXPECT_NE(second_on, std::thread::id());
  set_num_threads(1);
  std::vector<int> order;
  run_both([&] { order.push_back(1); }, [&] { order.push_back(2); });
  EXPECT_EQ(order, (std::vector<int>{1, 2}));
  set_num_threads(2);
  EXPECT_THROW(run_both([] { throw std::runtime_error("first"); }, [] {}), std::runtime_error);
  EXPECT_THROW(run_both([] {}, [] { throw std::out_of_range("second"); }), std::out_of_range);
  set_num_threads(0);
}

// A worker that wakes after its round closed (the caller took every chunk) leaves the
// round alone: no chunk of a loop runs after the loop returned, and every chunk runs
// once. The pauses let the worker fall asleep, so that it wakes late; under
// AddressSanitizer a late worker reading the returned loop's task would also be caught
// touching the freed counts.
TEST(ParallelFor, ALateWorkerNeverRunsAClosedRound) {
  clear_contention();  // start from a pool no caller met at
  set_num_threads(2);
  static std::atomic<int> running_loop{-1};
  std::atomic<int> strays{0};
  for (int loop = 0; loop < 400; ++loop) {
    if (loop % 8 == 0) std::this_thread::sleep_for(std::chrono::microseconds(200));
    auto hits = std::make_unique<std::vector<std::atomic<int>>>(64);
    running_loop = loop;
    parallel_for(64, 1, [&, loop](Index b, Index e) {
      if (running_loop.load() != loop) ++strays;
      for (Index i = b; i < e; ++i) ++(*hits)[static_cast<size_t>(i)];
    });
    running_loop = -1;
    for (auto& h : *hits) ASSERT_EQ(h.load(), 1) << "loop " << loop;
  }
  EXPECT_EQ(strays.load(), 0);
  set_num_threads(0);
}

// A loop inside a task runs on its own thread, and is not taken for a second caller: the
// next loop still gets the pool.
TEST(RunBoth, ALoopInsideATaskLeavesThePoolToTheNextLoop) {
  clear_contention();  // start from a pool no caller met at
  set_num_threads(2);
  std::vector<std::thread::id> inner;
  run_both([&] { inner = chunk_threads(); }, [] {});
  EXPECT_EQ(inner[0], inner[1]);
  const std::vector<std::thread::id> after = chunk_threads();
  EXPECT_NE(after[0], after[1]);
  set_num_threads(0);
}

}  // namespace
}  // namespace hapf
