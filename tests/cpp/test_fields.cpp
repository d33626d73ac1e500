#include "hapf/fields.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace hapf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(FieldParams, PaperPresets) {
  const FieldParams t1 = FieldParams::paper_table1();
  EXPECT_EQ(t1.influence_distance, 2.0);
  EXPECT_EQ(t1.repulsive_gain, 450.0);
  EXPECT_EQ(t1.attractive_gain, 0.0025);
  EXPECT_EQ(t1.distance_scale, 100.0);
  EXPECT_EQ(t1.distance_offset, 1.0);
  const FieldParams t2 = FieldParams::paper_table2();
  EXPECT_EQ(t2.influence_distance, 20.0);
  EXPECT_EQ(t2.repulsive_gain, 1000.0);
  EXPECT_EQ(t2.attractive_gain, 0.0025);
  EXPECT_EQ(t2.distance_scale, 1.0);
  EXPECT_EQ(t2.distance_offset, 0.0);
  EXPECT_NO_THROW(t1.validate());
  EXPECT_NO_THROW(t2.validate());
}

void expect_invalid(FieldParams p, const std::string& name) {
  try {
    p.validate();
    FAIL() << "no exception for " << name;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

TEST(FieldParams, InvalidValuesThrowNamingTheParameter) {
  const double nan = std::nan("");
  FieldParams p;
  p.attractive_gain = -1;
  expect_invalid(p, "attractive_gain");
  p = {};
  p.attractive_gain = nan;
  expect_invalid(p, "attractive_gain");
  p = {};
  p.repulsive_gain = -0.5;
  expect_invalid(p, "repulsive_gain");
  p = {};
  p.repulsive_gain = nan;
  expect_invalid(p, "repulsive_gain");
  p = {};
  p.influence_distance = 0;
  expect_invalid(p, "influence_distance");
  p = {};
  p.influence_distance = nan;
  expect_invalid(p, "influence_distance");
  p = {};
  p.distance_scale = 0;
  expect_invalid(p, "distance_scale");
  p = {};
  p.distance_scale = -2;
  expect_invalid(p, "distance_scale");
  p = {};
  p.distance_offset = -1;
  expect_invalid(p, "distance_offset");
  p = {};
  p.influence_distance = kInf;  // No cut-off at all is allowed.
  EXPECT_NO_THROW(p.validate());
}

TEST(Fields, HandComputedCells) {
  // 3 x 5, one obstacle at (1, 0); goal (1, 4).
  OccupancyArray occ = OccupancyArray::Zero(3, 5);
  occ(1, 0) = 1;
  FieldParams p;
  p.attractive_gain = 2.0;
  p.repulsive_gain = 8.0;
  p.influence_distance = 2.0;
  p.distance_scale = 1.0;
  p.distance_offset = 0.0;
  const Fields f = compute_fields(occ, {1, 4}, p);

  // (0, 0): d = 1, rho = 1 <= 2: U_rep = 1/2 * 8 * (1 - 1/2)^2 = 1; U_att = 1/2 * 2 * (1 + 16) = 17.
  EXPECT_DOUBLE_EQ(f.distance(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(f.repulsive(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(f.attractive(0, 0), 17.0);
  EXPECT_DOUBLE_EQ(f.total(0, 0), 18.0);
  // (0, 1): d = sqrt(2), rho <= 2: U_rep = 4 * (1/sqrt(2) - 1/2)^2.
  EXPECT_DOUBLE_EQ(f.repulsive(0, 1), 4.0 * std::pow(1.0 / std::sqrt(2.0) - 0.5, 2));
  // (1, 2): d = 2 = rho0, still inside: U_rep = 0 exactly (1/2 - 1/2).
  EXPECT_DOUBLE_EQ(f.repulsive(1, 2), 0.0);
  // (1, 3): d = 3 > rho0: U_rep = 0.
  EXPECT_DOUBLE_EQ(f.repulsive(1, 3), 0.0);
  // The goal: U_att = 0.
  EXPECT_DOUBLE_EQ(f.attractive(1, 4), 0.0);
  // The obstacle with offset 0: rho = 0, U_rep and U are +inf.
  EXPECT_EQ(f.repulsive(1, 0), kInf);
  EXPECT_EQ(f.total(1, 0), kInf);
  // Gradient along columns at (1, 4), one-sided: U(1,4) - U(1,3) = 0 - 1/2*2*1 = -1.
  EXPECT_DOUBLE_EQ(f.gradient_col(1, 4), -1.0);
  // Central difference at (0, 3): (U(0,4) - U(0,2)) / 2 = ((1 + 0) - (1 + 4)) / 2 = -2.
  EXPECT_DOUBLE_EQ(f.gradient_col(0, 3), -2.0);
  // Along rows at (0, 4), one-sided: U(1,4) - U(0,4) = 0 - 1 = -1.
  EXPECT_DOUBLE_EQ(f.gradient_row(0, 4), -1.0);
  EXPECT_EQ(f.goal, (Cell{1, 4}));
}

TEST(Fields, ClassicDistanceMappingKeepsObstaclesFinite) {
  OccupancyArray occ = OccupancyArray::Zero(4, 4);
  occ(0, 0) = 1;
  const Fields f = compute_fields(occ, {3, 3}, FieldParams::paper_table1());
  // rho = 0 / 100 + 1 = 1: U_rep = 1/2 * 450 * (1 - 1/2)^2 = 56.25.
  EXPECT_DOUBLE_EQ(f.repulsive(0, 0), 56.25);
  // (3, 3): d = sqrt(18), rho = 1 + sqrt(18)/100.
  const double rho = 1.0 + std::sqrt(18.0) / 100.0;
  EXPECT_DOUBLE_EQ(f.repulsive(3, 3), 225.0 * std::pow(1.0 / rho - 0.5, 2));
  EXPECT_TRUE(f.total.allFinite());
}

TEST(Fields, NoObstacleMeansNoRepulsion) {
  const Fields f = compute_fields(OccupancyArray::Zero(3, 3), {0, 0}, FieldParams{});
  EXPECT_TRUE((f.distance == kInf).all());
  EXPECT_TRUE((f.repulsive == 0.0).all());
  EXPECT_TRUE((f.total == f.attractive).all());
}

TEST(Fields, NoRepulsiveGainIsNoRepulsionEvenWhenOneOverRhoOverflows) {
  // Regression (fuzzer): offset 2.2e-308 made 1 / rho overflow on obstacles, and 0 * inf NaN.
  OccupancyArray occ = OccupancyArray::Zero(4, 4);
  occ(1, 1) = 1;
  FieldParams p;
  p.repulsive_gain = 0.0;
  p.attractive_gain = 0.0;
  p.distance_offset = 2.2250738585072014e-308;
  const Fields f = compute_fields(occ, {0, 3}, p);
  EXPECT_FALSE(f.total.isNaN().any());
  EXPECT_EQ(f.repulsive(1, 1), 0.0);
  EXPECT_EQ(repulsive_potential(0.0, p), 0.0);
  p.repulsive_gain = 1.0;  // with a gain, the overflow is an infinite barrier
  EXPECT_EQ(repulsive_potential(0.0, p), std::numeric_limits<double>::infinity());
  // Regression (fuzzer): rho = rho0 = 2.2e-311 made both reciprocals inf, and inf - inf NaN.
  p.influence_distance = 2.225073858507e-311;
  p.distance_offset = 2.225073858507e-311;
  p.repulsive_gain = 1000.0;
  EXPECT_EQ(repulsive_potential(0.0, p), 0.0);  // rho = rho0: exactly 0
  EXPECT_FALSE(compute_fields(occ, {0, 3}, p).total.isNaN().any());
}

// The vectorised rows and the scalar formula round alike: each cell equals
// repulsive_potential() bit for bit, at any distance scale and offset.
TEST(Fields, EveryDistanceScaleMatchesTheScalarFormulaExactly) {
  FieldArray d(4, 64);
  for (Index i = 0; i < d.size(); ++i) d.data()[i] = std::sqrt(static_cast<double>(i % 97)) * 1.37;
  d(0, 0) = kInf;
  for (double scale : {1.0, 2.0, 8.0, 0.5, 0x1p-1000, 0x1p-1060, 3.0, 0.1, 1e-300}) {
    FieldParams p;
    p.distance_scale = scale;
    p.influence_distance = 20.0;
    for (double offset : {0.0, 0.25}) {
      p.distance_offset = offset;
      const FieldArray u = potential_field(d, {2, 7}, p, /*attractive=*/false);
      for (Index i = 0; i < d.size(); ++i) {
        const double expected = repulsive_potential(d.data()[i], p);
        ASSERT_TRUE(u.data()[i] == expected || (std::isnan(u.data()[i]) && std::isnan(expected)))
            << "scale " << scale << " offset " << offset << " cell " << i << ": " << u.data()[i]
            << " vs " << expected;
      }
    }
  }
}

// The blocks beyond the reach are skipped only where every cell is beyond it: a row of
// distances that crosses rho0 in the middle of a block, with NaN and negative values.
TEST(Fields, BlocksBeyondTheReachKeepEveryCellsValue) {
  FieldArray d(3, 100);
  for (Index c = 0; c < 100; ++c) {
    d(0, c) = static_cast<double>(c) * 0.5;       // crosses 20 at column 40
    d(1, c) = 19.0 + static_cast<double>(c % 7);  // straddles 20 in every block
    d(2, c) = c % 33 == 0 ? std::nan("") : (c == 64 ? -1.0 : 100.0);
  }
  const FieldParams p = FieldParams::paper_table2();
  const FieldArray u = potential_field(d, {1, 50}, p, /*attractive=*/false);
  // The row form's cases cell by cell (a NaN distance is no obstacle within reach: 0).
  const auto expected = [&p](double distance) {
    const double rho = p.rho(distance);
    const double rho0 = p.influence_distance;
    if (rho == 0.0) return kInf;
    if (!(rho < rho0)) return 0.0;
    const double excess = (rho0 - rho) / (rho * rho0);
    return (0.5 * p.repulsive_gain * excess) * excess;
  };
  for (Index i = 0; i < d.size(); ++i) {
    EXPECT_EQ(u.data()[i], expected(d.data()[i])) << "cell " << i;
  }
  EXPECT_EQ(u(2, 0), 0.0);
  EXPECT_GT(u(2, 64), 0.0);
  EXPECT_GT(u(0, 39), 0.0);
  EXPECT_EQ(u(0, 40), 0.0);
}

// CellPotential, which the hybrid's search evaluates where it reads U, equals the field
// cell for cell: every distance scale (powers of two multiply, others divide), offsets,
// an unbounded reach, no repulsion, both potentials, and infinite, zero, negative and
// NaN distances.
TEST(Fields, CellPotentialEqualsTheFieldBitForBit) {
  FieldArray d(5, 70);
  for (Index i = 0; i < d.size(); ++i) d.data()[i] = std::sqrt(static_cast<double>(i % 97)) * 1.37;
  d(0, 0) = kInf;
  d(1, 5) = std::nan("");
  d(2, 9) = -3.0;
  d(3, 3) = 0.0;
  for (double scale : {1.0, 2.0, 8.0, 0.5, 0x1p-1000, 0x1p-1060, 0x1p1023, 3.0, 0.1, 100.0}) {
    for (double offset : {0.0, 0.25, 1.0}) {
      for (double rho0 : {20.0, 2.0, kInf}) {
        for (double eta : {1000.0, 0.0}) {
          FieldParams p;
          p.distance_scale = scale;
          p.distance_offset = offset;
          p.influence_distance = rho0;
          p.repulsive_gain = eta;
          p.attractive_gain = 0.0025;
          for (bool attractive : {true, false}) {
            const FieldArray u = potential_field(d, {2, 7}, p, attractive);
            const CellPotential at({2, 7}, p, attractive);
            for (Index r = 0; r < d.rows(); ++r) {
              for (Index c = 0; c < d.cols(); ++c) {
                const double want = u(r, c);
                const double got = at(d(r, c), r, c);
                ASSERT_TRUE(got == want || (std::isnan(got) && std::isnan(want)))
                    << "scale " << scale << " offset " << offset << " rho0 " << rho0 << " eta "
                    << eta << " attractive " << attractive << " cell (" << r << ", " << c
                    << "): " << got << " vs " << want;
              }
            }
          }
        }
      }
    }
  }
  FieldParams bad;
  bad.distance_scale = -1.0;
  EXPECT_THROW(CellPotential({0, 0}, bad), std::invalid_argument);
}

TEST(Fields, SingleRowGridHasZeroRowGradient) {
  const Fields f = compute_fields(OccupancyArray::Zero(1, 4), {0, 0}, FieldParams{});
  EXPECT_TRUE((f.gradient_row == 0.0).all());
  EXPECT_DOUBLE_EQ(f.gradient_col(0, 0), f.total(0, 1) - f.total(0, 0));
}

TEST(Fields, BadGoalAndParametersThrow) {
  const OccupancyArray occ = OccupancyArray::Zero(3, 3);
  EXPECT_THROW(compute_fields(occ, {3, 0}, FieldParams{}), std::out_of_range);
  EXPECT_THROW(compute_fields(occ, {0, -1}, FieldParams{}), std::out_of_range);
  FieldParams bad;
  bad.distance_scale = 0;
  EXPECT_THROW(compute_fields(occ, {0, 0}, bad), std::invalid_argument);
  EXPECT_THROW(compute_fields(OccupancyArray(0, 0), {0, 0}, FieldParams{}), std::invalid_argument);
}

TEST(Gradient, MatchesNumpyConvention) {
  FieldArray f(3, 3);
  f << 1, 2, 4,
       2, 4, 8,
       4, 8, 16;
  FieldArray gr(3, 3), gc(3, 3);
  gradient(f, gr, gc);
  // Rows: one-sided at 0 and 2, central at 1.
  EXPECT_DOUBLE_EQ(gr(0, 2), 4.0);
  EXPECT_DOUBLE_EQ(gr(1, 2), 6.0);
  EXPECT_DOUBLE_EQ(gr(2, 2), 8.0);
  EXPECT_DOUBLE_EQ(gc(2, 0), 4.0);
  EXPECT_DOUBLE_EQ(gc(2, 1), 6.0);
  EXPECT_DOUBLE_EQ(gc(2, 2), 8.0);
  FieldArray wrong(2, 3);
  EXPECT_THROW(gradient(f, wrong, gc), std::invalid_argument);
}

}  // namespace
}  // namespace hapf
