// Refusing work that cannot fit in memory, before allocating anything.
#pragma once

#include "hapf/grid.hpp"

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>

namespace hapf {

/// Thrown when a call would need more memory than the limit; Python sees MemoryError.
class MemoryLimitExceeded : public std::length_error {
 public:
  using std::length_error::length_error;
};

/// Sets the bytes one call may allocate; 0 (the default) means the memory available now (MemAvailable).
void set_memory_limit(std::size_t bytes);
/// The bytes one call may allocate at the moment.
std::size_t memory_limit();

/// Asks the kernel to back the 2 MiB-aligned interior of [data, data + bytes) with huge pages, for blocks over 2 MiB; a hint, effective before first touch.
void advise_huge_pages(void* data, std::size_t bytes);
/// An uninitialised rows x cols field whose pages come huge where the kernel allows (for arrays filled completely).
FieldArray dense_field(Index rows, Index cols);

/// Frees a block from zeroed_block: a mapping of `mapped` bytes, or from calloc when mapped is 0.
struct BlockDeleter {
  std::size_t mapped = 0;  ///< Bytes of the block's own mapping; 0 for a calloc block.
  /// Returns the block to the system.
  void operator()(void* block) const;
};
/// An array of T from zeroed_block.
template <typename T>
using Block = std::unique_ptr<T[], BlockDeleter>;
/// A zero-filled block of `bytes` whose pages are committed on first touch; with `huge` and from 2 MiB, a mapping of its own, its pages huge where the kernel allows.
void* zeroed_block(std::size_t bytes, bool huge, BlockDeleter& deleter);
/// n zero bits as T (an integer or floating type), from zeroed_block.
template <typename T>
Block<T> zeroed_array(std::size_t n, bool huge) {
  BlockDeleter deleter;
  void* block = zeroed_block(n * sizeof(T), huge, deleter);
  return Block<T>(static_cast<T*>(block), deleter);
}

/// Throws MemoryLimitExceeded naming `what`, the grid and the sizes unless rows * cols * bytes_per_cell fits the limit (without a set limit, a need of at most half of a reading under a second old passes on it).
void require_memory(Index rows, Index cols, double bytes_per_cell, const char* what);

}  // namespace hapf
