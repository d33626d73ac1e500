// hapf_bench: the C++ core alone on Google Benchmark.
//
//   build/dev/benchmarks/cpp/hapf_bench [--benchmark_filter=REGEX] [--benchmark_format=json]
//
// The paper's map 1 at scales x1, x2, x4, x8: nearest-neighbour upscaling, start and goal
// scaled, and the fields' distance mapping and attractive gain scaled with the map
// (distance_scale * s, xi / s^2), so that every scale is the same problem. MovingAI maps
// are read from $HAPF_MOVINGAI or ../shared/benchmarks/movingai beside the source tree.
#include "hapf/apf_planner.hpp"
#include "hapf/astar.hpp"
#include "hapf/distance_transform.hpp"
#include "hapf/dynamic_fields.hpp"
#include "hapf/dynamic_map.hpp"
#include "hapf/fields.hpp"
#include "hapf/hybrid.hpp"
#include "hapf/navfn.hpp"
#include "hapf/paper_maps.hpp"
#include "hapf/replanner.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include <cstdlib>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace hapf;

struct Problem {
  OccupancyArray occupancy;
  Cell start;
  Cell goal;
  FieldParams table1;
  FieldParams table2;
  int scale;
};

const Problem& paper_problem(int s) {
  static std::map<int, Problem> cache;
  auto it = cache.find(s);
  if (it != cache.end()) return it->second;
  const PaperMap m = paper_map(1);
  const OccupancyArray& o = m.grid.occupancy();
  Problem p;
  p.scale = s;
  p.occupancy.resize(o.rows() * s, o.cols() * s);
  for (Index r = 0; r < p.occupancy.rows(); ++r) {
    for (Index c = 0; c < p.occupancy.cols(); ++c) p.occupancy(r, c) = o(r / s, c / s);
  }
  p.start = {m.start.row * s + s / 2, m.start.col * s + s / 2};
  p.goal = {m.goal.row * s + s / 2, m.goal.col * s + s / 2};
  p.table1 = FieldParams::paper_table1();
  p.table2 = FieldParams::paper_table2();
  for (FieldParams* f : {&p.table1, &p.table2}) {
    f->distance_scale *= s;
    f->attractive_gain /= static_cast<double>(s) * s;
  }
  return cache.emplace(s, std::move(p)).first->second;
}

