#include "hapf/memory.hpp"

#include "hapf/distance_transform.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

namespace hapf {
namespace {

TEST(Memory, RefusedBeforeAllocatingWithTheSizes) {
  set_memory_limit(1000);
  try {
    distance_transform(OccupancyArray::Zero(100, 100));
    FAIL() << "no exception";
  } catch (const MemoryLimitExceeded& e) {
    EXPECT_NE(std::string(e.what()).find("100 x 100 grid"), std::string::npos) << e.what();
  }
  set_memory_limit(0);
  EXPECT_GT(memory_limit(), 1000u);
  EXPECT_NO_THROW(distance_transform(OccupancyArray::Zero(100, 100)));
}

// Without a set limit, small needs pass on a recent reading of the available memory; a
// need beyond it is still refused (the reading is taken again), with the sizes.
TEST(Memory, ARecentReadingPassesOnlySmallNeeds) {
  set_memory_limit(0);
  const std::size_t available = memory_limit();
  EXPECT_NO_THROW(require_memory(10, 10, 8.0, "small"));  // takes or reuses a reading
  EXPECT_NO_THROW(require_memory(10, 10, 8.0, "small"));
  const double per_cell = 2.0 * static_cast<double>(available) / 100.0;  // twice what is free
  try {
    require_memory(10, 10, per_cell, "large");
    FAIL() << "no exception";
  } catch (const MemoryLimitExceeded& e) {
    EXPECT_NE(std::string(e.what()).find("large needs"), std::string::npos) << e.what();
  }
  // Just over half of the reading: the file is read again, and it fits.
  EXPECT_NO_THROW(require_memory(10, 10, 0.51 * static_cast<double>(available) / 100.0, "half"));
}

#if defined(__linux__)
// The VmFlags of the mapping that holds `address`, from /proc/self/smaps ("" if none).
std::string vm_flags_at(const void* address) {
  const auto target = reinterpret_cast<std::uintptr_t>(address);
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    std::uintptr_t lo = 0;
    std::uintptr_t hi = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> lo >> dash >> hi && dash == '-') {
      inside = lo <= target && target < hi;
    } else if (inside && line.rfind("VmFlags:", 0) == 0) {
      return line;
    }
  }
  return "";
}

// True when the kernel offers transparent huge pages (in any mode).
bool has_transparent_huge_pages() {
  std::ifstream thp("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string modes;
  std::getline(thp, modes);
  return !modes.empty();
}

TEST(Memory, DenseFieldsAreAdvisedForHugePages) {
  if (!has_transparent_huge_pages()) GTEST_SKIP() << "no transparent huge pages on this kernel";
  FieldArray field = dense_field(2048, 4096);  // 64 MiB: whole 2 MiB blocks inside
  ASSERT_EQ(field.rows(), 2048);
  ASSERT_EQ(field.cols(), 4096);
  // The middle of the buffer lies in the advised, 2 MiB-aligned interior: "hg" is the
  // madvise(MADV_HUGEPAGE) flag, set whether or not the kernel has huge pages free.
  const std::string flags = vm_flags_at(field.data() + field.size() / 2);
  EXPECT_NE(flags.find(" hg"), std::string::npos) << flags;
  // So is a field below glibc's largest mmap threshold (32 MiB), which may come from its
  // heap: 8 MiB, with at least three whole 2 MiB blocks inside.
  FieldArray middle = dense_field(1024, 1024);
  const std::string middle_flags = vm_flags_at(middle.data() + middle.size() / 2);
  EXPECT_NE(middle_flags.find(" hg"), std::string::npos) << middle_flags;
  // A small or unaligned range is left alone and does not fail.
  double few[3] = {0, 0, 0};
  advise_huge_pages(few, sizeof few);
  advise_huge_pages(nullptr, 0);
}

TEST(Memory, ZeroedBlocksOfTheirOwnAreAlignedAdvisedAndZero) {
  if (!has_transparent_huge_pages()) GTEST_SKIP() << "no transparent huge pages on this kernel";
  constexpr std::size_t kHuge = std::size_t{1} << 21;
  // 3 MiB + 8 bytes: a mapping of its own, rounded up to two huge pages.
  const std::size_t n = (3 * kHuge / 2) / sizeof(std::uint32_t) + 2;
  Block<std::uint32_t> block = zeroed_array<std::uint32_t>(n, true);
  ASSERT_NE(block.get(), nullptr);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(block.get()) % kHuge, 0u);
  EXPECT_EQ(block.get_deleter().mapped, 2 * kHuge);
  EXPECT_NE(vm_flags_at(block.get() + n / 2).find(" hg"), std::string::npos);
  std::uint64_t sum = 0;
  for (std::size_t i = 0; i < n; ++i) sum += block[i];
  EXPECT_EQ(sum, 0u);
  block[n - 1] = 7;  // the last element is writable
  EXPECT_EQ(block[n - 1], 7u);
}
#endif

TEST(Memory, ZeroedBlocksFromCallocWhenSmallOrNotHuge) {
  for (const bool huge : {false, true}) {
    for (const std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{1000}}) {
      Block<double> block = zeroed_array<double>(n, huge);
      ASSERT_NE(block.get(), nullptr);
      EXPECT_EQ(block.get_deleter().mapped, 0u);  // from calloc
      for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(block[i], 0.0);
    }
  }
  // Large but not asked to be huge: calloc too, zero all the same.
  const std::size_t n = (std::size_t{4} << 20) / sizeof(double);
  Block<double> block = zeroed_array<double>(n, false);
  EXPECT_EQ(block.get_deleter().mapped, 0u);
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) sum += block[i];
  EXPECT_EQ(sum, 0.0);
}

}  // namespace
}  // namespace hapf
