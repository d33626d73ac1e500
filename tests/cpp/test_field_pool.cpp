#include "hapf/field_pool.hpp"

#include "hapf/distance_transform.hpp"
#include "hapf/fields.hpp"
#include "hapf/hybrid.hpp"
#include "hapf/paper_maps.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <utility>

namespace hapf {
namespace {

constexpr Index kCols = 1024;  // 8 KiB a row
// Rows for a buffer of `mib` MiB.
constexpr Index rows_for(Index mib) { return mib * 128; }

TEST(FieldPool, AReleasedBufferIsGivenToTheNextCallOfItsSize) {
  clear_field_pool();
  FieldArray a = pooled_field(rows_for(8), kCols);
  const double* data = a.data();
  recycle_field(a);
  EXPECT_EQ(a.size(), 0);  // the caller's array is left empty
  EXPECT_EQ(field_pool_bytes(), std::size_t{8} << 20);
  FieldArray other = pooled_field(rows_for(4), kCols);  // another size: a fresh buffer
  EXPECT_NE(other.data(), data);
  FieldArray again = pooled_field(kCols, rows_for(8));  // the same cells in another shape
  EXPECT_EQ(again.data(), data);
  EXPECT_EQ(again.rows(), kCols);
  EXPECT_EQ(again.cols(), rows_for(8));
  EXPECT_EQ(field_pool_bytes(), 0u);
}

TEST(FieldPool, SmallAndEmptyBuffersAreFreedNotKept) {
  clear_field_pool();
  FieldArray small = pooled_field(10, 10);
  recycle_field(small);
  FieldArray empty;
  recycle_field(empty);
  EXPECT_EQ(small.size(), 0);
  EXPECT_EQ(field_pool_bytes(), 0u);
}

TEST(FieldPool, TheOldestBuffersMakeRoomWithinTheLimit) {
  clear_field_pool();
  // Three buffers of 100 MiB: the limit (256 MiB) keeps the last two.
  FieldArray a = pooled_field(rows_for(100), kCols);
  FieldArray b = pooled_field(rows_for(100), kCols);
  FieldArray c = pooled_field(rows_for(100), kCols);
  const double* pb = b.data();
  const double* pc = c.data();
  recycle_field(a);
  recycle_field(b);
  recycle_field(c);
  EXPECT_EQ(field_pool_bytes(), std::size_t{200} << 20);
  FieldArray x = pooled_field(rows_for(100), kCols);
  FieldArray y = pooled_field(rows_for(100), kCols);
  // The newest first.
  EXPECT_EQ(x.data(), pc);
  EXPECT_EQ(y.data(), pb);
  EXPECT_EQ(field_pool_bytes(), 0u);
  FieldArray huge = pooled_field(rows_for(300), kCols);  // over the limit: never kept
  recycle_field(huge);
  EXPECT_EQ(field_pool_bytes(), 0u);
}

// A plan's result hands its fields back when it dies, and the next plan of that size
// runs on them with the same answer. Its field is built on first access only, and a
// copy shares it.
TEST(FieldPool, HybridResultsRecycleTheirFields) {
  clear_field_pool();
  OccupancyArray occ = OccupancyArray::Zero(600, 900);  // 4.3 MB a field
  add_rectangle(occ, 100, 500, 400, 420);
  const Cell start{300, 100};
  const Cell goal{300, 800};
  const std::size_t bytes = std::size_t{600 * 900 * 8};
  const double* distance = nullptr;
  const double* field = nullptr;
  {
    HybridResult first = plan_hybrid(occ, start, goal);
    ASSERT_EQ(first.status, PlanStatus::REACHED);
    distance = first.distance.data();
    field = first.potential_field().data();
    EXPECT_EQ(first.potential_field().data(), field);  // built once, then kept
    const HybridResult copy = first;                  // shares the field
    EXPECT_EQ(copy.potential_field().data(), field);
  }
  // Both distances (the copy's is its own) and the shared field, handed back by the last owner.
  EXPECT_EQ(field_pool_bytes(), 3 * bytes);
  const HybridResult second = plan_hybrid(occ, start, goal);
  EXPECT_EQ(field_pool_bytes(), 2 * bytes);  // a distance reused; the field not yet built
  EXPECT_TRUE(second.distance.data() == distance || second.distance.data() == field);
  const FieldArray& u = second.potential_field();
  EXPECT_EQ(field_pool_bytes(), bytes);
  EXPECT_TRUE(u.data() == distance || u.data() == field);
  // The lazily built field is potential_field() of the distance, bit for bit.
  const FieldArray want = potential_field(second.distance, goal, FieldParams::paper_table2());
  EXPECT_EQ(std::memcmp(u.data(), want.data(), sizeof(double) * occ.size()), 0);
  const FieldArray d = distance_transform(occ);
  EXPECT_EQ(std::memcmp(second.distance.data(), d.data(), sizeof(double) * occ.size()), 0);
  // A moved-from result has no field, and says so with an empty array.
  HybridResult third = plan_hybrid(occ, start, goal);
  const HybridResult taken = std::move(third);
  EXPECT_EQ(taken.cost, second.cost);
  EXPECT_EQ(third.potential_field().size(), 0);  // NOLINT(bugprone-use-after-move)
}

// The six arrays of a Fields, in declaration order.
std::array<const FieldArray*, 6> arrays(const Fields& f) {
  return {&f.distance, &f.attractive, &f.repulsive, &f.total, &f.gradient_row, &f.gradient_col};
}

// compute_fields' six arrays come from the pool and go back to it when the Fields die;
// the next call of that size takes them, with the same fields bit for bit. A copy has
// arrays of its own, and a moved-from Fields hands nothing back twice.
TEST(FieldPool, FieldsRecycleTheirArrays) {
  clear_field_pool();
  OccupancyArray occ = OccupancyArray::Zero(600, 900);  // 4.3 MB an array
  add_rectangle(occ, 100, 500, 400, 420);
  const Cell goal{300, 800};
  const std::size_t bytes = std::size_t{600 * 900 * 8};
  const auto same = [&](const FieldArray& a, const FieldArray& b) {
    return std::memcmp(a.data(), b.data(), sizeof(double) * occ.size()) == 0;
  };
  Fields first_copy;
  {
    const Fields first = compute_fields(occ, goal, FieldParams::paper_table2());
    first_copy = first;
    EXPECT_EQ(field_pool_bytes(), 0u);
  }
  EXPECT_EQ(field_pool_bytes(), 6 * bytes);  // the copy keeps its own six
  {
    const Fields second = compute_fields(occ, goal, FieldParams::paper_table2());
    EXPECT_EQ(field_pool_bytes(), 0u);  // all six taken again
    for (size_t i = 0; i < 6; ++i) EXPECT_TRUE(same(*arrays(second)[i], *arrays(first_copy)[i]));
    Fields moved = compute_fields(occ, goal, FieldParams::paper_table2());
    const Fields taken = std::move(moved);
    EXPECT_EQ(moved.total.size(), 0);  // NOLINT(bugprone-use-after-move)
  }
  EXPECT_EQ(field_pool_bytes(), 12 * bytes);  // second's and taken's, none twice
  clear_field_pool();
}

// Kept buffers hold whatever their last owner left: compute_fields writes every cell of
// the six it takes. Six buffers of NaN in the pool, then the fields of another map of the
// same shape (another goal, offset, scale and reach), against the same fields computed
// with an empty pool.
TEST(FieldPool, FieldsOnKeptBuffersWriteEveryCell) {
  OccupancyArray occ = OccupancyArray::Zero(500, 700);  // 2.8 MB an array
  add_rectangle(occ, 50, 200, 300, 260);
  add_rectangle(occ, 350, 400, 380, 690);
  FieldParams params = FieldParams::paper_table2();
  params.distance_scale = 3.0;
  params.distance_offset = 0.5;
  params.influence_distance = 7.5;
  const Cell goal{450, 20};
  clear_field_pool();
  const Fields fresh = compute_fields(occ, goal, params);
  for (int i = 0; i < 6; ++i) {
    FieldArray garbage = FieldArray::Constant(500, 700, std::nan(""));
    recycle_field(garbage);
  }
  ASSERT_EQ(field_pool_bytes(), std::size_t{6 * 500 * 700 * 8});
  const Fields kept = compute_fields(occ, goal, params);
  EXPECT_EQ(field_pool_bytes(), 0u);  // all six came from the pool
  for (size_t i = 0; i < 6; ++i) {
    const FieldArray& a = *arrays(kept)[i];
    EXPECT_EQ(std::memcmp(a.data(), arrays(fresh)[i]->data(), sizeof(double) * occ.size()), 0);
    EXPECT_FALSE(a.isNaN().any());
  }
  clear_field_pool();
}

}  // namespace
}  // namespace hapf
