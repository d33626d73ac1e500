"""Changing maps: incremental updates and D* Lite against recomputing from scratch, in one process.

    make bench            (or: .venv/bin/python benchmarks/bench_dynamic.py [--scales 1 8])

The workload of issue 13: the paper's map 1 at scale s (as in bench_peers.py, Table 2
field scaled with the map). A disc of radius 5 s cells moves 2 s cells per update across
the hybrid's path, 50 updates. Each update, in turn within the step:

- incremental: DynamicMap.update(occupied=..., free=...) of the cells the move takes and
  frees, then DynamicFields.update() (distance cap = the field's reach, 20 s cells);
- from scratch: distance_transform + potential_field of the same occupancy;
- replan: Replanner.plan(start) (its fields, then the D* Lite repair);
- from scratch: plan_hybrid(occupancy, start, goal), whose cost must equal the replan's.

Writes benchmarks/results/dynamic.md and dynamic.json.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

import hapf
from hapf.sim import obstacles

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_peers import OUT, problem


def crossing(path: np.ndarray, scale: int, steps: int) -> list[tuple[float, float]]:
    """Disc centres crossing the path at its middle, perpendicular to it, 2 s cells apart."""
    mid = len(path) // 2
    a, b = path[max(0, mid - 5)], path[min(len(path) - 1, mid + 5)]
    tangent = (b - a) / np.linalg.norm(b - a)
    normal = np.array([-tangent[1], tangent[0]])
    centre = path[mid].astype(float)
    half = steps // 2
    return [tuple(centre + normal * 2 * scale * (k - half)) for k in range(steps + 1)]


def percentile(values: list[float], q: float) -> float:
    return float(np.percentile(np.asarray(values), q))


def bench_scale(scale: int, steps: int) -> dict[str, Any]:
    p = problem(scale)
    occ, start, goal, fp = p["occ"], p["start"], p["goal"], p["fp"]
    # The repulsion's reach in cells (rho = rho0): the distance cap that keeps fields exact.
    reach = (fp.influence_distance - fp.distance_offset) * fp.distance_scale
    path = np.asarray(hapf.plan_hybrid(occ, start, goal, fp).path)
    centres = crossing(path, scale, steps)
    radius = 5.0 * scale
    dmap = hapf.DynamicMap(occ, distance_cap=reach)
    fields = hapf.DynamicFields(dmap, goal, fp)
    planner = hapf.Replanner(dmap, goal, field_params=fp)
    first = planner.plan(start)
    static = occ.copy()
    current = obstacles.disc_cells(centres[0], radius, occ.shape)
    current = current[~static[current[:, 0], current[:, 1]]]
    dmap.set_occupied(current)
    fields.update()
    planner.plan(start)
    t: dict[str, list[float]] = {"update": [], "full": [], "replan": [], "scratch": []}
    repaired = 0
    worst = 0.0
    first_path = {tuple(c) for c in np.asarray(first.path)}
    on_path: list[bool] = []
    for centre in centres[1:]:
        nxt = obstacles.disc_cells(centre, radius, occ.shape)
        nxt = nxt[~static[nxt[:, 0], nxt[:, 1]]]
        taken, freed = obstacles.move(current, nxt, occ.shape)
        current = nxt
        t0 = time.perf_counter()
        dmap.update(occupied=taken, free=freed)
        fields.update()
        t1 = time.perf_counter()
        now = np.array(dmap.occupancy)
        t2 = time.perf_counter()
        d = hapf.distance_transform(now)
        hapf.potential_field(d, goal, fp)
        t3 = time.perf_counter()
        got = planner.plan(start)
        t4 = time.perf_counter()
        want = hapf.plan_hybrid(now, start, goal, fp)
        t5 = time.perf_counter()
        t["update"].append(t1 - t0)
        t["full"].append(t3 - t2)
        t["replan"].append(t4 - t3)
        t["scratch"].append(t5 - t4)
        repaired += got.repaired
        on_path.append(bool(first_path & set(map(tuple, current))))
        if got.status != want.status or (want.status == hapf.PlanStatus.REACHED
                                         and abs(got.cost - want.cost) > 1e-9 * want.cost):
            raise AssertionError(f"x{scale}: replan {got} differs from {want}")
        worst = max(worst, abs(got.cost - want.cost) / want.cost)
    med = {k: statistics.median(v) for k, v in t.items()}
    per_step = [a + b for a, b in zip(t["update"], t["replan"])]
    return {
        "scale": scale, "cells": int(occ.size), "steps": steps, "distance_cap": reach,
        "update_ms": 1e3 * med["update"], "full_ms": 1e3 * med["full"],
        "update_speedup": med["full"] / med["update"],
        "replan_ms": 1e3 * med["replan"], "scratch_ms": 1e3 * med["scratch"],
        "replan_speedup": med["scratch"] / med["replan"],
        "step_ms_median": 1e3 * statistics.median(per_step),
        "step_ms_p99": 1e3 * percentile(per_step, 99),
        "step_ms_max": 1e3 * max(per_step),
        "repaired": repaired, "steps_on_first_path": sum(on_path),
        "max_relative_cost_error": worst,
        "replan_ms_when_on_path": 1e3 * statistics.median(
            [r for r, c in zip(t["replan"], on_path) if c] or [0.0]),
    }


def markdown(rows: list[dict[str, Any]]) -> str:
    lines = ["# Changing maps: incremental against from scratch", "",
             "Medians over the updates of one run in one process "
             "(benchmarks/bench_dynamic.py).", "",
             "| scale | cells | update (EDT + field) ms | full EDT + field ms | speed-up | "
             "replan ms | plan_hybrid ms | speed-up | update + replan per step: median / p99 "
             "/ max ms | repaired |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(
            f"| x{r['scale']} | {r['cells']:,} | {r['update_ms']:.2f} | {r['full_ms']:.2f} | "
            f"{r['update_speedup']:.1f}x | {r['replan_ms']:.2f} | {r['scratch_ms']:.2f} | "
            f"{r['replan_speedup']:.1f}x | {r['step_ms_median']:.2f} / {r['step_ms_p99']:.2f} / "
            f"{r['step_ms_max']:.2f} | {r['repaired']} of {r['steps']} |")
    lines.append("")
    for r in rows:
        lines.append(f"- x{r['scale']}: the disc covers cells of the first path in "
                     f"{r['steps_on_first_path']} of {r['steps']} updates, where a replan "
                     f"takes {r['replan_ms_when_on_path']:.2f} ms (median); the largest "
                     f"relative cost difference to plan_hybrid is "
                     f"{r['max_relative_cost_error']:.1e}.")
    return "\n".join(lines) + "\n"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scales", type=int, nargs="+", default=[1, 8])
    parser.add_argument("--steps", type=int, default=50)
    parser.add_argument("--out", type=Path, default=OUT)
    args = parser.parse_args()
    rows = []
    for scale in args.scales:
        print(f"scale x{scale} ...", file=sys.stderr, flush=True)
        rows.append(bench_scale(scale, args.steps))
    args.out.mkdir(parents=True, exist_ok=True)
    text = markdown(rows)
    (args.out / "dynamic.md").write_text(text)
    (args.out / "dynamic.json").write_text(json.dumps(rows, indent=1))
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
