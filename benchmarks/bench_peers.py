"""hapf side by side with the libraries users would pick instead, in one process.

    make bench            (or: .venv/bin/python benchmarks/bench_peers.py [--scales 1 2 4 8])

Every contestant of a task runs in turn within each repeat (alternating, so that load
and frequency changes hit all alike, in an order shuffled every repeat, so that none
always runs after the same one), and the table reports medians and the ratio of
hapf's median to each peer's. The problem is the paper's map 1 at scales x1 to x8
(nearest-neighbour upscaling, start and goal scaled, the Table 2 distance mapping and
attractive gain scaled with the map), so every scale is the same problem.

- EDT: hapf.distance_transform vs scipy.ndimage.distance_transform_edt and OpenCV's
  cv2.distanceTransform(DIST_L2, DIST_MASK_PRECISE) (float32).
- Field assembly (distance -> total potential): hapf.potential_field vs the fastest numpy
  version we know (broadcast attractive term, in-place operations).
- A* on the Table 2 total field, length_weighted, diagonal moves allowed past corners
  (the peers' rule): hapf (octile heuristic, and with the attractive bound) vs pyastar2d
  (a diagonal step costs the same as a straight one: an easier objective), python-tcod
  (SimpleGraph, integer costs; same objective up to rounding) and scikit-image's
  MCP_Geometric (its cost is the trapezoid model: compared with hapf's trapezoid).
- A* one-shot at x1 and x4: plan_astar and a fresh AStarPlanner with default parameters
  (length_weighted) on the Table 2 repulsive field, against pyastar2d on the same weights.
- Hybrid end to end (occupancy -> EDT -> field -> A* -> path), its peak memory per cell
  at the largest scale (in a fresh process), and the batch speed-up on 2 threads.

Writes benchmarks/results/peers.md, peers.json and peers.png.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import statistics
import subprocess
import sys
import textwrap
import threading
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np

import hapf

OUT = Path(__file__).resolve().parent / "results"


def write_results(name: str, text: str, rows: list[dict[str, Any]]) -> None:
    """Writes OUT/<name>.md (``text``) and OUT/<name>.json (``rows``), and prints ``text``."""
    OUT.mkdir(parents=True, exist_ok=True)
    (OUT / f"{name}.md").write_text(text)
    (OUT / f"{name}.json").write_text(json.dumps(rows, indent=1))
    print(text)


def shuffled_rounds(tasks: dict[str, Callable[[], Any]], samples: dict[str, list[float]],
                    rounds: int, seed: int
                    ) -> tuple[dict[str, Any], dict[str, Any], list[dict[str, Any]]]:
    """Each task once untimed (first calls, caches, pools), then ``rounds`` rounds of every
    task in a seeded shuffled order; each task appends its round's sample (seconds) to
    ``samples``. Returns the medians and the (fastest, slowest) rounds, in ms (None for a
    task with no samples), and a JSON row per sample list."""
    for fn in tasks.values():
        fn()
    for v in samples.values():
        v.clear()
    order = list(tasks)
    shuffle = random.Random(seed).shuffle
    for _ in range(rounds):
        shuffle(order)
        for name in order:
            tasks[name]()
    med = {k: statistics.median(v) * 1e3 if v else None for k, v in samples.items()}
    lo_hi = {k: (min(v) * 1e3, max(v) * 1e3) if v else (None, None) for k, v in samples.items()}
    rows = [{"task": k, "median_ms": med[k], "round_min_ms": lo_hi[k][0],
             "round_max_ms": lo_hi[k][1], "rounds": len(samples[k])} for k in samples]
    return med, lo_hi, rows


def fmt_ms(v: float | None) -> str:
    """A time in ms to three decimals, or n/a."""
    return "n/a" if v is None else f"{v:.3f}"


def problem(scale: int) -> dict[str, Any]:
    m = hapf.paper_map(1)
    occ = np.ascontiguousarray(np.repeat(np.repeat(m.occupancy, scale, 0), scale, 1))
    start = (m.start[0] * scale + scale // 2, m.start[1] * scale + scale // 2)
    goal = (m.goal[0] * scale + scale // 2, m.goal[1] * scale + scale // 2)
    fp = hapf.FieldParams(attractive_gain=0.0025 / scale**2, repulsive_gain=1000.0,
                          influence_distance=20.0, distance_scale=float(scale))
    return {"occ": occ, "start": start, "goal": goal, "fp": fp, "scale": scale}


def numpy_potential(d: np.ndarray, goal: tuple[int, int], p: hapf.FieldParams) -> np.ndarray:
    """The fastest numpy field assembly we know: a broadcast attractive term and in-place ops."""
    rows, cols = d.shape
    dr = (np.arange(rows, dtype=float) - goal[0]) ** 2
    dc = (np.arange(cols, dtype=float) - goal[1]) ** 2
    total = np.add.outer(dr, dc)
    total *= 0.5 * p.attractive_gain
    rho = d / p.distance_scale
    rho += p.distance_offset
    with np.errstate(divide="ignore"):
        rep = np.reciprocal(rho)
    rep -= 1.0 / p.influence_distance
    np.square(rep, out=rep)
    rep *= 0.5 * p.repulsive_gain
    rep[rho > p.influence_distance] = 0.0
    total += rep
    return total


def alternate(tasks: dict[str, Callable[[], Any]], repeats: int) -> dict[str, float]:
    """Median seconds of each callable, the callables run in turn within every repeat.

    Each callable runs once untimed first, so that no contestant's median carries the
    one-off costs of a first call (thread pools started, buffers allocated, caches cold).
    The order is shuffled in every repeat (seeded): in a fixed order each callable always
    follows the same one, and the one after a peer finds its data evicted from the cache
    (on map 1 at x1, 50 to 70 us of a 0.5 ms A* query, whichever hapf call it was).
    """
    for fn in tasks.values():
        fn()
    times: dict[str, list[float]] = {name: [] for name in tasks}
    order = list(tasks)
    shuffle = random.Random(15).shuffle
    for _ in range(repeats):
        shuffle(order)
        for name in order:
            fn = tasks[name]
            t0 = time.perf_counter()
            fn()
            times[name].append(time.perf_counter() - t0)
    return {name: statistics.median(ts) for name, ts in times.items()}


def bench_scale(scale: int, repeats: int) -> list[dict[str, Any]]:
    import cv2
    import pyastar2d
    import tcod
    from scipy import ndimage
    from skimage.graph import MCP_Geometric

    pr = problem(scale)
    occ, start, goal, fp = pr["occ"], pr["start"], pr["goal"], pr["fp"]
    free_u8 = (~occ).astype(np.uint8)
    rows: list[dict[str, Any]] = []

    def record(task: str, medians: dict[str, float], hapf_name: str, agreement: str) -> None:
        for name, seconds in medians.items():
            rows.append({"scale": scale, "cells": occ.size, "task": task, "contestant": name,
                         "median_ms": 1e3 * seconds,
                         "hapf_ratio": medians[hapf_name] / seconds, "agreement": agreement})

    # EDT.
    d = hapf.distance_transform(occ)
    d_scipy = ndimage.distance_transform_edt(free_u8)
    d_cv = cv2.distanceTransform(free_u8, cv2.DIST_L2, cv2.DIST_MASK_PRECISE)
    agree = (f"max |hapf - scipy| {np.abs(d - d_scipy).max():.1e}; "
             f"max |hapf - cv2| {np.abs(d - d_cv).max():.1e} (cv2 is float32)")
    # Millisecond tasks get more samples: their medians are noisier.
    quick = max(repeats, 41) if scale <= 2 else repeats
    record("EDT", alternate({
        "hapf": lambda: hapf.distance_transform(occ),
        "OpenCV": lambda: cv2.distanceTransform(free_u8, cv2.DIST_L2, cv2.DIST_MASK_PRECISE),
        "scipy": lambda: ndimage.distance_transform_edt(free_u8),
    }, quick if scale < 8 else max(3, repeats // 2)), "hapf", agree)

    # Field assembly.
    u = hapf.potential_field(d, goal, fp)
    u_np = numpy_potential(d, goal, fp)
    free = ~occ
    scale_ = np.maximum(np.abs(u[free]), 1.0)
    gap = np.abs(u[free] - u_np[free]) / scale_  # obstacles' inf - inf left out
    agree = f"max relative difference on free cells {gap.max():.1e}"
    record("field assembly", alternate({
        "hapf": lambda: hapf.potential_field(d, goal, fp),
        "numpy": lambda: numpy_potential(d, goal, fp),
    }, quick), "hapf", agree)

    # A* on the total field.
    lw = hapf.AStarParams(cost_model="length_weighted", corner_cutting=True, compute_metrics=False)
    tr = hapf.AStarParams(cost_model="trapezoid", corner_cutting=True, compute_metrics=False)
    ref = hapf.plan_astar(occ, u, start, goal, lw)
    bounded = hapf.plan_astar(occ, u, start, goal, lw, attractive_gain=fp.attractive_gain)
    weights = np.where(occ, np.inf, 1.0 + u).astype(np.float32)
    # tcod sums int32 costs: scale them so that the whole path stays below 2^30.
    k = max(1, int(2**30 // (70 * ref.cost)))
    tcod_cost = np.where(occ, 0, np.round(k * (1.0 + np.where(occ, 0.0, u)))).astype(np.int32)

    def run_tcod() -> Any:
        graph = tcod.path.SimpleGraph(cost=tcod_cost, cardinal=70, diagonal=99)
        finder = tcod.path.Pathfinder(graph)
        finder.add_root(start)
        finder.resolve(goal)
        return finder.distance[goal]

    mcp_costs = np.where(occ, np.inf, 1.0 + u)

    def run_mcp() -> float:
        mcp = MCP_Geometric(mcp_costs, fully_connected=True)
        cumulative, _ = mcp.find_costs([start], [goal])
        return float(cumulative[goal])

    tcod_total = run_tcod() / (70 * k)
    mcp_total = run_mcp()
    trap = hapf.plan_astar(occ, u, start, goal, tr)
    agree = (f"hapf length_weighted cost {ref.cost:.6g} (bound: {bounded.cost:.6g}); "
             f"tcod {tcod_total:.6g} (rel. {abs(tcod_total - ref.cost) / ref.cost:.1e}, integer "
             f"costs); MCP_Geometric {mcp_total:.8g} = hapf trapezoid {trap.cost:.8g} "
             f"(rel. {abs(mcp_total - trap.cost) / trap.cost:.1e}); pyastar2d: other objective")
    a_reps = repeats if scale < 8 else 3
    medians = alternate({
        "hapf (+attractive bound)": lambda: hapf.plan_astar(
            occ, u, start, goal, lw, attractive_gain=fp.attractive_gain),
        "hapf (octile)": lambda: hapf.plan_astar(occ, u, start, goal, lw),
        "pyastar2d": lambda: pyastar2d.astar_path(weights, start, goal, allow_diagonal=True),
        "tcod": run_tcod,
        "hapf trapezoid (octile)": lambda: hapf.plan_astar(occ, u, start, goal, tr),
        "MCP_Geometric": run_mcp,
    }, a_reps)
    record("A* length_weighted", {k_: v for k_, v in medians.items()
                                  if k_ in ("hapf (+attractive bound)", "hapf (octile)",
                                            "pyastar2d", "tcod")},
           "hapf (+attractive bound)", agree)
    record("A* trapezoid", {k_: v for k_, v in medians.items()
                            if k_ in ("hapf trapezoid (octile)", "MCP_Geometric")},
           "hapf trapezoid (octile)", agree)

    # One-shot A* as a new user calls it (issue 15): default AStarParams but the cost
    # model, on the Table 2 repulsive field; pyastar2d on the same weights (its own
    # objective: a diagonal step costs what a straight one does).
    u_rep = hapf.potential_field(d, goal, fp, attractive=False)
    plain = hapf.AStarParams(cost_model="length_weighted")
    rep_weights = np.where(occ, np.inf, 1.0 + u_rep).astype(np.float32)
    one = hapf.plan_astar(occ, u_rep, start, goal, plain)
    if scale in (1, 4):
        def fresh() -> Any:
            return hapf.AStarPlanner(occ, u_rep, plain).plan(start, goal)

        medians = alternate({
            "hapf plan_astar (defaults)": lambda: hapf.plan_astar(occ, u_rep, start, goal, plain),
            "hapf AStarPlanner, fresh": fresh,
            "pyastar2d": lambda: pyastar2d.astar_path(rep_weights, start, goal,
                                                      allow_diagonal=True),
        }, quick if scale < 4 else repeats)
        record("A* one-shot, defaults", medians, "hapf plan_astar (defaults)",
               f"hapf cost {one.cost:.6g}, {one.expansions} expansions; metrics computed on "
               f"first read (min clearance {one.metrics.min_clearance:.3g})")

    # The navigation function: the whole cost-to-goal field, then the path down it, as a
    # plain call. skimage's MCP_Geometric with no end cell is the same field under the
    # trapezoid objective (hapf's with corner cutting); its traceback is the path.
    if scale in (1, 2):
        nav_params = hapf.NavfnParams(cost_model="trapezoid", corner_cutting=True)

        def run_mcp_field() -> Any:
            mcp = MCP_Geometric(mcp_costs, fully_connected=True)
            cumulative, _ = mcp.find_costs([goal])
            return cumulative, mcp.traceback(start)

        nav = hapf.plan_navfn(occ, u, start, goal, nav_params)
        field, _ = run_mcp_field()
        reach = np.isfinite(nav.cost_to_goal)
        same_reach = bool((reach == np.isfinite(field)).all())
        rel = np.abs(nav.cost_to_goal[reach] - field[reach]) / np.maximum(field[reach], 1.0)
        medians = alternate({
            "hapf plan_navfn (defaults, trapezoid)": lambda: hapf.plan_navfn(
                occ, u, start, goal, nav_params),
            "MCP_Geometric, whole field": run_mcp_field,
        }, repeats)
        record("navigation function", medians, "hapf plan_navfn (defaults, trapezoid)",
               f"g(start) {nav.cost:.8g} against {field[start]:.8g}; the same reachable cells: "
               f"{same_reach}; max relative difference of the fields {rel.max():.1e}; "
               f"{nav.expansions} expansions")

    # Hybrid end to end.
    medians = alternate({"hapf": lambda: hapf.plan_hybrid(occ, start, goal, fp)}, repeats)
    record("hybrid end to end", medians, "hapf", f"expansions {bounded.expansions}")
    return rows


# Linux's own counters: clear_refs "5" resets the peak (VmHWM) to the current RSS, so
# the peak during the call minus the RSS before it is what the call added.
MEMORY_SCRIPT = textwrap.dedent("""
    import sys, numpy as np, hapf
    def status(key):
        for line in open("/proc/self/status"):
            if line.startswith(key + ":"):
                return int(line.split()[1]) * 1024
    s = int(sys.argv[1])
    m = hapf.paper_map(1)
    occ = np.ascontiguousarray(np.repeat(np.repeat(m.occupancy, s, 0), s, 1))
    start = (m.start[0] * s + s // 2, m.start[1] * s + s // 2)
    goal = (m.goal[0] * s + s // 2, m.goal[1] * s + s // 2)
    fp = hapf.FieldParams(attractive_gain=0.0025 / s**2, distance_scale=float(s))
    with open("/proc/self/clear_refs", "w") as f:
        f.write("5")
    before = status("VmRSS")
    r = hapf.plan_hybrid(occ, start, goal, fp)
    peak = status("VmHWM")
    print((peak - before) / occ.size, r.status.name)
""")


def memory_per_cell(scale: int) -> float:
    """Peak resident memory added by one end-to-end hybrid, per cell, in a fresh process."""
    done = subprocess.run([sys.executable, "-c", MEMORY_SCRIPT, str(scale)], check=True,
                          capture_output=True, text=True)
    return float(done.stdout.split()[0])


_control_arrays = threading.local()


def control_kernel() -> None:
    """The host control: np.sin over 16,384 float64 four times, on the calling thread's
    own arrays (128 KiB each, in its core's L2), about 1 ms; the GIL is released inside."""
    arrays = getattr(_control_arrays, "xy", None)
    if arrays is None:
        x = np.linspace(0.0, 100.0, 16384)
        arrays = _control_arrays.xy = (x, np.empty_like(x))
    x, y = arrays
    for _ in range(4):
        np.sin(x, out=y)


def control_round(pools: dict[int, ThreadPoolExecutor], calls: int = 16) -> dict[int, float]:
    """Seconds of ``calls`` control_kernel calls on each pool, by its number of threads."""
    seconds = {}
    for workers, pool in pools.items():
        t0 = time.perf_counter()
        list(pool.map(lambda _: control_kernel(), range(calls)))
        seconds[workers] = time.perf_counter() - t0
    return seconds


def batch_speedup(scale: int, runs: int) -> dict[str, float]:
    """Wall time of ``runs`` independent hybrid plans on 1 and on 2 threads, and in the same
    rounds the host control (``control_kernel``, 16 calls) on 1 and on 2 threads."""
    pr = problem(scale)

    def one(_: int) -> None:
        hapf.plan_hybrid(pr["occ"], pr["start"], pr["goal"], pr["fp"])

    hapf.set_num_threads(1)  # one core per plan, so that the threads are the parallelism
    times: dict[int, list[float]] = {1: [], 2: []}
    control: dict[int, list[float]] = {1: [], 2: []}
    try:
        with ThreadPoolExecutor(1) as one_pool, ThreadPoolExecutor(2) as two_pool:
            pools = {1: one_pool, 2: two_pool}
            for pool in pools.values():
                list(pool.map(one, range(4)))  # warm up
                list(pool.map(lambda _: control_kernel(), range(4)))
            # Alternating, medians; the four batches of a round in a seeded shuffled order,
            # as bench_threads.speedups() takes them (it says why).
            order = random.Random(5)
            batches = [(kind, workers) for kind in ("control", "plans") for workers in pools]
            for _ in range(5):
                order.shuffle(batches)
                for kind, workers in batches:
                    if kind == "control":
                        control[workers].append(control_round({workers: pools[workers]})[workers])
                        continue
                    t0 = time.perf_counter()
                    list(pools[workers].map(one, range(runs)))
                    times[workers].append(time.perf_counter() - t0)
    finally:
        hapf.set_num_threads(0)
    result = {f"{w} thread(s) s": statistics.median(ts) for w, ts in times.items()}
    result["speed-up"] = result["1 thread(s) s"] / result["2 thread(s) s"]
    result["host control speed-up"] = statistics.median(control[1]) / statistics.median(control[2])
    return result


def markdown(rows: list[dict[str, Any]], memory: dict[int, float], batch: dict[str, float]) -> str:
    lines = ["# hapf side by side", "",
             f"Machine: {os.cpu_count()} cores; {sys.platform}; Python {sys.version.split()[0]}; "
             "medians of alternating runs in one process (benchmarks/bench_peers.py).", "",
             "| task | scale | cells | contestant | median (ms) | hapf / contestant |",
             "|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['task']} | x{r['scale']} | {r['cells']:,} | {r['contestant']} | "
                     f"{r['median_ms']:.2f} | {r['hapf_ratio']:.3f} |")
    lines += ["", "## Agreement", ""]
    seen = set()
    for r in rows:
        key = (r["task"], r["scale"])
        if key not in seen:
            seen.add(key)
            lines.append(f"- {r['task']} x{r['scale']}: {r['agreement']}")
    lines += ["", "## Memory and batch", ""]
    for scale, per_cell in memory.items():
        lines.append(f"- Peak resident memory of one end-to-end hybrid at x{scale}: "
                     f"{per_cell:.1f} bytes per cell.")
    lines.append(f"- {int(batch['runs'])} independent hybrid plans at x{int(batch['scale'])}: "
                 f"{batch['1 thread(s) s']:.2f} s on 1 thread, {batch['2 thread(s) s']:.2f} s "
                 f"on 2 threads: {batch['speed-up']:.2f}x (the GIL is released in every call); "
                 f"the host control in the same rounds (benchmarks/bench_peers.py, "
                 f"control_kernel): {batch['host control speed-up']:.2f}x.")
    return "\n".join(lines) + "\n"


def plot(rows: list[dict[str, Any]], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    tasks = list(dict.fromkeys(r["task"] for r in rows))
    fig, axes = plt.subplots(1, len(tasks), figsize=(4.2 * len(tasks), 3.8))
    for ax, task in zip(np.atleast_1d(axes), tasks):
        for name in dict.fromkeys(r["contestant"] for r in rows if r["task"] == task):
            pts = [(r["cells"], r["median_ms"]) for r in rows
                   if r["task"] == task and r["contestant"] == name]
            ax.loglog(*zip(*pts), "o-", label=name)
        ax.set_title(task)
        ax.set_xlabel("cells")
        ax.set_ylabel("median ms")
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scales", type=int, nargs="+", default=[1, 2, 4, 8])
    parser.add_argument("--repeats", type=int, default=9)
    parser.add_argument("--out", type=Path, default=OUT)
    args = parser.parse_args()
    rows: list[dict[str, Any]] = []
    for scale in args.scales:
        print(f"scale x{scale} ...", file=sys.stderr, flush=True)
        rows += bench_scale(scale, args.repeats)
    memory = {max(args.scales): memory_per_cell(max(args.scales))}
    batch = batch_speedup(2, 24)
    batch.update(scale=2, runs=24)
    args.out.mkdir(parents=True, exist_ok=True)
    text = markdown(rows, memory, batch)
    (args.out / "peers.md").write_text(text)
    (args.out / "peers.json").write_text(json.dumps({"rows": rows, "memory_bytes_per_cell": memory,
                                                     "batch": batch}, indent=1))
    plot(rows, args.out / "peers.png")
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
