#include "hapf/memory.hpp"

#include "hapf/distance_transform.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace hapf
