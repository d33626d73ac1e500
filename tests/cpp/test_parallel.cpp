#include "hapf/parallel.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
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

}  // namespace
}  // namespace hapf
