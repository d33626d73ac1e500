"""The crowd benchmark: a robot crosses a scene of real pedestrians (ETH/UCY), as
SocNavBench and CoRL crowd-navigation work run it, with CrowdNav's metrics.

Episode k draws from ``default_rng([seed, k])``: a start time t0 in the recording, and a
start and a goal on opposite edges of the scene's extent, 1 m inside it, at least 8 m
apart, the robot's edge 1 m clear of every pedestrian's at t0. The pedestrians are then

- replayed (``reactive="none"``): their recorded tracks, unaware of the robot; or
- walking with ORCA (``reactive="orca"``): each from where it is at t0 (or from its first
  recorded position, when it enters later, at that time) to its last recorded position, at
  its recorded mean speed, avoiding the others and the robot (:mod:`hapf.sim.orca`).

Every episode is written as a scenario (``scenarios/episode_<k>.yaml``, times counted from
t0, beside the scene's empty map) that ``hapf simulate`` runs alone. The robot is
CrowdNav's, a disc of 0.3 m at 1.0 m/s forwards or backwards (here a diff drive with a
Jackal's turn rate and accelerations), with a 360-degree lidar, unless another is given.

Metrics, as CrowdNav and SocNavBench report them: the success, collision and timeout rates
(a run that stopped short without a collision is a timeout; they sum to the episodes) with
Wilson intervals; time to goal and path length over the successes; the minimum
separation (the least gap between the robot's edge and a pedestrian's); and the
discomfort frequency, the share of steps (all the episodes' steps pooled, as CrowdNav
counts them) whose gap is below 0.2 m. Beside them, how long
the pedestrian hit had been in the scene at the contact (``collider_age``), and the share
of episodes that end in a *sudden* collision, with one there less than ``SUDDEN`` seconds.
"""

from __future__ import annotations

import json
import math
import os
import statistics
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from hapf.experiments.study import outcome_rates
from hapf.experiments.tables import markdown_table, write_rows, write_text
from hapf.io.crowds import Crowd, load_eth_ucy

#: CrowdNav's robot, as a diff drive: a disc of 0.3 m at 1.0 m/s, forwards or backwards
#: (CrowdNav's holonomic robot moves at 1.0 m/s in any direction, and a Jackal reverses as
#: fast as it drives); the turn rate and the accelerations are the Jackal preset's
#: (hapf.sim.scenario.PRESETS), close to CrowdNav's robot that changes velocity at once.
CROWDNAV_ROBOT = {"model": "diff_drive", "radius": 0.3, "max_speed": 1.0, "min_speed": -1.0,
                  "max_angular_speed": 4.0, "max_accel": 20.0, "max_decel": 20.0,
                  "max_angular_accel": 25.0}
#: A 360-degree lidar, one beam a degree, to 10 m.
LIDAR_360 = {"type": "lidar", "beams": 360, "fov": 2 * math.pi, "range_min": 0.1,
             "range_max": 10.0, "noise_std": 0.0}
#: Metres: the start and goal lie this far inside the scene's extent, the robot's edge is
#: this far from every pedestrian's at the start, and the grid reaches this far beyond.
INSET = 1.0
#: Metres between the start and the goal, at least.
MIN_CROSSING = 8.0
#: Metres: a gap below this is discomfort (CrowdNav's 0.2 m).
DISCOMFORT = 0.2
#: Seconds per simulator step.
DT = 0.1
#: The episode's limit: this many times the crossing at full speed, and at least 25 s
#: (CrowdNav's time limit).
TIME_FACTOR = 3.0
MIN_TIME_LIMIT = 25.0
#: The grid's resolution, metres.
RESOLUTION = 0.05
#: Seconds: a collision is *sudden* when the pedestrian hit had been in the scene less than
#: this at the contact: about what tracking a person (three scans, 0.3 s) and turning aside
#: take. Why it is reported: a replayed pedestrian appears at its first sample, and the
#: recordings start a track wherever the camera first saw the person (a door, the edge of
#: the view), so some appear beside the robot.
SUDDEN = 1.0
REACTIVE = ("none", "orca")
ROW_COLUMNS = ("episode", "t0", "start_x", "start_y", "goal_x", "goal_y", "status", "method",
               "time", "path_length", "min_separation", "discomfort", "steps", "collider_age",
               "pedestrians")


