// A*'s open list: entries ordered by f, then the larger g, then the smaller cell.
//
// Reference for the radix heap: R. K. Ahuja, K. Mehlhorn, J. B. Orlin, R. E. Tarjan,
// "Faster Algorithms for the Shortest Path Problem", J. ACM 37(2):213-223, 1990.
//
// Why the tie-breaks: the larger g is the entry closer to the goal (fewer expansions on
// open ground), and the cell index makes the order total, so that a search is
// deterministic. Why bit patterns: f >= 0 and g >= 0 in every search, and the bits of a
// non-negative IEEE double (or float) order like its value, so an entry is one unsigned
// 128-bit key and a comparison is two integer compares with no branch to mispredict;
// the sifts of the open list are most of a search's time.
#pragma once

#include "hapf/compiler_hints.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <vector>

namespace hapf {

/// An open-list entry, 16 bytes: key (f, ~g, cell) compared as one unsigned 128-bit integer.
struct OpenEntry {
  std::uint64_t tie;  ///< ~bits(float g) << 32 | cell: the larger g first, then the smaller cell.
  std::uint64_t f;    ///< bits(f), f >= 0.
  /// The cell index of the entry.
  std::uint32_t cell() const { return static_cast<std::uint32_t>(tie); }
};

/// The entry for a cell reached at cost g with f = g + h (both >= 0); g is kept in single precision, for the tie-break only.
inline OpenEntry open_entry(double f, double g, std::uint32_t cell) {
  std::uint64_t f_bits = 0;
  std::memcpy(&f_bits, &f, sizeof f);
  const float g_single = static_cast<float>(g);
  std::uint32_t g_bits = 0;
  std::memcpy(&g_bits, &g_single, sizeof g_single);
  return {(static_cast<std::uint64_t>(~g_bits) << 32) | cell, f_bits};
}

/// True if `a` pops before `b`.
inline bool before(const OpenEntry& a, const OpenEntry& b) {
#if defined(__SIZEOF_INT128__)
  __extension__ using U128 = unsigned __int128;  // a GCC and Clang extension
  return ((static_cast<U128>(a.f) << 64) | a.tie) < ((static_cast<U128>(b.f) << 64) | b.tie);
#else
  return a.f < b.f || (a.f == b.f && a.tie < b.tie);
#endif
}

/// The order of the open lists' entries: by their key.
struct OpenOrder {
  /// True if `a` pops before `b`.
  bool operator()(const OpenEntry& a, const OpenEntry& b) const { return before(a, b); }
};

/// Writes `e` into `slot`.
template <typename Item>
void store_item(Item& slot, const Item& e) {
  slot = e;
}
/// Writes `e` into `slot` one word at a time.
// Why not a copy of the struct: the entry is built in two registers, and copying it
// through a const reference spilled it to the stack and reloaded it as one 16-byte word,
// a load that the two 8-byte stores before it cannot forward (a stall on every push);
// written word by word, the stores forward.
inline void store_item(OpenEntry& slot, const OpenEntry& e) {
  slot.tie = e.tie;
  slot.f = e.f;
}

/// A 4-ary min-heap of Items under Order (a functor: true if its first argument pops first), for any order of pushes.
/// Why 4-ary: half the levels of a binary heap, and the four children of a node lie side
/// by side (64 bytes of OpenEntry), so a sift-down reads one or two cache lines a level.
template <typename Item, typename Order = OpenOrder>
class QuaternaryHeap {
 public:
  /// True if no item is held.
  bool empty() const { return items_.empty(); }
  /// Items held.
  std::size_t size() const { return items_.size(); }
  /// Reserves room for n items.
  void reserve(std::size_t n) { items_.reserve(n); }
  /// Removes every item, keeping the storage for the next search.
  void clear() { items_.clear(); }
  /// The first item; the heap must not be empty.
  const Item& top() const { return items_.front(); }
  /// The items, in heap order (not sorted).
  const std::vector<Item>& items() const { return items_; }

  /// Adds an item.
  void push(Item e) {
    std::size_t hole = items_.size();
    items_.emplace_back();
    while (hole > 0) {
      const std::size_t parent = (hole - 1) / 4;
      if (!Order{}(e, items_[parent])) break;
      items_[hole] = items_[parent];
      hole = parent;
    }
    store_item(items_[hole], e);
  }

