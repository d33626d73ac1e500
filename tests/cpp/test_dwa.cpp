#include "hapf/dwa.hpp"

#include "hapf/distance_transform.hpp"
#include "hapf/parallel.hpp"
#include "local_test_maps.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace hapf {
namespace {

std::vector<Vec2> straight(Vec2 a, Vec2 b, int n) {
  std::vector<Vec2> path;
  for (int i = 0; i <= n; ++i) path.push_back({a.x + (b.x - a.x) * i / n, a.y + (b.y - a.y) * i / n});
  return path;
}

DiffDriveLimits burger() { return DiffDriveLimits{}; }

void expect_in_window(const RobotState& s, const Twist2& c, double dt, const DiffDriveLimits& lim) {
  const VelocityWindow w = dynamic_window(s, dt, lim);
  EXPECT_GE(c.v, w.v_lo - 1e-12);
  EXPECT_LE(c.v, w.v_hi + 1e-12);
  EXPECT_GE(c.w, w.w_lo - 1e-12);
  EXPECT_LE(c.w, w.w_hi + 1e-12);
  const Twist2 clipped = clip_to_window(s, c, dt, lim);
  EXPECT_NEAR(clipped.v, c.v, 1e-12);
  EXPECT_NEAR(clipped.w, c.w, 1e-12);
}

TEST(Dwa, DrivesStraightDownAStraightPlanOnAnEmptyMap) {
  const FieldArray d = distance_transform(test_maps::empty(40, 40));
  const GridFrame frame{40, 40, 0.05, 0.0, 0.0};
  const LocalCostmap map(d, frame, Footprint::disc(0.105));
  DwaParams params;
  params.vtheta_samples = 21;  // an odd count samples w = 0 exactly
  Dwa dwa(params);
  LocalProblem problem;
  problem.state = {{0.3, 1.0, 0.0}, {0.0, 0.0}};
  problem.path = straight({0.3, 1.0}, {1.8, 1.0}, 30);
  problem.goal = {1.8, 1.0};
  const LocalPlan plan = dwa.compute(map, problem);
  ASSERT_EQ(plan.status, PlanStatus::REACHED);
  // The fastest speed the window reaches from rest in 0.1 s at 2.5 m/s^2, and no turn.
  EXPECT_DOUBLE_EQ(plan.command.v, 0.22);
  EXPECT_DOUBLE_EQ(plan.command.w, 0.0);
  EXPECT_EQ(plan.candidates, 20u * 21u);
  EXPECT_EQ(plan.trajectory.size(), 18u);  // the start and 17 poses of 0.1 s
}

TEST(Dwa, NeverChoosesACollidingRolloutWhenAFreeOneExists) {
  // Random maps and states; at rest in a free pose the stand-still rollout (an odd
  // sample count puts (0, 0) in the symmetric window) is free, so a free one exists. Whatever the state, the chosen rollout is free at every
  // pose, and the command lies in the dynamic window.
  const Footprint fp = Footprint::polygon({{-0.21, -0.165}, {-0.21, 0.165}, {0.21, 0.165}, {0.21, -0.165}});
  DiffDriveLimits jackal;
  jackal.max_speed = 2.0;
  jackal.min_speed = -2.0;
  jackal.max_angular_speed = 4.0;
  jackal.max_accel = jackal.max_decel = 20.0;
  jackal.max_angular_accel = 25.0;
  int free_starts = 0, chose = 0;
  for (unsigned seed = 0; seed < 30; ++seed) {
    const OccupancyArray occ = test_maps::random_blobs(60, 60, 25, seed);
    const FieldArray d = distance_transform(occ);
    const GridFrame frame{60, 60, 0.05, 0.0, 0.0};
    const LocalCostmap map(d, frame, fp);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> xy(0.5, 2.5), yaw(-3.1, 3.1), v(-1.0, 1.5), w(-2.0, 2.0);
    DwaParams params;
    params.vx_samples = params.vtheta_samples = 21;
    Dwa dwa(params);
    for (int k = 0; k < 10; ++k) {
      LocalProblem problem;
      const bool rest = k % 2 == 0;
      problem.state = {{xy(rng), xy(rng), yaw(rng)}, {rest ? 0.0 : v(rng), rest ? 0.0 : w(rng)}};
      problem.goal = {xy(rng), xy(rng)};
      problem.path = straight({problem.state.pose.x, problem.state.pose.y}, problem.goal, 40);
      problem.limits = jackal;
      const LocalPlan plan = dwa.compute(map, problem);
      expect_in_window(problem.state, plan.command, problem.dt, jackal);
      const bool start_free = !map.in_collision(problem.state.pose);
      if (rest && start_free) {
        ++free_starts;
        EXPECT_EQ(plan.status, PlanStatus::REACHED);
      }
      if (plan.status == PlanStatus::REACHED && start_free) {
        ++chose;
        for (const Pose2& q : plan.trajectory) EXPECT_FALSE(map.in_collision(q));
      }
    }
  }
  EXPECT_GT(free_starts, 30);
  EXPECT_GT(chose, 60);
}

TEST(Dwa, BrakesWhenEveryRolloutCollides) {
  // The robot at 1 m/s faces a wall 0.2 m ahead: the window (0.75 m/s at least, at
  // 2.5 m/s^2 within 0.1 s) holds no speed that stops or turns before it.
  OccupancyArray occ = test_maps::empty(20, 20);
  for (Index i = 0; i < 20; ++i) occ(i, 14) = 1;
  const FieldArray d = distance_transform(occ);
  const GridFrame frame{20, 20, 0.05, 0.0, 0.0};
  const LocalCostmap map(d, frame, Footprint::disc(0.105));
  LocalProblem problem;
  problem.state = {{0.45, 0.5, 0.0}, {1.0, 0.0}};
  problem.limits.max_speed = 1.0;
  problem.path = straight({0.45, 0.5}, {0.9, 0.5}, 10);
  problem.goal = {0.9, 0.5};
  Dwa dwa;
  const LocalPlan plan = dwa.compute(map, problem);
  EXPECT_EQ(plan.status, PlanStatus::COLLISION);
  EXPECT_EQ(plan.candidates, 0u);
  EXPECT_DOUBLE_EQ(plan.command.v, 0.75);  // the hardest braking the window allows
}

TEST(Dwa, BadParametersAndProblemsThrowNamingThem) {
  DwaParams p;
  p.vx_samples = 0;
  try {
    Dwa{p};
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("vx_samples"), std::string::npos);
  }
  p = DwaParams{};
  p.sim_time = -1.0;
  EXPECT_THROW(Dwa{p}, std::invalid_argument);
  const FieldArray d = distance_transform(test_maps::empty(10, 10));
  const LocalCostmap map(d, GridFrame{10, 10, 0.1, 0, 0}, Footprint::disc(0.1));
  Dwa dwa;
  LocalProblem bad;
  bad.dt = 0.0;
  EXPECT_THROW(dwa.compute(map, bad), std::invalid_argument);
  bad.dt = 0.1;
  bad.path = {{0.5, std::nan("")}};
  EXPECT_THROW(dwa.compute(map, bad), std::invalid_argument);
  bad.path.clear();
  EXPECT_EQ(dwa.compute(map, bad).status, PlanStatus::NO_PATH);
}

}  // namespace
}  // namespace hapf

