#include "hapf/dwa.hpp"

#include "hapf/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace hapf {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

int sign_of(double x) { return x > 0.0 ? 1 : (x < 0.0 ? -1 : 0); }

// The samples of [lo, hi]: n evenly spaced, ends included; one sample is the value
// nearest `current` (the speed kept).
double sample(double lo, double hi, std::int64_t n, std::int64_t i, double current) {
  if (n == 1) return std::clamp(current, lo, hi);
  return lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(n - 1);
}

// A rate toward target, changing at most by `rate` * dt.
double ramp(double value, double target, double rate, double dt) {
  const double step = rate * dt;
  return value + std::clamp(target - value, -step, step);
}

// PathDist's and GoalDist's distances of a point, in metres: to the plan's polyline in
// the window, and to the local goal along the plan (from the nearest point of each
// segment, the straight gap to it plus the arc left after it; the least). Why segments
// and not points: a rollout ending between two plan points would look off the plan.
struct PlanDistances {
  double to_path;
  double to_goal;
};

PlanDistances plan_distances(const std::vector<Vec2>& path, const std::vector<double>& arc_left,
                             PathWindow w, Vec2 p) {
  if (w.last - w.first == 1) {
    const double gap = std::hypot(path[w.first].x - p.x, path[w.first].y - p.y);
    return {gap, gap};
  }
  double to_path2 = std::numeric_limits<double>::infinity();
  double to_goal = std::numeric_limits<double>::infinity();
  // From the local goal back: the arc left only grows, so once it alone exceeds the best
  // distance to the goal, no earlier segment can give less (only to_path is then sought).
  for (std::size_t i = w.last - 1; i-- > w.first;) {
    const Vec2 a = path[i], b = path[i + 1];
    const double ex = b.x - a.x, ey = b.y - a.y, len2 = ex * ex + ey * ey;
    const double t = len2 > 0.0 ? std::clamp(((p.x - a.x) * ex + (p.y - a.y) * ey) / len2, 0.0, 1.0) : 0.0;
    const double dx = a.x + t * ex - p.x, dy = a.y + t * ey - p.y, gap2 = dx * dx + dy * dy;
    to_path2 = std::min(to_path2, gap2);
    const double arc = arc_left[i + 1 - w.first] + (1.0 - t) * std::sqrt(len2);
    if (arc < to_goal) to_goal = std::min(to_goal, std::sqrt(gap2) + arc);
  }
  return {std::sqrt(to_path2), to_goal};
}

}  // namespace

VelocityWindow dynamic_window(const RobotState& state, double dt, const DiffDriveLimits& limits) {
  const Twist2 slowest = clip_to_window(state, {limits.min_speed, -limits.max_angular_speed}, dt, limits);
  const Twist2 fastest = clip_to_window(state, {limits.max_speed, limits.max_angular_speed}, dt, limits);
  return {slowest.v, fastest.v, slowest.w, fastest.w};
}

VelocityWindow sampled_window(const RobotState& state, double dt, const DiffDriveLimits& limits,
                              double min_vel_x) {
  VelocityWindow w = dynamic_window(state, dt, limits);
  w.v_lo = std::min(std::max(w.v_lo, min_vel_x), w.v_hi);
  return w;
}

Dwa::Dwa(const DwaParams& params) : params_(params) { params_.validate(); }

void Dwa::reset() {
  sign_v_ = sign_w_ = 0;
  flipped_v_ = flipped_w_ = false;
  has_reset_pose_ = false;
}