def draw_episode(crowd: Crowd, seed: int, k: int, robot_radius: float,
                 max_speed: float) -> dict[str, float]:
    """Episode ``k``'s t0, start and goal (metres, seconds), drawn from ``[seed, k]``."""
    rng = np.random.default_rng([seed, k])
    x0, y0, x1, y1 = crowd.extent()
    first, last = crowd.duration()
    spans = {"x": x1 - x0 - 2 * INSET, "y": y1 - y0 - 2 * INSET}
    axes = [a for a, span in spans.items() if span >= MIN_CROSSING]
    if not axes:
        raise ValueError(f"{crowd.name}: the scene ({x1 - x0:.1f} x {y1 - y0:.1f} m) is too small "
                         f"for a crossing of {MIN_CROSSING} m, {INSET} m inside its edges")
    for _ in range(10_000):
        axis = axes[int(rng.integers(len(axes)))]
        if axis == "x":
            a = (x0 + INSET, float(rng.uniform(y0 + INSET, y1 - INSET)))
            b = (x1 - INSET, float(rng.uniform(y0 + INSET, y1 - INSET)))
        else:
            a = (float(rng.uniform(x0 + INSET, x1 - INSET)), y0 + INSET)
            b = (float(rng.uniform(x0 + INSET, x1 - INSET)), y1 - INSET)
        start, goal = (a, b) if rng.random() < 0.5 else (b, a)
        if math.dist(start, goal) < MIN_CROSSING:
            continue
        limit = time_limit(start, goal, max_speed)
        t0 = float(rng.uniform(first, max(first, last - limit)))
        t0 = round(t0 / DT) * DT
        gaps = [np.linalg.norm(p - start) - robot_radius - ped.radius
                for ped in crowd.pedestrians if (p := ped.position(t0)) is not None]
        if all(g >= INSET for g in gaps):
            return {"t0": t0, "start_x": start[0], "start_y": start[1], "goal_x": goal[0],
                    "goal_y": goal[1]}
    raise ValueError(f"{crowd.name}: no start 1 m clear of the pedestrians in 10000 draws")


def time_limit(start: Sequence[float], goal: Sequence[float], max_speed: float) -> float:
    """Seconds an episode may take."""
    return max(MIN_TIME_LIMIT, TIME_FACTOR * math.dist(start, goal) / max_speed)


def _obstacles(crowd: Crowd, t0: float, limit: float, reactive: str) -> list[dict[str, Any]]:
    """The pedestrians of the episode's window, as scenario obstacles (times from t0)."""
    out = []
    for ped in crowd.pedestrians:
        if ped.end < t0 or ped.start > t0 + limit:
            continue
        track = ped.track.copy()
        track[:, 0] -= t0
        if reactive == "none":
            out.append({"shape": "disc", "radius": ped.radius,
                        "motion": {"type": "replay",
                                   "track": [[round(float(t), 4), float(x), float(y)]
                                             for t, x, y in track]}})
            continue
        speed = ped.mean_speed()
        if speed <= 0.0 or len(track) < 2:
            continue  # a pedestrian who stands: nowhere to walk to
        here = ped.position(t0)
        position = here if here is not None else track[0, 1:]
        out.append({"shape": "disc", "radius": ped.radius,
                    "position": [float(position[0]), float(position[1])],
                    "motion": {"type": "orca", "goal": [float(track[-1, 1]), float(track[-1, 2])],
                               "speed": float(speed), "start_time": max(0.0, float(track[0, 0]))}})
    return out


def write_scene_map(crowd: Crowd, folder: Path) -> Path:
    """The scene's empty map (ROS YAML + PGM): its extent plus INSET on every side."""
    import hapf_cpp
    from hapf.maps import save_map

    x0, y0, x1, y1 = crowd.extent()
    cols = math.ceil((x1 - x0 + 2 * INSET) / RESOLUTION)
    rows = math.ceil((y1 - y0 + 2 * INSET) / RESOLUTION)
    grid = hapf_cpp.GridMap(np.zeros((rows, cols), dtype=bool), resolution=RESOLUTION,
                            origin=(x0 - INSET, y0 - INSET))
    folder.mkdir(parents=True, exist_ok=True)
    return save_map(grid, folder / f"{crowd.name}_map.yaml")


def robot_spec(robot: str | os.PathLike[str] | None) -> dict[str, Any]:
    """The scenario's ``robot:``: CrowdNav's by default, a preset name, or a YAML file of
    robot fields."""
    from hapf.sim.scenario import PRESETS

    if robot is None:
        return dict(CROWDNAV_ROBOT)
    if str(robot) in PRESETS:
        return {"preset": str(robot)}
    path = Path(robot)
    if not path.is_file():
        raise ValueError(f"robot: {robot!r} is neither a preset ({', '.join(PRESETS)}) nor a file")
    import yaml

    data = yaml.safe_load(path.read_text())
    if not isinstance(data, dict):
        raise ValueError(f"{path}: expected a mapping of robot fields")
    return data.get("robot", data)


