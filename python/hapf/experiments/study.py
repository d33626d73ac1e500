"""The study on trap maps: every method on the trap suite, success with its confidence,
path quality against the optimum, and what the rows show.

:func:`run_study` draws N start/goal pairs per map of :func:`hapf.maps.trap_suite` (the
map's own pair first, then seeded random free cells; only pairs that plain A* can reach
count), runs every method variant on every pair through the sweep engine (processes or
Dask, with progress), and writes:

- ``rows.csv`` / ``rows.json``: one row per run;
- ``summary.csv`` / ``summary.json``: per method variant, the success rate with its
  Wilson 95 % interval, path length over the optimal (plain A*) length, min and mean
  clearance, smoothness and time, overall and per family;
- ``success_by_family.png`` and ``length_vs_clearance.png``;
- ``results.md``: the table, and sentences each decided from the rows.
"""

from __future__ import annotations

import math
import os
import statistics
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

import hapf_cpp
from hapf import planners
from hapf.experiments.sweeps import Task, sweep
from hapf.experiments.tables import markdown_table, write_rows, write_text
from hapf.maps import traps as trap_maps

#: The method variants of the study: (method, params), every registered planner. APF
#: and each of its escapes run on the paper's Table 1 fields (its APF setting) and on
#: Table 2's (its hybrid setting), whose repulsion reaches 20 cells instead of 100.
VARIANTS: tuple[tuple[str, dict[str, Any]], ...] = (
    *((method, fields) for method in ("apf", *(f"apf+{e}" for e in planners.ESCAPES))
      for fields in ({}, {"fields": "table2"})),
    ("astar", {}),
    ("navfn", {}),
    ("navfn", {"descent": "gradient"}),
    ("hybrid", {"cost_model": "additive", "potential": "total"}),
    ("hybrid", {"cost_model": "length_weighted", "potential": "total"}),
    ("hybrid", {"cost_model": "trapezoid", "potential": "total"}),
    ("hybrid", {"cost_model": "length_weighted", "potential": "repulsive"}),
)


def wilson_interval(
    successes: int, trials: int, z: float = 1.959963984540054
) -> tuple[float, float]:
    """The Wilson score interval of a success rate (95 % by default); (0, 1) for no trials."""
    if trials == 0:
        return 0.0, 1.0
    p = successes / trials
    centre = (p + z * z / (2 * trials)) / (1 + z * z / trials)
    spread = math.sqrt(p * (1 - p) / trials + z * z / (4 * trials * trials))
    half = z * spread / (1 + z * z / trials)
    return max(0.0, centre - half), min(1.0, centre + half)


def outcome_rates(statuses: Sequence[str]) -> dict[str, float]:
    """The success, collision and timeout rates of episodes' statuses, each with its
    Wilson 95 % interval (``success_rate``, ``success_low``, ``success_high``, ...). A run
    that stopped short of the goal without a collision counts as a timeout, as BARN and
    CrowdNav know only these three; so the rates sum to 1."""
    n = len(statuses)
    counts = {"success": sum(s == "REACHED" for s in statuses),
              "collision": sum(s == "COLLISION" for s in statuses)}
    counts["timeout"] = n - counts["success"] - counts["collision"]
    out: dict[str, float] = {}
    for name, k in counts.items():
        low, high = wilson_interval(k, n)
        out.update({f"{name}_rate": k / n if n else 0.0, f"{name}_low": low,
                    f"{name}_high": high})
    return out


Pair = tuple[tuple[int, int], tuple[int, int]]


def study_pairs(trap: trap_maps.TrapMap, count: int, seed: int) -> list[Pair]:
    """The map's own pair, then seeded random pairs of free cells that A* connects."""
    pairs = [(trap.start, trap.goal)]
    occupancy = np.asarray(trap.grid.occupancy)
    free = np.argwhere(~occupancy)
    rng = np.random.default_rng([seed, trap_maps.FAMILIES.index(trap.family), 7])
    for _ in range(100 * count):
        if len(pairs) >= count:
            break
        a, b = (tuple(int(v) for v in free[i]) for i in rng.integers(len(free), size=2))
        if a != b and hapf_cpp.reachable(occupancy, a)[b]:
            pairs.append((a, b))
    return pairs[:count]


