#include "hapf/memory.hpp"

#include <atomic>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace hapf {
namespace {

std::atomic<std::size_t> g_limit{0};

// MemAvailable (the kernel's estimate, page cache included) or, without /proc, the free
// physical pages. Why not total memory: a limit beyond what is free would let a call
// push the machine into swap or the OOM killer instead of raising an error.
std::size_t available_bytes() {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  std::size_t value = 0;
  std::string unit;
  while (meminfo >> key >> value >> unit) {
    if (key == "MemAvailable:") return value * 1024;
  }
  const long pages = sysconf(_SC_AVPHYS_PAGES);
  const long page = sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? static_cast<std::size_t>(pages) * static_cast<std::size_t>(page)
                               : static_cast<std::size_t>(-1);
}

std::string megabytes(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f MB", bytes / 1e6);
  return text;
}

}  // namespace

void set_memory_limit(std::size_t bytes) { g_limit = bytes; }

std::size_t memory_limit() {
  const std::size_t set = g_limit.load();
  return set ? set : available_bytes();
}

void require_memory(Index rows, Index cols, double bytes_per_cell, const char* what) {
  // In doubles: rows * cols * bytes cannot overflow there.
  const double need = static_cast<double>(rows) * static_cast<double>(cols) * bytes_per_cell;
  const double limit = static_cast<double>(memory_limit());
  if (need > limit) {
    std::ostringstream msg;
    msg << what << " needs " << megabytes(need) << " for a " << rows << " x " << cols
        << " grid, more than the memory limit of " << megabytes(limit)
        << " (hapf.set_memory_limit changes it)";
    throw MemoryLimitExceeded(msg.str());
  }
}

}  // namespace hapf