LocalPlan Dwa::compute(const LocalCostmap& costmap, const LocalProblem& problem) {
  validate_problem(problem);
  const DwaParams& p = params_;
  const RobotState& s = problem.state;
  const DiffDriveLimits& lim = problem.limits;
  const double res = costmap.frame().resolution;
  LocalPlan plan;
  if (problem.path.empty()) {
    plan.status = PlanStatus::NO_PATH;
    plan.command = braking_command(problem);
    return plan;
  }

  // Oscillation memory: cleared once the robot has moved or turned enough.
  if (!has_reset_pose_ ||
      std::hypot(s.pose.x - reset_pose_.x, s.pose.y - reset_pose_.y) >= p.oscillation_reset_dist ||
      std::abs(wrap_angle(s.pose.yaw - reset_pose_.yaw)) >= p.oscillation_reset_angle) {
    flipped_v_ = flipped_w_ = false;
    reset_pose_ = s.pose;
    has_reset_pose_ = true;
  }

  // The pruned plan, and the arc left from each of its points to the local goal.
  const PathWindow win = path_window(problem.path, {s.pose.x, s.pose.y}, p.prune_distance);
  std::vector<double> arc_left(win.last - win.first, 0.0);
  for (std::size_t i = win.last - 1; i > win.first; --i) {
    const Vec2 a = problem.path[i - 1], b = problem.path[i];
    arc_left[i - 1 - win.first] = arc_left[i - win.first] + std::hypot(b.x - a.x, b.y - a.y);
  }

  // The alignment critics are off within forward_point_distance of the local goal.
  const Vec2 local_goal = problem.path[win.last - 1];
  const double align = std::hypot(s.pose.x - local_goal.x, s.pose.y - local_goal.y) >
                               p.forward_point_distance
                           ? 1.0
                           : 0.0;

  // 1-2. The window and its samples.
  const VelocityWindow window = sampled_window(s, problem.dt, lim, p.min_vel_x);
  const auto steps = static_cast<int>(std::ceil(p.sim_time / p.time_granularity - 1e-9));
  const double g = p.sim_time / steps;
  const bool start_colliding = costmap.in_collision(s.pose);
  const double start_distance = costmap.obstacle_distance(s.pose.x, s.pose.y);

  // 3-4. One rollout and its score (+inf when it collides); `out` takes its poses.
  const auto n_w = static_cast<std::size_t>(p.vtheta_samples);
  const auto sample_of = [&](std::size_t i) {
    return Twist2{sample(window.v_lo, window.v_hi, p.vx_samples, static_cast<std::int64_t>(i / n_w),
                         s.velocity.v),
                  sample(window.w_lo, window.w_hi, p.vtheta_samples, static_cast<std::int64_t>(i % n_w),
                         s.velocity.w)};
  };
  const double radius = costmap.footprint().radius();
  const auto rollout = [&](Twist2 target, std::vector<Pose2>* out) {
    const double vs = target.v, ws = target.w;
    Pose2 pose = s.pose;
    Twist2 vel = s.velocity;
    if (out) out->assign(1, pose);
    bool escaping = start_colliding;
    double worst_cost = costmap.cost(pose);
    // Conservative advancement: after a check, the centre may travel `travel` metres at
    // any turn, or every point of the footprint move `motion` metres, with every pose
    // free; only the sub-steps beyond both are checked.
    double travel = 0.0, motion = 0.0, travelled = 0.0, moved = 0.0;
    // Checks `q` and sets the allowances from it; false when it collides. Far from
    // obstacles (free_travel > 0) it is free at any heading, and the footprint's tests
    // are not run.
    const auto check = [&](const Pose2& q) {
      travelled = moved = 0.0;
      travel = costmap.free_travel(q);
      motion = 0.0;
      if (travel > 0.0) return true;
      const double slack = costmap.slack(q);  // one pass: in collision at slack <= 0
      if (slack <= 0.0) return false;
      motion = costmap.motion_of_slack(q, slack);
      return true;
    };
    if (!escaping) check(pose);
    // Once the velocity stops changing, each step turns the heading by the same angle:
    // the poses follow by a rotation (no sine or cosine per step).
    bool steady = false;
    double c_turn = 1.0, s_turn = 0.0, chord = 0.0, c_mean = 1.0, s_mean = 0.0;
    for (int k = 0; k < steps; ++k) {
      const Twist2 before = vel;
      vel.v = reachable_speed(vel.v, vs, g, lim.max_accel, lim.max_decel);
      vel.w = ramp(vel.w, ws, lim.max_angular_accel, g);
      const double sweep = std::abs(vel.v) * g + std::abs(vel.w) * g * radius;
      const int subs = std::max(1, static_cast<int>(std::ceil(sweep / (0.5 * res))));
      const double stride = std::abs(vel.v) * g / subs;  // the centre's per sub-step
      const double reach = sweep / subs;                  // the farthest point's
      for (int j = 1; j <= subs; ++j) {
        travelled += stride;
        moved += reach;
        if (!escaping && (travelled < travel || moved < motion)) continue;
        const Pose2 q = integrate_arc(pose, vel, g * j / subs);
        if (escaping) {
          // Leaving a collision: no nearer the obstacle until out of it.
          if (costmap.obstacle_distance(q.x, q.y) < start_distance) return kInfinity;
          if (!costmap.in_collision(q)) escaping = false;
          if (!escaping) check(q);
          continue;
        }
        if (!check(q)) return kInfinity;
      }
      if (steady && vel.v == before.v && vel.w == before.w) {
        pose.x += chord * c_mean;
        pose.y += chord * s_mean;
        pose.yaw = wrap_angle(pose.yaw + vel.w * g);
        const double c = c_mean * c_turn - s_mean * s_turn;
        s_mean = s_mean * c_turn + c_mean * s_turn;
        c_mean = c;
      } else {
        const Pose2 next = integrate_arc(pose, vel, g);
        // The next step's chord and mean heading, should the velocity hold.
        const double turn = vel.w * g;
        c_turn = std::cos(turn);
        s_turn = std::sin(turn);
        chord = std::hypot(next.x - pose.x, next.y - pose.y);
        const double mean = next.yaw + 0.5 * turn;
        c_mean = std::cos(mean);
        s_mean = std::sin(mean);
        if (chord > 0.0 && vel.v < 0.0) chord = -chord;
        steady = true;
        pose = next;
      }
      if (out) out->push_back(pose);
      // BaseObstacle: the inflation cost, above 0 only within inflation_radius.
      if (costmap.obstacle_distance(pose.x, pose.y) <= costmap.params().inflation_radius) {
        worst_cost = std::max(worst_cost, costmap.cost(pose));
      }
    }
    // 4. The critics.
    const Vec2 end{pose.x, pose.y};
    const Vec2 ahead{pose.x + p.forward_point_distance * std::cos(pose.yaw),
                     pose.y + p.forward_point_distance * std::sin(pose.yaw)};
    const PlanDistances at_end = plan_distances(problem.path, arc_left, win, end);
    const PlanDistances at_ahead = plan_distances(problem.path, arc_left, win, ahead);
    const bool oscillating = (flipped_v_ && sign_of(vs) != 0 && sign_of(vs) != sign_v_) ||
                             (flipped_w_ && sign_of(ws) != 0 && sign_of(ws) != sign_w_);
    return p.base_obstacle_scale * worst_cost + p.path_dist_scale * at_end.to_path / res +
           align * p.path_align_scale * at_ahead.to_path / res +
           p.goal_dist_scale * at_end.to_goal / res +
           align * p.goal_align_scale * at_ahead.to_goal / res +
           p.oscillation_scale * (oscillating ? 1.0 : 0.0);
  };

  // The rollouts run in parallel over the pool; the least score is found in sample
  // order, so the choice does not depend on the threads.
  const std::size_t n = static_cast<std::size_t>(p.vx_samples) * n_w;
  std::vector<double> scores(n);
  parallel_for(static_cast<Index>(n), 40, [&](Index begin, Index end) {
    for (auto i = static_cast<std::size_t>(begin); i < static_cast<std::size_t>(end); ++i) {
      scores[i] = rollout(sample_of(i), nullptr);
    }
  });
  std::size_t best_i = n;
  double best = kInfinity;
  for (std::size_t i = 0; i < n; ++i) {
    if (scores[i] == kInfinity) continue;
    ++plan.candidates;
    if (scores[i] < best) {
      best = scores[i];
      best_i = i;
    }
  }
  if (plan.candidates == 0) {
    plan.status = PlanStatus::COLLISION;
    plan.command = braking_command(problem);
    return plan;
  }
  // The command: the best sample, which lies in the window (clip_to_window only rounds),
  // and its rollout again for its poses.
  const Twist2 best_sample = sample_of(best_i);
  plan.command = clip_to_window(s, best_sample, problem.dt, lim);
  rollout(best_sample, &plan.trajectory);
  plan.score = best;
  // Remember the signs for the oscillation critic.
  for (auto [value, sign, flipped] :
       {std::tuple<double, int*, bool*>{plan.command.v, &sign_v_, &flipped_v_},
        std::tuple<double, int*, bool*>{plan.command.w, &sign_w_, &flipped_w_}}) {
    const int now = sign_of(value);
    if (now == 0) continue;
    if (*sign != 0 && now != *sign) *flipped = true;
    *sign = now;
  }
  return plan;
}

}  // namespace hapf
