"""Independent calls from 2 Python threads against 1, with default settings (issue 15).

    make bench            (or: .venv/bin/python benchmarks/bench_threads.py)

For plan_hybrid, plan_astar (on the Table 2 total field) and distance_transform on the
paper's map 1 at x1 and x2 (as in bench_peers.py): the wall time of 16 calls (32 for the
transform) on a pool of 1 thread and on a pool of 2, alternating, medians of 5 rounds.
The ratio is the 1-thread time over the 2-thread time: 2.0 would be perfect scaling.
hapf's own thread pool is left at its default (one thread per core). Writes
benchmarks/results/threads.md and threads.json.
"""

from __future__ import annotations

import statistics
import sys
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import hapf

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_peers import problem, write_results


def speedup(fn: Callable[[], Any], runs: int, rounds: int = 5) -> dict[str, float]:
    """Median wall time of ``runs`` calls on 1 and on 2 threads, and their ratio."""
    times: dict[int, list[float]] = {1: [], 2: []}
    with ThreadPoolExecutor(1) as one, ThreadPoolExecutor(2) as two:
        pools = {1: one, 2: two}
        for pool in pools.values():
            list(pool.map(lambda _: fn(), range(4)))  # warm up
        for _ in range(rounds):
            for workers, pool in pools.items():
                t0 = time.perf_counter()
                list(pool.map(lambda _: fn(), range(runs)))
                times[workers].append(time.perf_counter() - t0)
    t1, t2 = statistics.median(times[1]), statistics.median(times[2])
    return {"one_thread_s": t1, "two_threads_s": t2, "speedup": t1 / t2}


def calls(scale: int) -> dict[str, tuple[Callable[[], Any], int]]:
    """The calls measured at one scale, with how many make a batch."""
    p = problem(scale)
    occ, start, goal, fp = p["occ"], p["start"], p["goal"], p["fp"]
    u = hapf.potential_field(hapf.distance_transform(occ), goal, fp)
    return {
        "plan_hybrid": (lambda: hapf.plan_hybrid(occ, start, goal, fp), 16),
        "plan_astar": (lambda: hapf.plan_astar(occ, u, start, goal), 16),
        "distance_transform": (lambda: hapf.distance_transform(occ), 32),
    }


def main() -> int:
    rows = []
    for scale in (1, 2):
        for name, (fn, runs) in calls(scale).items():
            rows.append({"scale": scale, "call": name, "runs": runs, **speedup(fn, runs)})
    lines = ["# Two Python threads against one", "",
             "Default settings; medians of 5 alternating rounds (benchmarks/bench_threads.py).",
             "", "| call | scale | calls | 1 thread (s) | 2 threads (s) | speed-up |",
             "|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['call']} | x{r['scale']} | {r['runs']} | {r['one_thread_s']:.3f} | "
                     f"{r['two_threads_s']:.3f} | {r['speedup']:.2f}x |")
    text = "\n".join(lines) + "\n"
    write_results("threads", text, rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
