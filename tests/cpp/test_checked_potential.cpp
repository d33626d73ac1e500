#include "hapf/checked_potential.hpp"

#include "hapf/astar.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

namespace hapf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(CheckedPotential, FreeCellsMustBeFiniteAndNonNegative) {
  OccupancyArray occ(2, 3);
  occ << 0, 1, 0, 0, 0, 0;
  FieldArray u = FieldArray::Zero(2, 3);
  u(0, 1) = kInf;  // an obstacle may hold anything
  const OccupancyMap o(occ.data(), 2, 3);
  EXPECT_NO_THROW(CheckedPotential::check(o, FieldMap(u.data(), 2, 3)));
  for (double bad : {-1.0, kInf, std::numeric_limits<double>::quiet_NaN()}) {
    u(1, 2) = bad;
    try {
      CheckedPotential::check(o, FieldMap(u.data(), 2, 3));
      FAIL() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("at (1, 2)"), std::string::npos) << e.what();
    }
  }
  FieldArray wrong = FieldArray::Zero(3, 2);
  EXPECT_THROW(CheckedPotential::check(o, FieldMap(wrong.data(), 3, 2)), std::invalid_argument);
}

TEST(CheckedPotential, ABuiltFieldIsTrustedOnlyWhenItsBoundIsFinite) {
  OccupancyArray occ = OccupancyArray::Zero(2, 2);
  FieldArray u = FieldArray::Zero(2, 2);
  u(1, 1) = -5.0;  // not a field the builder could make: shows which path was taken
  const OccupancyMap o(occ.data(), 2, 2);
  const FieldMap view(u.data(), 2, 2);
  EXPECT_NO_THROW(CheckedPotential::built_field(o, view, FieldParams::paper_table2()));
  FieldParams absurd = FieldParams::paper_table2();
  absurd.attractive_gain = 1e308;  // the bound overflows: the field is checked
  EXPECT_THROW(CheckedPotential::built_field(o, view, absurd), std::invalid_argument);
}

TEST(CheckedPotential, BoundsThePotentialOnFreeCells) {
  OccupancyArray occ(2, 3);
  occ << 0, 1, 0, 0, 0, 1;
  FieldArray u(2, 3);
  u << 0.5, 1e9, 2.0, 3.5, 0.0, kInf;  // the obstacles' values do not count
  const OccupancyMap o(occ.data(), 2, 3);
  EXPECT_EQ(CheckedPotential::check(o, FieldMap(u.data(), 2, 3)).free_bound(), 3.5);
  const OccupancyArray walls = OccupancyArray::Ones(2, 3);
  EXPECT_EQ(CheckedPotential::check(OccupancyMap(walls.data(), 2, 3), FieldMap(u.data(), 2, 3))
                .free_bound(),
            0.0);  // no free cell
  // A built field's bound is the builder's: U_rep at distance 1 plus U_att at the far corner.
  const OccupancyArray open = OccupancyArray::Zero(2, 3);
  const FieldArray zero = FieldArray::Zero(2, 3);
  const FieldParams p = FieldParams::paper_table2();
  EXPECT_EQ(CheckedPotential::built_field(OccupancyMap(open.data(), 2, 3), FieldMap(zero.data(), 2, 3), p)
                .free_bound(),
            repulsive_potential(1.0, p) + 0.5 * p.attractive_gain * (2.0 * 2.0 + 3.0 * 3.0));
}

TEST(CheckedPotential, CarriesTheOccupancyItWasCheckedOn) {
  OccupancyArray occ(1, 3);
  occ << 0, 1, 0;
  const FieldArray u = FieldArray::Zero(1, 3);
  const CheckedPotential checked =
      CheckedPotential::check(OccupancyMap(occ.data(), 1, 3), FieldMap(u.data(), 1, 3));
  EXPECT_EQ(checked.occupancy().data(), occ.data());
  AStarPlanner planner(checked);  // plans on that occupancy: the wall at (0, 1) blocks
  EXPECT_EQ(planner.plan({0, 0}, {0, 2}).status, PlanStatus::NO_PATH);
  const OccupancyArray none(0, 0);
  EXPECT_THROW(CheckedPotential::check(OccupancyMap(none.data(), 0, 0), FieldMap(u.data(), 0, 0)),
               std::invalid_argument);
}

}  // namespace
}  // namespace hapf
