"""Independent calls from 2 Python threads against 1, with default settings (issue 15).

    make bench            (or: .venv/bin/python benchmarks/bench_threads.py)

For plan_hybrid, plan_astar (on the Table 2 total field) and distance_transform on the
paper's map 1 at x1 and x2 (as in bench_peers.py): the wall time of 16 calls (32 for the
transform) on a pool of 1 thread and on a pool of 2, alternating, over 9 rounds. The
speed-up is the 1-thread time over the 2-thread time, round by round, and its median:
2.0 would be perfect scaling. Why paired: on this project's 2-core host the second
core's speed moved from minute to minute (two processes of the same transform ran at
the same speed, then one at half of it, in consecutive runs), and a ratio of two
medians taken at different moments mixed those states. Why every round visits the six
calls in turn: the host's cores slow down for seconds at a time (bench_host.py), and with
each call's rounds run back to back one slow stretch fell on one call; visited in turn,
every call's rounds spread over the whole run and meet the same host. Within a call's
round, its batches come in a seeded shuffled order (see speedups()).
hapf's own thread pool is left at its default (one thread per core): that is issue 15's
figure.

The same rounds also run with ``set_num_threads(1)`` (every call on its caller's thread),
interleaved with the default ones, to tell apart what limits the default figure:
- ``serial speed-up``: what two callers gain on this host when no call is parallel;
- ``p``: a lone caller's gain from the pool (serial 1-thread time over default 1-thread
  time). Two callers that each run serially gain at most 2 / p over one caller that has
  the pool, so the default speed-up can reach 1.7 only where p <= 1.18;
- ``2 threads, default / serial``: the time of two callers with the pool at its default
  over their time with it off. Near 1 or below, concurrent callers are not slowed by the
  pool: it yields to them. Well above 1, its workers fight the callers for the cores.
- ``host control``: in the same rounds, the same 1- and 2-thread pools run a numpy kernel
  that releases the GIL and stays in each core's L2 cache (bench_peers.control_kernel:
  np.sin over 16,384 float64, each thread on arrays of its own). It has no shared data,
  no allocation and no hapf code: what it gains is what this host gives two busy threads
  at that moment. Why it is there: on this project's 2-core VM two C++ threads of a pure
  arithmetic loop gained 1.6x in one minute and 2.0x in the next, and a ratio of hapf's
  alone cannot tell such a minute from a fault of hapf's.

Writes benchmarks/results/threads.md and threads.json.
"""

from __future__ import annotations

import random
import statistics
import sys
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import hapf

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_peers import control_kernel, control_round, problem, write_results


def batch(pool: ThreadPoolExecutor, fn: Callable[[], Any], calls: int) -> None:
    """``calls`` calls of ``fn`` on ``pool``, waited for."""
    list(pool.map(lambda _: fn(), range(calls)))


