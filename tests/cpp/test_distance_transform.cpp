#include "hapf/distance_transform.hpp"

#include "hapf/parallel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

namespace hapf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The O(N^2) oracle: for every cell, the nearest obstacle centre by exhaustive search.
FieldArray brute_force(const OccupancyArray& occ) {
  FieldArray out = FieldArray::Constant(occ.rows(), occ.cols(), kInf);
  for (Index r = 0; r < occ.rows(); ++r) {
    for (Index c = 0; c < occ.cols(); ++c) {
      double best = kInf;
      for (Index r2 = 0; r2 < occ.rows(); ++r2) {
        for (Index c2 = 0; c2 < occ.cols(); ++c2) {
          if (occ(r2, c2) == 0) continue;
          const double dr = static_cast<double>(r - r2);
          const double dc = static_cast<double>(c - c2);
          best = std::min(best, dr * dr + dc * dc);
        }
      }
      out(r, c) = std::sqrt(best);
    }
  }
  return out;
}

void expect_matches_oracle(const OccupancyArray& occ) {
  const FieldArray got = distance_transform(occ);
  const FieldArray want = brute_force(occ);
  ASSERT_EQ(got.rows(), want.rows());
  ASSERT_EQ(got.cols(), want.cols());
  for (Index r = 0; r < occ.rows(); ++r) {
    for (Index c = 0; c < occ.cols(); ++c) {
      if (std::isinf(want(r, c))) {
        EXPECT_TRUE(std::isinf(got(r, c)) && got(r, c) > 0) << "at " << r << "," << c;
      } else {
        EXPECT_NEAR(got(r, c), want(r, c), 1e-12) << "at " << r << "," << c;
      }
    }
  }
}

TEST(DistanceTransform, RandomGridsMatchBruteForce) {
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> size(1, 24);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const Index rows = size(rng);
    const Index cols = size(rng);
    const double density = unit(rng) * 0.6;
    OccupancyArray occ(rows, cols);
    for (Index i = 0; i < occ.size(); ++i) occ.data()[i] = unit(rng) < density ? 1 : 0;
    SCOPED_TRACE(testing::Message() << "trial " << trial << " shape " << rows << "x" << cols);
    expect_matches_oracle(occ);
  }
}

// The row pass's shortcuts (distance_transform.cpp): runs of obstacles that end the
// envelope, at a row's start, middle and end, and columns without any obstacle between
// them. Walls and blocks make long runs, which random cells rarely do; the values are
// square roots of the same integers, so they must be equal, not near.
TEST(DistanceTransform, WallsBlocksAndFreeColumnsMatchBruteForceExactly) {
  std::mt19937 rng(2026);
  std::uniform_int_distribution<int> size(1, 40);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 150; ++trial) {
    const Index rows = size(rng);
    const Index cols = size(rng);
    OccupancyArray occ = OccupancyArray::Zero(rows, cols);
    const int blocks = static_cast<int>(unit(rng) * 6);
    for (int b = 0; b < blocks; ++b) {
      const auto r0 = static_cast<Index>(unit(rng) * static_cast<double>(rows));
      const auto c0 = static_cast<Index>(unit(rng) * static_cast<double>(cols));
      const Index h = 1 + static_cast<Index>(unit(rng) * 4);
      const Index w = 1 + static_cast<Index>(unit(rng) * static_cast<double>(cols));
      occ.block(r0, c0, std::min(h, rows - r0), std::min(w, cols - c0)).setOnes();
    }
    // Some columns cleared from top to bottom, so that they hold no obstacle at all.
    for (Index c = 0; c < cols; ++c) {
      if (unit(rng) < 0.3) occ.col(c).setZero();
    }
    SCOPED_TRACE(testing::Message() << "trial " << trial << " shape " << rows << "x" << cols);
    const FieldArray got = distance_transform(occ);
    const FieldArray want = brute_force(occ);
    for (Index r = 0; r < rows; ++r) {
      for (Index c = 0; c < cols; ++c) {
        ASSERT_EQ(got(r, c), want(r, c)) << "at " << r << "," << c;
      }
    }
  }
}

