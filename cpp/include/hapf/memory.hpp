// Refusing work that cannot fit in memory, before allocating anything.
#pragma once

#include "hapf/grid.hpp"

#include <cstddef>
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

/// Asks the kernel to back the 2 MiB-aligned interior of [data, data + bytes) with huge pages, for blocks over 32 MiB; a hint, effective before first touch.
void advise_huge_pages(void* data, std::size_t bytes);
/// An uninitialised rows x cols field whose pages come huge where the kernel allows (for arrays filled completely).
FieldArray dense_field(Index rows, Index cols);

/// Throws MemoryLimitExceeded naming `what`, the grid and the sizes unless rows * cols * bytes_per_cell fits the limit (without a set limit, a need of at most half of a reading under a second old passes on it).
void require_memory(Index rows, Index cols, double bytes_per_cell, const char* what);

}  // namespace hapf
