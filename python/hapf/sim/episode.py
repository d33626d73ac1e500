"""One episode: the world steps, the robot senses, its controller acts, and every
instant is checked for collision against the obstacles' true geometry.

The simulator is split as a robot's software is: the truth (:mod:`hapf.sim.world`), the
robot and its motion model (:mod:`hapf.sim.robot`), its sensor
(:mod:`hapf.sim.sensors`), its belief (:mod:`hapf.sim.robot_map`) and its controller
(:mod:`hapf.sim.controllers`), which sees an Observation and never the truth.

Each step of dt seconds is split in two, so that every motion is swept against shapes
that stand still:
1. the obstacles move (linear, patrol, random walk; bouncing off walls) while the robot
   stands: each obstacle's straight motion is checked against the robot's footprint;
2. the robot senses (the range oracle reports the obstacles within ``sensor_range``, or
   the lidar scans and the costmap follows), its controller gives a command, and the
   robot moves on it while the obstacles stand: the footprint, at its true heading, is
   checked along the motion against them, the map's cells and the map's edge.
Both checks run in the C++ core (:class:`hapf_cpp.Scene`) at sub-steps at which no point
of the footprint moves more than a quarter cell. A collision is an overlap of the
footprint with a shape (clearance below 0). The episode ends REACHED (within
goal_tolerance), COLLISION, TIMEOUT (time_limit) or STUCK (less than the robot's radius
of net motion in the last STUCK_SECONDS).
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

from hapf.sim.controllers import Controller, Observation, make_controller
from hapf.sim.robot import Command, Robot
from hapf.sim.robot_map import RobotMap
from hapf.sim.scenario import Scenario
from hapf.sim.sensors import Lidar, make_sensor
from hapf.sim.world import World

#: Net motion below the robot's radius over this many seconds ends the episode STUCK.
STUCK_SECONDS = 30.0

#: Every this many beams of a scan are kept for the animation's rays.
RAY_STRIDE = 12

STEP_COLUMNS = ("step", "t", "x", "y", "yaw", "v", "w", "clearance", "replanned")
OBSTACLE_COLUMNS = ("step", "id", "shape", "x", "y", "radius", "width", "height", "in_map")


@dataclass
class Episode:
    """The outcome of one run: the status, the metrics and the recorded trajectory.

    With ``record_plans``, ``plans`` holds the controller's path (cells) after each step,
    ``intents`` its intended motion ((x, y) points), ``trajectories`` a local planner's
    chosen trajectory ((x, y) points: DWA's best rollout, MPPI's optimal sequence),
    ``rays`` a subset of each scan (the sensor pose and every RAY_STRIDE-th range) and
    ``marks`` the costmap's marked cells."""

    status: str
    method: str
    metrics: dict[str, Any]
    steps: list[dict[str, Any]] = field(default_factory=list)
    plans: list[np.ndarray | None] = field(default_factory=list)
    intents: list[np.ndarray | None] = field(default_factory=list)
    trajectories: list[np.ndarray | None] = field(default_factory=list)
    rays: list[tuple[tuple[float, float, float], np.ndarray] | None] = field(
        default_factory=list)
    marks: list[np.ndarray | None] = field(default_factory=list)
    #: Where each obstacle was after each step, and whether it was in the robot's map.
    track: ObstacleTrack | None = None

    @property
    def obstacles(self) -> list[dict[str, Any]]:
        """One row per obstacle and step (the columns of OBSTACLE_COLUMNS), made from the
        track when first read."""
        if self.track is None:
            return []
        if self.track.rows is None:
            self.track.rows = self.track.make_rows()
        return self.track.rows