void cells_counter(benchmark::State& state, Index cells) {
  state.counters["cells/s"] = benchmark::Counter(
      static_cast<double>(cells) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_DistanceTransform(benchmark::State& state) {
  const Problem& p = paper_problem(static_cast<int>(state.range(0)));
  FieldArray out(p.occupancy.rows(), p.occupancy.cols());
  for (auto _ : state) {
    distance_transform_into(p.occupancy, out);
    benchmark::DoNotOptimize(out.data());
  }
  cells_counter(state, p.occupancy.size());
}

void BM_FieldAssembly(benchmark::State& state) {
  const Problem& p = paper_problem(static_cast<int>(state.range(0)));
  const FieldArray d = distance_transform(p.occupancy);
  for (auto _ : state) {
    FieldArray u = potential_field(d, p.goal, p.table2);
    benchmark::DoNotOptimize(u.data());
  }
  cells_counter(state, p.occupancy.size());
}

// The floor issue 15 measures against: one float64 read-and-write pass over the grid,
// b = a + 1 on one thread into a buffer already mapped (numpy's np.add(a, 1.0, out=b)).
void BM_MemoryPass(benchmark::State& state) {
  const Problem& p = paper_problem(static_cast<int>(state.range(0)));
  const FieldArray a = FieldArray::Constant(p.occupancy.rows(), p.occupancy.cols(), 1.0);
  FieldArray b(a.rows(), a.cols());
  for (auto _ : state) {
    b = a + 1.0;
    benchmark::DoNotOptimize(b.data());
    benchmark::ClobberMemory();
  }
  cells_counter(state, p.occupancy.size());
}

void BM_ComputeFields(benchmark::State& state) {
  const Problem& p = paper_problem(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    Fields f = compute_fields(p.occupancy, p.goal, p.table1);
    benchmark::DoNotOptimize(f.total.data());
  }
  cells_counter(state, p.occupancy.size());
}

void BM_Apf(benchmark::State& state) {
  const Problem& p = paper_problem(static_cast<int>(state.range(0)));
  const Fields f = compute_fields(p.occupancy, p.goal, p.table1);
  ApfParams params;
  params.step = p.scale;
  params.goal_tolerance = 2.0 * p.scale;
  params.oscillation_radius = 2.0 * p.scale;
  int iterations = 0;
  for (auto _ : state) {
    const ApfResult r = plan_apf(f, p.start, p.goal, params);
    iterations = static_cast<int>(*r.iterations);
    benchmark::DoNotOptimize(r.path.data());
  }
  state.counters["steps"] = iterations;
}

// A* on the Table 2 total field; range(1) is the cost model, range(2) 1 with the attractive bound.
void BM_AStar(benchmark::State& state) {
  const Problem& p = paper_problem(static_cast<int>(state.range(0)));
  const FieldArray u = potential_field(distance_transform(p.occupancy), p.goal, p.table2);
  AStarParams params;
  params.cost_model = static_cast<CostModel>(state.range(1));
  params.compute_metrics = false;
  const double bound = state.range(2) ? p.table2.attractive_gain : 0.0;
  const Heuristic heuristic = Heuristic::attractive_bound(bound);
  AStarPlanner planner(p.occupancy, u, params);
  Index expansions = 0;
  for (auto _ : state) {
    const AStarResult r = planner.plan(p.start, p.goal, heuristic);
    expansions += *r.expansions;
    benchmark::DoNotOptimize(r.cost);
  }
  state.counters["expansions/s"] =
      benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kIsRate);
  state.SetLabel(std::string(to_string(params.cost_model)) + (bound > 0 ? "+bound" : ""));
}

// Issue 15's one-shot A*: a new planner per query (its thread's spare reused), default
// parameters but length_weighted and no metrics, on the Table 2 repulsive field.
void BM_AStarOneShot(benchmark::State& state) {
  const Problem& p = paper_problem(static_cast<int>(state.range(0)));
  const FieldArray u = potential_field(distance_transform(p.occupancy), p.goal, p.table2, false);
  AStarParams params;
  params.cost_model = CostModel::LENGTH_WEIGHTED;
  params.compute_metrics = false;
  Index expansions = 0;
  for (auto _ : state) {
    const AStarResult r = plan_astar(p.occupancy, u, p.start, p.goal, params);
    expansions += *r.expansions;
    benchmark::DoNotOptimize(r.cost);
  }
  state.counters["expansions/s"] =
      benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kIsRate);
}

// The navigation function on the Table 2 total field: the whole cost-to-goal field by
// Dijkstra, then the optimal descent, without metrics.
void BM_Navfn(benchmark::State& state) {
  const Problem& p = paper_problem(static_cast<int>(state.range(0)));
  const FieldArray u = potential_field(distance_transform(p.occupancy), p.goal, p.table2);
  NavfnParams params;
  params.compute_metrics = false;
  Index expansions = 0;
  for (auto _ : state) {
    const NavfnResult r = plan_navfn(p.occupancy, u, p.start, p.goal, params);
    expansions += *r.expansions;
    benchmark::DoNotOptimize(r.cost);
  }
  state.counters["expansions/s"] =
      benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kIsRate);
}

void BM_HybridEndToEnd(benchmark::State& state) {
  const Problem& p = paper_problem(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const HybridResult r = plan_hybrid(p.occupancy, p.start, p.goal, p.table2);
    benchmark::DoNotOptimize(r.cost);
  }
  cells_counter(state, p.occupancy.size());
}