// Rows made final one at a time, in any order, by two threads at once, then the rest:
// every row equals the whole transform's, the band seams and an int32 map included.
TEST(DistanceTransform, BandsOnDemandFromTwoThreadsEqualTheWholeTransform) {
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const auto& shape : {std::pair<Index, Index>{333, 257}, {1000, 40}, {16500, 3}}) {
    OccupancyArray occ(shape.first, shape.second);
    for (Index i = 0; i < occ.size(); ++i) occ.data()[i] = unit(rng) < 0.02 ? 1 : 0;
    const FieldArray want = distance_transform(occ);
    FieldArray got = FieldArray::Constant(occ.rows(), occ.cols(), -1.0);
    {
      BandedDistanceTransform bands(occ, got);
      // Another transform on this thread meanwhile leaves the bands' seeds alone.
      OccupancyArray other_map = OccupancyArray::Zero(97, 31);
      other_map(50, 7) = 1;
      EXPECT_EQ(distance_transform(other_map)(50, 9), 2.0);
      std::vector<Index> order(static_cast<size_t>(occ.rows()));
      for (Index r = 0; r < occ.rows(); ++r) order[static_cast<size_t>(r)] = r;
      std::shuffle(order.begin(), order.end(), rng);
      std::thread other([&] { bands.complete_from(occ.rows() - 1, occ.rows() / 2); });
      Index early = -1;  // a row that was not final when ensure_row returned
      for (size_t i = 0; i < order.size() / 3 && early < 0; ++i) {
        const Index r = order[i];
        bands.ensure_row(r);
        // Final as soon as ensure_row returns, whoever computed it.
        if (!(got.row(r) == want.row(r)).all()) early = r;
      }
      bands.complete(0);
      other.join();
      EXPECT_EQ(early, -1) << "row " << early << " read before it was final";
    }
    SCOPED_TRACE(testing::Message() << occ.rows() << " x " << occ.cols());
    for (Index r = 0; r < occ.rows(); ++r) {
      for (Index c = 0; c < occ.cols(); ++c) ASSERT_EQ(got(r, c), want(r, c)) << r << "," << c;
    }
  }
}

// complete_from walks from one row's band toward another's, then beyond each: upward,
// downward, within one band and from rows off the map (clamped to its first and last
// bands), while another thread makes a middle row final; every row ends equal to the
// whole transform's.
TEST(DistanceTransform, BandsFromOneRowTowardAnotherEqualTheWholeTransform) {
  std::mt19937 rng(78);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  OccupancyArray occ(700, 90);
  for (Index i = 0; i < occ.size(); ++i) occ.data()[i] = unit(rng) < 0.03 ? 1 : 0;
  const FieldArray want = distance_transform(occ);
  const std::pair<Index, Index> walks[] = {{650, 40}, {40, 650}, {300, 310}, {-5, 900}, {900, -5}, {0, 0}};
  for (const auto& [from, toward] : walks) {
    SCOPED_TRACE(testing::Message() << "from " << from << " toward " << toward);
    FieldArray got = FieldArray::Constant(occ.rows(), occ.cols(), -1.0);
    {
      BandedDistanceTransform bands(occ, got);
      std::thread other([&] { bands.ensure_row(occ.rows() / 2); });
      bands.complete_from(from, toward);
      other.join();
    }
    ASSERT_TRUE((got == want).all());
  }
}

TEST(DistanceTransform, BandsOnDemandCheckTheOutputShape) {
  const OccupancyArray occ = OccupancyArray::Zero(10, 10);
  FieldArray wrong(10, 9);
  EXPECT_THROW(BandedDistanceTransform(occ, wrong), std::invalid_argument);
  set_num_threads(1);
  EXPECT_FALSE(BandedDistanceTransform::runs_in_parallel(OccupancyArray::Zero(1000, 1000)));
  set_num_threads(0);
  EXPECT_FALSE(BandedDistanceTransform::runs_in_parallel(OccupancyArray::Zero(1000, 1000)));
  EXPECT_TRUE(BandedDistanceTransform::runs_in_parallel(OccupancyArray::Zero(1500, 1500)) ==
              (num_threads(1500 * 1500, 1) > 1));
}

TEST(DistanceTransform, NoObstacleIsInfiniteEverywhere) {
  const FieldArray d = distance_transform(OccupancyArray::Zero(5, 7));
  EXPECT_TRUE((d == kInf).all());
}

