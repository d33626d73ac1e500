"""The BARN benchmark (Perille, Truong, Xiao and Stone, "Benchmarking Metric Ground
Navigation", SSRR 2020; the ICRA BARN Challenge) in hapf's simulator.

A Jackal crosses a Gazebo world of narrow passages under the benchmark's protocol: it
starts at (-2.25, 3.0) facing +y (yaw 1.57), the goal lies 10 m ahead at (-2.25, 13.0),
it succeeds within 1 m of the goal, a collision ends the run, and 100 s is the limit. The
robot is the ``jackal`` preset with its footprint, and the lidar the benchmark's (720
beams over 270 degrees, 0.1-30 m, sigma 0.001 m, 0.065 m behind the base's centre).

Per run the metric is ``success * OT / clip(AT, 2 OT, 8 OT)`` (its maximum 0.5), with AT
the run's time and OT = L / 2.0 m/s, L the length of the polyline of the start, the
world's path file (lattice indices mapped to metres as ``x = 0.15 a - 4.575``,
``y = 0.15 b + 5.075``) and the goal.

The runs go through the sweep engine (:func:`hapf.experiments.sweeps.journaled_sweep`): a progress
bar, processes or Dask, and a killed run resumes from its journal.
"""

from __future__ import annotations

import json
import math
import os
import re
import statistics
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from hapf.experiments.study import outcome_rates
from hapf.experiments.tables import markdown_table, write_rows, write_text

#: The protocol's start pose (x, y, yaw) and goal, metres and radians.
START = (-2.25, 3.0, 1.57)
GOAL = (-2.25, 13.0)
#: Metres from the goal that count as success.
SUCCESS_RADIUS = 1.0
#: Seconds before a run times out.
TIME_LIMIT = 100.0
#: m/s: the speed OT is measured at.
OT_SPEED = 2.0
#: The benchmark's lidar (a Hokuyo UST-10 model): hapf's scenario ``sensor:`` keys.
LIDAR = {"type": "lidar", "beams": 720, "fov": 4.71238898038469, "range_min": 0.1,
         "range_max": 30.0, "noise_std": 0.001, "offset": [-0.065, 0.0]}
#: Seconds per simulator step (the controllers' period).
DT = 0.1
#: The rows' columns, in order.
ROW_COLUMNS = ("world", "method", "run", "status", "time", "metric", "min_clearance",
               "path_length", "cylinders", "reference_length")


def parse_worlds(spec: str) -> list[int]:
    """World numbers from ``"0-249"``, ``"0,6,12"`` or a mix (``"0-9,20"``), in order."""
    out: list[int] = []
    for part in str(spec).split(","):
        part = part.strip()
        m = re.fullmatch(r"(\d+)(?:-(\d+))?", part)
        if not m:
            raise ValueError(f"worlds: {part!r} is not N or N-M (e.g. 0-249 or 0,6,12)")
        lo, hi = int(m.group(1)), int(m.group(2) or m.group(1))
        if hi < lo:
            raise ValueError(f"worlds: {part!r} runs backwards")
        out += [n for n in range(lo, hi + 1) if n not in out]
    return out


def world_file(barn_dir: str | os.PathLike[str], world: int) -> Path:
    """``worlds/world_N.world`` or ``world_N.world.gz`` under ``barn_dir``."""
    base = Path(barn_dir) / "worlds"
    for name in (f"world_{world}.world.gz", f"world_{world}.world"):
        if (base / name).is_file():
            return base / name
    raise ValueError(f"{base}: no world_{world}.world[.gz]")


def reference_path(barn_dir: str | os.PathLike[str], world: int) -> np.ndarray:
    """The (M + 2, 2) polyline in metres: the start, the path file's points, the goal."""
    path = Path(barn_dir) / "path_files" / f"path_{world}.npy"
    if not path.is_file():
        raise ValueError(f"{path}: no such path file")
    cells = np.load(path, allow_pickle=False)
    if cells.ndim != 2 or cells.shape[1] != 2:
        raise ValueError(f"{path}: expected an (M, 2) array, got shape {cells.shape}")
    xy = np.column_stack([0.15 * cells[:, 0] - 4.575, 0.15 * cells[:, 1] + 5.075])
    return np.vstack([START[:2], xy, GOAL])


def optimal_time(barn_dir: str | os.PathLike[str], world: int) -> float:
    """OT: the reference polyline's length over 2.0 m/s, seconds."""
    xy = reference_path(barn_dir, world)
    return float(np.linalg.norm(np.diff(xy, axis=0), axis=1).sum()) / OT_SPEED


