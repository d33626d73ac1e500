// The open list of LPA* and D* Lite: entries popped in the order of (k1, k2, cell).
//
// References: S. Koenig, M. Likhachev, D. Furcy, "Lifelong Planning A*", Artificial
// Intelligence 155(1-2):93-146, 2004; for the radix heap, R. K. Ahuja, K. Mehlhorn,
// J. B. Orlin, R. E. Tarjan, "Faster Algorithms for the Shortest Path Problem", J. ACM
// 37(2):213-223, 1990.
//
// Why a radix heap: a repair at x8 holds about 10^5 live entries and as many stale ones,
// and the pops of a 4-ary heap over them, nine levels deep, dominate a repair. Within one
// ComputeShortestPath the keys LPA* expands never decrease (Koenig, Likhachev & Furcy),
// so nearly every push there is at or above the last popped k1 and costs an append.
// Why a second heap: pushes below the last popped k1 happen too (an update lowers keys
// before the repair runs), and a radix heap cannot take them. They go to a 4-ary heap
// that is popped first; each of its entries lies below every radix entry, so the order is
// exactly (k1, k2, cell) for any sequence of pushes, with no rounding clamp. Once it holds
// 64 entries they move into the buckets: the last key is lowered to their smallest, which
// moves only the buckets near it (RadixBuckets::lower).
#pragma once

#include "hapf/grid.hpp"
#include "hapf/open_list.hpp"

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace hapf {

/// A min-priority queue of (k1, k2, cell) entries, keys >= 0, popped in exactly that order (lexicographic) whatever the order of pushes.
class LpaQueue {
 public:
  /// An entry: the two keys of LPA* and the cell.
  struct Entry {
    double k1;  ///< Primary key, >= 0.
    double k2;  ///< Secondary key, >= 0.
    Index id;   ///< Cell index, the last tie-break.
  };

  /// True if no entry is held.
  bool empty() const { return size_ == 0; }
  /// Entries held.
  std::size_t size() const { return size_; }

  /// Removes every entry, keeping the storage.
  void clear() {
    low_.clear();
    equal_.clear();
    buckets_.clear();
    last_ = 0;
    size_ = 0;
  }

  /// Adds an entry; std::invalid_argument for a key that is negative or NaN.
  void push(const Entry& e) {
    if (!(e.k1 >= 0.0) || !(e.k2 >= 0.0)) throw std::invalid_argument("LpaQueue: keys must be >= 0");
    const std::uint64_t k1 = bits(e.k1);
    ++size_;
    if (k1 < last_) {
      low_.push({k1, e.k2, e.id});
    } else if (k1 == last_) {
      equal_.push({e.k2, e.id});
    } else {
      buckets_.put({k1, e.k2, e.id}, last_);
    }
  }

  /// The first entry; the queue must not be empty.
  Entry top() {
    if (low_.size() >= kRebaseAt) rebase();
    if (!low_.empty()) {
      const Item& t = low_.top();
      return {value(t.k1), t.k2, t.id};
    }
    if (equal_.empty()) refill();
    const Tie& t = equal_.top();
    return {value(last_), t.k2, t.id};
  }

  /// Removes the first entry; the queue must not be empty.
  void pop() {
    if (low_.size() >= kRebaseAt) rebase();
    --size_;
    if (!low_.empty()) {
      low_.pop();
      return;
    }
    if (equal_.empty()) refill();
    equal_.pop();
  }

  /// Calls visit(entry) for every entry held, in no particular order.
  template <typename Visit>
  void for_each(Visit&& visit) const {
    for (const Item& t : low_.items()) visit(Entry{value(t.k1), t.k2, t.id});
    for (const Tie& t : equal_.items()) visit(Entry{value(last_), t.k2, t.id});
    buckets_.for_each([&](const Item& t) { visit(Entry{value(t.k1), t.k2, t.id}); });
  }

 private:
  struct Item {
    std::uint64_t k1;  // the bits of k1: for keys >= 0 they order like the values
    double k2;
    Index id;
  };
  struct Tie {  // an entry whose k1 is last_
    double k2;
    Index id;
  };
  struct ItemOrder {
    bool operator()(const Item& a, const Item& b) const {
      if (a.k1 != b.k1) return a.k1 < b.k1;
      if (a.k2 != b.k2) return a.k2 < b.k2;
      return a.id < b.id;
    }
  };
  struct KeyOfK1 {
    std::uint64_t operator()(const Item& e) const { return e.k1; }
  };
  struct TieOrder {
    bool operator()(const Tie& a, const Tie& b) const {
      if (a.k2 != b.k2) return a.k2 < b.k2;
      return a.id < b.id;
    }
  };

  static std::uint64_t bits(double x) {
    x += 0.0;  // -0 becomes +0, whose bits order below every positive value
    std::uint64_t b = 0;
    std::memcpy(&b, &x, sizeof b);
    return b;
  }
  static double value(std::uint64_t b) {
    double x = 0;
    std::memcpy(&x, &b, sizeof x);
    return x;
  }

  // Lowers last_ to the smallest entry below it and moves those entries into the
  // buckets (RadixBuckets::lower says why only the near buckets move).
  void rebase() {
    const std::uint64_t new_last = low_.top().k1;  // the smallest k1 below last_
    moving_.clear();
    for (const Tie& t : equal_.items()) moving_.push_back({last_, t.k2, t.id});
    equal_.clear();
    buckets_.lower(last_, new_last, moving_);
    last_ = new_last;
    for (const Item& e : low_.items()) {
      if (e.k1 == last_) {
        equal_.push({e.k2, e.id});
      } else {
        buckets_.put(e, last_);
      }
    }
    low_.clear();
  }

  // Below this many entries under last_, a 4-ary heap serves them; from it on, rebase.
  static constexpr std::size_t kRebaseAt = 64;

  // The equal bucket is empty (and so is low_): the lowest non-empty bucket's smallest k1
  // becomes last_, and its entries with it move to the equal bucket.
  void refill() {
    buckets_.refill(last_, [this](const Item& e) { equal_.push({e.k2, e.id}); });
  }

  QuaternaryHeap<Item, ItemOrder> low_;   // entries with k1 below last_: popped first
  QuaternaryHeap<Tie, TieOrder> equal_;   // entries with k1 == last_
  RadixBuckets<Item, KeyOfK1> buckets_;  // entries with k1 above last_
  std::uint64_t last_ = 0;               // bits of the k1 of the equal bucket
  std::size_t size_ = 0;
  std::vector<Item> moving_;  // rebase's copy of the equal bucket, kept for its storage
};

}  // namespace hapf