def write_episode_scenarios(dataset: str | os.PathLike[str], out_dir: Path, *, episodes: int,
                            seed: int, robot: str | os.PathLike[str] | None,
                            reactive: str) -> list[dict[str, Any]]:
    """Draw the episodes and write each as ``scenarios/episode_<k>.yaml``; returns their
    rows (episode, t0, start, goal, scenario path)."""
    import yaml

    from hapf.sim.scenario import parse_scenario

    if reactive not in REACTIVE:
        raise ValueError(f"reactive must be one of {', '.join(REACTIVE)}, got {reactive!r}")
    if isinstance(episodes, bool) or not isinstance(episodes, int) or episodes < 1:
        raise ValueError(f"episodes must be an integer >= 1, got {episodes!r}")
    crowd = load_eth_ucy(dataset)
    spec = robot_spec(robot)
    folder = out_dir / "scenarios"
    map_path = write_scene_map(crowd, folder)
    radius, speed = _robot_size(spec)
    rows = []
    for k in range(episodes):
        drawn = draw_episode(crowd, seed, k, radius, speed)
        start = (drawn["start_x"], drawn["start_y"])
        goal = (drawn["goal_x"], drawn["goal_y"])
        limit = time_limit(start, goal, speed)
        heading = math.atan2(goal[1] - start[1], goal[0] - start[0])
        scenario = {"map": map_path.name, "robot": spec,
                    "start": [start[0], start[1], round(heading, 6)], "goal": list(goal),
                    "dt": DT, "time_limit": round(limit, 3), "seed": seed * 100_003 + k,
                    "goal_tolerance": 0.3, "sensor": dict(LIDAR_360),
                    "obstacles": _obstacles(crowd, drawn["t0"], limit, reactive)}
        path = folder / f"episode_{k}.yaml"
        header = (f"# {crowd.name}, episode {k} (seed {seed}, reactive {reactive}): t0 = "
                  f"{drawn['t0']:.1f} s in the recording; times below count from t0.\n")
        path.write_text(header + yaml.safe_dump(scenario, sort_keys=False,
                                                default_flow_style=None, width=100))
        parse_scenario(scenario, base=folder)  # refuses what the simulator would
        rows.append({"episode": k, **drawn, "scenario": str(path),
                     "pedestrians": len(scenario["obstacles"])})
    return rows


def _robot_size(spec: dict[str, Any]) -> tuple[float, float]:
    from hapf.sim.scenario import _robot

    robot = _robot(spec)
    return robot.planning_radius, robot.max_speed


def separations(episode: Any, footprint: Any) -> np.ndarray:
    """Per step (after the first), the least gap (metres) between the robot's footprint and
    a pedestrian's disc present then (inf with none present)."""
    by_step: dict[int, list[tuple[float, float, float]]] = {}
    for o in episode.obstacles:
        by_step.setdefault(int(o["step"]), []).append((o["x"], o["y"], o["radius"]))
    gaps = []
    for s in episode.steps[1:]:
        pose = (s["x"], s["y"], float(s.get("yaw") or 0.0))
        discs = by_step.get(int(s["step"]), [])
        gaps.append(min((footprint.clearance_to_disc(pose, d) for d in discs), default=math.inf))
    return np.array(gaps, dtype=float)


def collider_age(episode: Any, scenario: Any) -> float | None:
    """Seconds the pedestrian the robot collided with had been in the scene at the contact:
    since its appearance (a replay's first sample; an ORCA walker's first recorded step,
    which may follow its start time: it waits to enter until clear of the robot), or since
    the episode's start when it was there already; None unless the episode ended in a
    collision with a pedestrian. The one hit is the disc nearest the footprint at the last
    step."""
    if episode.metrics["status"] != "COLLISION" or not episode.steps:
        return None
    last = episode.steps[-1]
    pose = (last["x"], last["y"], float(last.get("yaw") or 0.0))
    here = [o for o in episode.obstacles if int(o["step"]) == int(last["step"])]
    if not here:
        return None
    footprint = scenario.robot.shape()
    hit = min(here, key=lambda o: footprint.clearance_to_disc(pose, (o["x"], o["y"],
                                                                     o["radius"])))
    motion = scenario.obstacles[int(hit["id"])].motion
    if motion.type == "replay" and motion.track:
        appeared = motion.track[0][0]
    else:
        first = min(int(o["step"]) for o in episode.obstacles if o["id"] == hit["id"])
        appeared = next(float(s["t"]) for s in episode.steps if int(s["step"]) == first)
    # (max: a rounded -0.0 reads 0.0.)
    return max(0.0, round(float(last["t"]) - max(0.0, float(appeared)), 6))