  /// Removes and returns the first item; the heap must not be empty.
  Item pop() {
    const Item top = items_.front();
    const Item last = items_.back();
    items_.pop_back();
    const std::size_t n = items_.size();
    if (n == 0) return top;
    // Sift the hole left at the root down, then drop the last item into it.
    std::size_t hole = 0;
    for (;;) {
      const std::size_t first = 4 * hole + 1;
      if (first >= n) break;
      std::size_t best = first;
      const std::size_t end = std::min(first + 4, n);
      for (std::size_t c = first + 1; c < end; ++c) best = Order{}(items_[c], items_[best]) ? c : best;
      if (!Order{}(items_[best], last)) break;
      items_[hole] = items_[best];
      hole = best;
    }
    items_[hole] = last;
    return top;
  }

 private:
  std::vector<Item> items_;
};

/// The open list of a search in any order of f (weighted A*): a 4-ary heap of entries.
using FourAryHeap = QuaternaryHeap<OpenEntry>;

/// The number of leading zero bits of x != 0.
inline int count_leading_zeros(std::uint64_t x) {  // x != 0
#if defined(__GNUC__) || defined(__clang__)
  return __builtin_clzll(x);
#else
  int n = 0;
  for (std::uint64_t bit = std::uint64_t{1} << 63; !(x & bit); bit >>= 1) ++n;
  return n;
#endif
}
/// The number of trailing zero bits of x != 0.
inline int count_trailing_zeros(std::uint64_t x) {  // x != 0
#if defined(__GNUC__) || defined(__clang__)
  return __builtin_ctzll(x);
#else
  int n = 0;
  for (std::uint64_t bit = 1; !(x & bit); bit <<= 1) ++n;
  return n;
#endif
}

/// The buckets of a radix heap on 64-bit keys (KeyOf{}(item)): bucket b > 0 holds the items whose key first differs from the heap's last key at bit b - 1.
/// A push is an append; a refill moves the lowest non-empty bucket's items down, each
/// item at most 64 times over its life and in practice a few.
template <typename Item, typename KeyOf>
class RadixBuckets {
 public:
  /// True if every bucket is empty.
  bool empty() const { return nonempty_ == 0; }
  /// Removes every item, keeping the storage.
  void clear() {
    for (std::vector<Item>& bucket : buckets_) bucket.clear();
    nonempty_ = 0;
  }

  /// Adds an item whose key differs from `last`.
  HAPF_ALWAYS_INLINE void put(const Item& e, std::uint64_t last) {
    const auto b = static_cast<std::size_t>(64 - count_leading_zeros(KeyOf{}(e) ^ last));
    store_item(buckets_[b].emplace_back(), e);
    nonempty_ |= std::uint64_t{1} << (b - 1);
  }

  /// Empties the lowest non-empty bucket (there must be one): `last` becomes its smallest key, its items with that key go to equal(item), the others back into lower buckets.
  template <typename Equal>
  void refill(std::uint64_t& last, Equal&& equal) {
    const std::size_t b = static_cast<std::size_t>(count_trailing_zeros(nonempty_)) + 1;
    nonempty_ &= nonempty_ - 1;
    std::vector<Item>& from = buckets_[b];
    std::uint64_t lowest = KeyOf{}(from.front());
    for (const Item& e : from) lowest = std::min(lowest, KeyOf{}(e));
    last = lowest;
    for (const Item& e : from) {
      if (KeyOf{}(e) == last) {
        equal(e);
      } else {
        put(e, last);  // into a bucket below b
      }
    }
    from.clear();
  }

