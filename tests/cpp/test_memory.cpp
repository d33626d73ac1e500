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

TEST(Memory, DenseFieldsAreAdvisedForHugePages) {
  std::ifstream thp("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string modes;
  std::getline(thp, modes);
  if (modes.empty()) GTEST_SKIP() << "no transparent huge pages on this kernel";
  FieldArray field = dense_field(2048, 4096);  // 64 MiB: whole 2 MiB blocks inside
  ASSERT_EQ(field.rows(), 2048);
  ASSERT_EQ(field.cols(), 4096);
  // The middle of the buffer lies in the advised, 2 MiB-aligned interior: "hg" is the
  // madvise(MADV_HUGEPAGE) flag, set whether or not the kernel has huge pages free.
  const std::string flags = vm_flags_at(field.data() + field.size() / 2);
  EXPECT_NE(flags.find(" hg"), std::string::npos) << flags;
  // A small or unaligned range is left alone and does not fail.
  double few[3] = {0, 0, 0};
  advise_huge_pages(few, sizeof few);
  advise_huge_pages(nullptr, 0);
}
#endif

}  // namespace
}  // namespace hapf