// Random 512 x 512 maps, 20 % obstacles, lambda 0: many queries on one planner.
void BM_RandomMapQueries(benchmark::State& state) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> unit(0, 1);
  OccupancyArray occ(512, 512);
  for (Index i = 0; i < occ.size(); ++i) occ.data()[i] = unit(rng) < 0.2;
  const FieldArray zero = FieldArray::Zero(512, 512);
  AStarParams params;
  params.potential_weight = 0;
  params.compute_metrics = false;
  AStarPlanner planner(occ, zero, params);
  std::vector<std::pair<Cell, Cell>> queries;
  while (queries.size() < 100) {
    const Cell a{static_cast<Index>(unit(rng) * 512), static_cast<Index>(unit(rng) * 512)};
    const Cell b{static_cast<Index>(unit(rng) * 512), static_cast<Index>(unit(rng) * 512)};
    if (!occ(a.row, a.col) && !occ(b.row, b.col)) queries.emplace_back(a, b);
  }
  for (auto _ : state) {
    for (const auto& [a, b] : queries) benchmark::DoNotOptimize(planner.plan(a, b).cost);
  }
  state.counters["queries/s"] = benchmark::Counter(
      static_cast<double>(queries.size() * state.iterations()), benchmark::Counter::kIsRate);
}

// --- MovingAI: every scenario of a map, one planner reused.

std::string movingai_root() {
  if (const char* env = std::getenv("HAPF_MOVINGAI")) return env;
  return std::string(HAPF_SOURCE_DIR) + "/../shared/benchmarks/movingai";
}

struct Scenarios {
  OccupancyArray occupancy;
  std::vector<std::pair<Cell, Cell>> queries;
};

// Land passability (. G S), the benchmark's rule for land endpoints; rows whose start is
// not land are left out.
bool load_movingai(const std::string& name, Scenarios& out) {
  std::ifstream map(movingai_root() + "/maps/" + name + ".map");
  std::ifstream scen(movingai_root() + "/scen/" + name + ".map.scen");
  if (!map || !scen) return false;
  std::string word, line;
  Index height = 0, width = 0;
  while (map >> word && word != "map") {
    if (word == "height") map >> height;
    if (word == "width") map >> width;
  }
  std::getline(map, line);
  out.occupancy.resize(height, width);
  for (Index r = 0; r < height && std::getline(map, line); ++r) {
    for (Index c = 0; c < width; ++c) {
      const char ch = c < static_cast<Index>(line.size()) ? line[static_cast<size_t>(c)] : '@';
      out.occupancy(r, c) = (ch == '.' || ch == 'G' || ch == 'S') ? 0 : 1;
    }
  }
  std::getline(scen, line);  // version
  while (std::getline(scen, line)) {
    std::istringstream fields(line);
    std::string bucket, mapname;
    Index w, h, sx, sy, gx, gy;
    if (!(fields >> bucket >> mapname >> w >> h >> sx >> sy >> gx >> gy)) continue;
    if (out.occupancy(sy, sx) || out.occupancy(gy, gx)) continue;
    out.queries.push_back({{sy, sx}, {gy, gx}});
  }
  return true;
}

// Issue 13's workload: a disc of radius 5 s moving 2 s cells per update across the
// hybrid's path at its middle, 50 updates, then back (so iterations can go on).
struct Crossing {
  CellList first;               // the disc before the first update
  std::vector<CellList> taken;  // per update, the cells the disc takes
  std::vector<CellList> freed;  // and frees
};

