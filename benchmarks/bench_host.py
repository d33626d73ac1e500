"""The host's two cores, each alone and both together: what issue 15's target 2 can show here.

    make bench            (or: .venv/bin/python benchmarks/bench_host.py [--seconds 40])

For about 40 s, windows of 0.25 s in turn: core 0 alone, core 1 alone, both, and two
threads that the kernel places itself (as bench_threads.py's are). Each thread but the
last two is pinned to its core (os.sched_setaffinity); each runs bench_peers.control_kernel
(np.sin over 16,384 float64 four times, the GIL released, each thread on arrays of its
own) as often as it can. A core's speed in a window is its kernels per second over the
best single-core window of the run. No hapf code runs.

Why: bench_threads.py's host control, taken in the same rounds as hapf's calls, gained
1.3x to 1.9x from one run to the next, and two C++ threads of a pure arithmetic loop
1.6x in one minute and 2.0x in the next. This tells whether that is the two threads
getting in each other's way (a core fast alone and slow beside the other) or each core's
own speed moving with the host's other work (slow alone as often as together), and how
much the kernel's placement of two unpinned threads costs. The gain of a cycle is two
threads' kernels together over the mean of the two cores alone: what two threads gain over
one thread on whichever core it lands.

Writes benchmarks/results/host.md, host.json and host.png.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import threading
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_peers import OUT, control_kernel, write_results

WINDOW_S = 0.25
FULL_SPEED = 0.9  # a window at 90% of the run's best or more counts as full speed


def _count(core: int | None, seconds: float, out: list[int], slot: int,
           go: threading.Barrier) -> None:
    """Pins the calling thread to ``core`` (None: leaves it to the kernel), then counts
    control kernels for ``seconds``."""
    if core is not None:
        os.sched_setaffinity(0, {core})  # 0: the calling thread (Linux)
    control_kernel()  # its arrays made before the clock starts
    go.wait()
    n, end = 0, time.perf_counter() + seconds
    while time.perf_counter() < end:
        control_kernel()
        n += 1
    out[slot] = n


def window(cores: tuple[int | None, ...], seconds: float = WINDOW_S) -> list[float]:
    """Kernels per second of one thread on each of ``cores`` (None: unpinned), run at once
    for ``seconds``."""
    counts = [0] * len(cores)
    go = threading.Barrier(len(cores))
    threads = [threading.Thread(target=_count, args=(core, seconds, counts, i, go))
               for i, core in enumerate(cores)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return [n / seconds for n in counts]


def measure(seconds: float) -> list[dict[str, float]]:
    """Cycles of windows (core 0 alone, core 1 alone, both pinned, two unpinned) for about
    ``seconds``."""
    if len(os.sched_getaffinity(0)) < 2:
        raise SystemExit("bench_host needs two cores")
    cores = sorted(os.sched_getaffinity(0))[:2]
    cycles = []
    t0 = time.perf_counter()
    while time.perf_counter() - t0 < seconds:
        at = time.perf_counter() - t0
        (a0,), (a1,) = window((cores[0],)), window((cores[1],))
        b0, b1 = window(tuple(cores))
        f0, f1 = window((None, None))
        cycles.append({"t_s": at, "alone0": a0, "alone1": a1, "both0": b0, "both1": b1,
                        "free0": f0, "free1": f1})
    best = max(max(r["alone0"], r["alone1"]) for r in cycles)
    for r in cycles:
        for key in ("alone0", "alone1", "both0", "both1", "free0", "free1"):
            r[key] /= best
        one = 0.5 * (r["alone0"] + r["alone1"])
        r["gain"] = (r["both0"] + r["both1"]) / one
        r["unpinned_gain"] = (r["free0"] + r["free1"]) / one
    return cycles


def summary(cycles: list[dict[str, float]]) -> dict[str, Any]:
    """Medians, spreads and shares of the windows."""
    alone = [r[k] for r in cycles for k in ("alone0", "alone1")]
    both = [r[k] for r in cycles for k in ("both0", "both1")]
    gains = [r["gain"] for r in cycles]
    unpinned = [r["unpinned_gain"] for r in cycles]
    full = [r["gain"] for r in cycles
            if min(r["alone0"], r["alone1"], r["both0"], r["both1"]) >= FULL_SPEED]
    slow_alone = sum(x < FULL_SPEED for x in alone) / len(alone)
    slow_both = sum(x < FULL_SPEED for x in both) / len(both)
    return {
        "cycles": len(cycles),
        "alone_median": statistics.median(alone), "alone_min": min(alone),
        "both_median": statistics.median(both), "both_min": min(both),
        "slow_alone_share": slow_alone, "slow_both_share": slow_both,
        "gain_median": statistics.median(gains),
        "gain_share_at_1_7": sum(g >= 1.7 for g in gains) / len(gains),
        "unpinned_gain_median": statistics.median(unpinned),
        "unpinned_gain_share_at_1_7": sum(g >= 1.7 for g in unpinned) / len(unpinned),
        "full_speed_cycles": len(full),
        "full_speed_gain_median": statistics.median(full) if full else None,
    }


def plot(cycles: list[dict[str, float]], path: Path) -> None:
    """Each core's speed alone and together, and the gains of every cycle, over time."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = [r["t_s"] for r in cycles]
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(9, 5.5), sharex=True)
    for key, style, label in (("alone0", "o-", "core 0 alone"), ("alone1", "s-", "core 1 alone"),
                              ("both0", "o--", "core 0 beside core 1"),
                              ("both1", "s--", "core 1 beside core 0")):
        top.plot(t, [r[key] for r in cycles], style, ms=3, lw=1, label=label)
    top.axhline(FULL_SPEED, color="grey", lw=0.8, ls=":")
    top.set_ylabel("speed / run's best")
    top.set_title("np.sin control on each vCPU, 0.25 s windows (no hapf code)")
    top.legend(fontsize=7, ncol=4, loc="lower left")
    bottom.plot(t, [r["gain"] for r in cycles], "k.-", lw=1, label="pinned")
    bottom.plot(t, [r["unpinned_gain"] for r in cycles], ".-", color="tab:purple", lw=1,
                label="unpinned (the kernel places them)")
    bottom.axhline(1.7, color="red", lw=0.8, ls="--", label="issue 15's 1.7x")
    bottom.axhline(2.0, color="grey", lw=0.8, ls=":")
    bottom.set_ylabel("2 threads / 1 thread")
    bottom.set_xlabel("time (s)")
    bottom.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def markdown(s: dict[str, Any]) -> str:
    """host.md: the summary in words and one table."""
    pct = lambda x: f"{100 * x:.0f}%"  # noqa: E731
    return "\n".join([
        "# The host's two cores", "",
        f"{s['cycles']} cycles of 0.25 s windows (benchmarks/bench_host.py): core 0 alone, "
        "core 1 alone, both at once, then two threads the kernel places itself; each "
        "thread runs the host control (np.sin, the GIL released, no hapf code). Speeds "
        "are over the run's best single-core window; a window at "
        f"{pct(FULL_SPEED)} or more is at full speed. The gain is two threads' kernels "
        "over the mean of the two cores alone. Figure: host.png.", "",
        "| | median | lowest | windows below full speed |",
        "|---|---|---|---|",
        f"| a core alone | {s['alone_median']:.2f} | {s['alone_min']:.2f} | "
        f"{pct(s['slow_alone_share'])} |",
        f"| a core beside the other | {s['both_median']:.2f} | {s['both_min']:.2f} | "
        f"{pct(s['slow_both_share'])} |", "",
        f"- Gain of two pinned threads over one: median {s['gain_median']:.2f}x; "
        f"{pct(s['gain_share_at_1_7'])} of the cycles at 1.7x or more.",
        f"- Gain of two unpinned threads over one: median {s['unpinned_gain_median']:.2f}x; "
        f"{pct(s['unpinned_gain_share_at_1_7'])} of the cycles at 1.7x or more.",
        f"- In the {s['full_speed_cycles']} cycles with all four pinned windows at full speed: "
        + (f"median {s['full_speed_gain_median']:.2f}x." if s["full_speed_cycles"] else "none."),
        "- A core slow alone as often as beside the other is the host's other work, not "
        "two threads in each other's way.", ""])


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=40.0)
    args = parser.parse_args()
    cycles = measure(args.seconds)
    s = summary(cycles)
    write_results("host", markdown(s), [{"summary": s}, *cycles])
    plot(cycles, OUT / "host.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
