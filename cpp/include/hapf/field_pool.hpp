// Large field buffers kept for reuse after their owner is done with them.
//
// Why: glibc serves every block above its mmap threshold (at most 32 MiB) with a fresh
// mapping, and the kernel zeroes and maps a fresh mapping a page at a time on first
// touch. For the 3200 x 4800 map of the benchmarks a field is 123 MB, and zeroing its
// pages took a fifth of plan_hybrid's CPU time (perf, clear_page_erms). A buffer handed
// back here is given out again, already mapped, to the next call of the same size.
#pragma once

#include "hapf/grid.hpp"

#include <cstddef>

namespace hapf {

/// The bytes of released buffers the pool keeps at most (256 MiB: two fields of the benchmarks' largest map).
constexpr std::size_t kFieldPoolBytes = std::size_t{256} << 20;
/// Buffers below this size (1 MiB) are not kept: glibc's heap recycles them without page faults.
constexpr std::size_t kFieldPoolMinBytes = std::size_t{1} << 20;

/// A rows x cols field with undefined contents: a kept buffer of that size if there is one, else dense_field(rows, cols).
FieldArray pooled_field(Index rows, Index cols);
/// Hands `field`'s buffer to the pool (the oldest kept ones make room) and leaves `field` empty; small buffers are freed.
void recycle_field(FieldArray& field);
/// The bytes the pool holds now.
std::size_t field_pool_bytes();
/// Frees every kept buffer.
void clear_field_pool();

}  // namespace hapf