def speedups(cells: dict[str, tuple[Callable[[], Any], int]],
             rounds: int = 9) -> dict[str, dict[str, float]]:
    """For each cell (a call and its batch size): median wall times of its batch on 1 and on
    2 threads, with hapf's pool at its default and with it off (``set_num_threads(1)``),
    and the host control (``control_kernel``) on 1 and on 2 threads. Every round visits
    the cells in turn; within a cell's round the three blocks (control, default, serial)
    and, in each, the one- and two-thread batches come in a shuffled order."""
    settings = {"default": 0, "serial": 1}
    order = random.Random(15)
    times: dict[str, dict[tuple[str, int], list[float]]] = {
        cell: {(name, workers): [] for name in (*settings, "control") for workers in (1, 2)}
        for cell in cells}
    with ThreadPoolExecutor(1) as one, ThreadPoolExecutor(2) as two:
        pools = {1: one, 2: two}
        try:
            for fn, _ in cells.values():
                for threads in settings.values():
                    hapf.set_num_threads(threads)
                    for pool in pools.values():
                        batch(pool, fn, 4)  # warm up
            for pool in pools.values():
                list(pool.map(lambda _: control_kernel(), range(4)))
            for _ in range(rounds):
                for cell, (fn, runs) in cells.items():
                    t = times[cell]
                    # Why a whole batch on each pool first, untimed: the calls before were
                    # another call's, and the memory for this call's results was faulted
                    # in again after them. Without it the first timed batch of every
                    # call, the default one-thread one, took 70 to 336 page faults a
                    # call, and the others 0 to 8; in runs 16 and 17 that made the
                    # transform's one-thread batches 1.12x to 1.19x slower with the pool
                    # at its default than with it off (p 0.84 to 0.90), though both run
                    # the same serial transform, and its speed-up read 2.0x to 2.2x.
                    hapf.set_num_threads(0)
                    for pool in pools.values():
                        batch(pool, fn, runs)
                    # Why shuffled (seeded, as bench_peers.alternate does): in six runs of
                    # a script that timed four or five fixed orders of these batches in
                    # turn, this harness's fixed order (control, then each setting's one-
                    # and two-thread batches) gave the lowest speed-up each time, 0.06 to
                    # 0.29 below the next order (distance_transform and plan_hybrid at x1
                    # and x2), in other runs none. A fixed order would carry such an
                    # effect into every round; shuffled, the rounds spread it.
                    blocks = ["control", *settings]
                    order.shuffle(blocks)
                    for name in blocks:
                        workers_order = list(pools)
                        order.shuffle(workers_order)
                        if name != "control":
                            hapf.set_num_threads(settings[name])
                        for workers in workers_order:
                            if name == "control":
                                seconds = control_round({workers: pools[workers]})[workers]
                            else:
                                t0 = time.perf_counter()
                                batch(pools[workers], fn, runs)
                                seconds = time.perf_counter() - t0
                            t[name, workers].append(seconds)
        finally:
            hapf.set_num_threads(0)
    return {cell: summary(t) for cell, t in times.items()}


def summary(times: dict[tuple[str, int], list[float]]) -> dict[str, float]:
    """One cell's medians and paired ratios."""
    m = {key: statistics.median(ts) for key, ts in times.items()}

    def paired(a: tuple[str, int], b: tuple[str, int]) -> float:
        return statistics.median(x / y for x, y in zip(times[a], times[b]))

    p = paired(("serial", 1), ("default", 1))
    return {"one_thread_s": m["default", 1], "two_threads_s": m["default", 2],
            "speedup": paired(("default", 1), ("default", 2)),
            "serial_one_thread_s": m["serial", 1], "serial_two_threads_s": m["serial", 2],
            "serial_speedup": paired(("serial", 1), ("serial", 2)),
            "lone_caller_p": p, "bound": 2.0 / p,
            "two_threads_default_over_serial": paired(("default", 2), ("serial", 2)),
            "host_control_speedup": paired(("control", 1), ("control", 2))}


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
    cells = {(scale, name): cell for scale in (1, 2) for name, cell in calls(scale).items()}
    results = speedups(cells)
    rows = [{"scale": scale, "call": name, "runs": cells[scale, name][1], **r}
            for (scale, name), r in results.items()]
    lines = ["# Two Python threads against one", "",
             "9 alternating rounds (benchmarks/bench_threads.py), each visiting the six calls",
             "in turn, each call's batches in a shuffled order: times are medians, ratios",
             "medians of the rounds' ratios. Issue 15's",
             "figure is the speed-up with default settings; the serial columns are the same",
             "calls with `set_num_threads(1)`, in the same rounds. p is a lone caller's gain",
             "from the pool, 2 / p the most two serial callers can gain over it, and the last",
             "column but one two callers' time with the pool at its default over their time",
             "with it off. The host control is a numpy kernel with the GIL released and",
             "nothing shared (np.sin in each core's L2 cache), on the same pools in the same",
             "rounds: what this host gave two busy threads in those minutes (bench_host.py",
             "follows each core's speed on its own).",
             "",
             "| call | scale | calls | 1 thread (s) | 2 threads (s) | speed-up "
             "| serial speed-up | p | 2 / p | 2 threads, default / serial | host control |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['call']} | x{r['scale']} | {r['runs']} | {r['one_thread_s']:.3f} | "
                     f"{r['two_threads_s']:.3f} | {r['speedup']:.2f}x | "
                     f"{r['serial_speedup']:.2f}x | {r['lone_caller_p']:.2f} | "
                     f"{r['bound']:.2f} | {r['two_threads_default_over_serial']:.2f} | "
                     f"{r['host_control_speedup']:.2f}x |")
    text = "\n".join(lines) + "\n"
    write_results("threads", text, rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