  /// Lowers the last key from `last` to `new_last`: the items that then belong elsewhere (buckets 1..m, m the highest bit where the two differ) move to bucket m + 1, beside equal_items (the items whose key was `last`).
  /// Why nothing else moves: an item that differed from `last` above bit m differs from
  /// `new_last` there too (they agree above m), so it keeps its bucket; one that differed
  /// first below m, or not at all, first differs from `new_last` at bit m. Bucket m + 1 was
  /// empty: an item first differing from `last` at bit m, where `last` has the 1, would
  /// lie below it.
  void lower(std::uint64_t last, std::uint64_t new_last, const std::vector<Item>& equal_items) {
    const auto m = static_cast<std::size_t>(63 - count_leading_zeros(last ^ new_last));
    std::vector<Item>& up = buckets_[m + 1];
    up.insert(up.end(), equal_items.begin(), equal_items.end());
    for (std::size_t b = 1; b <= m; ++b) {
      up.insert(up.end(), buckets_[b].begin(), buckets_[b].end());
      buckets_[b].clear();
    }
    nonempty_ &= ~((std::uint64_t{1} << m) - 1);  // buckets 1..m are empty now
    if (!up.empty()) nonempty_ |= std::uint64_t{1} << m;
  }

  /// Calls visit(item) for every item held.
  template <typename Visit>
  void for_each(Visit&& visit) const {
    for (const std::vector<Item>& bucket : buckets_) {
      for (const Item& e : bucket) visit(e);
    }
  }

 private:
  std::vector<Item> buckets_[65];
  std::uint64_t nonempty_ = 0;  // bit b - 1 set: bucket b holds items
};

/// Tie keys sorted with the smallest last, so that a pop is a pop_back: the equal-f bucket of RadixHeap.
/// Why sorted and not a heap: in A* every entry pushed at the current f has a larger g
/// than the entry just popped (an edge costs at least its length), hence a smaller tie key
/// than every key held, and it goes at the end, or among the few pushed by the same
/// expansion, so a push moves few keys or none, where a 4-ary heap sifts each one up to
/// its root and back down.
/// A push is linear in the keys smaller than it: quadratic at worst, for pushes in
/// increasing order at one f, which no search here makes.
class TieStack {
 public:
  /// True if no key is held.
  bool empty() const { return keys_.empty(); }
  /// Keys held.
  std::size_t size() const { return keys_.size(); }
  /// Reserves room for n keys.
  void reserve(std::size_t n) { keys_.reserve(n); }
  /// Removes every key, keeping the storage.
  void clear() { keys_.clear(); }
  /// Adds a key in its place, after the larger ones.
  HAPF_ALWAYS_INLINE void push(std::uint64_t tie) {
    std::size_t hole = keys_.size();
    keys_.push_back(tie);
    while (hole > 0 && keys_[hole - 1] < tie) {
      keys_[hole] = keys_[hole - 1];
      --hole;
    }
    keys_[hole] = tie;
  }
  /// Adds a key at the end, out of order: sort() must come before the next push or pop.
  void append(std::uint64_t tie) { keys_.push_back(tie); }
  /// Puts the keys in order again after append().
  void sort() { std::sort(keys_.begin(), keys_.end(), std::greater<std::uint64_t>()); }
  /// Removes and returns the smallest key; there must be one.
  std::uint64_t pop() {
    const std::uint64_t tie = keys_.back();
    keys_.pop_back();
    return tie;
  }

 private:
  std::vector<std::uint64_t> keys_;  // in decreasing order
};

/// A radix heap on the bits of f, for monotone use: no entry pushed has an f below the
/// last popped one by more than a rounding (a consistent heuristic guarantees it).
/// The equal-f bucket is a TieStack of the tie keys alone, so the pop order is
/// FourAryHeap's; the others are RadixBuckets on f.
class RadixHeap {
 public:
  /// True if no entry is held.
  bool empty() const { return size_ == 0; }
  /// Entries held.
  std::size_t size() const { return size_; }
  /// Reserves room for n entries of equal f.
  void reserve(std::size_t n) { equal_.reserve(n); }
  /// Removes every entry, keeping the buckets' storage for the next search.
  void clear() {
    equal_.clear();
    buckets_.clear();
    last_ = 0;
    size_ = 0;
  }

  /// Adds an entry. An f below the last popped one is raised to it.
  HAPF_ALWAYS_INLINE void push(OpenEntry e) {
    // Why raise: in a search with a consistent heuristic f falls below the last popped
    // f only by a rounding of g + step + h, never mathematically; taking it as equal is
    // an error of an ulp, and any input keeps the heap well formed.
    e.f = std::max(e.f, last_);
    ++size_;
    if (e.f == last_) {
      equal_.push(e.tie);
    } else {
      buckets_.put(e, last_);
    }
  }