CellList disc(const OccupancyArray& occ, double r0, double c0, double radius) {
  std::vector<Index> cells;
  for (Index r = std::max<Index>(0, static_cast<Index>(std::ceil(r0 - radius)));
       r <= std::min<Index>(occ.rows() - 1, static_cast<Index>(std::floor(r0 + radius))); ++r) {
    for (Index c = std::max<Index>(0, static_cast<Index>(std::ceil(c0 - radius)));
         c <= std::min<Index>(occ.cols() - 1, static_cast<Index>(std::floor(c0 + radius))); ++c) {
      const double dr = static_cast<double>(r) - r0;
      const double dc = static_cast<double>(c) - c0;
      if (dr * dr + dc * dc <= radius * radius && !occ(r, c)) {
        cells.push_back(r);
        cells.push_back(c);
      }
    }
  }
  CellList out(static_cast<Index>(cells.size() / 2), 2);
  for (Index i = 0; i < out.rows(); ++i) out.row(i) << cells[2 * i], cells[2 * i + 1];
  return out;
}

// Cells of a not in b.
CellList minus(const CellList& a, const CellList& b, Index cols) {
  std::vector<Index> keys;
  for (Index i = 0; i < b.rows(); ++i) keys.push_back(b(i, 0) * cols + b(i, 1));
  std::sort(keys.begin(), keys.end());
  std::vector<Index> kept;
  for (Index i = 0; i < a.rows(); ++i) {
    if (!std::binary_search(keys.begin(), keys.end(), a(i, 0) * cols + a(i, 1))) kept.push_back(i);
  }
  CellList out(static_cast<Index>(kept.size()), 2);
  for (size_t i = 0; i < kept.size(); ++i) out.row(static_cast<Index>(i)) = a.row(kept[i]);
  return out;
}

const Crossing& crossing(int s) {
  static std::map<int, Crossing> cache;
  auto it = cache.find(s);
  if (it != cache.end()) return it->second;
  const Problem& p = paper_problem(s);
  const HybridResult h = plan_hybrid(p.occupancy, p.start, p.goal, p.table2);
  const Index mid = h.path.rows() / 2;
  const Index a = std::max<Index>(0, mid - 5);
  const Index b = std::min<Index>(h.path.rows() - 1, mid + 5);
  double tr = static_cast<double>(h.path(b, 0) - h.path(a, 0));
  double tc = static_cast<double>(h.path(b, 1) - h.path(a, 1));
  const double n = std::hypot(tr, tc);
  tr /= n;
  tc /= n;
  std::vector<CellList> discs;
  for (int k = -25; k <= 25; ++k) {
    discs.push_back(disc(p.occupancy, static_cast<double>(h.path(mid, 0)) - tc * 2.0 * s * k,
                         static_cast<double>(h.path(mid, 1)) + tr * 2.0 * s * k, 5.0 * s));
  }
  Crossing out;
  out.first = discs.front();
  const Index cols = p.occupancy.cols();
  for (size_t i = 1; i < discs.size(); ++i) {
    out.taken.push_back(minus(discs[i], discs[i - 1], cols));
    out.freed.push_back(minus(discs[i - 1], discs[i], cols));
  }
  for (size_t i = discs.size() - 1; i > 0; --i) {  // and back
    out.taken.push_back(minus(discs[i - 1], discs[i], cols));
    out.freed.push_back(minus(discs[i], discs[i - 1], cols));
  }
  return cache.emplace(s, std::move(out)).first->second;
}

// One update of the workload: DynamicMap.update and DynamicFields.update (cap = reach).
void BM_DynamicUpdate(benchmark::State& state) {
  const int s = static_cast<int>(state.range(0));
  const Problem& p = paper_problem(s);
  const Crossing& x = crossing(s);
  DynamicMap map(p.occupancy, DynamicFields::repulsion_reach(p.table2));
  map.update(x.first, CellList(0, 2));
  DynamicFields fields(map, p.goal, p.table2);
  size_t k = 0;
  for (auto _ : state) {
    map.update(x.taken[k], x.freed[k]);
    fields.update();
    k = (k + 1) % x.taken.size();
  }
  state.counters["cells"] = static_cast<double>(p.occupancy.size());
}

