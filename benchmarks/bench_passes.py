"""plan_hybrid end to end against the memory floor, with its split (issue 15, target 3).

    make bench            (or: .venv/bin/python benchmarks/bench_passes.py [--scales 8])

The unit is one memory pass: ``np.add(a, 1.0, out=b)`` on float64 arrays of the map's
shape, b already written once (no page faults), timed in the same round as everything
else. On the paper's map 1 at scale s (as in bench_peers.py, Table 2 field scaled), each
round times, one after the other:

- the pass;
- ``plan_hybrid(occ, start, goal, fp)`` end to end (default parameters);
- its parts called one by one: ``distance_transform``, ``potential_field`` (total),
  the search (a fresh ``AStarPlanner`` with ``compute_metrics=False`` planning with the
  attractive bound, as plan_hybrid does) and the path's metrics (``path_metrics``).

plan_hybrid builds no field (its search computes U where it reads it, and the result
builds the field when first asked), so it costs less than the sum of its parts. Each
figure is the median over the rounds of its time divided by that round's pass. Writes
benchmarks/results/passes.md and passes.json.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

import hapf

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_peers import problem, write_results


def timed(fn: Callable[[], Any]) -> float:
    """Seconds for one call of ``fn``."""
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0


def bench_scale(scale: int, rounds: int) -> dict[str, Any]:
    p = problem(scale)
    occ, start, goal, fp = p["occ"], p["start"], p["goal"], p["fp"]
    a = np.random.default_rng(0).random(occ.shape)
    b = np.empty_like(a)
    distance = hapf.distance_transform(occ)
    field = hapf.potential_field(distance, goal, fp)
    quiet = hapf.AStarParams(compute_metrics=False)
    reference = hapf.plan_hybrid(occ, start, goal, fp)
    path = reference.path

    def search() -> None:
        planner = hapf.AStarPlanner(occ, field, quiet)
        r = planner.plan(start, goal, attractive_gain=fp.attractive_gain)
        if r.cost != reference.cost:
            raise AssertionError(f"x{scale}: the search's cost {r.cost} is not plan_hybrid's")

    parts: dict[str, Callable[[], Any]] = {
        "pass": lambda: np.add(a, 1.0, out=b),
        "plan_hybrid": lambda: hapf.plan_hybrid(occ, start, goal, fp),
        "distance_transform": lambda: hapf.distance_transform(occ),
        "potential_field": lambda: hapf.potential_field(distance, goal, fp),
        "search": search,
        "path_metrics": lambda: hapf.path_metrics(path, distance, field),
    }
    for fn in parts.values():  # warm up: buffers mapped, pools filled
        fn()
        fn()
    seconds: dict[str, list[float]] = {name: [] for name in parts}
    passes: dict[str, list[float]] = {name: [] for name in parts}
    for _ in range(rounds):
        this = {name: timed(fn) for name, fn in parts.items()}
        for name, t in this.items():
            seconds[name].append(t)
            passes[name].append(t / this["pass"])
    row: dict[str, Any] = {"scale": scale, "cells": int(occ.size), "rounds": rounds,
                           "expansions": int(reference.expansions)}
    for name in parts:
        row[f"{name}_ms"] = 1e3 * statistics.median(seconds[name])
        row[f"{name}_passes"] = statistics.median(passes[name])
    return row


def markdown(rows: list[dict[str, Any]]) -> str:
    lines = ["# plan_hybrid against the memory floor", "",
             "Medians over rounds of time / that round's float64 pass "
             "(benchmarks/bench_passes.py).", "",
             "| scale | cells | pass ms | plan_hybrid ms | plan_hybrid passes | "
             "EDT | field | search | path |", "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(
            f"| x{r['scale']} | {r['cells']:,} | {r['pass_ms']:.1f} | {r['plan_hybrid_ms']:.1f} | "
            f"**{r['plan_hybrid_passes']:.2f}** | {r['distance_transform_passes']:.2f} | "
            f"{r['potential_field_passes']:.2f} | {r['search_passes']:.2f} | "
            f"{r['path_metrics_passes']:.3f} |")
    lines += ["", "EDT, field, search and path are the parts called one by one, in passes; "
              "plan_hybrid computes U where its search reads it and builds no field."]
    return "\n".join(lines) + "\n"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scales", type=int, nargs="+", default=[8])
    parser.add_argument("--rounds", type=int, default=15)
    args = parser.parse_args()
    rows = []
    for scale in args.scales:
        print(f"scale x{scale} ...", file=sys.stderr, flush=True)
        rows.append(bench_scale(scale, args.rounds))
    text = markdown(rows)
    write_results("passes", text, rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
