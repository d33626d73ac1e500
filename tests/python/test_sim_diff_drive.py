"""The simulator's diff-drive robots with a lidar: the scenario format, the shipped
scenarios' target, a BARN door at which the local APF's push held the robot, and an
independent re-check of the saved episodes (footprint collisions against the true shapes
and the map's cells, the speed limits, and motion on arcs along the heading), from the CSV
files alone."""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import numpy as np
import pytest

from hapf import sim
from hapf.experiments import barn
from hapf.sim import controllers

BARN = Path(__file__).parent / "data" / "barn"
SCENARIOS = Path(__file__).resolve().parents[2] / "maps" / "scenarios"
DIFF_DRIVE = ("tb3_house_walkers", "waffle_doorway_crossing", "jackal_hidden_corner",
              "jackal_crowd_crossing", "jackal_corridor_oncoming")

BASE = {"map": "open", "robot": {"preset": "jackal"}, "start": [10.5, 9.5, 0.5],
        "goal": [140.5, 89.5], "dt": 0.1, "time_limit": 100,
        "sensor": {"type": "lidar"}}


def test_presets_fill_the_robot_and_fields_override_them():
    s = sim.parse_scenario(BASE)
    assert s.robot.model == "diff_drive" and s.start == (10.5, 9.5) and s.start_yaw == 0.5
    assert s.robot.footprint == ((-0.21, -0.165), (-0.21, 0.165), (0.21, 0.165), (0.21, -0.165))
    assert (s.robot.max_speed, s.robot.max_angular_speed, s.robot.max_accel) == (2.0, 4.0, 20.0)
    assert s.robot_radius == pytest.approx(math.hypot(0.21, 0.165))
    s = sim.parse_scenario({**BASE, "robot": {"preset": "jackal", "max_speed": 0.5,
                                              "radius": 0.3}})
    assert s.robot.max_speed == 0.5 and s.robot.footprint is None and s.robot.radius == 0.3
    assert sim.parse_scenario({**BASE, "start": [10.5, 9.5]}).start_yaw == 0.0
    lidar = sim.parse_scenario(BASE).sensor
    assert (lidar.type, lidar.beams, lidar.range_max) == ("lidar", 720, 30.0)
    # Old files: the holonomic disc and the range oracle.
    old = sim.parse_scenario({**BASE, "robot": {"radius": 1.0, "max_speed": 2.0},
                              "sensor_range": 10, "sensor": {"type": "range"}})
    assert old.robot.model == "holonomic" and old.sensor.type == "range"


@pytest.mark.parametrize("change, message", [
    ({"robot": {"preset": "roomba"}},
     "robot.preset: must be one of turtlebot3_burger, turtlebot3_waffle, jackal"),
    ({"robot": {"model": "diff_drive", "max_speed": 1,
                "footprint": [[-1, -1], [1, 1], [1, -1], [-1, 1]]}},
     "robot.footprint: footprint is not a simple polygon"),
    ({"robot": {"model": "diff_drive", "max_speed": 1, "footprint": [[1, 1], [2, 1], [2, 2]]}},
     "robot.footprint: .*centre"),
    ({"robot": {"preset": "jackal", "max_accel": 0}}, "robot.max_accel: must be > 0"),
    ({"robot": {"preset": "jackal", "max_angular_speed": -1}},
     "robot.max_angular_speed: must be > 0"),
    ({"robot": {"preset": "jackal", "min_speed": 0.2}}, "robot.min_speed: must be <= 0"),
    ({"robot": {"model": "tank", "max_speed": 1, "radius": 1}}, "robot.model: must be one of"),
    ({"robot": {"radius": 1, "footprint": [[1, 0], [-1, 1], [-1, -1]], "max_speed": 1}},
     "not both"),
    ({"start": [10.5, 9.5, "north"]}, r"start\[2\] \(yaw\): expected a finite number"),
    ({"sensor": {"type": "lidar", "beams": 1}}, "sensor.beams: expected an integer >= 2"),
    ({"sensor": {"type": "lidar", "range_min": 3, "range_max": 2}}, "range_min must be <"),
    ({"sensor": {"type": "sonar"}}, "sensor.type: must be one of range, lidar"),
    ({"sensor": {"type": "range", "beams": 5}}, "belong to type lidar"),
    ({"costmap": {"obstacle_max_range": -1}}, "costmap.obstacle_max_range: must be > 0"),
    ({"costmap": {"range": 2}}, "costmap: unknown field"),
])
def test_a_malformed_robot_or_sensor_names_the_field(change, message):
    with pytest.raises(ValueError, match=message):
        sim.parse_scenario({**BASE, **change})


def test_the_range_oracle_still_needs_its_range():
    with pytest.raises(ValueError, match="sensor_range: missing"):
        sim.parse_scenario({**BASE, "sensor": {"type": "range"}})


@pytest.mark.parametrize("name", DIFF_DRIVE)
def test_hybrid_apf_reaches_every_diff_drive_scenario_without_collision(name):
    for seed in range(5):
        e = sim.run_episode(sim.load_scenario(SCENARIOS / f"{name}.yaml", seed=seed),
                            "hybrid+apf")
        assert e.status == "REACHED", (name, seed, e.status)
        assert e.metrics["min_clearance"] > 0.0