def barn_metric(success: bool, actual_time: float, ot: float) -> float:
    """``success * OT / clip(AT, 2 OT, 8 OT)``."""
    if not success:
        return 0.0
    return ot / min(max(actual_time, 2.0 * ot), 8.0 * ot)


def barn_scenario(barn_dir: str | os.PathLike[str], world: int, *, seed: int = 0):
    """The simulator's scenario for BARN world ``world`` under the protocol (the grid
    covers the start and the goal too)."""
    from hapf.io.worlds import load_world
    from hapf.sim.scenario import parse_scenario

    path = world_file(barn_dir, world)
    grid = load_world(path, cover=(START[:2], GOAL))
    return parse_scenario({
        "map": str(path), "robot": {"preset": "jackal"}, "start": list(START),
        "goal": list(GOAL), "dt": DT, "time_limit": TIME_LIMIT, "seed": seed,
        "goal_tolerance": SUCCESS_RADIUS, "sensor": dict(LIDAR),
    }, grid=grid, name=f"world_{world}")


def _task_key(task: Sequence[Any]) -> str:
    return json.dumps([int(task[1]), str(task[2]), int(task[3])])


def _row_key(row: dict[str, Any]) -> str:
    return json.dumps([int(row["world"]), str(row["method"]), int(row["run"])])


def run_barn_task(task: tuple[str, int, str, int, str]) -> dict[str, Any]:
    """One run's row: (barn_dir, world, method, run, episodes dir or "") (a sweep runner:
    module level, so that workers import it). The row keeps a thinned trajectory for the
    gallery under ``trajectory``."""
    from hapf.sim.episode import run_episode, write_episode

    barn_dir, world, method, run, episodes = task
    scenario = barn_scenario(barn_dir, world, seed=run)
    episode = run_episode(scenario, method)
    m = episode.metrics
    ot = optimal_time(barn_dir, world)
    success = m["status"] == "REACHED"
    if episodes:
        name = f"world_{world}" + ("" if run == 0 else f"_run_{run}")
        write_episode(episode, scenario, Path(episodes) / method / name, animation=False)
    xy = np.array([[s["x"], s["y"]] for s in episode.steps])
    return {"world": world, "method": method, "run": run, "status": m["status"],
            "time": m["duration"], "metric": barn_metric(success, m["duration"], ot),
            "min_clearance": m["min_clearance"], "path_length": m["path_length"],
            "cylinders": len(scenario.grid.shapes), "reference_length": ot * OT_SPEED,
            "trajectory": [*np.round(xy[::5], 3).tolist(), np.round(xy[-1], 3).tolist()]}