def run_crowd_task(task: tuple[str, str, int, str]) -> dict[str, Any]:
    """One episode's row: (scenario path, method, episode, episodes dir or "") (a sweep
    runner: module level, so that workers import it)."""
    from hapf.sim.episode import run_episode, write_episode
    from hapf.sim.scenario import load_scenario

    path, method, k, episodes = task
    scenario = load_scenario(path)
    record = bool(episodes) and k == 0
    episode = run_episode(scenario, method, record_plans=record)
    m = episode.metrics
    gaps = separations(episode, scenario.robot.shape())
    if episodes:
        write_episode(episode, scenario, Path(episodes) / method / f"episode_{k}",
                      animation=record)
    finite = gaps[np.isfinite(gaps)]
    return {"episode": k, "method": method, "status": m["status"], "time": m["duration"],
            "path_length": m["path_length"],
            "min_separation": float(finite.min()) if len(finite) else None,
            "discomfort": float(np.mean(gaps < DISCOMFORT)) if len(gaps) else 0.0,
            "steps": len(gaps),
            "collider_age": collider_age(episode, scenario)}


def is_sudden(row: dict[str, Any]) -> bool:
    """Whether a row's episode ended in a collision with a pedestrian who had been in the
    scene less than SUDDEN seconds."""
    age = row.get("collider_age")
    return row["status"] == "COLLISION" and age is not None and age < SUDDEN