TEST(DistanceTransform, AllObstacleIsZeroEverywhere) {
  const FieldArray d = distance_transform(OccupancyArray::Ones(4, 3));
  EXPECT_TRUE((d == 0.0).all());
}

TEST(DistanceTransform, SingleCellGrids) {
  EXPECT_EQ(distance_transform(OccupancyArray::Ones(1, 1))(0, 0), 0.0);
  EXPECT_EQ(distance_transform(OccupancyArray::Zero(1, 1))(0, 0), kInf);
}

TEST(DistanceTransform, OneRowAndOneColumn) {
  OccupancyArray row = OccupancyArray::Zero(1, 6);
  row(0, 2) = 1;
  const FieldArray d = distance_transform(row);
  const double want[] = {2, 1, 0, 1, 2, 3};
  for (Index c = 0; c < 6; ++c) EXPECT_EQ(d(0, c), want[c]);

  OccupancyArray col = OccupancyArray::Zero(5, 1);
  col(4, 0) = 1;
  const FieldArray e = distance_transform(col);
  for (Index r = 0; r < 5; ++r) EXPECT_EQ(e(r, 0), static_cast<double>(4 - r));
}

TEST(DistanceTransform, SingleObstacleGivesExactEuclideanDistances) {
  OccupancyArray occ = OccupancyArray::Zero(7, 9);
  occ(3, 4) = 1;
  const FieldArray d = distance_transform(occ);
  for (Index r = 0; r < 7; ++r) {
    for (Index c = 0; c < 9; ++c) {
      EXPECT_DOUBLE_EQ(d(r, c), std::hypot(static_cast<double>(r - 3), static_cast<double>(c - 4)));
    }
  }
  EXPECT_DOUBLE_EQ(d(0, 0), 5.0);  // The 3-4-5 triangle, exactly.
}

// Below 16384 rows the column distances are int16, from 16384 on int32: both sides of
// the switch, with a distance of 16383 rows (the largest int16 case) and beyond.
TEST(DistanceTransform, TallMapsOnBothSidesOfTheInt16Switch) {
  const auto exact = [](Index dr, Index dc) { return std::sqrt(static_cast<double>(dr * dr + dc * dc)); };
  for (Index rows : {Index{16383}, Index{16384}, Index{20001}}) {
    OccupancyArray occ = OccupancyArray::Zero(rows, 3);
    occ(0, 1) = 1;
    occ(rows / 2, 2) = 1;
    const FieldArray d = distance_transform(occ);
    for (Index r = 0; r < rows; r += 97) {
      for (Index c = 0; c < 3; ++c) {
        const double to_first = exact(r, c - 1);
        const double to_second = exact(r - rows / 2, c - 2);
        ASSERT_EQ(d(r, c), std::min(to_first, to_second)) << rows << " (" << r << ", " << c << ")";
      }
    }
    EXPECT_EQ(d(rows - 1, 1), exact(rows - 1 - rows / 2, 1));
  }
  OccupancyArray lone = OccupancyArray::Zero(16383, 1);
  lone(0, 0) = 1;
  EXPECT_EQ(distance_transform(lone)(16382, 0), 16382.0);
}

// Bands have at most 254 rows, so that step 1a's byte offsets hold a band's first and
// last obstacle rows: maps of 3 columns with bands of 254 rows by the eighth-of-the-map
// rule (2032 rows) and by the cap (2040 and 5000 rows), obstacles on the bands' first and
// last rows and scattered, against the nearest obstacle by exhaustive search.
TEST(DistanceTransform, TallNarrowMapsAtTheLongestBand) {
  std::mt19937 rng(254);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (Index rows : {Index{2032}, Index{2040}, Index{5000}}) {
    const Index band = 254;
    OccupancyArray occ = OccupancyArray::Zero(rows, 3);
    std::vector<Cell> obstacles;
    const auto put = [&](Index r, Index c) {
      if (occ(r, c) != 0) return;
      occ(r, c) = 1;
      obstacles.push_back({r, c});
    };
    for (Index b = 0; b * band < rows; b += 3) {
      put(b * band, 0);                             // a band's first row
      put(std::min(rows, b * band + band) - 1, 1);  // its last row
    }
    for (Index r = 0; r < rows; ++r) {
      for (Index c = 0; c < 3; ++c) {
        if (unit(rng) < 0.004) put(r, c);
      }
    }
    const FieldArray d = distance_transform(occ);
    for (Index r = 0; r < rows; ++r) {
      for (Index c = 0; c < 3; ++c) {
        double best = kInf;
        for (const Cell& o : obstacles) {
          const auto dr = static_cast<double>(r - o.row);
          const auto dc = static_cast<double>(c - o.col);
          best = std::min(best, dr * dr + dc * dc);
        }
        ASSERT_EQ(d(r, c), std::sqrt(best)) << rows << " (" << r << ", " << c << ")";
      }
    }
  }
}