def summarize(rows: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per method: runs, the success, collision and timeout rates (a run that stopped
    short of the goal without a collision counts as a timeout, as the benchmark knows
    only these three), each with its Wilson 95 % interval, the mean time of the
    successes and the mean metric."""
    out = []
    for method in dict.fromkeys(r["method"] for r in rows):
        group = [r for r in rows if r["method"] == method]
        row: dict[str, Any] = {"method": method, "runs": len(group),
                               **outcome_rates([r["status"] for r in group])}
        won = [r["time"] for r in group if r["status"] == "REACHED"]
        row["mean_time"] = statistics.fmean(won) if won else None
        row["mean_metric"] = statistics.fmean(r["metric"] for r in group)
        out.append(row)
    return out


def gazebo_dwa_record(barn_dir: str | os.PathLike[str]) -> dict[str, Any] | None:
    """BARN's own DWA runs in Gazebo (``dwa_out.txt``: world success collided timeout
    time ...), summarised as :func:`summarize` does, the metric recomputed from the path
    files; None when the file is absent."""
    path = Path(barn_dir) / "dwa_out.txt"
    if not path.is_file():
        return None
    rows = []
    for number, line in enumerate(path.read_text().splitlines(), 1):
        fields = line.split()
        if not fields:
            continue
        try:
            world, success, collided, _timeout = (int(float(v)) for v in fields[:4])
            t = float(fields[4])
        except (ValueError, IndexError):
            raise ValueError(f"{path}:{number}: expected 'world success collided timeout "
                             f"time ...', got {line.strip()!r}") from None
        status = "REACHED" if success else ("COLLISION" if collided else "TIMEOUT")
        try:
            ot = optimal_time(barn_dir, world)
        except ValueError:
            ot = math.nan
        rows.append({"method": "BARN's DWA (Gazebo)", "status": status, "time": t,
                     "metric": barn_metric(bool(success), t, ot) if math.isfinite(ot) else 0.0})
    return summarize(rows)[0] if rows else None


TABLE = (("method", "method"), ("runs", "runs"), ("success", "success_rate"),
         ("95 % low", "success_low"), ("95 % high", "success_high"),
         ("collision", "collision_rate"), ("timeout", "timeout_rate"),
         ("mean time (s)", "mean_time"), ("mean metric", "mean_metric"))


def findings(summary: Sequence[dict[str, Any]], record: dict[str, Any] | None) -> list[str]:
    """Sentences decided from the summary."""
    out = [f"{s['method']} succeeds in {100 * s['success_rate']:.1f} % of {s['runs']} runs "
           f"(95 % interval {100 * s['success_low']:.1f}-{100 * s['success_high']:.1f} %), "
           f"collides in {100 * s['collision_rate']:.1f} % and times out in "
           f"{100 * s['timeout_rate']:.1f} %; its mean metric is {s['mean_metric']:.3f}."
           for s in summary]
    best = max(summary, key=lambda s: (s["success_rate"], s["mean_metric"]))
    out.append(f"The most successful method here is {best['method']}.")
    safe = [s["method"] for s in summary if s["collision_rate"] == 0.0]
    out.append(f"Without a single collision: {', '.join(safe) or 'none'}.")
    if record is not None:
        beat = [s["method"] for s in summary if s["success_rate"] > record["success_rate"]]
        out.append(f"BARN's own DWA in Gazebo succeeded in {100 * record['success_rate']:.1f} % "
                   f"of its {record['runs']} runs (mean metric {record['mean_metric']:.3f}); "
                   "that is a physics simulator, a different condition from this 2-D one. "
                   + (f"Above that rate here: {', '.join(beat)}." if beat
                      else "No method here is above that rate."))
    return out


def run_barn_benchmark(barn_dir: str | os.PathLike[str], out_dir: str | os.PathLike[str], *,
                       worlds: Sequence[int] | str = "0-249", methods: Sequence[str],
                       runs: int = 1, save_episodes: bool = False,
                       **sweep_options: Any) -> list[Path]:
    """Every world x method x run; writes rows, summary, results.md and figures into
    ``out_dir`` and returns the files written. A killed run resumes: the rows already in
    ``out_dir``'s journal are kept."""
    from hapf.experiments.sweeps import journaled_sweep
    from hapf.sim.controllers import check_methods

    barn_dir = Path(barn_dir)
    numbers = parse_worlds(worlds) if isinstance(worlds, str) else [int(w) for w in worlds]
    if not numbers:
        raise ValueError("worlds: none given")
    methods = check_methods(methods)
    if isinstance(runs, bool) or not isinstance(runs, int) or runs < 1:
        raise ValueError(f"runs must be an integer >= 1, got {runs!r}")
    for n in numbers:  # every file is there before anything runs
        world_file(barn_dir, n)
        reference_path(barn_dir, n)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    episodes = str(out / "episodes") if save_episodes else ""
    tasks = [(str(barn_dir), n, m, r, episodes) for n in numbers for m in methods
             for r in range(runs)]
    journal = out / "rows.partial.jsonl"
    rows = journaled_sweep(tasks, journal, task_key=_task_key, row_key=_row_key, resume=True,
                           runner=run_barn_task, **sweep_options)
    trajectories = {(r["world"], r["method"], r["run"]): r.pop("trajectory", None) for r in rows}
    summary = summarize(rows)
    record = gazebo_dwa_record(barn_dir)
    written = write_rows(rows, out / "rows", columns=ROW_COLUMNS)
    written += write_rows(summary, out / "summary", columns=list(summary[0]))
    written += _figures(barn_dir, out, rows, trajectories, methods)
    lines = ["# BARN benchmark", "",
             f"{len(numbers)} worlds x {len(methods)} methods x {runs} run(s), {len(rows)} "
             "runs, in hapf's 2-D simulator under BARN's protocol.", "",
             *markdown_table(summary + ([record] if record else []), TABLE), "",
             "## What it shows", "", *(f"- {s}" for s in findings(summary, record)), ""]
    written.append(write_text("\n".join(lines), out / "results.md"))
    journal.unlink()
    return written