@dataclass(eq=False)
class ObstacleTrack:
    """The obstacles over an episode: their shapes, and after each step their positions
    (N, 2), in-map flags and presence; kept as arrays and made into rows only when read."""

    shapes: list[tuple[str, float | None, float | None, float | None]]
    positions: list[np.ndarray] = field(default_factory=list)
    in_map: list[list[bool]] = field(default_factory=list)
    present: list[np.ndarray] = field(default_factory=list)
    rows: list[dict[str, Any]] | None = None

    def record(self, positions: np.ndarray, in_map: list[bool],
               present: np.ndarray | None = None) -> None:
        """The state after a step (step 0 first); ``present`` (default: all) says which
        obstacles are in the world."""
        self.positions.append(positions)
        self.in_map.append(list(in_map))
        self.present.append(np.ones(len(positions), bool) if present is None
                            else np.asarray(present, bool).copy())

    def make_rows(self) -> list[dict[str, Any]]:
        """The rows of obstacles.csv: each obstacle present at each step."""
        rows = []
        for step, (xy, flags, here) in enumerate(zip(self.positions, self.in_map,
                                                     self.present)):
            for i, (shape, radius, width, height) in enumerate(self.shapes):
                if not here[i]:
                    continue
                rows.append({"step": step, "id": i, "shape": shape, "x": float(xy[i, 0]),
                             "y": float(xy[i, 1]), "radius": radius, "width": width,
                             "height": height, "in_map": int(flags[i])})
        return rows

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, ObstacleTrack):
            return NotImplemented
        return (self.shapes == other.shapes and self.in_map == other.in_map
                and all(np.array_equal(a, b) for a, b in zip(self.positions, other.positions))
                and all(np.array_equal(a, b) for a, b in zip(self.present, other.present))
                and len(self.positions) == len(other.positions))