TEST(DistanceTransform, ObstaclesOnEachBorder) {
  for (int side = 0; side < 4; ++side) {
    OccupancyArray occ = OccupancyArray::Zero(6, 8);
    if (side == 0) occ.row(0).setConstant(1);
    if (side == 1) occ.row(5).setConstant(1);
    if (side == 2) occ.col(0).setConstant(1);
    if (side == 3) occ.col(7).setConstant(1);
    SCOPED_TRACE(side);
    expect_matches_oracle(occ);
    const FieldArray d = distance_transform(occ);
    // A full border line makes the distance the plain offset from it.
    if (side == 0) EXPECT_EQ(d(5, 3), 5.0);
    if (side == 1) EXPECT_EQ(d(0, 3), 5.0);
    if (side == 2) EXPECT_EQ(d(2, 7), 7.0);
    if (side == 3) EXPECT_EQ(d(2, 0), 7.0);
  }
  OccupancyArray corner = OccupancyArray::Zero(5, 5);
  corner(4, 4) = 1;
  expect_matches_oracle(corner);
}

TEST(DistanceTransform, IntoBufferAndShapeChecks) {
  OccupancyArray occ = OccupancyArray::Zero(3, 3);
  occ(1, 1) = 1;
  FieldArray out(3, 3);
  distance_transform_into(occ, out);
  EXPECT_DOUBLE_EQ(out(0, 0), std::sqrt(2.0));
  FieldArray wrong(3, 4);
  EXPECT_THROW(distance_transform_into(occ, wrong), std::invalid_argument);
  EXPECT_THROW(distance_transform(OccupancyArray(0, 4)), std::invalid_argument);
}

// The column pass runs in bands of at most an eighth of the rows: what crosses a band's
// edge is the distance to the nearest obstacle above and below it, carried over bands
// without obstacles. One column with an obstacle at the top only, one at the bottom
// only, one without, and one with both; then some rows alone across band edges.
TEST(DistanceTransform, ColumnDistancesCrossBandsWithoutObstacles) {
  const Index rows = 100;
  OccupancyArray occ = OccupancyArray::Zero(rows, 4);
  occ(0, 0) = 1;
  occ(rows - 1, 1) = 1;
  occ(3, 3) = 1;
  occ(rows - 4, 3) = 1;
  const FieldArray d = distance_transform(occ);
  const auto exact = [](Index dr, Index dc) { return std::sqrt(static_cast<double>(dr * dr + dc * dc)); };
  for (Index r = 0; r < rows; ++r) {
    for (Index c = 0; c < 4; ++c) {
      const double want = std::min({exact(r, c), exact(rows - 1 - r, c - 1), exact(r - 3, c - 3),
                                    exact(rows - 4 - r, c - 3)});
      ASSERT_EQ(d(r, c), want) << "(" << r << ", " << c << ")";
    }
  }
  FieldArray some(64, 4);
  distance_transform_rows_into(occ, 13, 77, some);
  EXPECT_TRUE((some == d.middleRows(13, 64)).all());
}

TEST(DistanceTransform, SomeRowsOnlyEqualThoseOfTheWholeTransform) {
  OccupancyArray occ = OccupancyArray::Zero(9, 7);
  occ(0, 3) = 1;
  occ(8, 0) = 1;
  const FieldArray all = distance_transform(occ);
  FieldArray rows(4, 7);
  distance_transform_rows_into(occ, 3, 7, rows);
  EXPECT_TRUE((rows == all.middleRows(3, 4)).all());
  EXPECT_THROW(distance_transform_rows_into(occ, 3, 10, rows), std::out_of_range);
  EXPECT_THROW(distance_transform_rows_into(occ, 2, 7, rows), std::invalid_argument);
}

}  // namespace
}  // namespace hapf
