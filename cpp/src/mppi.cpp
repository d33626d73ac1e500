#include "hapf/mppi.hpp"

#include "hapf/nav2_costs.hpp"
#include "hapf/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hapf {
namespace {

// SplitMix64 (Steele, Lea and Flood, "Fast Splittable Pseudorandom Number Generators",
// OOPSLA 2014): a stream per sample, seeded by a hash of (seed, call, sample).
std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::uint64_t hash_pair(std::uint64_t a, std::uint64_t b) {
  std::uint64_t s = a ^ (b * 0xD6E8FEB86659FD93ULL);
  return splitmix64(s);
}

// Two independent standard normals by Marsaglia's polar method. Why not Box-Muller: it
// needs a sine and a cosine per pair, and the noise is a third of the step's work.
struct Normals {
  std::uint64_t state;
  double uniform() { return static_cast<double>(splitmix64(state) >> 11) * 0x1.0p-53 * 2.0 - 1.0; }
  void pair(double& a, double& b) {
    double u, v, s;
    do {
      u = uniform();
      v = uniform();
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double f = std::sqrt(-2.0 * std::log(s) / s);
    a = u * f;
    b = v * f;
  }
};

double squared(double x) { return x * x; }

// The plan as the critics see it: the pruned points, which are blocked, and the goal.
struct PlanView {
  std::vector<Vec2> points;
  std::vector<char> blocked;
  Vec2 goal;
  double goal_yaw = 0.0;
  double robot_to_goal = 0.0;
};

std::size_t nearest_index(const std::vector<Vec2>& pts, std::size_t end, double x, double y) {
  std::size_t best_i = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < end; ++i) {
    const double d = squared(pts[i].x - x) + squared(pts[i].y - y);
    if (d < best) {
      best = d;
      best_i = i;
    }
  }
  return best_i;
}

}  // namespace

Mppi::Mppi(const MppiParams& params) : params_(params) {
  params_.validate();
  reset();
}

void Mppi::reset() {
  sequence_.assign(static_cast<size_t>(params_.time_steps), Twist2{});
  calls_ = 0;
}

