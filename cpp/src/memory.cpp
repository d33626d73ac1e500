#include "hapf/memory.hpp"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <new>
#include <sstream>
#include <string>
#include <unistd.h>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace hapf {
namespace {

std::atomic<std::size_t> g_limit{0};

// The size of a transparent huge page on x86-64 and arm64 (4 KiB base pages).
constexpr std::uintptr_t kHugePage = std::uintptr_t{1} << 21;

// x rounded down (or up) to a multiple of kHugePage.
constexpr std::uintptr_t huge_page_floor(std::uintptr_t x) { return x & ~(kHugePage - 1); }
constexpr std::uintptr_t huge_page_ceil(std::uintptr_t x) { return huge_page_floor(x + kHugePage - 1); }

// The last reading of available_bytes() and its time in steady-clock ticks (0: none).
std::atomic<std::size_t> g_reading{0};
std::atomic<std::int64_t> g_reading_ticks{0};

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

// Why huge pages: a fresh block costs a page fault per 4 KiB on first touch, and a field
// of a 3200 x 4800 map is 123 MB, 30 000 faults, which otherwise dominate a plan's time
// in the kernel. With transparent huge pages in "madvise" mode (Debian's and Ubuntu's
// default) only this hint gets 2 MiB pages. The cost: the kernel may first compact
// memory to find them, which can slow a fresh process's first plan.
// Why from 2 MiB: smaller blocks come from glibc's heap, warm once recycled, and advising
// them slowed repeated plans. The field pool (field_pool.hpp) recycles released fields
// itself; what still meets fresh memory is a result kept while the next call runs and a
// process's first calls, which the hint serves with far fewer faults (and fewer TLB
// misses for the searches that read the field). And only arrays that are filled
// completely: for a sparse one a huge page would commit memory never used (the A* state
// takes zeroed_block instead, astar.cpp says when).
void advise_huge_pages(void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  // A smaller block seldom holds a whole aligned huge page.
  if (bytes <= kHugePage) return;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = huge_page_ceil(begin);
  const std::uintptr_t last = huge_page_floor(begin + bytes);
  // A hint only: without THP (or on an old kernel) madvise fails and nothing changes.
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

// Why a mapping of its own: a block from glibc's heap has no 2 MiB-aligned interior to
// advise, or shares its pages with other blocks, and a fresh mapping is zero already, so
// a sparse array (the A* state) still commits only the pages it touches. Why from 2 MiB:
// a smaller block would be one huge page or none, and a mapping costs two system calls.
void* zeroed_block(std::size_t bytes, bool huge, BlockDeleter& deleter) {
  deleter.mapped = 0;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (huge && bytes >= kHugePage) {
    const std::size_t length = huge_page_ceil(bytes);
    // One huge page more than needed, to cut an aligned run out of it: the head before
    // the aligned start and the tail after its end (kHugePage bytes between them) go back.
    void* raw = mmap(nullptr, length + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) throw std::bad_alloc();
    const auto begin = reinterpret_cast<std::uintptr_t>(raw);
    const std::uintptr_t aligned = huge_page_ceil(begin);
    const std::uintptr_t head = aligned - begin;
    if (head > 0) munmap(raw, head);
    if (head < kHugePage) munmap(reinterpret_cast<void*>(aligned + length), kHugePage - head);
    // A hint only: without THP the pages stay small and nothing else changes.
    madvise(reinterpret_cast<void*>(aligned), length, MADV_HUGEPAGE);
    deleter.mapped = length;
    return reinterpret_cast<void*>(aligned);
  }
#else
  (void)huge;
#endif
  void* block = std::calloc(bytes > 0 ? bytes : 1, 1);
  if (!block) throw std::bad_alloc();
  return block;
}

void BlockDeleter::operator()(void* block) const {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (mapped > 0) {
    munmap(block, mapped);
    return;
  }
#endif
  std::free(block);
}

FieldArray dense_field(Index rows, Index cols) {
  FieldArray field(rows, cols);
  advise_huge_pages(field.data(), static_cast<std::size_t>(field.size()) * sizeof(double));
  return field;
}

void set_memory_limit(std::size_t bytes) { g_limit = bytes; }

std::size_t memory_limit() {
  const std::size_t set = g_limit.load();
  return set ? set : available_bytes();
}

void require_memory(Index rows, Index cols, double bytes_per_cell, const char* what) {
  // In doubles: rows * cols * bytes cannot overflow there.
  const double need = static_cast<double>(rows) * static_cast<double>(cols) * bytes_per_cell;
  const std::size_t set = g_limit.load();
  // Why a recent reading: reading /proc/meminfo costs about 14 us here, and a plan_astar
  // query on map 1 (about 0.65 ms) checked twice. A need of at most half of what was
  // available less than a second ago passes on that reading; a larger one, or an older
  // reading, reads the file again. A check is a snapshot either way: memory can go
  // between it and the allocation.
  if (!set) {
    const std::int64_t now = std::chrono::steady_clock::now().time_since_epoch().count();
    const std::int64_t second =
        std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::seconds(1)).count();
    const std::int64_t at = g_reading_ticks.load(std::memory_order_relaxed);
    if (at != 0 && now - at < second &&
        need <= 0.5 * static_cast<double>(g_reading.load(std::memory_order_relaxed))) {
      return;
    }
  }
  double limit = 0.0;
  if (set) {
    limit = static_cast<double>(set);
  } else {
    const std::size_t available = available_bytes();
    g_reading.store(available, std::memory_order_relaxed);
    g_reading_ticks.store(std::chrono::steady_clock::now().time_since_epoch().count(),
                          std::memory_order_relaxed);
    limit = static_cast<double>(available);
  }
  if (need > limit) {
    std::ostringstream msg;
    msg << what << " needs " << megabytes(need) << " for a " << rows << " x " << cols
        << " grid, more than the memory limit of " << megabytes(limit)
        << " (hapf.set_memory_limit changes it)";
    throw MemoryLimitExceeded(msg.str());
  }
}

}  // namespace hapf
