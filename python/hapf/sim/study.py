"""The dynamic study: every scenario x method x seed, through the sweep engine.

Per method (and per scenario and method): the success, collision, timeout and stuck
rates as CrowdNav reports them, the success rate's Wilson 95 % interval, the mean time to
goal and clearance of the successes, and a BARN-style score: per episode, success times
OT / clip(AT, 4 OT, 8 OT) (OT the optimal time, the shortest path on the static map at
full speed; AT the time taken), averaged. Writes ``episodes.csv/json``, ``summary.csv/json``,
``success_by_scenario.png`` and ``results.md``.
"""

from __future__ import annotations

import os
import statistics
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

import hapf_cpp
from hapf.experiments.study import wilson_interval
from hapf.experiments.tables import markdown_table, write_rows, write_text
from hapf.maps.catalogue import SHIPPED_SCENARIOS
from hapf.sim.controllers import METHODS, check_methods
from hapf.sim.episode import run_episode
from hapf.sim.scenario import Scenario, load_scenario

#: The shipped scenarios: maps/scenarios/ of the source tree, installed into the package.
SHIPPED = SHIPPED_SCENARIOS


def shipped_scenarios() -> list[Path]:
    """The shipped scenario files (the map files beside them excluded)."""
    found = sorted(p for p in SHIPPED.glob("*.yaml") if not p.name.endswith("_map.yaml"))
    if not found:
        raise ValueError(f"no shipped scenarios in {SHIPPED}; pass the scenario files")
    return found


def optimal_time(scenario: Scenario) -> float:
    """The shortest path's length on the static map (robot's footprint), at full speed."""
    grid = scenario.grid
    d = hapf_cpp.distance_transform(grid.occupancy)
    blocked = d <= scenario.robot_radius / grid.resolution
    start = grid.world_to_cell(*scenario.start)
    goal = grid.world_to_cell(*scenario.goal)
    blocked[start] = blocked[goal] = False
    r = hapf_cpp.plan_astar(blocked, np.zeros(blocked.shape), start, goal,
                            hapf_cpp.AStarParams(potential_weight=0.0))
    return r.length * grid.resolution / scenario.max_speed if r.status.name == "REACHED" \
        else float("nan")


def run_episode_task(task: tuple[str, str, int]) -> dict[str, Any]:
    """One episode's row (a sweep runner: module level, so that workers import it)."""
    path, method, seed = task
    scenario = load_scenario(path, seed=seed)
    m = run_episode(scenario, method).metrics
    ot = optimal_time(scenario)
    at = m["duration"]
    m["barn_score"] = (ot / min(max(at, 4 * ot), 8 * ot)) if m["status"] == "REACHED" else 0.0
    m["scenario"] = Path(path).stem
    return m


def summarize(rows: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per method, overall and per scenario."""
    groups: dict[tuple[str, str], list[dict[str, Any]]] = {}
    for r in rows:
        for scenario in ("all", r["scenario"]):
            groups.setdefault((r["method"], scenario), []).append(r)
    out = []
    for (method, scenario), group in sorted(groups.items()):
        n = len(group)
        won = [r for r in group if r["status"] == "REACHED"]
        low, high = wilson_interval(len(won), n)
        out.append({
            "method": method, "scenario": scenario, "episodes": n,
            "success_rate": len(won) / n, "success_low": low, "success_high": high,
            "collision_rate": sum(r["status"] == "COLLISION" for r in group) / n,
            "timeout_rate": sum(r["status"] == "TIMEOUT" for r in group) / n,
            "stuck_rate": sum(r["status"] == "STUCK" for r in group) / n,
            "time_to_goal": statistics.fmean(r["time_to_goal"] for r in won) if won else None,
            "min_clearance": statistics.fmean(r["min_clearance"] for r in won) if won else None,
            "barn_score": statistics.fmean(r["barn_score"] for r in group),
        })
    return out


def findings(summary: Sequence[dict[str, Any]]) -> list[str]:
    """Sentences decided from the summary."""
    overall = [s for s in summary if s["scenario"] == "all"]
    out = [f"{s['method']} reaches the goal in {100 * s['success_rate']:.0f} % of episodes "
           f"(95 % interval {100 * s['success_low']:.0f}-{100 * s['success_high']:.0f} %), "
           f"collides in {100 * s['collision_rate']:.0f} %, times out in "
           f"{100 * s['timeout_rate']:.0f} % and is stuck in {100 * s['stuck_rate']:.0f} %."
           for s in overall]
    safe = [s["method"] for s in overall if s["collision_rate"] == 0.0]
    out.append(f"Without a single collision: {', '.join(safe) or 'none'}.")
    best = max(overall, key=lambda s: (s["barn_score"], s["method"]), default=None)
    if best:
        out.append(f"The best BARN-style score is {best['method']}'s, {best['barn_score']:.3f} "
                   "(0.25 would be every episode at the optimal time).")
    return out


TABLE = (("method", "method"), ("success", "success_rate"), ("95 % low", "success_low"),
         ("95 % high", "success_high"), ("collision", "collision_rate"),
         ("timeout", "timeout_rate"), ("stuck", "stuck_rate"), ("time to goal (s)", "time_to_goal"),
         ("min clear. (m)", "min_clearance"), ("BARN score", "barn_score"))


def run_dynamic_study(out_dir: str | os.PathLike[str], *, seeds: int = 5,
                      scenarios: Sequence[str | os.PathLike[str]] | None = None,
                      methods: Sequence[str] | None = None, **sweep_options: Any) -> list[Path]:
    """Every scenario x method x seed 0..seeds-1; returns the files written."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from hapf.experiments.sweeps import sweep
    from hapf.plotting import save_figure

    methods = check_methods(methods or list(METHODS))
    paths = [str(p) for p in (scenarios or shipped_scenarios())]
    tasks = [(p, m, s) for p in paths for m in methods for s in range(seeds)]
    rows = list(sweep(tasks, runner=run_episode_task, **sweep_options))
    summary = summarize(rows)
    out = Path(out_dir)
    written = write_rows(rows, out / "episodes", columns=list(rows[0]))
    written += write_rows(summary, out / "summary", columns=list(summary[0]))
    names = sorted({s["scenario"] for s in summary if s["scenario"] != "all"})
    rate = {(s["method"], s["scenario"]): s["success_rate"] for s in summary}
    fig, ax = plt.subplots(figsize=(10, 4.5))
    image = ax.imshow([[rate.get((m, n), np.nan) for n in names] for m in methods], vmin=0,
                      vmax=1, cmap="viridis", aspect="auto")
    ax.set_xticks(range(len(names)), names, rotation=20, ha="right")
    ax.set_yticks(range(len(methods)), methods)
    fig.colorbar(image, ax=ax, label="success rate")
    ax.set_title(f"Success by scenario and method ({seeds} seeds each)")
    written.append(save_figure(fig, out / "success_by_scenario.png"))
    overall = [s for s in summary if s["scenario"] == "all"]
    lines = ["# Dynamic study", "", f"{len(paths)} scenarios x {len(methods)} methods x "
             f"{seeds} seeds, {len(rows)} episodes.", "", *markdown_table(overall, TABLE), "",
             "## What it shows", "", *(f"- {s}" for s in findings(summary))]
    written.append(write_text("\n".join(lines) + "\n", out / "results.md"))
    return written