def test_hybrid_apf_follows_its_path_through_a_door_where_the_push_held_it(monkeypatch):
    # BARN world 166: at a door 0.75 m wide, the push off the crowded left jamb turns the
    # heading into the right one, and the guard holds the robot there. Once held for
    # STANDOFF_SECONDS, the robot follows its path by pure pursuit and gets through.
    scenario = barn.barn_scenario(BARN, 166)
    e = sim.run_episode(scenario, "hybrid+apf")
    assert e.status == "REACHED"
    assert e.metrics["min_clearance"] > 0.0
    # Without the pursuit, the same robot stands at the door until it is STUCK.
    monkeypatch.setattr(controllers, "PURSUE_SECONDS", 0.0)
    held = sim.run_episode(scenario, "hybrid+apf")
    assert held.status == "STUCK"
    last = held.steps[-1]
    assert math.dist((last["x"], last["y"]), (-1.73, 5.98)) < 0.1


def _arc(x, y, yaw, v, w, t):
    """The closed-form unicycle motion (independent of the simulator's)."""
    if abs(w) < 1e-12:
        return x + v * t * math.cos(yaw), y + v * t * math.sin(yaw), yaw + w * t
    return (x + v / w * (math.sin(yaw + w * t) - math.sin(yaw)),
            y - v / w * (math.cos(yaw + w * t) - math.cos(yaw)), yaw + w * t)


def _collides(points: np.ndarray, obstacles: list[dict], occ: np.ndarray, res: float) -> bool:
    for o in obstacles:
        c = np.array([float(o["x"]), float(o["y"])])
        if o["shape"] == "disc":
            if (np.hypot(*(points - c).T) < float(o["radius"])).any():
                return True
        else:
            half = np.array([float(o["width"]), float(o["height"])]) / 2
            if (np.abs(points - c) < half).all(axis=1).any():
                return True
    rows, cols = occ.shape
    col = np.floor(points[:, 0] / res).astype(int)
    row = rows - 1 - np.floor(points[:, 1] / res).astype(int)
    off = (col < 0) | (col >= cols) | (row < 0) | (row >= rows)
    return bool(off.any() or occ[row[~off], col[~off]].any())


def _footprint_points(footprint, x, y, yaw) -> np.ndarray:
    """Points on the footprint's edges and inside it, placed at (x, y, yaw)."""
    from matplotlib.path import Path as MplPath

    p = np.asarray(footprint, float)
    t = np.linspace(0, 1, 30)[:, None]
    edges = np.concatenate([p[i] + t * (p[(i + 1) % len(p)] - p[i]) for i in range(len(p))])
    gx, gy = np.meshgrid(np.linspace(p[:, 0].min(), p[:, 0].max(), 12),
                         np.linspace(p[:, 1].min(), p[:, 1].max(), 12))
    grid = np.stack([gx.ravel(), gy.ravel()], 1)
    local = np.concatenate([edges, grid[MplPath(p).contains_points(grid)]])
    c, s = math.cos(yaw), math.sin(yaw)
    return np.stack([x + c * local[:, 0] - s * local[:, 1],
                     y + s * local[:, 0] + c * local[:, 1]], 1)


@pytest.mark.parametrize("name", ["jackal_crowd_crossing", "waffle_doorway_crossing"])
def test_saved_episodes_recheck_clean_from_the_csv_files(name, tmp_path):
    scenario = sim.load_scenario(SCENARIOS / f"{name}.yaml")
    episode = sim.run_episode(scenario, "hybrid+apf")
    files = sim.write_episode(episode, scenario, tmp_path, animation=False)
    summary = json.loads(files[0].read_text())
    assert summary["model"] == "diff_drive" and summary["sensor"] == "lidar"
    footprint = summary["footprint"]
    steps = list(csv.DictReader(files[1].open()))
    assert list(steps[0]) == ["step", "t", "x", "y", "yaw", "v", "w", "clearance", "replanned"]
    obstacles: dict[int, list[dict]] = {}
    for o in csv.DictReader(files[2].open()):
        obstacles.setdefault(int(o["step"]), []).append(o)
    r = scenario.robot
    dt = scenario.dt
    occ = np.asarray(scenario.grid.occupancy)
    res = scenario.grid.resolution
    for a, b in zip(steps, steps[1:]):
        x, y, yaw, v0, w0 = (float(a[k]) for k in ("x", "y", "yaw", "v", "w"))
        v, w = float(b["v"]), float(b["w"])
        # The limits and the accelerations.
        assert r.min_speed - 1e-9 <= v <= r.max_speed + 1e-9
        assert abs(w) <= r.max_angular_speed + 1e-9
        assert abs(v - v0) <= max(r.max_accel, r.max_decel) * dt + 1e-9
        assert abs(w - w0) <= r.max_angular_accel * dt + 1e-9
        # Motion along the heading, on the arc of (v, w).
        ex, ey, eyaw = _arc(x, y, yaw, v, w, dt)
        assert (float(b["x"]), float(b["y"])) == pytest.approx((ex, ey), abs=1e-6)
        assert math.remainder(float(b["yaw"]) - eyaw, 2 * math.pi) == pytest.approx(0, abs=1e-6)
        # No overlap of the footprint with the true shapes or the map, at the step's end
        # and at four instants along the arc.
        for k in range(1, 5):
            px, py, pyaw = _arc(x, y, yaw, v, w, dt * k / 4)
            pts = _footprint_points(footprint, px, py, pyaw)
            assert not _collides(pts, obstacles[int(b["step"])], occ, res), (b["step"], k)
