"""The host's two cores, each alone and both together: what issue 15's target 2 can show here.

    make bench            (or: .venv/bin/python benchmarks/bench_host.py [--seconds 40])

For about 40 s, cycles of 0.25 s windows: with the arithmetic kernel, core 0 alone, core 1
alone, both, and two threads that the OS scheduler places (as bench_threads.py's are);
then with the memory kernel, core 0 alone, core 1 alone and both. Each thread but the
unpinned two is pinned to its core (os.sched_setaffinity) and runs its kernel as often as
it can, on arrays of its own, the GIL released inside. No hapf code runs.
- arithmetic: bench_peers.control_kernel, np.sin over 16,384 float64 four times (128 KiB
  arrays, in the core's L2);
- memory: np.add over 262,144 float64 six times (2 MiB arrays, past the 1 MiB L2), a
  stand-in for the transform and the searches, which sweep arrays of that size.
A core's speed in a window is its kernels per second over the kernel's best single-core
window of the run. The gain of a cycle is two threads' kernels together over the mean of
the two cores alone: what two threads gain over one thread on whichever core it lands.

Why: bench_threads.py's host control gained 1.3x to 1.9x from one run to the next, and
two C++ threads of plan_hybrid 1.3x in one run and 1.9x in the next while an arithmetic
loop in the same rounds gained 2.0x each time. This tells whether that is two threads in
each other's way (a core fast alone and slow beside the other), each core's own speed
moving with the host's other work (slow alone as often as together), or the memory that
the two cores share.

Writes benchmarks/results/host.md, host.json and host.png.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_peers import OUT, control_kernel, write_results

WINDOW_S = 0.25
FULL_SPEED = 0.9  # a window at 90% of the run's best or more counts as full speed


_memory_arrays = threading.local()


def memory_kernel() -> None:
    """The memory kernel: np.add over 262,144 float64 (2 MiB) six times, on the calling
    thread's own arrays; the GIL is released inside."""
    arrays = getattr(_memory_arrays, "ab", None)
    if arrays is None:
        arrays = _memory_arrays.ab = (np.ones(262144), np.empty(262144))
    a, b = arrays
    for _ in range(6):
        np.add(a, 1.0, out=b)


KERNELS: dict[str, Callable[[], None]] = {"arithmetic": control_kernel, "memory": memory_kernel}


def _count(kernel: Callable[[], None], core: int | None, seconds: float, out: list[int],
           slot: int, go: threading.Barrier) -> None:
    """Pins the calling thread to ``core`` (None: leaves it to the OS scheduler), then counts
    calls of ``kernel`` for ``seconds``."""
    if core is not None:
        os.sched_setaffinity(0, {core})  # 0: the calling thread (Linux)
    kernel()  # its arrays made before the clock starts
    go.wait()
    n, end = 0, time.perf_counter() + seconds
    while time.perf_counter() < end:
        kernel()
        n += 1
    out[slot] = n