// What the update replaces: the full EDT and field of the map.
void BM_FullEdtAndField(benchmark::State& state) {
  const Problem& p = paper_problem(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const FieldArray d = distance_transform(p.occupancy);
    FieldArray u = potential_field(d, p.goal, p.table2);
    benchmark::DoNotOptimize(u.data());
  }
}

// One update and the Replanner's repair after it, from the start: arg 0 the scale, arg 1
// the search (0 LPA*, 1 D* Lite). Iterations walk the disc across the path and back; the
// counters give the median and p99 of a step (update plus replan), to read beside
// BM_HybridEndToEnd, plan_hybrid from scratch in the same run.
void BM_UpdateAndReplan(benchmark::State& state) {
  const int s = static_cast<int>(state.range(0));
  const ReplanSearch search = state.range(1) == 0 ? ReplanSearch::LPA_STAR : ReplanSearch::DSTAR_LITE;
  const Problem& p = paper_problem(s);
  const Crossing& x = crossing(s);
  DynamicMap map(p.occupancy, DynamicFields::repulsion_reach(p.table2));
  map.update(x.first, CellList(0, 2));
  Replanner planner(map, p.goal, p.table2, {}, HybridPotential::TOTAL, search);
  planner.plan(p.start);  // the fresh search, outside the timing
  size_t k = 0;
  std::int64_t expansions = 0;
  std::vector<double> ms;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    map.update(x.taken[k], x.freed[k]);
    const ReplanResult r = planner.plan(p.start);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    expansions += r.expansions.value_or(0);
    k = (k + 1) % x.taken.size();
  }
  std::sort(ms.begin(), ms.end());
  state.counters["expansions"] = static_cast<double>(expansions) / static_cast<double>(state.iterations());
  state.counters["median_ms"] = ms[ms.size() / 2];
  state.counters["p99_ms"] = ms[std::min(ms.size() - 1, ms.size() * 99 / 100)];
}

void BM_MovingAI(benchmark::State& state, const std::string& name) {
  Scenarios s;
  if (!load_movingai(name, s)) {
    state.SkipWithError(("MovingAI files not found under " + movingai_root()).c_str());
    return;
  }
  const FieldArray zero = FieldArray::Zero(s.occupancy.rows(), s.occupancy.cols());
  AStarParams params;
  params.potential_weight = 0;
  params.compute_metrics = false;
  AStarPlanner planner(s.occupancy, zero, params);
  Index expansions = 0;
  for (auto _ : state) {
    for (const auto& [a, b] : s.queries) expansions += *planner.plan(a, b).expansions;
  }
  state.counters["queries/s"] = benchmark::Counter(
      static_cast<double>(s.queries.size() * state.iterations()), benchmark::Counter::kIsRate);
  state.counters["expansions/s"] =
      benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kIsRate);
}

const int kRegistered = [] {
  for (const char* name : {"arena2", "den312d", "brc202d", "AR0011SR", "Berlin_0_256",
                           "random512-10-0", "8room_000", "nighthaven", "maze512-1-0",
                           "Paris_0_1024"}) {
    benchmark::RegisterBenchmark((std::string("BM_MovingAI/") + name).c_str(),
                                 [name](benchmark::State& st) { BM_MovingAI(st, name); })
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1);
  }
  return 0;
}();

}  // namespace

BENCHMARK(BM_DistanceTransform)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FieldAssembly)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MemoryPass)->Arg(1)->Arg(8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ComputeFields)->Arg(1)->Arg(8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Apf)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AStar)
    ->ArgsProduct({{1, 2, 4, 8}, {0, 1, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AStarOneShot)->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Navfn)->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HybridEndToEnd)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RandomMapQueries)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DynamicUpdate)->Arg(1)->Arg(8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FullEdtAndField)->Arg(1)->Arg(8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_UpdateAndReplan)
    ->ArgsProduct({{1, 8}, {0, 1}})
    ->Iterations(100)
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
