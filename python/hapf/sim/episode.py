"""One episode: the world steps, the robot senses, its method acts, and every instant is
checked for collision against the obstacles' true geometry.

Each step of dt seconds is split in two, so that every motion is swept against a shape
that stands still:
1. the obstacles move (linear, patrol, random walk; bouncing off walls) while the robot
   stands: each obstacle's swept path is checked against the robot's disc;
2. the robot senses (its map takes the obstacles within ``sensor_range``) and its method
   gives a direction; the robot moves ``max_speed * dt`` along it while the obstacles
   stand: the robot's swept segment is checked against them and against the map's cells.
A collision is an overlap of the robot's disc with a shape (clearance below 0). The
episode ends REACHED (within goal_tolerance), COLLISION, TIMEOUT (time_limit) or STUCK
(less than the robot's radius of net motion in the last STUCK_SECONDS).
"""

from __future__ import annotations

import json
import math
import os
import statistics
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from hapf.sim.controllers import make_controller
from hapf.sim.scenario import Scenario
from hapf.sim.world import World

#: Net motion below the robot's radius over this many seconds ends the episode STUCK.
STUCK_SECONDS = 30.0

STEP_COLUMNS = ("step", "t", "x", "y", "clearance", "replanned")
OBSTACLE_COLUMNS = ("step", "id", "shape", "x", "y", "radius", "width", "height", "in_map")


@dataclass
class Episode:
    """The outcome of one run: the status, the metrics and the recorded trajectory."""

    status: str
    method: str
    metrics: dict[str, Any]
    steps: list[dict[str, Any]] = field(default_factory=list)
    obstacles: list[dict[str, Any]] = field(default_factory=list)
    plans: list[np.ndarray | None] = field(default_factory=list)


def _obstacle_rows(world: World, step: int) -> list[dict[str, Any]]:
    rows = []
    for i, o in enumerate(world.obstacles):
        disc = o.spec.shape == "disc"
        rows.append({"step": step, "id": i, "shape": o.spec.shape,
                     "x": float(o.position[0]), "y": float(o.position[1]),
                     "radius": o.spec.radius if disc else None,
                     "width": None if disc else o.spec.size[0],
                     "height": None if disc else o.spec.size[1],
                     "in_map": int(o.in_map)})
    return rows