def summarize(rows: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per method: the rates with Wilson intervals, time and path length over the
    successes, the least separation and the discomfort frequency: the share of all the
    method's steps (each row's ``discomfort`` times its ``steps``, pooled) whose gap is
    below DISCOMFORT, as CrowdNav's explorer counts it (steps in danger over the steps of
    every episode), so that a short episode weighs as its steps do."""
    out = []
    for method in dict.fromkeys(r["method"] for r in rows):
        group = [r for r in rows if r["method"] == method]
        row: dict[str, Any] = {"method": method, "episodes": len(group),
                               **outcome_rates([r["status"] for r in group])}
        won = [r for r in group if r["status"] == "REACHED"]
        row["time_to_goal"] = statistics.fmean(r["time"] for r in won) if won else None
        row["path_length"] = statistics.fmean(r["path_length"] for r in won) if won else None
        seps = [r["min_separation"] for r in group if r["min_separation"] is not None]
        row["min_separation"] = min(seps) if seps else None
        steps = sum(r["steps"] for r in group)
        row["discomfort"] = (sum(r["discomfort"] * r["steps"] for r in group) / steps
                             if steps else 0.0)
        # The same in percent, for the tables (a share of 0.003 reads 0.00 at two decimals).
        row["discomfort_percent"] = 100.0 * row["discomfort"]
        row["sudden_collision_rate"] = sum(is_sudden(r) for r in group) / len(group)
        out.append(row)
    return out


TABLE = (("method", "method"), ("episodes", "episodes"), ("success", "success_rate"),
         ("95 % low", "success_low"), ("95 % high", "success_high"),
         ("collision", "collision_rate"), ("timeout", "timeout_rate"),
         ("time to goal (s)", "time_to_goal"), ("path (m)", "path_length"),
         ("min separation (m)", "min_separation"),
         ("discomfort (% of steps)", "discomfort_percent"),
         ("sudden collision", "sudden_collision_rate"))


def findings(summary: Sequence[dict[str, Any]]) -> list[str]:
    """Sentences decided from the summary."""
    out = [f"{s['method']} reaches the goal in {100 * s['success_rate']:.1f} % of "
           f"{s['episodes']} episodes (95 % interval {100 * s['success_low']:.1f}-"
           f"{100 * s['success_high']:.1f} %), collides in {100 * s['collision_rate']:.1f} % "
           f"and times out in {100 * s['timeout_rate']:.1f} %; it is within 0.2 m of a "
           f"pedestrian in {100 * s['discomfort']:.1f} % of its steps." for s in summary]
    hit = False
    for s in summary:
        n = round(s["collision_rate"] * s["episodes"])
        if n:
            hit = True
            sudden = round(s["sudden_collision_rate"] * s["episodes"])
            out.append(f"{sudden} of {s['method']}'s {n} collision{'s' if n != 1 else ''} "
                       f"{'were' if n != 1 else 'was'} with a pedestrian who had been in the "
                       f"scene less than {SUDDEN:g} s.")
    if hit:
        out.append("A pedestrian appears where its recorded track starts, where the camera "
                   "first saw the person (a door, the edge of the view), sometimes "
                   "beside the robot.")
    best = max(summary, key=lambda s: (s["success_rate"], -s["collision_rate"],
                                       -s["discomfort"]))
    out.append(f"The most successful method here is {best['method']}.")
    calm = min(summary, key=lambda s: s["discomfort"])
    out.append(f"The least discomfort is {calm['method']}'s ({100 * calm['discomfort']:.1f} % "
               "of steps).")
    return out


def run_crowd_benchmark(dataset: str | os.PathLike[str], out_dir: str | os.PathLike[str], *,
                        methods: Sequence[str], episodes: int = 10, seed: int = 0,
                        robot: str | os.PathLike[str] | None = None, reactive: str = "none",
                        save_episodes: bool = False, **sweep_options: Any) -> list[Path]:
    """Every episode x method; writes episodes.csv, rows, summary, results.md and figures
    into ``out_dir`` and returns the files written. A killed run resumes from its
    journal."""
    from hapf.experiments.sweeps import journaled_sweep
    from hapf.sim.controllers import check_methods

    methods = check_methods(methods)
    if reactive == "orca":
        from hapf.sim.orca import _core

        _core()  # navground is there before anything runs
    out = Path(out_dir)
    drawn = write_episode_scenarios(dataset, out, episodes=episodes, seed=seed, robot=robot,
                                    reactive=reactive)
    saved = str(out / "episodes") if save_episodes else ""
    tasks = [(d["scenario"], m, d["episode"], saved) for d in drawn for m in methods]
    journal = out / "rows.partial.jsonl"
    rows = journaled_sweep(tasks, journal, resume=True, runner=run_crowd_task,
                           task_key=lambda t: json.dumps([t[2], t[1]]),
                           row_key=lambda r: json.dumps([r["episode"], r["method"]]),
                           **sweep_options)
    by_episode = {d["episode"]: d for d in drawn}
    for r in rows:
        d = by_episode[r["episode"]]
        r.update({k: d[k] for k in ("t0", "start_x", "start_y", "goal_x", "goal_y",
                                    "pedestrians")})
    rows = [{k: r[k] for k in ROW_COLUMNS} for r in rows]
    summary = summarize(rows)
    written = write_rows(rows, out / "rows", columns=ROW_COLUMNS)
    written += write_rows(rows, out / "episodes", columns=ROW_COLUMNS)
    written += write_rows(summary, out / "summary", columns=list(summary[0]))
    written += _figures(out, rows, methods)
    name = Path(dataset).stem
    how = "replayed" if reactive == "none" else "with ORCA"
    lines = [f"# Crowd benchmark: {name}, pedestrians {how}",
             "", f"{episodes} episodes (seed {seed}) x {len(methods)} methods; each episode's "
             "scenario is in scenarios/ (`hapf simulate scenarios/episode_<k>.yaml`).", "",
             *markdown_table(summary, TABLE), "", "## What it shows", "",
             *(f"- {s}" for s in findings(summary)), ""]
    written.append(write_text("\n".join(lines), out / "results.md"))
    journal.unlink()
    return written


def _figures(out: Path, rows: list[dict[str, Any]], methods: list[str]) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from hapf.plotting import save_figure

    summary = {s["method"]: s for s in summarize(rows)}
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4))
    x = np.arange(len(methods))
    rates = [(summary[m]["success_rate"], summary[m]["collision_rate"],
              summary[m]["timeout_rate"]) for m in methods]
    bottom = np.zeros(len(methods))
    for j, (label, colour) in enumerate((("success", "tab:green"), ("collision", "tab:red"),
                                         ("timeout", "tab:orange"))):
        values = np.array([r[j] for r in rates])
        left.bar(x, values, bottom=bottom, color=colour, label=label)
        bottom += values
    left.set_xticks(x, methods, rotation=20, ha="right")
    left.set_ylabel("share of episodes")
    left.legend(fontsize=8)
    right.bar(x, [100 * summary[m]["discomfort"] for m in methods], color="tab:purple")
    right.set_xticks(x, methods, rotation=20, ha="right")
    right.set_ylabel("discomfort: steps within 0.2 m (%)")
    fig.suptitle("Outcomes and discomfort by method")
    fig.tight_layout()
    return [save_figure(fig, out / "outcomes.png")]


__all__ = ["CROWDNAV_ROBOT", "LIDAR_360", "draw_episode", "run_crowd_benchmark",
           "run_crowd_task", "separations", "summarize", "write_episode_scenarios"]
