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

#include <algorithm>
#include <cstdint>
#include <cstring>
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

/// Writes `e` into `slot` one word at a time.
// Why not a copy of the struct: the entry is built in two registers, and copying it
// through a const reference spilled it to the stack and reloaded it as one 16-byte word,
// a load that the two 8-byte stores before it cannot forward. perf annotate put a quarter
// of an A* search's samples (map 1 at x4) just after those reloads; written word by word,
// BM_AStarOneShot/4 went from 12.1-12.5 ms to 11.5-12.1 ms (binaries alternating).
inline void store(OpenEntry& slot, const OpenEntry& e) {
  slot.tie = e.tie;
  slot.f = e.f;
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

/// A 4-ary min-heap of Items under `before`, for any order of pushes.
/// Why 4-ary: half the levels of a binary heap, and the four children of a node lie side
/// by side (64 bytes of OpenEntry, 32 of tie keys), so a sift-down reads one or two cache lines a level.
template <typename Item>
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

  /// Adds an item.
  void push(Item e) {
    std::size_t hole = items_.size();
    items_.emplace_back();
    while (hole > 0) {
      const std::size_t parent = (hole - 1) / 4;
      if (!before(e, items_[parent])) break;
      items_[hole] = items_[parent];
      hole = parent;
    }
    store(items_[hole], e);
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
      for (std::size_t c = first + 1; c < end; ++c) best = before(items_[c], items_[best]) ? c : best;
      if (!before(items_[best], last)) break;
      items_[hole] = items_[best];
      hole = best;
    }
    items_[hole] = last;
    return top;
  }

 private:
  static bool before(std::uint64_t a, std::uint64_t b) { return a < b; }
  static bool before(const OpenEntry& a, const OpenEntry& b) { return hapf::before(a, b); }
  static void store(std::uint64_t& slot, std::uint64_t e) { slot = e; }
  static void store(OpenEntry& slot, const OpenEntry& e) { hapf::store(slot, e); }

  std::vector<Item> items_;
};

/// The open list of a search in any order of f (weighted A*): a 4-ary heap of entries.
using FourAryHeap = QuaternaryHeap<OpenEntry>;

/// A radix heap on the bits of f, for monotone use: no entry pushed has an f below the
/// last popped one by more than a rounding (a consistent heuristic guarantees it).
/// Bucket b > 0 holds the entries whose f first differs from the last popped f at bit
/// b - 1, so a push is an append; a pop that finds the equal-f bucket empty moves the
/// lowest non-empty bucket's entries down, each entry at most 64 times over its life
/// and in practice a few. The equal-f bucket is a 4-ary heap of the tie keys alone, so
/// the pop order is FourAryHeap's.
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
    for (std::vector<OpenEntry>& bucket : buckets_) bucket.clear();
    nonempty_ = 0;
    last_ = 0;
    size_ = 0;
  }

  /// Adds an entry. An f below the last popped one is raised to it.
  void push(OpenEntry e) {
    // Why raise: in a search with a consistent heuristic f falls below the last popped
    // f only by a rounding of g + step + h, never mathematically; taking it as equal is
    // an error of an ulp, and any input keeps the heap well formed.
    e.f = std::max(e.f, last_);
    ++size_;
    if (e.f == last_) {
      equal_.push(e.tie);
    } else {
      put(e);
    }
  }

  /// Removes and returns the first entry; the heap must not be empty.
  OpenEntry pop() {
    if (equal_.empty()) {
      // The lowest non-empty bucket, from the bit mask of non-empty ones.
      const std::size_t b = static_cast<std::size_t>(count_trailing_zeros(nonempty_)) + 1;
      nonempty_ &= nonempty_ - 1;
      std::vector<OpenEntry>& from = buckets_[b];
      std::uint64_t lowest = from.front().f;
      for (const OpenEntry& e : from) lowest = std::min(lowest, e.f);
      last_ = lowest;
      for (const OpenEntry& e : from) {
        if (e.f == last_) {
          equal_.push(e.tie);
        } else {
          put(e);  // into a bucket below b
        }
      }
      from.clear();
    }
    --size_;
    return {equal_.pop(), last_};
  }

 private:
  void put(OpenEntry e) {
    const auto b = static_cast<std::size_t>(64 - count_leading_zeros(e.f ^ last_));
    store(buckets_[b].emplace_back(), e);
    nonempty_ |= std::uint64_t{1} << (b - 1);
  }
  static int count_leading_zeros(std::uint64_t x) {  // x != 0
#if defined(__GNUC__) || defined(__clang__)
    return __builtin_clzll(x);
#else
    int n = 0;
    for (std::uint64_t bit = std::uint64_t{1} << 63; !(x & bit); bit >>= 1) ++n;
    return n;
#endif
  }
  static int count_trailing_zeros(std::uint64_t x) {  // x != 0
#if defined(__GNUC__) || defined(__clang__)
    return __builtin_ctzll(x);
#else
    int n = 0;
    for (std::uint64_t bit = 1; !(x & bit); bit <<= 1) ++n;
    return n;
#endif
  }

  // Why ties alone: every entry of the equal-f bucket has f = last_, so the tie orders
  // it, in half the bytes and with one 64-bit compare instead of a 128-bit one.
  QuaternaryHeap<std::uint64_t> equal_;
  std::vector<OpenEntry> buckets_[65];
  std::uint64_t nonempty_ = 0;  // bit b - 1 set: bucket b holds entries
  std::uint64_t last_ = 0;
  std::size_t size_ = 0;
};

}  // namespace hapf