OUTCOME_COLOURS = {"REACHED": "tab:green", "COLLISION": "tab:red", "TIMEOUT": "tab:orange",
                   "STUCK": "tab:purple"}


def _figures(barn_dir: Path, out: Path, rows: list[dict[str, Any]],
             trajectories: dict[tuple[int, str, int], Any], methods: list[str]) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D
    from matplotlib.patches import Circle

    from hapf.io.worlds import read_world_shapes
    from hapf.plotting import save_figure

    written = []
    worlds = sorted({r["world"] for r in rows})
    shown = worlds if len(worlds) <= 8 else [worlds[round(i * (len(worlds) - 1) / 7)]
                                              for i in range(8)]
    cols = min(4, len(shown))
    nrows = math.ceil(len(shown) / cols)
    fig, axes = plt.subplots(nrows, cols, figsize=(3.2 * cols, 4.6 * nrows), squeeze=False)
    styles = ["-", "--", ":", "-."]
    for ax, world in zip(axes.flat, shown):
        shapes = read_world_shapes(world_file(barn_dir, world))
        for x, y, radius in shapes.discs:
            ax.add_patch(Circle((x, y), radius, color="0.3"))
        for k, method in enumerate(methods):
            row = next((r for r in rows if r["world"] == world and r["method"] == method
                        and r["run"] == 0), None)
            xy = trajectories.get((world, method, 0))
            if row is None or not xy:
                continue
            xy = np.asarray(xy)
            ax.plot(xy[:, 0], xy[:, 1], styles[k % len(styles)],
                    color=OUTCOME_COLOURS.get(row["status"], "k"), lw=1.4)
        ax.plot(*START[:2], "bo", ms=5)
        ax.plot(*GOAL, "r*", ms=10)
        ax.set_title(f"world {world} ({len(shapes)} cylinders)", fontsize=9)
        ax.set_aspect("equal")
        ax.set_xlim(-5.5, 1.0)
        ax.set_ylim(-0.5, 14.0)
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
    for ax in list(axes.flat)[len(shown):]:
        ax.axis("off")
    handles = [Line2D([], [], color=c, label=s.lower()) for s, c in OUTCOME_COLOURS.items()]
    handles += [Line2D([], [], color="k", ls=styles[k % len(styles)], label=m)
                for k, m in enumerate(methods)]
    fig.legend(handles=handles, loc="lower center", ncol=min(5, len(handles)), fontsize=8)
    fig.suptitle("BARN worlds: each method's trajectory, coloured by outcome")
    fig.tight_layout(rect=(0, 0.06, 1, 0.97))
    written.append(save_figure(fig, out / "gallery.png"))

    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    for method in methods:
        own = sorted((r for r in rows if r["method"] == method),
                     key=lambda r: r["reference_length"])
        length = np.array([r["reference_length"] for r in own])
        won = np.array([r["status"] == "REACHED" for r in own], dtype=float)
        metric = np.array([r["metric"] for r in own])
        bins = np.unique(np.quantile(length, np.linspace(0, 1, 6))) if len(own) > 5 \
            else np.array([length.min(), length.max() + 1e-9])
        which = np.clip(np.digitize(length, bins[1:-1]), 0, len(bins) - 2)
        centres = [float(length[which == b].mean()) for b in range(len(bins) - 1)
                   if (which == b).any()]
        left.plot(centres, [won[which == b].mean() for b in range(len(bins) - 1)
                            if (which == b).any()], "o-", label=method)
        right.plot(centres, [metric[which == b].mean() for b in range(len(bins) - 1)
                             if (which == b).any()], "o-", label=method)
    left.set_xlabel("reference path length (m)")
    left.set_ylabel("success rate")
    left.set_ylim(-0.05, 1.05)
    right.set_xlabel("reference path length (m)")
    right.set_ylabel("mean metric (max 0.5)")
    right.set_ylim(0, 0.52)
    left.legend(fontsize=8)
    fig.suptitle("Success and metric against the world's difficulty (quintiles of path length)")
    fig.tight_layout()
    written.append(save_figure(fig, out / "difficulty.png"))
    return written


__all__ = ["GOAL", "LIDAR", "START", "SUCCESS_RADIUS", "TIME_LIMIT", "barn_metric",
           "barn_scenario", "gazebo_dwa_record", "optimal_time", "parse_worlds",
           "reference_path", "run_barn_benchmark", "run_barn_task", "summarize"]