def study_tasks(seed: int = 0, pairs_per_map: int = 5,
                families: Sequence[str] | None = None,
                variants: Sequence[tuple[str, dict[str, Any]]] = VARIANTS) -> list[Task]:
    """Every (map, pair, variant) of the study, maps named ``trap:<family>:<seed>``."""
    for method, _ in variants:
        planners.get(method)
    tasks = []
    for family in families or trap_maps.FAMILIES:
        trap = trap_maps.trap_map(family, seed)
        spec = f"trap:{family}:{seed}"
        for start, goal in study_pairs(trap, pairs_per_map, seed):
            for method, params in variants:
                tasks.append(Task(spec, start, goal, method, tuple(sorted(params.items()))))
    return tasks


def _family(row: dict[str, Any]) -> str:
    return row["map"].split(":")[1]


def summarize(rows: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per variant (and per variant and family): success with its Wilson interval, and the
    means of length over the optimum, clearance and smoothness over the successes."""
    optimal = {(r["map"], tuple(r["start"]), tuple(r["goal"])): r["path_length"]
               for r in rows if r["method"] == "astar" and r["reached"]}
    groups: dict[tuple[str, str], list[dict[str, Any]]] = {}
    for r in rows:
        if (r["map"], tuple(r["start"]), tuple(r["goal"])) not in optimal:
            continue  # a pair A* cannot reach does not count
        for family in ("all", _family(r)):
            groups.setdefault((r["variant"], family), []).append(r)
    out = []
    for (variant, family), group in groups.items():
        won = [r for r in group if r["reached"]]
        low, high = wilson_interval(len(won), len(group))

        def mean(key: str, values: list[dict[str, Any]] = won) -> float | None:
            return statistics.fmean(r[key] for r in values) if values else None

        out.append({
            "variant": variant, "family": family, "runs": len(group), "successes": len(won),
            "success_rate": len(won) / len(group), "success_low": low, "success_high": high,
            "length_ratio": statistics.fmean(
                r["path_length"] / optimal[(r["map"], tuple(r["start"]), tuple(r["goal"]))]
                for r in won) if won else None,
            "min_clearance": mean("min_clearance"), "mean_clearance": mean("mean_clearance"),
            "smoothness": mean("smoothness"),
            "time_ms": statistics.median(r["time_ms"] for r in group),
            "collision_free": all(r["collision_free"] for r in won),
            # The escapes' share of APF's steps, over every run (None for searches).
            "escape_step_share": _share(group),
        })
    return out


def _share(rows: Sequence[dict[str, Any]]) -> float | None:
    steps = [(r.get("escape_steps"), r.get("iterations")) for r in rows]
    total = sum(i for e, i in steps if e is not None and i)
    return sum(e for e, i in steps if e is not None and i) / total if total else None


def findings(summary: Sequence[dict[str, Any]]) -> list[str]:
    """Sentences on what the summary shows, each decided from it."""
    overall = {s["variant"]: s for s in summary if s["family"] == "all"}
    out = []
    for name in sorted(overall):
        s = overall[name]
        out.append(f"{name} reaches {s['successes']} of {s['runs']} reachable pairs "
                   f"({100 * s['success_rate']:.0f} %, 95 % interval "
                   f"{100 * s['success_low']:.0f}-{100 * s['success_high']:.0f} %).")
    complete = [n for n, s in overall.items() if s["successes"] == s["runs"]]
    if complete:
        out.append(f"Reaching every reachable pair: {', '.join(sorted(complete))}.")
    apf = overall.get("apf")
    if apf:
        trapped = sorted({s["family"] for s in summary
                          if s["variant"] == "apf" and s["family"] != "all"
                          and s["success_rate"] < 1.0})
        out.append(f"APF fails somewhere on {len(trapped)} of {len(trap_maps.FAMILIES)} "
                   f"families: {', '.join(trapped) or 'none'}.")
    escapes = sorted((s for n, s in overall.items() if n.startswith("apf+")),
                     key=lambda s: (-s["success_rate"], s["variant"]))
    if escapes:
        best = escapes[0]
        high = [s["variant"] for s in escapes if s["success_rate"] >= 0.9]
        out.append(f"Among APF's escapes, {best['variant']} reaches the most pairs "
                   f"({100 * best['success_rate']:.0f} %); "
                   + (f"{len(high)} of {len(escapes)} escape variants reach 90 % or more: "
                      f"{', '.join(high)}." if high
                      else f"none of the {len(escapes)} escape variants reaches 90 %."))
        share = best.get("escape_step_share")
        if share is not None:
            out.append(f"{best['variant']} spends {100 * share:.0f} % of its steps escaping; "
                       "the rest is APF's descent.")
    collided = [n for n, s in overall.items() if not s["collision_free"]]
    out.append("Every reported success is collision-free." if not collided
               else f"Successes that collide: {', '.join(sorted(collided))}.")
    # Quality compares like with like: only methods that reach every pair, on the same pairs.
    fair = [overall[n] for n in complete if overall[n]["min_clearance"] is not None]
    if len(fair) > 1:
        safest = max(fair, key=lambda s: s["min_clearance"])
        shortest = min(fair, key=lambda s: s["length_ratio"])
        out.append(f"Among the methods that reach every pair, {safest['variant']} keeps the most "
                   f"clearance ({safest['min_clearance']:.1f} cells on average) and "
                   f"{shortest['variant']} has the shortest paths "
                   f"({shortest['length_ratio']:.3f} times the 8-connected optimum).")
    below = sorted(n for n, s in overall.items()
                   if s["length_ratio"] is not None and s["length_ratio"] < 1.0)
    if below:
        out.append(f"{', '.join(below)} move at any angle, so their paths can be shorter than "
                   "the optimum over 8-connected moves (a ratio below 1).")
    return out


TABLE = (("method", "variant"), ("success", "success_rate"), ("95 % low", "success_low"),
         ("95 % high", "success_high"), ("length / optimal", "length_ratio"),
         ("min clear.", "min_clearance"), ("mean clear.", "mean_clearance"),
         ("smoothness", "smoothness"), ("escape steps", "escape_step_share"),
         ("time (ms)", "time_ms"))


def _figures(summary: Sequence[dict[str, Any]], out: Path) -> list[Path]:
    import matplotlib.pyplot as plt

    from hapf.plotting import save_figure

    variants = sorted({s["variant"] for s in summary})
    families = [f for f in trap_maps.FAMILIES if any(s["family"] == f for s in summary)]
    rate = {(s["variant"], s["family"]): s["success_rate"] for s in summary}
    fig, ax = plt.subplots(figsize=(10, 4.5))
    image = ax.imshow([[rate.get((v, f), np.nan) for f in families] for v in variants],
                      vmin=0, vmax=1, cmap="viridis", aspect="auto")
    ax.set_xticks(range(len(families)), families, rotation=30, ha="right")
    ax.set_yticks(range(len(variants)), variants)
    fig.colorbar(image, ax=ax, label="success rate")
    ax.set_title("Success rate by family and method (reachable pairs only)")
    paths = [save_figure(fig, out / "success_by_family.png")]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for s in summary:
        if s["family"] == "all" and s["length_ratio"] is not None:
            ax.plot(s["min_clearance"], s["length_ratio"], "o")
            ax.annotate(s["variant"], (s["min_clearance"], s["length_ratio"]), fontsize=7)
    ax.set_xlabel("mean minimum clearance (cells)")
    ax.set_ylabel("path length / optimal length")
    ax.set_title("The clearance-length trade-off on the trap suite")
    paths.append(save_figure(fig, out / "length_vs_clearance.png"))
    return paths


def run_study(
    out_dir: str | os.PathLike[str],
    *,
    seed: int = 0,
    pairs_per_map: int = 5,
    families: Sequence[str] | None = None,
    variants: Sequence[tuple[str, dict[str, Any]]] = VARIANTS,
    **sweep_options: Any,
) -> list[Path]:
    """Run the study into ``out_dir`` and return the files written.

    ``sweep_options`` go to :func:`hapf.experiments.sweeps.sweep` (``workers``, ``engine``,
    ``scheduler``, ``progress``).
    """
    out = Path(out_dir)
    tasks = study_tasks(seed, pairs_per_map, families, variants)
    rows = list(sweep(tasks, **sweep_options))
    summary = summarize(rows)
    written = write_rows(rows, out / "rows")
    written += write_rows(summary, out / "summary", columns=list(summary[0]) if summary else
                          ["variant"])
    written += _figures(summary, out)
    overall = sorted((s for s in summary if s["family"] == "all"), key=lambda s: s["variant"])
    lines = ["# Study on the trap suite", "",
             f"Seed {seed}, {pairs_per_map} start/goal pairs per map, "
             f"{len({r['map'] for r in rows})} maps, {len(rows)} runs. Only pairs that plain A* "
             "reaches count. Length is over the optimal (plain A*) length; clearances in cells; "
             "times vary between runs.", "", *markdown_table(overall, TABLE), "",
             "## What it shows", ""]
    lines += [f"- {sentence}" for sentence in findings(summary)]
    written.append(write_text("\n".join(lines) + "\n", out / "results.md"))
    return written
