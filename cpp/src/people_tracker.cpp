#include "hapf/people_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>

namespace hapf {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Hit {
  int beam;
  double range, x, y;
};

// A run of hits (beams in scan order) as a disc, or nothing when it is wider than a
// person.
bool cluster_disc(const std::vector<Hit>& run, const Pose2& sensor, const LidarParams& lidar,
                  const TrackerParams& p, ScanCluster& out) {
  const Hit& a = run.front();
  const Hit& b = run.back();
  const double width = std::hypot(b.x - a.x, b.y - a.y);
  if (width > p.max_width) return false;
  double nearest = std::numeric_limits<double>::infinity();
  for (const Hit& h : run) nearest = std::min(nearest, h.range);
  // The bearing midway between the first and last beams (a wrapped run's last beam
  // counts a full turn on).
  double first = lidar.beam_angle(sensor.yaw, a.beam);
  double last = lidar.beam_angle(sensor.yaw, b.beam);
  if (last < first) last += 2.0 * kPi;
  const double bearing = 0.5 * (first + last);
  out.radius = std::max(p.min_radius, 0.5 * width);
  // Why one radius beyond the nearest hit: the nearest hit of a disc seen from outside
  // lies on the line from the sensor to its centre.
  const double reach = nearest + out.radius;
  out.x = sensor.x + reach * std::cos(bearing);
  out.y = sensor.y + reach * std::sin(bearing);
  return true;
}

}  // namespace

Background::Background(const GridMap& map) : grown_(map.occupancy()), frame_(map.frame()) {
  // 1. Grow every obstacle cell by one (its eight neighbours).
  const OccupancyArray& occ = map.occupancy();
  for (Index r = 0; r < occ.rows(); ++r) {
    for (Index c = 0; c < occ.cols(); ++c) {
      if (!occ(r, c)) continue;
      for (Index dr = -1; dr <= 1; ++dr) {
        for (Index dc = -1; dc <= 1; ++dc) {
          const Index rr = r + dr, cc = c + dc;
          if (rr >= 0 && rr < occ.rows() && cc >= 0 && cc < occ.cols()) grown_(rr, cc) = 1;
        }
      }
    }
  }
}

bool Background::covers(double x, double y) const {
  // Off the grid (or not finite): not the map's. Checked in cells before the cell is
  // taken, so that GridFrame::cell_of never meets a point beyond the grid.
  const double u = (x - frame_.origin_x) / frame_.resolution;
  const double v = (y - frame_.origin_y) / frame_.resolution;
  if (!(u >= 0.0 && v >= 0.0 && u < static_cast<double>(frame_.cols) &&
        v < static_cast<double>(frame_.rows))) {
    return false;
  }
  const Cell cell = frame_.cell_of(x, y);
  return grown_(cell.row, cell.col) != 0;
}

void TrackerParams::validate() const {
  validate_params(*this);
  if (window < 2) {
    throw std::invalid_argument("window must be >= 2 (a velocity needs two sightings), got " +
                                std::to_string(window));
  }
}

std::vector<ScanCluster> scan_clusters(const Pose2& sensor, const std::vector<double>& ranges,
                                       const LidarParams& lidar, const TrackerParams& params,
                                       const Background* background) {
  if (static_cast<std::int64_t>(ranges.size()) != lidar.beams) {
    throw std::invalid_argument("scan_clusters: " + std::to_string(ranges.size()) +
                                " ranges for a lidar of " + std::to_string(lidar.beams) + " beams");
  }
  // 1. The runs of finite hits off the background whose neighbours lie within cluster_gap.
  // Why a background hit ends a run: a person beside a wall is then a run of their own.
  std::vector<std::vector<Hit>> runs;
  std::vector<Hit> run;
  for (int i = 0; i < lidar.beams; ++i) {
    const double r = ranges[static_cast<size_t>(i)];
    if (!std::isfinite(r) || r <= 0.0) {
      if (!run.empty()) runs.push_back(std::move(run));
      run.clear();
      continue;
    }
    const double a = lidar.beam_angle(sensor.yaw, i);
    const Hit h{i, r, sensor.x + r * std::cos(a), sensor.y + r * std::sin(a)};
    if (background != nullptr && background->covers(h.x, h.y)) {
      if (!run.empty()) runs.push_back(std::move(run));
      run.clear();
      continue;
    }
    if (!run.empty() && std::hypot(h.x - run.back().x, h.y - run.back().y) > params.cluster_gap) {
      runs.push_back(std::move(run));
      run.clear();
    }
    run.push_back(h);
  }
  if (!run.empty()) runs.push_back(std::move(run));
  // 2. A full circle's last run and first are one when their ends touch.
  const double step = lidar.fov / static_cast<double>(lidar.beams - 1);
  if (runs.size() > 1 && lidar.fov >= 2.0 * kPi - 1.5 * step) {
    const Hit& end = runs.back().back();
    const Hit& start = runs.front().front();
    if (end.beam == lidar.beams - 1 && start.beam == 0 &&
        std::hypot(end.x - start.x, end.y - start.y) <= params.cluster_gap) {
      std::vector<Hit> joined = std::move(runs.back());
      runs.pop_back();
      joined.insert(joined.end(), runs.front().begin(), runs.front().end());
      runs.front() = std::move(joined);
    }
  }
  // 3. Each person-sized run as a disc.
  std::vector<ScanCluster> out;
  for (const auto& r : runs) {
    ScanCluster c;
    if (cluster_disc(r, sensor, lidar, params, c)) out.push_back(c);
  }
  return out;
}