def run_episode(scenario: Scenario, method: str, *, danger: float | None = None,
                record_plans: bool = False) -> Episode:
    """Run ``method`` on ``scenario``; ``danger`` (metres, default the robot's radius) is
    the clearance below which time counts as time in danger."""
    controller = make_controller(method)
    world = World(scenario)
    radius = scenario.robot_radius
    danger = radius if danger is None else danger
    dt = scenario.dt
    robot = np.asarray(scenario.start, dtype=float)
    goal = np.asarray(scenario.goal, dtype=float)
    world.sense(robot)
    controller.reset(world, robot)
    steps: list[dict[str, Any]] = []
    obstacles = _obstacle_rows(world, 0)
    plans: list[np.ndarray | None] = []
    reach = 2.0 * (scenario.max_speed * dt + radius) + danger
    history = [robot.copy()]
    min_clearance = math.inf
    in_danger = 0.0
    length = 0.0
    status = "TIMEOUT"
    max_steps = math.ceil(scenario.time_limit / dt)
    window = max(1, math.ceil(STUCK_SECONDS / dt))
    steps.append({"step": 0, "t": 0.0, "x": float(robot[0]), "y": float(robot[1]),
                  "clearance": None, "replanned": 0})
    step_times: list[float] = []
    for step in range(1, max_steps + 1):
        t_step = time.perf_counter()
        # 1. The obstacles move; each one's swept path against the standing robot.
        before = [o.position.copy() for o in world.obstacles]
        world.move_obstacles()
        clearance = math.inf
        for o, p0 in zip(world.obstacles, before):
            # In the obstacle's frame the robot moves from robot - p0 to robot - p1.
            rel0 = robot - p0 + o.position
            clearance = min(clearance, world.distance_to_obstacle(o, rel0, robot) - radius)
        # 2. Sense and act; the robot's swept segment against the standing world.
        replans = controller.replans
        changed = world.sense(robot)
        direction = controller.act(world, robot, changed)
        nxt = robot.copy()
        if direction is not None:
            move = np.array([direction[1], -direction[0]])  # (row, col) to (x, y)
            nxt = robot + move * min(scenario.max_speed * dt, float(np.linalg.norm(goal - robot)))
        for o in world.obstacles:
            clearance = min(clearance, world.distance_to_obstacle(o, robot, nxt) - radius)
        clearance = min(clearance, world.distance_to_static(robot, nxt, reach) - radius)
        length += float(np.linalg.norm(nxt - robot))
        robot = nxt
        step_times.append(time.perf_counter() - t_step)
        history.append(robot.copy())
        min_clearance = min(min_clearance, clearance)
        if clearance < danger:
            in_danger += dt
        steps.append({"step": step, "t": step * dt, "x": float(robot[0]), "y": float(robot[1]),
                      "clearance": clearance, "replanned": controller.replans - replans})
        obstacles += _obstacle_rows(world, step)
        if record_plans:
            plans.append(None if getattr(controller, "path", None) is None
                         else np.array(controller.path))
        if clearance < 0.0:
            status = "COLLISION"
            break
        if float(np.linalg.norm(goal - robot)) <= scenario.goal_tolerance:
            status = "REACHED"
            break
        if step >= window and float(np.linalg.norm(history[-1] - history[-1 - window])) < radius:
            status = "STUCK"
            break
    t_end = steps[-1]["t"]
    latencies = sorted(controller.latencies)

    def pct(q: float) -> float | None:
        return float(np.percentile(latencies, q)) * 1e3 if latencies else None

    metrics = {
        "status": status, "method": method, "scenario": scenario.path, "seed": scenario.seed,
        "robot_radius": radius, "time_to_goal": t_end if status == "REACHED" else None,
        "duration": t_end, "steps": len(steps) - 1, "path_length": length,
        "min_clearance": min_clearance, "time_in_danger": in_danger,
        "danger_threshold": danger, "replans": controller.replans,
        "replan_ms_p50": pct(50), "replan_ms_p95": pct(95),
        "replan_ms_max": max(latencies) * 1e3 if latencies else None,
        # Wall time of a whole step (motion, sensing, the method, the checks): not part of
        # the recorded run, which is deterministic.
        "step_ms_median": 1e3 * statistics.median(step_times) if step_times else None,
        "step_ms_max": 1e3 * max(step_times) if step_times else None,
    }
    return Episode(status, method, metrics, steps, obstacles, plans)


def _csv(rows: list[dict[str, Any]], columns: tuple[str, ...], path: Path) -> Path:
    import csv

    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if r.get(k) is None else r[k]) for k in columns})
    return path


def write_episode(episode: Episode, scenario: Scenario, out_dir: str | os.PathLike[str], *,
                  animation: bool = True) -> list[Path]:
    """summary.json, steps.csv, obstacles.csv and (by default) animation.gif in ``out_dir``,
    and animation.mp4 too where ffmpeg is installed."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written = [out / "summary.json"]
    written[0].write_text(json.dumps(episode.metrics, indent=1) + "\n")
    written.append(_csv(episode.steps, STEP_COLUMNS, out / "steps.csv"))
    written.append(_csv(episode.obstacles, OBSTACLE_COLUMNS, out / "obstacles.csv"))
    if animation:
        from hapf.sim import animation as anim

        written.append(anim.animate(episode, scenario, out / "animation.gif"))
        if anim.ffmpeg_available():
            written.append(anim.animate(episode, scenario, out / "animation.mp4"))
    return written


def summarize(episodes: list[Episode]) -> dict[str, Any]:
    """Success, collision, timeout and stuck rates over episodes (CrowdNav's), with times."""
    n = len(episodes)
    count = {s: sum(e.status == s for e in episodes) for s in ("REACHED", "COLLISION",
                                                                "TIMEOUT", "STUCK")}
    times = [e.metrics["time_to_goal"] for e in episodes if e.status == "REACHED"]
    return {"episodes": n, **{f"{k.lower()}_rate": v / n if n else 0.0 for k, v in count.items()},
            "time_to_goal_mean": statistics.fmean(times) if times else None}
