#include "hapf/mppi.hpp"

#include "hapf/distance_transform.hpp"
#include "hapf/dwa.hpp"
#include "hapf/parallel.hpp"
#include "local_test_maps.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace hapf {
namespace {

struct Rollout {
  std::vector<Twist2> commands;
  std::vector<RobotState> states;
};

// Five control steps of MPPI from one state toward a goal past a blob, the robot moving
// on each command.
Rollout run_steps(const MppiParams& params, int threads) {
  set_num_threads(threads);
  const OccupancyArray occ = test_maps::random_blobs(60, 60, 25, 7);
  const FieldArray d = distance_transform(occ);
  const LocalCostmap map(d, GridFrame{60, 60, 0.05, 0.0, 0.0}, Footprint::disc(0.105));
  Mppi mppi(params);
  LocalProblem problem;
  problem.state = {{0.3, 0.3, 0.7}, {0.0, 0.0}};
  problem.goal = {2.6, 2.6};
  for (int i = 0; i <= 40; ++i) problem.path.push_back({0.3 + 2.3 * i / 40.0, 0.3 + 2.3 * i / 40.0});
  Rollout out;
  for (int k = 0; k < 5; ++k) {
    const LocalPlan plan = mppi.compute(map, problem);
    out.commands.push_back(plan.command);
    out.states.push_back(problem.state);
    problem.state = step_diff_drive(problem.state, plan.command, problem.dt, problem.limits);
  }
  set_num_threads(0);
  return out;
}

TEST(Mppi, SameSeedSameCommandsOnAnyNumberOfThreads) {
  MppiParams params;
  params.batch_size = 500;
  const Rollout one = run_steps(params, 1), two = run_steps(params, 2), four = run_steps(params, 4);
  for (size_t k = 0; k < one.commands.size(); ++k) {
    EXPECT_EQ(one.commands[k].v, two.commands[k].v);
    EXPECT_EQ(one.commands[k].w, two.commands[k].w);
    EXPECT_EQ(one.commands[k].v, four.commands[k].v);
    EXPECT_EQ(one.commands[k].w, four.commands[k].w);
  }
  params.seed = 1;
  const Rollout other = run_steps(params, 2);
  bool differs = false;
  for (size_t k = 0; k < one.commands.size(); ++k) differs = differs || other.commands[k].w != one.commands[k].w;
  EXPECT_TRUE(differs);
}

TEST(Mppi, CommandsStayInTheDynamicWindowAndHeadForTheGoal) {
  MppiParams params;
  params.batch_size = 1000;
  const Rollout r = run_steps(params, 2);
  const DiffDriveLimits lim;
  for (size_t k = 0; k < r.commands.size(); ++k) {
    const VelocityWindow w = dynamic_window(r.states[k], 0.1, lim);
    EXPECT_GE(r.commands[k].v, w.v_lo - 1e-12);
    EXPECT_LE(r.commands[k].v, w.v_hi + 1e-12);
    EXPECT_GE(r.commands[k].w, w.w_lo - 1e-12);
    EXPECT_LE(r.commands[k].w, w.w_hi + 1e-12);
  }
  // Five steps down a diagonal plan it faces: moving forward by the last step.
  EXPECT_GT(r.commands.back().v, 0.1);
}

TEST(Mppi, BadParametersThrowNamingThem) {
  MppiParams p;
  p.temperature = 0.0;
  try {
    Mppi{p};
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("temperature"), std::string::npos);
  }
  p = MppiParams{};
  p.batch_size = 0;
  EXPECT_THROW(Mppi{p}, std::invalid_argument);
  p = MppiParams{};
  p.path_align_max_path_occupancy_ratio = 1.5;
  EXPECT_THROW(Mppi{p}, std::invalid_argument);
}

}  // namespace
}  // namespace hapf