PeopleTracker::PeopleTracker(const TrackerParams& params) : params_(params) { params_.validate(); }

PeopleTracker::PeopleTracker(const TrackerParams& params, const GridMap& background)
    : params_(params) {
  params_.validate();
  background_.emplace(background);
}

void PeopleTracker::refit(State& s) const {
  // The least-squares line through the sightings, x(t) and y(t); the track sits on it at
  // the last sighting's time. Why a fit and not the last two: a cluster's centre jitters
  // by a few centimetres as the beams sweep a person, which a difference of two 0.1 s
  // sightings turns into tenths of a metre a second.
  const auto n = static_cast<double>(s.seen.size());
  const Sighting& last = s.seen.back();
  if (s.seen.size() < 2) {
    s.track.x = last.x;
    s.track.y = last.y;
    s.track.vx = s.track.vy = 0.0;
    return;
  }
  double mt = 0.0, mx = 0.0, my = 0.0;
  for (const Sighting& q : s.seen) {
    mt += q.t;
    mx += q.x;
    my += q.y;
  }
  mt /= n;
  mx /= n;
  my /= n;
  double stt = 0.0, stx = 0.0, sty = 0.0;
  for (const Sighting& q : s.seen) {
    stt += (q.t - mt) * (q.t - mt);
    stx += (q.t - mt) * (q.x - mx);
    sty += (q.t - mt) * (q.y - my);
  }
  s.track.vx = stt > 0.0 ? stx / stt : 0.0;
  s.track.vy = stt > 0.0 ? sty / stt : 0.0;
  s.track.x = mx + s.track.vx * (last.t - mt);
  s.track.y = my + s.track.vy * (last.t - mt);
}

void PeopleTracker::update(const Pose2& sensor, const std::vector<double>& ranges,
                           const LidarParams& lidar, double t) {
  if (!std::isfinite(t) || (updates_ > 0 && !(t > last_t_))) {
    throw std::invalid_argument("PeopleTracker.update: t must be finite and after the last "
                                "update's, got " + std::to_string(t));
  }
  // 1. Cluster (throws before anything changes).
  const std::vector<ScanCluster> clusters = scan_clusters(sensor, ranges, lidar, params_,
                                                             background_ ? &*background_ : nullptr);
  // 2. Every track predicted to t: where its line puts it.
  std::vector<std::pair<double, double>> predicted;
  predicted.reserve(states_.size());
  for (const State& s : states_) {
    const double since = t - s.seen.back().t;
    predicted.emplace_back(s.track.x + s.track.vx * since, s.track.y + s.track.vy * since);
  }
  // 3. The pairs within the gate, nearest first (greedy global nearest neighbour).
  std::vector<std::tuple<double, size_t, size_t>> pairs;
  for (size_t i = 0; i < states_.size(); ++i) {
    for (size_t j = 0; j < clusters.size(); ++j) {
      const double d = std::hypot(predicted[i].first - clusters[j].x,
                                  predicted[i].second - clusters[j].y);
      if (d <= params_.gate) pairs.emplace_back(d, i, j);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<char> track_taken(states_.size(), 0), cluster_taken(clusters.size(), 0);
  for (const auto& [d, i, j] : pairs) {
    if (track_taken[i] || cluster_taken[j]) continue;
    track_taken[i] = cluster_taken[j] = 1;
    State& s = states_[i];
    s.seen.push_back({t, clusters[j].x, clusters[j].y});
    while (static_cast<std::int64_t>(s.seen.size()) > params_.window) s.seen.pop_front();
    s.track.radius = clusters[j].radius;
    s.track.hits += 1;
    s.track.missed = 0;
    refit(s);
  }
  // 4. Misses age; new clusters start tracks.
  std::vector<State> kept;
  kept.reserve(states_.size() + clusters.size());
  for (size_t i = 0; i < states_.size(); ++i) {
    State& s = states_[i];
    if (!track_taken[i]) s.track.missed += 1;
    if (s.track.missed <= params_.max_missed) kept.push_back(std::move(s));
  }
  for (size_t j = 0; j < clusters.size(); ++j) {
    if (cluster_taken[j]) continue;
    State s;
    s.track.id = next_id_++;
    s.track.radius = clusters[j].radius;
    s.track.hits = 1;
    s.seen.push_back({t, clusters[j].x, clusters[j].y});
    refit(s);
    kept.push_back(std::move(s));
  }
  states_ = std::move(kept);
  last_t_ = t;
  ++updates_;
}

std::vector<Track> PeopleTracker::tracks() const {
  std::vector<Track> out;
  for (const State& s : states_) {
    if (s.track.hits < params_.min_hits) continue;
    Track tr = s.track;
    const double since = last_t_ - s.seen.back().t;
    tr.x += tr.vx * since;
    tr.y += tr.vy * since;
    out.push_back(tr);
  }
  return out;
}

}  // namespace hapf