LocalPlan Mppi::compute(const LocalCostmap& costmap, const LocalProblem& problem) {
  validate_problem(problem);
  const MppiParams& p = params_;
  const RobotState& s = problem.state;
  const DiffDriveLimits& lim = problem.limits;
  const auto T = static_cast<std::size_t>(p.time_steps);
  const auto B = static_cast<std::size_t>(p.batch_size);
  const double dt = p.model_dt;
  LocalPlan plan;
  if (problem.path.empty()) {
    plan.status = PlanStatus::NO_PATH;
    plan.command = braking_command(problem);
    return plan;
  }

  // The plan the critics see.
  PlanView view;
  const PathWindow win = path_window(problem.path, {s.pose.x, s.pose.y}, p.prune_distance);
  view.points.assign(problem.path.begin() + static_cast<std::ptrdiff_t>(win.first),
                     problem.path.begin() + static_cast<std::ptrdiff_t>(win.last));
  const std::size_t n = view.points.size();
  view.blocked.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = view.points[i], b = view.points[std::min(i + 1, n - 1)];
    const double yaw = (i + 1 < n) ? std::atan2(b.y - a.y, b.x - a.x) : s.pose.yaw;
    view.blocked[i] = costmap.in_collision({a.x, a.y, yaw});
  }
  view.goal = problem.goal;
  const std::vector<Vec2>& full = problem.path;
  view.goal_yaw = full.size() >= 2 ? std::atan2(full.back().y - full[full.size() - 2].y,
                                                full.back().x - full[full.size() - 2].x)
                                   : s.pose.yaw;
  view.robot_to_goal = std::hypot(s.pose.x - view.goal.x, s.pose.y - view.goal.y);

  // 1. The warm start: the last solution moved on by the control period (dt / model_dt
  // steps, at least one), its last control repeated. Why not always one step: Nav2 runs
  // at model_dt = 1 / controller_frequency; at a longer period the solution's first
  // controls are already in the past.
  if (calls_ > 0) {
    const auto shift = std::min<std::size_t>(
        T, std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(problem.dt / dt))));
    const Twist2 last = sequence_.back();
    std::rotate(sequence_.begin(), sequence_.begin() + static_cast<std::ptrdiff_t>(shift), sequence_.end());
    std::fill(sequence_.end() - static_cast<std::ptrdiff_t>(shift), sequence_.end(), last);
  }

  std::vector<double> cv(B * T), cw(B * T), px(B * T), py(B * T), pyaw(B * T), costs(B);
  std::vector<std::size_t> reached(B);
  const double inv_var_v = p.vx_std > 0.0 ? 1.0 / squared(p.vx_std) : 0.0;
  const double inv_var_w = p.wz_std > 0.0 ? 1.0 / squared(p.wz_std) : 0.0;
  bool all_collide = false;

  for (std::int64_t iteration = 0; iteration < p.iteration_count; ++iteration) {
    const std::uint64_t call = calls_++;
    // 2-3. Samples and rollouts, and each rollout's nearest plan point at its end.
    parallel_for(static_cast<Index>(B), 64, [&](Index begin, Index end) {
      for (auto b = static_cast<std::size_t>(begin); b < static_cast<std::size_t>(end); ++b) {
        Normals rng{hash_pair(hash_pair(static_cast<std::uint64_t>(p.seed), call), b)};
        Pose2 pose = s.pose;
        Twist2 last = s.velocity;
        double control_cost = 0.0;
        for (std::size_t t = 0; t < T; ++t) {
          double nv, nw;
          rng.pair(nv, nw);
          const Twist2 u = sequence_[t];
          // The speed is not clamped to the limits here (ConstraintCritic prices leaving
          // them, and the updated sequence is clamped): as Nav2. Why: clamped samples
          // average toward the middle of the speed range, and the robot would never
          // reach its top speed.
          double v = u.v + p.vx_std * nv;
          double w = std::clamp(u.w + p.wz_std * nw, -lim.max_angular_speed, lim.max_angular_speed);
          // The motion model: what the accelerations reach from the step before.
          v = reachable_speed(last.v, v, dt, lim.max_accel, lim.max_decel);
          w = last.w + std::clamp(w - last.w, -lim.max_angular_accel * dt, lim.max_angular_accel * dt);
          last = {v, w};
          const std::size_t k = b * T + t;
          cv[k] = v;
          cw[k] = w;
          // The path-integral control cost, on the noise as bounded by the constraints.
          control_cost += p.gamma * (inv_var_v * u.v * (v - u.v) + inv_var_w * u.w * (w - u.w));
          pose = integrate_arc(pose, last, dt);
          px[k] = pose.x;
          py[k] = pose.y;
          pyaw[k] = pose.yaw;
        }
        // ConstraintCritic: the speed outside the limits, times model_dt.
        double outside = 0.0;
        for (std::size_t t = 0; t < T; ++t) {
          const double v = cv[b * T + t];
          outside += (std::max(v - lim.max_speed, 0.0) + std::max(lim.min_speed - v, 0.0)) * dt;
        }
        costs[b] = control_cost + p.constraint_weight * outside;
        reached[b] = nearest_index(view.points, n, pose.x, pose.y);
      }
    });
    const std::size_t furthest = *std::max_element(reached.begin(), reached.end());
    std::size_t blocked_to_furthest = 0;
    for (std::size_t i = 0; i <= furthest; ++i) blocked_to_furthest += view.blocked[i] ? 1 : 0;
    const bool align_on =
        view.robot_to_goal >= p.path_align_threshold_to_consider &&
        furthest >= static_cast<std::size_t>(p.path_align_offset_from_furthest) &&
        static_cast<double>(blocked_to_furthest) / static_cast<double>(furthest + 1) <=
            p.path_align_max_path_occupancy_ratio;
    auto aimed = [&](std::int64_t offset) {
      std::size_t i = std::min(furthest + static_cast<std::size_t>(offset), n - 1);
      while (i + 1 < n && view.blocked[i]) ++i;
      return view.points[i];
    };
    const Vec2 follow_point = aimed(p.path_follow_offset_from_furthest);
    const Vec2 angle_point = aimed(p.path_angle_offset_from_furthest);
    const bool angle_on =
        view.robot_to_goal >= p.path_angle_threshold_to_consider &&
        std::abs(wrap_angle(std::atan2(angle_point.y - s.pose.y, angle_point.x - s.pose.x) - s.pose.yaw)) >
            p.path_angle_max_angle_to_furthest;
    const bool near_goal = view.robot_to_goal < p.cost_near_goal_distance;
    const auto cost_step = static_cast<std::size_t>(p.cost_trajectory_point_step);
    const auto align_step = static_cast<std::size_t>(p.path_align_trajectory_point_step);
    const double cost_points =
        std::max(1.0, std::floor(static_cast<double>(T) / static_cast<double>(cost_step)));

    // 4. The critics.
    parallel_for(static_cast<Index>(B), 64, [&](Index begin, Index end) {
      for (auto b = static_cast<std::size_t>(begin); b < static_cast<std::size_t>(end); ++b) {
        const std::size_t o = b * T;
        double total = costs[b];
        // CostCritic.
        bool collide = false;
        double repulsive = 0.0;
        for (std::size_t t = 0; t < T && !collide; t += cost_step) {
          const Pose2 q{px[o + t], py[o + t], pyaw[o + t]};
          if (costmap.in_collision(q)) {
            collide = true;
          } else {
            const double c = costmap.cost(q);
            if (c >= static_cast<double>(kInscribedCost)) repulsive += p.cost_critical_cost;
            else if (!near_goal) repulsive += c;
          }
        }
        total += p.cost_weight / 254.0 * (collide ? p.cost_collision_cost : repulsive) / cost_points;
        // GoalCritic and GoalAngleCritic.
        if (view.robot_to_goal < p.goal_threshold_to_consider) {
          double sum = 0.0;
          for (std::size_t t = 0; t < T; ++t) sum += std::hypot(px[o + t] - view.goal.x, py[o + t] - view.goal.y);
          total += p.goal_weight * sum / static_cast<double>(T);
        }
        if (view.robot_to_goal < p.goal_angle_threshold_to_consider) {
          double sum = 0.0;
          for (std::size_t t = 0; t < T; ++t) sum += std::abs(wrap_angle(pyaw[o + t] - view.goal_yaw));
          total += p.goal_angle_weight * sum / static_cast<double>(T);
        }
        // PathAlignCritic: the mean distance to the plan up to the furthest point reached.
        if (align_on) {
          double sum = 0.0;
          std::size_t count = 0;
          for (std::size_t t = align_step - 1; t < T; t += align_step) {
            double best = std::numeric_limits<double>::infinity();
            for (std::size_t i = 0; i <= furthest; ++i) {
              best = std::min(best, squared(view.points[i].x - px[o + t]) + squared(view.points[i].y - py[o + t]));
            }
            sum += std::sqrt(best);
            ++count;
          }
          if (count) total += p.path_align_weight * sum / static_cast<double>(count);
        }
        // PathFollowCritic.
        if (view.robot_to_goal >= p.path_follow_threshold_to_consider) {
          total += p.path_follow_weight *
                   std::hypot(px[o + T - 1] - follow_point.x, py[o + T - 1] - follow_point.y);
        }
        // PathAngleCritic.
        if (angle_on) {
          double sum = 0.0;
          for (std::size_t t = 0; t < T; ++t) {
            sum += std::abs(wrap_angle(
                std::atan2(angle_point.y - py[o + t], angle_point.x - px[o + t]) - pyaw[o + t]));
          }
          total += p.path_angle_weight * sum / static_cast<double>(T);
        }
        // PreferForwardCritic.
        if (view.robot_to_goal >= p.prefer_forward_threshold_to_consider) {
          double back = 0.0;
          for (std::size_t t = 0; t < T; ++t) back += std::max(-cv[o + t], 0.0) * dt;
          total += p.prefer_forward_weight * back;
        }
        costs[b] = total;
      }
    });

    // 5. The softmax update, reduced in order.
    const double least = *std::min_element(costs.begin(), costs.end());
    all_collide = least >= p.cost_weight / 254.0 * p.cost_collision_cost / cost_points &&
                  p.cost_weight > 0.0 && p.cost_collision_cost > 0.0;
    std::vector<double> weight(B);
    double sum = 0.0;
    for (std::size_t b = 0; b < B; ++b) sum += weight[b] = std::exp(-(costs[b] - least) / p.temperature);
    for (std::size_t t = 0; t < T; ++t) {
      double v = 0.0, w = 0.0;
      for (std::size_t b = 0; b < B; ++b) {
        v += weight[b] * cv[b * T + t];
        w += weight[b] * cw[b * T + t];
      }
      // The sequence within the limits (Nav2's applyControlSequenceConstraints).
      sequence_[t] = {std::clamp(v / sum, lim.min_speed, lim.max_speed),
                      std::clamp(w / sum, -lim.max_angular_speed, lim.max_angular_speed)};
    }
    plan.score = least;
  }
  plan.candidates = B;

  // The optimal sequence's rollout, and its first control within the window.
  Pose2 pose = s.pose;
  plan.trajectory.reserve(T + 1);
  plan.trajectory.push_back(pose);
  for (const Twist2& u : sequence_) {
    pose = integrate_arc(pose, u, dt);
    plan.trajectory.push_back(pose);
  }
  if (all_collide) {
    plan.status = PlanStatus::COLLISION;
    plan.command = braking_command(problem);
    return plan;
  }
  plan.command = clip_to_window(s, sequence_.front(), problem.dt, lim);
  return plan;
}

}  // namespace hapf
