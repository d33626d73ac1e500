#include "hapf/lpa_queue.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>
#include <tuple>
#include <vector>

namespace hapf {
namespace {

using Key = std::tuple<double, double, Index>;  // (k1, k2, cell): std::tuple's order is the queue's

Key key_of(const LpaQueue::Entry& e) { return {e.k1, e.k2, e.id}; }

// Interleaved pushes, tops and pops against a std::multiset. Keys come from few levels so
// that ties on k1 and k2 are frequent; `below` is how often a push goes under the last
// popped k1 (an update before a repair), and `burst` pushes many in a row, so that the
// queue both serves them from its heap and moves them into its buckets (rebase).
void check_against_oracle(std::uint32_t seed, double below, int burst) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> level(0, 60);
  std::uniform_int_distribution<Index> cell(0, 40);
  std::bernoulli_distribution pop_now(0.45);
  std::bernoulli_distribution go_below(below);
  LpaQueue queue;
  std::multiset<Key> oracle;
  double last = 0.0;
  const auto push = [&](double k1) {
    const LpaQueue::Entry e{k1, 0.5 * level(rng), cell(rng)};
    queue.push(e);
    oracle.insert(key_of(e));
  };
  for (int step = 0; step < 30000; ++step) {
    if (step % 5000 == 4999) {  // a burst below everything popped so far
      for (int i = 0; i < burst; ++i) push(0.125 * level(rng) * last / 8.0);
    } else if (!oracle.empty() && pop_now(rng)) {
      ASSERT_EQ(key_of(queue.top()), *oracle.begin()) << "step " << step;
      queue.pop();
      last = std::get<0>(*oracle.begin());
      oracle.erase(oracle.begin());
    } else {
      // Mostly at or above the last popped k1, as a repair's expansions push; sometimes
      // below it; and values spread over many binary exponents.
      const double k1 = go_below(rng) ? last * level(rng) / 61.0 : last + 0.25 * level(rng) * (1 + level(rng));
      push(k1);
    }
    ASSERT_EQ(queue.size(), oracle.size());
  }
  std::multiset<Key> held;
  queue.for_each([&](const LpaQueue::Entry& e) { held.insert(key_of(e)); });
  EXPECT_EQ(held, oracle);
  while (!oracle.empty()) {
    ASSERT_EQ(key_of(queue.top()), *oracle.begin());
    queue.pop();
    oracle.erase(oracle.begin());
  }
  EXPECT_TRUE(queue.empty());
}

TEST(LpaQueue, PopsInKeyOrderWhateverThePushOrder) {
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    check_against_oracle(seed, 0.0, 10);
    check_against_oracle(seed, 0.05, 200);
    check_against_oracle(seed, 0.5, 1000);
  }
}

// Many pushes below the last popped k1, all equal: the entries at and above it (the
// equal bucket's and a near bucket's) move up to one bucket, and are popped after them.
TEST(LpaQueue, EntriesAboveABurstBelowComeAfterIt) {
  LpaQueue queue;
  queue.push({8.0, 0.0, 1});
  queue.push({8.0, 0.0, 2});
  queue.push({9.0, 0.0, 3});
  EXPECT_EQ(key_of(queue.top()), Key(8.0, 0.0, 1));
  queue.pop();
  for (Index i = 0; i < 100; ++i) queue.push({1.0, 0.0, 100 + i});
  for (Index i = 0; i < 100; ++i) {
    ASSERT_EQ(key_of(queue.top()), Key(1.0, 0.0, 100 + i));
    queue.pop();
  }
  EXPECT_EQ(key_of(queue.top()), Key(8.0, 0.0, 2));
  queue.pop();
  EXPECT_EQ(key_of(queue.top()), Key(9.0, 0.0, 3));
  queue.pop();
  EXPECT_TRUE(queue.empty());
}

TEST(LpaQueue, ClearKeysAtZeroInfinityAndNegativeZero) {
  LpaQueue queue;
  queue.push({5.0, 1.0, 3});
  queue.push({std::numeric_limits<double>::infinity(), 0.0, 1});
  queue.push({-0.0, 2.0, 4});
  queue.push({0.0, 1.0, 9});
  queue.push({0.0, 1.0, 2});
  const std::vector<Key> want = {{0.0, 1.0, 2}, {0.0, 1.0, 9}, {0.0, 2.0, 4}, {5.0, 1.0, 3},
                                 {std::numeric_limits<double>::infinity(), 0.0, 1}};
  for (const Key& k : want) {
    EXPECT_EQ(key_of(queue.top()), k);
    queue.pop();
  }
  EXPECT_TRUE(queue.empty());
  queue.push({1.0, 1.0, 1});
  queue.clear();
  EXPECT_TRUE(queue.empty());
  queue.push({0.5, 0.0, 7});  // below what was popped before the clear
  EXPECT_EQ(key_of(queue.top()), Key(0.5, 0.0, 7));
  EXPECT_THROW(queue.push({-1.0, 0.0, 0}), std::invalid_argument);
  EXPECT_THROW(queue.push({1.0, std::nan(""), 0}), std::invalid_argument);
  EXPECT_EQ(queue.size(), 1u);  // nothing half-applied
}

}  // namespace
}  // namespace hapf
