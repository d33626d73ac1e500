#include "hapf/open_list.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <set>
#include <stdexcept>
#include <tuple>
#include <vector>

namespace hapf {
namespace {

// The oracle's order, written out on the values: f, then the larger g, then the smaller cell.
using Key = std::tuple<double, float, std::uint32_t>;
struct OracleOrder {
  bool operator()(const Key& a, const Key& b) const {
    if (std::get<0>(a) != std::get<0>(b)) return std::get<0>(a) < std::get<0>(b);
    if (std::get<1>(a) != std::get<1>(b)) return std::get<1>(a) > std::get<1>(b);
    return std::get<2>(a) < std::get<2>(b);
  }
};

Key key_of(const OpenEntry& e) {
  double f = 0;
  std::memcpy(&f, &e.f, sizeof f);
  const auto g_bits = static_cast<std::uint32_t>(~(e.tie >> 32));
  float g = 0;
  std::memcpy(&g, &g_bits, sizeof g);
  return {f, g, e.cell()};
}

TEST(OpenList, EntryOrderIsTheValueOrder) {
  const OpenEntry a = open_entry(2.0, 1.0, 7);
  EXPECT_TRUE(before(open_entry(1.0, 0.0, 9), a));   // smaller f
  EXPECT_TRUE(before(open_entry(2.0, 1.5, 9), a));   // equal f, larger g
  EXPECT_TRUE(before(open_entry(2.0, 1.0, 3), a));   // equal f and g, smaller cell
  EXPECT_FALSE(before(a, a));
  EXPECT_TRUE(before(open_entry(0.0, 0.0, 0), open_entry(1e-300, 0.0, 0)));  // denormals order too
  EXPECT_TRUE(before(open_entry(1e300, 0.0, 0), open_entry(INFINITY, 0.0, 0)));
  EXPECT_EQ(key_of(a), Key(2.0, 1.0f, 7u));
}

// Interleaved pushes and pops, as in a search, against a std::multiset. Values come from
// a few distinct levels so that ties on f and on g are frequent.
template <typename Heap>
void check_against_oracle(bool monotone, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> level(0, 40);
  std::uniform_int_distribution<std::uint32_t> cell(0, 50);
  std::bernoulli_distribution pop_now(0.45);
  Heap heap;
  std::multiset<Key, OracleOrder> oracle;
  double last = 0.0;
  for (int step = 0; step < 20000; ++step) {
    if (!oracle.empty() && pop_now(rng)) {
      const OpenEntry e = heap.pop();
      ASSERT_EQ(key_of(e), *oracle.begin()) << "step " << step;
      oracle.erase(oracle.begin());
      last = std::get<0>(key_of(e));
    } else {
      // Monotone use: f at or above the last popped f, as a consistent heuristic gives.
      const double f = (monotone ? last : 0.0) + 0.25 * level(rng);
      const double g = 0.5 * level(rng);
      const OpenEntry e = open_entry(f, g, cell(rng));
      heap.push(e);
      oracle.insert(key_of(e));
    }
    ASSERT_EQ(heap.size(), oracle.size());
  }
  while (!oracle.empty()) {
    ASSERT_EQ(key_of(heap.pop()), *oracle.begin());
    oracle.erase(oracle.begin());
  }
  EXPECT_TRUE(heap.empty());
}

TEST(OpenList, FourAryHeapPopsInOrder) {
  for (std::uint32_t seed : {1u, 2u, 3u}) check_against_oracle<FourAryHeap>(false, seed);
}

TEST(OpenList, RadixHeapPopsInOrderWhenMonotone) {
  for (std::uint32_t seed : {1u, 2u, 3u}) check_against_oracle<RadixHeap>(true, seed);
}

// Dijkstra's use: every push at least 1 above the f last popped and at most `reach` above
// it, interleaved with pops, against the oracle; f on a grid of quarters, so that equal f
// and equal g are frequent, and whole units too (an f on a bucket's edge).
void check_ring_against_oracle(std::size_t buckets, double reach, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> quarters(4, static_cast<int>(4 * reach));
  std::uniform_int_distribution<std::uint32_t> cell(0, 50);
  std::bernoulli_distribution pop_now(0.3);
  UnitBucketRing ring(buckets);
  std::multiset<Key, OracleOrder> oracle;
  double last = 0.0;
  const OpenEntry first = open_entry(0.0, 0.0, 0);
  ring.push(first);
  oracle.insert(key_of(first));
  for (int step = 0; step < 20000; ++step) {
    if (!oracle.empty() && (pop_now(rng) || oracle.size() > 400)) {
      const OpenEntry e = ring.pop();
      ASSERT_EQ(key_of(e), *oracle.begin()) << "step " << step;
      oracle.erase(oracle.begin());
      last = std::get<0>(key_of(e));
      // A popped entry's successors, as Dijkstra relaxes them.
      for (int k = 0; k < 3; ++k) {
        const double f = last + 0.25 * quarters(rng);
        const OpenEntry next = open_entry(f, f, cell(rng));
        ring.push(next);
        oracle.insert(key_of(next));
      }
    }
    ASSERT_EQ(ring.size(), oracle.size());
    if (oracle.empty()) break;
  }
  while (!oracle.empty()) {
    ASSERT_EQ(key_of(ring.pop()), *oracle.begin());
    oracle.erase(oracle.begin());
  }
  EXPECT_TRUE(ring.empty());
}

TEST(OpenList, UnitBucketRingPopsInOrderWhenEveryStepCostsAtLeastOne) {
  check_ring_against_oracle(4, 2.0, 1);     // reach + 2 = buckets: the tightest ring
  check_ring_against_oracle(16, 9.75, 2);
  check_ring_against_oracle(1024, 700.0, 3);
}

TEST(OpenList, UnitBucketRingRefusesWhatWouldPopOutOfOrder) {
  EXPECT_THROW(UnitBucketRing(0), std::invalid_argument);
  EXPECT_THROW(UnitBucketRing(1), std::invalid_argument);
  EXPECT_THROW(UnitBucketRing(12), std::invalid_argument);
  UnitBucketRing ring(8);
  ring.push(open_entry(7.9, 0.0, 1));  // units 0 to 7 before the first pop
  EXPECT_THROW(ring.push(open_entry(8.0, 0.0, 2)), std::logic_error);  // would share unit 0's bucket
  EXPECT_THROW(ring.push(open_entry(-1.0, 0.0, 2)), std::logic_error);
  EXPECT_THROW(ring.push(open_entry(NAN, 0.0, 2)), std::logic_error);
  EXPECT_THROW(ring.push(open_entry(1e300, 0.0, 2)), std::logic_error);
  EXPECT_EQ(ring.size(), 1u);  // nothing half-applied
  EXPECT_EQ(ring.pop().cell(), 1u);  // bucket 7 taken: units 8 to 15 now
  EXPECT_THROW(ring.push(open_entry(7.95, 0.0, 3)), std::logic_error);  // in the bucket being popped
  ring.push(open_entry(8.0, 0.0, 4));
  ring.push(open_entry(15.5, 0.0, 5));
  EXPECT_THROW(ring.push(open_entry(16.0, 0.0, 6)), std::logic_error);
  EXPECT_EQ(ring.pop().cell(), 4u);
  EXPECT_EQ(ring.pop().cell(), 5u);
  EXPECT_TRUE(ring.empty());
}

// The equal-f bucket alone: keys pushed in any order, and batches appended then sorted,
// interleaved with pops, against a std::multiset; keys from a small range so that equal
// keys are frequent.
TEST(OpenList, TieStackPopsTheSmallestKeyFirst) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::uint64_t> key(0, 60);
  std::uniform_int_distribution<int> action(0, 9);
  TieStack stack;
  std::multiset<std::uint64_t> oracle;
  for (int step = 0; step < 20000; ++step) {
    const int a = action(rng);
    if (a < 4 && !oracle.empty()) {
      ASSERT_EQ(stack.pop(), *oracle.begin()) << "step " << step;
      oracle.erase(oracle.begin());
    } else if (a == 9) {
      for (int i = 0, n = action(rng); i < n; ++i) {
        const std::uint64_t k = key(rng);
        stack.append(k);
        oracle.insert(k);
      }
      stack.sort();
    } else {
      const std::uint64_t k = key(rng);
      stack.push(k);
      oracle.insert(k);
    }
    ASSERT_EQ(stack.size(), oracle.size());
  }
  while (!oracle.empty()) {
    ASSERT_EQ(stack.pop(), *oracle.begin());
    oracle.erase(oracle.begin());
  }
  EXPECT_TRUE(stack.empty());
}

// The pushes of an A* expansion at the current f: each smaller than every key held (a
// larger g), in any order among themselves.
TEST(OpenList, TieStackTakesSmallerKeysAtItsEnd) {
  TieStack stack;
  for (std::uint64_t k : {90u, 70u, 80u}) stack.push(k);
  EXPECT_EQ(stack.pop(), 70u);
  for (std::uint64_t k : {40u, 60u, 50u}) stack.push(k);
  for (std::uint64_t k : {40u, 50u, 60u, 80u, 90u}) EXPECT_EQ(stack.pop(), k);
  EXPECT_TRUE(stack.empty());
}

TEST(OpenList, RadixHeapRaisesAnEntryBelowTheLastPopped) {
  RadixHeap heap;
  heap.push(open_entry(5.0, 1.0, 1));
  heap.push(open_entry(9.0, 1.0, 2));
  EXPECT_EQ(heap.pop().cell(), 1u);
  // 4.999... arrives after 5 popped (a rounding in a search): it is taken as 5 and pops
  // before 9; the heap stays well formed.
  heap.push(open_entry(std::nextafter(5.0, 0.0), 2.0, 3));
  const OpenEntry raised = heap.pop();
  EXPECT_EQ(raised.cell(), 3u);
  EXPECT_EQ(std::get<0>(key_of(raised)), 5.0);
  EXPECT_EQ(heap.pop().cell(), 2u);
  EXPECT_TRUE(heap.empty());
}

}  // namespace
}  // namespace hapf