class Simulation:
    """One episode, a step at a time: the world, the robot, its sensor, its belief and,
    unless commands are given, its controller.

    ``step()`` lets the controller act; ``step(command)`` applies a command instead (the
    gymnasium environment's way). Each step: the obstacles move, the robot senses, the
    command is chosen, the robot moves, and both motions are checked against the truth.
    ``done`` and ``status`` tell when the episode ended; ``episode()`` gives the record."""

    def __init__(self, scenario: Scenario, method: str | Controller | None = None, *,
                 danger: float | None = None, record_plans: bool = False) -> None:
        self.scenario = scenario
        self.controller = None if method is None else make_controller(method)
        if method is None:
            self.name = "commands"
        elif isinstance(method, str):
            self.name = method
        else:
            self.name = self.controller.name or type(self.controller).__name__
        self.world = World(scenario)
        self.robot = Robot(scenario.robot, scenario.start, scenario.start_yaw)
        self.sensor = make_sensor(scenario)
        self.belief = RobotMap(scenario, reach=getattr(self.controller, "map_reach", 0.0))
        self.radius = scenario.robot_radius
        self.danger = self.radius if danger is None else danger
        self.dt = scenario.dt
        self.goal = np.asarray(scenario.goal, dtype=float)
        # Sub-steps of at most a quarter cell of any point's motion; clearances exact
        # below reach.
        self.max_step = scenario.grid.resolution / 4
        self.reach = 2.0 * (scenario.max_speed * self.dt + self.radius) + self.danger
        self.lidar = isinstance(self.sensor, Lidar)
        self.record_plans = record_plans
        self.record = Episode("TIMEOUT", self.name, {})
        self.status = "TIMEOUT"
        self.done = False
        self.step_index = 0
        self.max_steps = math.ceil(scenario.time_limit / self.dt)
        self.window = max(1, math.ceil(STUCK_SECONDS / self.dt))
        changed, self.scan = self._sense(0)
        #: What the robot saw last: the controller's (or an agent's) input.
        self.observation = self._observe(0, changed, self.scan)
        if self.controller is not None:
            self.controller.reset(self.observation)
        world = self.world
        self.track = ObstacleTrack([(o.spec.shape, o.spec.radius, None, None)
                                    if o.spec.shape == "disc" else
                                    (o.spec.shape, None, *o.spec.size)
                                    for o in world.obstacles])
        self.track.record(world.positions, self.belief.in_map, world.present)
        self.history = [self.robot.position]
        self.min_clearance = math.inf
        self.in_danger = 0.0
        self.length = 0.0
        x, y, yaw = self.robot.pose
        self.steps: list[dict[str, Any]] = [{"step": 0, "t": 0.0, "x": x, "y": y, "yaw": yaw,
                                             "v": 0.0, "w": 0.0, "clearance": None,
                                             "replanned": 0}]
        self.step_times: list[float] = []
        self.act_times: list[float] = []

    def _sense(self, step: int) -> tuple[bool, np.ndarray | None]:
        robot, belief = self.robot, self.belief
        if self.lidar:
            ranges, seen = self.sensor.scan(self.world, robot.pose, step)
            changed = belief.apply_scan(self.sensor.sensor_pose(robot.pose), ranges,
                                        self.sensor.params)
            belief.in_map = [False] * len(self.world.obstacles)
            for i in seen:
                belief.in_map[i] = True
            return changed, ranges
        return belief.apply_detections(self.sensor.sense(self.world, robot.position)), None

    def _observe(self, step: int, changed: bool, scan: np.ndarray | None) -> Observation:
        return Observation(step=step, t=step * self.dt, dt=self.dt, pose=self.robot.pose,
                           velocity=self.robot.velocity, scan=scan, map=self.belief,
                           changed=changed, goal=self.scenario.goal, robot=self.scenario.robot,
                           seed=self.scenario.seed)

    def _record_plans(self, scan: np.ndarray | None) -> None:
        controller, episode = self.controller, self.record
        episode.plans.append(None if getattr(controller, "path", None) is None
                             else np.array(controller.path))
        intent = getattr(controller, "intent", None)
        episode.intents.append(None if intent is None else np.array(intent))
        trajectory = getattr(controller, "trajectory", None)
        episode.trajectories.append(None if trajectory is None else np.array(trajectory))
        episode.rays.append(None if scan is None else
                            (self.sensor.sensor_pose(self.robot.pose),
                             np.array(scan[::RAY_STRIDE])))
        episode.marks.append(np.argwhere(self.belief.costmap.marks) if self.lidar else None)

    def step(self, command: Command | None = None) -> float:
        """One step; returns its least clearance (metres). RuntimeError once done, and
        ValueError for no command without a controller."""
        if self.done:
            raise RuntimeError(f"the episode has ended ({self.status})")
        if command is None and self.controller is None:
            raise ValueError("step() needs a command: this simulation has no controller")
        world, robot, controller = self.world, self.robot, self.controller
        dt = self.dt
        self.step_index += 1
        step = self.step_index
        t_step = time.perf_counter()
        # 1. The obstacles move over the step (ORCA walkers see the robot as it is now).
        x0, y0, yaw0 = robot.pose
        v0 = robot.velocity[0]
        discs_before, boxes_before = world.move_obstacles(
            (x0, y0, v0 * math.cos(yaw0), v0 * math.sin(yaw0), self.radius))
        # 2. Sense and act; the robot moves over the same step, and the two motions are
        #    checked together, at common instants. Why together: the robot against where
        #    the obstacles end would find overlaps at instants when they were elsewhere (a
        #    walker that crossed the robot's way behind it), the obstacles against a
        #    standing robot would miss the robot's own approach.
        replans = controller.replans if controller is not None else 0
        changed, self.scan = self._sense(step)
        self.observation = self._observe(step, changed, self.scan)
        if command is None:
            t_act = time.perf_counter()
            command = controller.act(self.observation)
            self.act_times.append(time.perf_counter() - t_act)
        v, w, heading = robot.applied(command, dt)
        x0, y0, _ = robot.pose
        clearance = world.scene.joint_swept_clearance(
            robot.footprint, (x0, y0, heading), (v, w), dt, discs_before, boxes_before,
            reach=self.reach, max_step=self.max_step)
        before = robot.position
        robot.move(command, dt)
        self.length += float(np.linalg.norm(robot.position - before))
        self.step_times.append(time.perf_counter() - t_step)
        self.history.append(robot.position)
        self.min_clearance = min(self.min_clearance, clearance)
        if clearance < self.danger:
            self.in_danger += dt
        x, y, yaw = robot.pose
        self.steps.append({"step": step, "t": step * dt, "x": x, "y": y, "yaw": yaw, "v": v,
                           "w": w, "clearance": clearance,
                           "replanned": (controller.replans - replans) if controller else 0})
        self.track.record(world.positions, self.belief.in_map, world.present)
        if self.record_plans:
            self._record_plans(self.scan)
        history = self.history
        if clearance < 0.0:
            self.status, self.done = "COLLISION", True
        elif float(np.linalg.norm(self.goal - robot.position)) <= self.scenario.goal_tolerance:
            self.status, self.done = "REACHED", True
        elif step >= self.window and float(np.linalg.norm(
                history[-1] - history[-1 - self.window])) < self.radius:
            self.status, self.done = "STUCK", True
        elif step >= self.max_steps:
            self.status, self.done = "TIMEOUT", True
        return clearance

    def episode(self) -> Episode:
        """The record so far: status, metrics, steps and the obstacles' track."""
        scenario = self.scenario
        steps = self.steps
        t_end = steps[-1]["t"]
        latencies = sorted(self.controller.latencies) if self.controller is not None else []

        def pct(q: float) -> float | None:
            return float(np.percentile(latencies, q)) * 1e3 if latencies else None

        status = self.status
        step_times = self.step_times
        metrics = {
            "status": status, "method": self.name, "scenario": scenario.path,
            "seed": scenario.seed, "model": scenario.robot.model, "robot_radius": self.radius,
            "time_to_goal": t_end if status == "REACHED" else None,
            "duration": t_end, "steps": len(steps) - 1, "path_length": self.length,
            "min_clearance": self.min_clearance, "time_in_danger": self.in_danger,
            "danger_threshold": self.danger,
            "replans": self.controller.replans if self.controller is not None else 0,
            "replan_ms_p50": pct(50), "replan_ms_p95": pct(95),
            "replan_ms_max": max(latencies) * 1e3 if latencies else None,
            # Wall time of a whole step (motion, sensing, the method, the checks): not part
            # of the recorded run, which is deterministic.
            "step_ms_median": 1e3 * statistics.median(step_times) if step_times else None,
            "step_ms_max": 1e3 * max(step_times) if step_times else None,
            # The controller's (global and local planner's) share of each step.
            "planner_step_ms_p50": _percentile_ms(self.act_times, 50),
            "planner_step_ms_p95": _percentile_ms(self.act_times, 95),
            "sensor": scenario.sensor.type,
        }
        if scenario.robot.footprint is not None:
            metrics["footprint"] = [list(p) for p in scenario.robot.footprint]
        episode = self.record
        episode.status, episode.metrics = status, metrics
        episode.steps, episode.track = steps, self.track
        return episode


def _percentile_ms(seconds: list[float], q: float) -> float | None:
    """The q-th percentile of durations in seconds, as milliseconds (None when empty)."""
    return float(np.percentile(seconds, q)) * 1e3 if seconds else None


def run_episode(scenario: Scenario, method: str | Controller, *, danger: float | None = None,
                record_plans: bool = False) -> Episode:
    """Run ``method`` (a registered name, or a Controller instance) on ``scenario``;
    ``danger`` (metres, default the robot's radius) is the clearance below which time
    counts as time in danger."""
    simulation = Simulation(scenario, method, danger=danger, record_plans=record_plans)
    while not simulation.done:
        simulation.step()
    return simulation.episode()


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