  /// Removes and returns the first entry; the heap must not be empty.
  OpenEntry pop() {
    if (equal_.empty()) {
      // The entries of the new f arrive in any order: sorted once, not inserted one by one.
      buckets_.refill(last_, [this](const OpenEntry& e) { equal_.append(e.tie); });
      equal_.sort();
    }
    --size_;
    return {equal_.pop(), last_};
  }

 private:
  struct KeyOfF {
    std::uint64_t operator()(const OpenEntry& e) const { return e.f; }
  };
  // Why ties alone: every entry of the equal-f bucket has f = last_, so the tie orders
  // it, in half the bytes and with one 64-bit compare instead of a 128-bit one.
  TieStack equal_;
  RadixBuckets<OpenEntry, KeyOfF> buckets_;
  std::uint64_t last_ = 0;
  std::size_t size_ = 0;
};

/// Dijkstra's open list when every edge costs at least 1: a ring of buckets one unit of f wide, the bucket being popped sorted once; it pops in FourAryHeap's order.
/// Why exact: an entry pushed while the bucket of floor(f) = b is being popped comes from an
/// entry of f >= b over an edge of cost >= 1, so its f is at least b + 1: that bucket is
/// complete when it is sorted, and every later one lies after it. Why a ring: every open
/// entry lies within the largest edge cost of the last popped f, so a ring of more buckets
/// than that cost plus one never holds two values of floor(f) in one bucket. Why faster than
/// RadixHeap there: the f of a Dijkstra's entries are all different, so the radix heap
/// empties a bucket at every pop and moves entries down several times each; here an entry
/// is written once and sorted once among those of its unit.
class UnitBucketRing {
 public:
  /// A ring of `buckets` buckets: a power of two, at least 2 and above the largest edge cost plus one; throws std::invalid_argument otherwise.
  explicit UnitBucketRing(std::size_t buckets) : ring_(checked(buckets)), mask_(buckets - 1) {}
  /// True if no entry is held.
  bool empty() const { return size_ == 0; }
  /// Entries held.
  std::size_t size() const { return size_; }
  /// Reserves room for n entries of one unit of f.
  void reserve(std::size_t n) { current_.reserve(n); }

  /// Adds an entry whose floor(f) lies from the unit after the bucket last taken (0 before the first pop) to buckets - 1 beyond it; throws std::logic_error otherwise.
  HAPF_ALWAYS_INLINE void push(OpenEntry e) {
    double f = 0.0;
    std::memcpy(&f, &e.f, sizeof f);
    // Why checked: an entry outside the ring would pop in the wrong order, silently; the
    // test is three compares a push, never true in a search with edges >= 1. The range
    // test comes first, so that the conversion to an integer is defined.
    if (!(f >= 0.0 && f < 0x1p63) || static_cast<std::uint64_t>(f) - next_ > mask_) {
      throw std::logic_error("UnitBucketRing: f outside the ring");
    }
    ring_[static_cast<std::uint64_t>(f) & mask_].push_back(e);
    ++size_;
  }

  /// Removes and returns the first entry; the ring must not be empty.
  OpenEntry pop() {
    if (pos_ == current_.size()) {
      // The next bucket that holds entries becomes the current one, sorted; its storage
      // and the old current one's trade places, so both keep their capacity.
      current_.clear();
      pos_ = 0;
      while (ring_[next_ & mask_].empty()) ++next_;
      std::swap(current_, ring_[next_ & mask_]);
      ++next_;
      std::sort(current_.begin(), current_.end(), OpenOrder{});
    }
    --size_;
    return current_[pos_++];
  }

 private:
  // `buckets` when it is a power of two >= 2, checked before the ring is allocated.
  static std::size_t checked(std::size_t buckets) {
    if (buckets < 2 || (buckets & (buckets - 1)) != 0) {
      throw std::invalid_argument("UnitBucketRing: buckets must be a power of two >= 2");
    }
    return buckets;
  }

  std::vector<std::vector<OpenEntry>> ring_;
  std::uint64_t mask_;
  std::vector<OpenEntry> current_;  // the bucket being popped, sorted
  std::size_t pos_ = 0;             // its next entry
  std::uint64_t next_ = 0;          // the unit of f of the next bucket to take
  std::size_t size_ = 0;
};

}  // namespace hapf