namespace hapf {
namespace {

TEST(Dwa, SameChoiceOnAnyNumberOfThreads) {
  const OccupancyArray occ = test_maps::random_blobs(60, 60, 25, 3);
  const FieldArray d = distance_transform(occ);
  const LocalCostmap map(d, GridFrame{60, 60, 0.05, 0.0, 0.0}, Footprint::disc(0.105));
  LocalProblem problem;
  problem.state = {{0.4, 0.4, 0.7}, {0.1, 0.2}};
  problem.goal = {2.6, 2.6};
  for (int i = 0; i <= 40; ++i) problem.path.push_back({0.4 + 2.2 * i / 40.0, 0.4 + 2.2 * i / 40.0});
  std::vector<LocalPlan> plans;
  for (int threads : {1, 2, 3}) {
    set_num_threads(threads);
    Dwa dwa;
    plans.push_back(dwa.compute(map, problem));
  }
  set_num_threads(0);
  for (const LocalPlan& p : plans) {
    EXPECT_EQ(p.command.v, plans[0].command.v);
    EXPECT_EQ(p.command.w, plans[0].command.w);
    EXPECT_EQ(p.score, plans[0].score);
    EXPECT_EQ(p.candidates, plans[0].candidates);
  }
}

}  // namespace
}  // namespace hapf