def window(kernel: Callable[[], None], cores: tuple[int | None, ...],
           seconds: float = WINDOW_S) -> list[float]:
    """Calls of ``kernel`` per second by one thread on each of ``cores`` (None: unpinned),
    run at once for ``seconds``."""
    counts = [0] * len(cores)
    go = threading.Barrier(len(cores))
    threads = [threading.Thread(target=_count, args=(kernel, core, seconds, counts, i, go))
               for i, core in enumerate(cores)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return [n / seconds for n in counts]


def measure(seconds: float) -> list[dict[str, float]]:
    """Cycles of windows for about ``seconds``: per kernel, core 0 alone, core 1 alone and
    both pinned; for the arithmetic one also two unpinned threads."""
    if len(os.sched_getaffinity(0)) < 2:
        raise SystemExit("bench_host needs two cores")
    c0, c1 = sorted(os.sched_getaffinity(0))[:2]
    cycles = []
    t0 = time.perf_counter()
    while time.perf_counter() - t0 < seconds:
        r = {"t_s": time.perf_counter() - t0}
        for name, kernel in KERNELS.items():
            (r[f"{name}_alone0"],) = window(kernel, (c0,))
            (r[f"{name}_alone1"],) = window(kernel, (c1,))
            r[f"{name}_both0"], r[f"{name}_both1"] = window(kernel, (c0, c1))
            if name == "arithmetic":
                r["arithmetic_free0"], r["arithmetic_free1"] = window(kernel, (None, None))
        cycles.append(r)
    for name in KERNELS:
        best = max(max(r[f"{name}_alone0"], r[f"{name}_alone1"]) for r in cycles)
        for r in cycles:
            for key in [k for k in r if k.startswith(name + "_")]:
                r[key] /= best
            one = 0.5 * (r[f"{name}_alone0"] + r[f"{name}_alone1"])
            r[f"{name}_gain"] = (r[f"{name}_both0"] + r[f"{name}_both1"]) / one
            if name == "arithmetic":
                r["unpinned_gain"] = (r["arithmetic_free0"] + r["arithmetic_free1"]) / one
    return cycles


def summary(cycles: list[dict[str, float]]) -> dict[str, Any]:
    """Medians, spreads and shares of the windows, per kernel."""
    out: dict[str, Any] = {"cycles": len(cycles)}
    for name in KERNELS:
        alone = [r[f"{name}_{k}"] for r in cycles for k in ("alone0", "alone1")]
        both = [r[f"{name}_{k}"] for r in cycles for k in ("both0", "both1")]
        gains = [r[f"{name}_gain"] for r in cycles]
        full = [r[f"{name}_gain"] for r in cycles
                if min(r[f"{name}_{k}"] for k in ("alone0", "alone1", "both0", "both1"))
                >= FULL_SPEED]
        out[name] = {
            "alone_median": statistics.median(alone), "alone_min": min(alone),
            "both_median": statistics.median(both), "both_min": min(both),
            "slow_alone_share": sum(x < FULL_SPEED for x in alone) / len(alone),
            "slow_both_share": sum(x < FULL_SPEED for x in both) / len(both),
            "gain_median": statistics.median(gains), "gain_min": min(gains),
            "gain_share_at_1_7": sum(g >= 1.7 for g in gains) / len(gains),
            "full_speed_cycles": len(full),
            "full_speed_gain_median": statistics.median(full) if full else None,
        }
    unpinned = [r["unpinned_gain"] for r in cycles]
    out["unpinned_gain_median"] = statistics.median(unpinned)
    out["unpinned_gain_share_at_1_7"] = sum(g >= 1.7 for g in unpinned) / len(unpinned)
    return out


def plot(cycles: list[dict[str, float]], path: Path) -> None:
    """Each core's speed alone and beside the other, and the gains of every cycle, per
    kernel, over time."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = [r["t_s"] for r in cycles]
    fig, axes = plt.subplots(3, 1, figsize=(9, 7.5), sharex=True)
    for ax, name in zip(axes, KERNELS):
        for key, style, label in (("alone0", "o-", "core 0 alone"),
                                  ("alone1", "s-", "core 1 alone"),
                                  ("both0", "o--", "core 0 beside core 1"),
                                  ("both1", "s--", "core 1 beside core 0")):
            ax.plot(t, [r[f"{name}_{key}"] for r in cycles], style, ms=3, lw=1, label=label)
        ax.axhline(FULL_SPEED, color="grey", lw=0.8, ls=":")
        ax.set_ylabel("speed / run's best")
        ax.set_title(f"{name} kernel on each vCPU, 0.25 s windows (no hapf code)")
        ax.legend(fontsize=7, ncol=4, loc="lower left")
    bottom = axes[2]
    bottom.plot(t, [r["arithmetic_gain"] for r in cycles], "k.-", lw=1, label="arithmetic, pinned")
    bottom.plot(t, [r["unpinned_gain"] for r in cycles], ".-", color="tab:purple", lw=1,
                label="arithmetic, unpinned")
    bottom.plot(t, [r["memory_gain"] for r in cycles], ".-", color="tab:green", lw=1,
                label="memory, pinned")
    bottom.axhline(1.7, color="red", lw=0.8, ls="--", label="issue 15's 1.7x")
    bottom.axhline(2.0, color="grey", lw=0.8, ls=":")
    bottom.set_title("two threads over one: the gain of each cycle")
    bottom.set_ylabel("2 threads / 1 thread")
    bottom.set_xlabel("time (s)")
    bottom.legend(fontsize=7, ncol=4, loc="lower left")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def markdown(s: dict[str, Any]) -> str:
    """host.md: the summary in words and one table."""
    def pct(x: float) -> str:
        return f"{100 * x:.0f}%"

    lines = [
        "# The host's two cores", "",
        f"{s['cycles']} cycles of 0.25 s windows (benchmarks/bench_host.py). Per kernel: "
        "core 0 alone, core 1 alone, both at once; for the arithmetic kernel also two "
        "threads the OS scheduler places. Each thread runs its kernel on arrays of its own, "
        "the GIL released (arithmetic: np.sin over 128 KiB, in L2; memory: np.add over "
        "2 MiB, past L2); no hapf code. Speeds are over the kernel's best single-core "
        f"window; a window at {pct(FULL_SPEED)} or more is at full speed. The gain is two "
        "threads' calls over the mean of the two cores alone. Figure: host.png.", "",
        "| kernel | a core alone: median (lowest) | below full speed | beside the other: "
        "median (lowest) | below full speed | gain: median (lowest) | cycles at 1.7x or more "
        "| gain with all four windows at full speed |",
        "|---|---|---|---|---|---|---|---|"]
    for name in KERNELS:
        k = s[name]
        full = (f"{k['full_speed_gain_median']:.2f}x ({k['full_speed_cycles']} cycles)"
                if k["full_speed_cycles"] else "no such cycle")
        lines.append(
            f"| {name} | {k['alone_median']:.2f} ({k['alone_min']:.2f}) | "
            f"{pct(k['slow_alone_share'])} | {k['both_median']:.2f} ({k['both_min']:.2f}) | "
            f"{pct(k['slow_both_share'])} | {k['gain_median']:.2f}x ({k['gain_min']:.2f}x) | "
            f"{pct(k['gain_share_at_1_7'])} | {full} |")
    lines += [
        "",
        f"- Two unpinned threads of the arithmetic kernel: gain median "
        f"{s['unpinned_gain_median']:.2f}x, {pct(s['unpinned_gain_share_at_1_7'])} of the "
        "cycles at 1.7x or more.",
        "- A core slow alone as often as beside the other is the host's other work, not two "
        "threads in each other's way; a memory gain below the arithmetic one in the same "
        "cycles is the memory the two cores share.", ""]
    return "\n".join(lines)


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
