"""Scenario files: a map, a robot, its start and goal, and obstacles that move or hide.

The format (YAML; world coordinates in metres in the map's ROS frame)::

    map: map1                 # a built-in map name, or a map file beside the scenario
    robot: {radius: 2.0, max_speed: 5.0}
    start: [50.5, 49.5]       # x, y, and optionally yaw (radians, default 0)
    goal: [350.5, 349.5]
    dt: 0.2                   # seconds per step
    time_limit: 200           # seconds
    sensor_range: 40          # metres: the range oracle's reach (sensor type range)
    seed: 0                   # random walks and the lidar's noise draw from it
    goal_tolerance: 2.0       # optional, metres (default: the robot's radius)
    obstacles:
      - shape: disc           # or rect
        position: [200, 150]
        radius: 4             # discs; rects take size: [width, height]
        motion: {type: linear, velocity: [0, 3]}      # or static
        # {type: patrol, waypoints: [[x, y], ...], speed: 2}
        # {type: replay, track: [[t, x, y], ...]}  (present from its first sample to its last)
        # {type: orca, goal: [x, y], speed: 1.2, start_time: 0}  (navground's ORCA: avoids
        #   the others and the robot; appears at start_time, or once 1 m clear of the
        #   robot, and leaves at its goal)
        # {type: random_walk, speed: 2}
        hidden: false         # true: in the world, not in the robot's first map

The robot is ``model: holonomic`` (the default: a disc that moves at ``max_speed`` in any
direction and turns at once) or ``model: diff_drive``, a unicycle with limits::

    robot:
      model: diff_drive
      preset: turtlebot3_burger   # or turtlebot3_waffle, jackal: fills every field below
      radius: 0.105               # a disc, or
      footprint: [[-0.21, -0.165], [-0.21, 0.165], [0.21, 0.165], [0.21, -0.165]]
      max_speed: 0.22             # m/s
      min_speed: 0.0              # m/s, negative allows reversing
      max_angular_speed: 2.84     # rad/s
      max_accel: 2.5              # m/s^2 (|v| growing)
      max_decel: 2.5              # m/s^2 (|v| shrinking)
      max_angular_accel: 3.2      # rad/s^2

A footprint is a simple polygon in the robot frame (x forward, y left, as Nav2's
``footprint``) that holds the robot's centre; a field given beside a preset overrides it.

The robot senses with ``sensor`` (default ``{type: range}``)::

    sensor: {type: lidar, beams: 720, fov: 4.712, range_min: 0.1, range_max: 30,
             noise_std: 0.0, offset: [0.0, 0.0]}   # offset: the sensor in the robot frame
    costmap: {obstacle_max_range: 2.5, raytrace_max_range: 3.0}   # Nav2's defaults

``type: range`` is an oracle that no robot has: every obstacle within ``sensor_range``
enters the robot's map with its exact cells, through walls. ``type: lidar`` casts rays
that stop at the first thing they hit, and the robot's map is built from its scans as
Nav2's obstacle layer builds it (hits nearer than obstacle_max_range are marked, the
cells along each ray up to its hit or raytrace_max_range are cleared).

:func:`load_scenario` reads one and raises ValueError naming the field at fault.
"""

from __future__ import annotations

import math
import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

import hapf_cpp

Point = tuple[float, float]

MOTIONS = ("static", "linear", "patrol", "random_walk", "replay", "orca")
SHAPES = ("disc", "rect")
MODELS = ("holonomic", "diff_drive")
SENSORS = ("range", "lidar")

#: The robots' presets: each a diff drive with its footprint and limits.
#: - TurtleBot3 Burger and Waffle: speeds from the ROBOTIS e-Manual's specifications
#:   (Burger 0.22 m/s and 2.84 rad/s, Waffle 0.26 m/s and 1.82 rad/s); accelerations
#:   (2.5 m/s^2, 3.2 rad/s^2) from turtlebot3_navigation's dwa_local_planner_params and
#:   turtlebot3_navigation2's burger.yaml / waffle.yaml (acc_lim_x, decel_lim_x,
#:   acc_lim_theta); the Burger's footprint is the disc of that burger.yaml's
#:   robot_radius (0.105 m), the Waffle's the polygon of turtlebot3_navigation's
#:   costmap_common_params_waffle.yaml.
#: - Jackal: the BARN benchmark's costmap footprint (0.42 x 0.33 m) and the base's limits
#:   from jackal_control's control.yaml as the benchmark's README states them (2.0 m/s,
#:   4 rad/s, 20 m/s^2, 25 rad/s^2); ROS's diff_drive_controller takes the reverse limit
#:   as the forward one's negative when none is given, and the deceleration as the
#:   acceleration.
PRESETS: dict[str, dict[str, Any]] = {
    "turtlebot3_burger": {"model": "diff_drive", "radius": 0.105, "max_speed": 0.22,
                          "min_speed": 0.0, "max_angular_speed": 2.84, "max_accel": 2.5,
                          "max_decel": 2.5, "max_angular_accel": 3.2},
    "turtlebot3_waffle": {"model": "diff_drive",
                          "footprint": [[-0.205, -0.155], [-0.205, 0.155], [0.077, 0.155],
                                        [0.077, -0.155]],
                          "max_speed": 0.26, "min_speed": 0.0, "max_angular_speed": 1.82,
                          "max_accel": 2.5, "max_decel": 2.5, "max_angular_accel": 3.2},
    "jackal": {"model": "diff_drive",
               "footprint": [[-0.21, -0.165], [-0.21, 0.165], [0.21, 0.165], [0.21, -0.165]],
               "max_speed": 2.0, "min_speed": -2.0, "max_angular_speed": 4.0,
               "max_accel": 20.0, "max_decel": 20.0, "max_angular_accel": 25.0},
}
LIMITS = ("max_speed", "min_speed", "max_angular_speed", "max_accel", "max_decel",
          "max_angular_accel")
ROBOT_FIELDS = ("model", "preset", "radius", "footprint", *LIMITS)


@dataclass(frozen=True)
class Motion:
    """How an obstacle moves: its type and that type's parameters (m/s, metres)."""

    type: str = "static"
    velocity: Point = (0.0, 0.0)
    waypoints: tuple[Point, ...] = ()
    speed: float = 0.0
    #: A replay's recorded track: (t, x, y) samples, seconds from the episode's start and
    #: metres, the times increasing; linearly interpolated, present from the first sample
    #: to the last.
    track: tuple[tuple[float, float, float], ...] = ()
    #: An ORCA walker's goal (x, y): it appears at ``start_time`` (seconds) where it is
    #: placed (or later, once that place is 1 m clear of the robot: hapf.sim.orca's
    #: ENTRY_GAP), walks there at ``speed`` avoiding the others and the robot
    #: (navground's ORCA), and leaves when it arrives.
    goal: Point | None = None
    start_time: float = 0.0


@dataclass(frozen=True)
class ObstacleSpec:
    """One obstacle of a scenario: a disc (radius) or a rect (size = width, height)."""

    shape: str
    position: Point
    radius: float = 0.0
    size: Point = (0.0, 0.0)
    motion: Motion = field(default_factory=Motion)
    hidden: bool = False


@dataclass(frozen=True)
class RobotSpec:
    """The robot: its motion model, footprint (a disc of ``radius`` or a polygon) and limits.

    A holonomic robot uses ``max_speed`` only; a diff drive every limit (m/s, rad/s and
    their rates, as :class:`hapf.DiffDriveLimits`)."""

    model: str = "holonomic"
    radius: float | None = 1.0
    footprint: tuple[Point, ...] | None = None
    max_speed: float = 1.0
    min_speed: float = 0.0
    max_angular_speed: float = 2.84
    max_accel: float = 2.5
    max_decel: float = 2.5
    max_angular_accel: float = 3.2
    preset: str | None = None

    def shape(self) -> hapf_cpp.Footprint:
        """The footprint as the C++ core's :class:`hapf_cpp.Footprint`."""
        if self.footprint is not None:
            return hapf_cpp.Footprint.polygon(self.footprint)
        return hapf_cpp.Footprint.disc(float(self.radius))

    def limits(self) -> hapf_cpp.DiffDriveLimits:
        """The limits as :class:`hapf_cpp.DiffDriveLimits`."""
        return hapf_cpp.DiffDriveLimits(**{k: getattr(self, k) for k in LIMITS})

    @property
    def planning_radius(self) -> float:
        """The disc the planners keep clear: the radius, or the footprint's circumscribed
        radius (conservative at every heading)."""
        return float(self.shape().radius)


@dataclass(frozen=True)
class SensorSpec:
    """The robot's sensor: the range oracle (``range``) or a 2-D lidar (``lidar``)."""

    type: str = "range"
    beams: int = 720
    fov: float = 4.71238898038469
    range_min: float = 0.1
    range_max: float = 30.0
    noise_std: float = 0.0
    offset: Point = (0.0, 0.0)

    def lidar_params(self, seed: int = 0) -> hapf_cpp.LidarParams:
        """The lidar's :class:`hapf_cpp.LidarParams`, its noise drawn from ``seed``."""
        return hapf_cpp.LidarParams(beams=self.beams, fov=self.fov, range_min=self.range_min,
                                    range_max=self.range_max, noise_std=self.noise_std,
                                    seed=seed)


@dataclass(frozen=True)
class CostmapSpec:
    """Nav2's obstacle-layer ranges (metres) for a costmap built from scans."""

    obstacle_max_range: float = 2.5
    raytrace_max_range: float = 3.0


@dataclass(frozen=True)
class Scenario:
    """A whole scenario, validated."""

    map: str
    grid: hapf_cpp.GridMap
    robot_radius: float
    max_speed: float
    start: Point
    goal: Point
    dt: float
    time_limit: float
    sensor_range: float
    seed: int
    goal_tolerance: float
    obstacles: tuple[ObstacleSpec, ...]
    path: str = ""
    start_yaw: float = 0.0
    robot: RobotSpec = field(default_factory=RobotSpec)
    sensor: SensorSpec = field(default_factory=SensorSpec)
    costmap: CostmapSpec = field(default_factory=CostmapSpec)


def _number(value: Any, where: str, *, positive: bool = False, non_negative: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ValueError(f"{where}: expected a finite number, got {value!r}")
    if positive and value <= 0:
        raise ValueError(f"{where}: must be > 0, got {value!r}")
    if non_negative and value < 0:
        raise ValueError(f"{where}: must be >= 0, got {value!r}")
    return float(value)


def _point(value: Any, where: str) -> Point:
    if not isinstance(value, (list, tuple)) or len(value) != 2:
        raise ValueError(f"{where}: expected [x, y], got {value!r}")
    return (_number(value[0], f"{where}[0]"), _number(value[1], f"{where}[1]"))


def _mapping(value: Any, where: str) -> Mapping[str, Any]:
    if not isinstance(value, Mapping):
        raise ValueError(f"{where}: expected a mapping, got {value!r}")
    return value


def _known(data: Mapping[str, Any], allowed: tuple[str, ...], where: str) -> None:
    unknown = sorted(set(data) - set(allowed))
    if unknown:
        raise ValueError(f"{where}: unknown field(s) {', '.join(map(str, unknown))}; "
                         f"known: {', '.join(allowed)}")


def _motion(value: Any, where: str) -> Motion:
    data = _mapping(value, where)
    _known(data, ("type", "velocity", "waypoints", "speed", "track", "goal", "start_time"),
           where)
    kind = data.get("type", "static")
    if kind not in MOTIONS:
        raise ValueError(f"{where}.type: must be one of {', '.join(MOTIONS)}, got {kind!r}")
    if kind == "linear":
        if "velocity" not in data:
            raise ValueError(f"{where}.velocity: a linear motion needs a velocity [vx, vy]")
        return Motion(kind, velocity=_point(data["velocity"], f"{where}.velocity"))
    if kind == "patrol":
        points = data.get("waypoints")
        if not isinstance(points, (list, tuple)) or len(points) < 2:
            raise ValueError(f"{where}.waypoints: a patrol needs at least two [x, y] waypoints")
        return Motion(kind, waypoints=tuple(_point(p, f"{where}.waypoints[{i}]")
                                            for i, p in enumerate(points)),
                      speed=_number(data.get("speed"), f"{where}.speed", positive=True))
    if kind == "random_walk":
        return Motion(kind, speed=_number(data.get("speed"), f"{where}.speed", positive=True))
    if kind == "replay":
        return Motion(kind, track=_track(data.get("track"), f"{where}.track"))
    if kind == "orca":
        return Motion(kind, goal=_point(data.get("goal"), f"{where}.goal"),
                      speed=_number(data.get("speed"), f"{where}.speed", positive=True),
                      start_time=_number(data.get("start_time", 0.0), f"{where}.start_time",
                                         non_negative=True))
    return Motion("static")


def _track(value: Any, where: str) -> tuple[tuple[float, float, float], ...]:
    """A replay's [[t, x, y], ...], checked: finite numbers, the times increasing."""
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if not isinstance(value, (list, tuple)) or not value:
        raise ValueError(f"{where}: a replay needs a track of one or more [t, x, y] samples")
    out = []
    for i, sample in enumerate(value):
        if not isinstance(sample, (list, tuple)) or len(sample) != 3:
            raise ValueError(f"{where}[{i}]: expected [t, x, y], got {sample!r}")
        t, x, y = (_number(v, f"{where}[{i}]") for v in sample)
        if out and not t > out[-1][0]:
            raise ValueError(f"{where}[{i}]: the times must increase ({t} after {out[-1][0]})")
        out.append((t, x, y))
    return tuple(out)


def _obstacle(value: Any, where: str) -> ObstacleSpec:
    data = _mapping(value, where)
    _known(data, ("shape", "position", "radius", "size", "motion", "hidden"), where)
    shape = data.get("shape")
    if shape not in SHAPES:
        raise ValueError(f"{where}.shape: must be disc or rect, got {shape!r}")
    hidden = data.get("hidden", False)
    if not isinstance(hidden, bool):
        raise ValueError(f"{where}.hidden: expected true or false, got {hidden!r}")
    motion = _motion(data.get("motion", {"type": "static"}), f"{where}.motion")
    # A replay starts at its first sample unless a position is given.
    position = _point(data["position"], f"{where}.position") if "position" in data or \
        motion.type != "replay" else (motion.track[0][1], motion.track[0][2])
    if shape == "disc":
        if "size" in data:
            raise ValueError(f"{where}.size: a disc takes a radius, not a size")
        radius = _number(data.get("radius"), f"{where}.radius", positive=True)
        return ObstacleSpec(shape, position, radius=radius, motion=motion, hidden=hidden)
    if "radius" in data:
        raise ValueError(f"{where}.radius: a rect takes a size [width, height], not a radius")
    size = _point(data.get("size"), f"{where}.size")
    if min(size) <= 0:
        raise ValueError(f"{where}.size: width and height must be > 0, got {list(size)}")
    return ObstacleSpec(shape, position, size=size, motion=motion, hidden=hidden)


FIELDS = ("map", "robot", "start", "goal", "dt", "time_limit", "sensor_range", "seed",
          "goal_tolerance", "obstacles", "sensor", "costmap")
REQUIRED = ("map", "robot", "start", "goal", "dt", "time_limit")


def _robot(value: Any) -> RobotSpec:
    data = dict(_mapping(value, "robot"))
    _known(data, ROBOT_FIELDS, "robot")
    preset = data.pop("preset", None)
    fields: dict[str, Any] = {}
    if preset is not None:
        if preset not in PRESETS:
            raise ValueError(f"robot.preset: must be one of {', '.join(PRESETS)}, got {preset!r}")
        fields.update(PRESETS[preset])
    if "radius" in data and "footprint" in data:
        raise ValueError("robot: give a radius (a disc) or a footprint (a polygon), not both")
    if "radius" in data:
        fields.pop("footprint", None)
    if "footprint" in data:
        fields.pop("radius", None)
    fields.update(data)
    model = fields.get("model", "holonomic")
    if model not in MODELS:
        raise ValueError(f"robot.model: must be one of {', '.join(MODELS)}, got {model!r}")
    if "max_speed" not in fields:
        raise ValueError("robot.max_speed: missing (or name a preset)")
    radius = footprint = None
    if "footprint" in fields:
        points = fields["footprint"]
        if not isinstance(points, (list, tuple)) or len(points) < 3:
            raise ValueError("robot.footprint: expected a polygon [[x, y], ...] of 3 or more "
                             f"vertices, got {points!r}")
        footprint = tuple(_point(p, f"robot.footprint[{i}]") for i, p in enumerate(points))
        try:
            hapf_cpp.Footprint.polygon(footprint)
        except ValueError as e:
            raise ValueError(f"robot.footprint: {e}") from None
    else:
        if "radius" not in fields:
            raise ValueError("robot.radius: missing (a disc's radius, or give a footprint)")
        radius = _number(fields["radius"], "robot.radius", positive=True)
    limits = {}
    for key in LIMITS:
        if key in fields:
            limits[key] = _number(fields[key], f"robot.{key}")
    for key, value in limits.items():
        if key == "min_speed":
            if value > 0:
                raise ValueError(f"robot.min_speed: must be <= 0 (negative allows reversing), "
                                 f"got {value!r}")
        elif value <= 0:
            raise ValueError(f"robot.{key}: must be > 0, got {value!r}")
    return RobotSpec(model=model, radius=radius, footprint=footprint, preset=preset, **limits)


def _sensor(value: Any) -> SensorSpec:
    data = _mapping(value, "sensor")
    _known(data, ("type", "beams", "fov", "range_min", "range_max", "noise_std", "offset"),
           "sensor")
    kind = data.get("type", "range")
    if kind not in SENSORS:
        raise ValueError(f"sensor.type: must be one of {', '.join(SENSORS)}, got {kind!r}")
    if kind == "range":
        extra = sorted(set(data) - {"type"})
        if extra:
            raise ValueError(f"sensor: {', '.join(extra)} belong to type lidar; the range "
                             "oracle reads sensor_range")
        return SensorSpec("range")
    beams = data.get("beams", 720)
    if isinstance(beams, bool) or not isinstance(beams, int) or beams < 2:
        raise ValueError(f"sensor.beams: expected an integer >= 2, got {beams!r}")
    spec = SensorSpec(
        "lidar", beams=beams,
        fov=_number(data.get("fov", SensorSpec.fov), "sensor.fov", positive=True),
        range_min=_number(data.get("range_min", SensorSpec.range_min), "sensor.range_min",
                          non_negative=True),
        range_max=_number(data.get("range_max", SensorSpec.range_max), "sensor.range_max",
                          positive=True),
        noise_std=_number(data.get("noise_std", 0.0), "sensor.noise_std", non_negative=True),
        offset=_point(data.get("offset", [0.0, 0.0]), "sensor.offset"))
    try:
        spec.lidar_params()
    except ValueError as e:
        raise ValueError(f"sensor: {e}") from None
    return spec


def _costmap(value: Any) -> CostmapSpec:
    data = _mapping(value, "costmap")
    _known(data, ("obstacle_max_range", "raytrace_max_range"), "costmap")
    return CostmapSpec(**{k: _number(data[k], f"costmap.{k}", positive=True) for k in data})


def _start(value: Any) -> tuple[Point, float]:
    if isinstance(value, (list, tuple)) and len(value) == 3:
        return (_point(value[:2], "start"), _number(value[2], "start[2] (yaw)"))
    if not isinstance(value, (list, tuple)) or len(value) != 2:
        raise ValueError(f"start: expected [x, y] or [x, y, yaw], got {value!r}")
    return _point(value, "start"), 0.0


def parse_scenario(data: Any, base: str | os.PathLike[str] = ".", name: str = "", *,
                   grid: hapf_cpp.GridMap | None = None) -> Scenario:
    """A Scenario from parsed YAML ``data``; map files are looked up relative to ``base``.
    ``grid``, when given, is the map already loaded (``map`` then only names it)."""
    from hapf import maps

    data = _mapping(data, "scenario")
    _known(data, FIELDS, "scenario")
    for key in REQUIRED:
        if key not in data:
            raise ValueError(f"{key}: missing (a scenario needs {', '.join(REQUIRED)}, and "
                             "sensor_range for the range sensor)")
    sensor = _sensor(data.get("sensor", {"type": "range"}))
    if sensor.type == "range" and "sensor_range" not in data:
        raise ValueError("sensor_range: missing (the range sensor's reach, metres)")
    spec = data["map"]
    if not isinstance(spec, str):
        raise ValueError(f"map: expected a built-in name or a file, got {spec!r}")
    candidate = Path(base) / spec
    if grid is None:
        try:
            grid = maps.resolve_map(str(candidate) if candidate.exists() else spec)[0]
        except (ValueError, OSError) as e:
            raise ValueError(f"map: {e}") from None
    elif not isinstance(grid, hapf_cpp.GridMap):
        raise TypeError(f"grid: expected a GridMap, got {type(grid).__name__}")
    robot = _robot(data["robot"])
    radius = robot.planning_radius
    speed = robot.max_speed
    start, start_yaw = _start(data["start"])
    goal = _point(data["goal"], "goal")
    for key, (x, y) in (("start", start), ("goal", goal)):
        try:
            cell = grid.world_to_cell(x, y)
        except (IndexError, ValueError):
            raise ValueError(f"{key}: ({x}, {y}) is off the map") from None
        if grid.occupancy[cell]:
            raise ValueError(f"{key}: ({x}, {y}) is on an obstacle of the map")
    seed = data.get("seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise ValueError(f"seed: expected an integer >= 0, got {seed!r}")
    obstacles = data.get("obstacles", [])
    if not isinstance(obstacles, list):
        raise ValueError(f"obstacles: expected a list, got {obstacles!r}")
    return Scenario(
        map=spec, grid=grid, robot_radius=radius, max_speed=speed, start=start, goal=goal,
        dt=_number(data["dt"], "dt", positive=True),
        time_limit=_number(data["time_limit"], "time_limit", positive=True),
        sensor_range=_number(data.get("sensor_range", sensor.range_max), "sensor_range",
                             non_negative=True),
        seed=seed,
        goal_tolerance=_number(data.get("goal_tolerance", radius), "goal_tolerance",
                               positive=True),
        obstacles=tuple(_obstacle(o, f"obstacles[{i}]") for i, o in enumerate(obstacles)),
        path=name, start_yaw=start_yaw, robot=robot, sensor=sensor,
        costmap=_costmap(data.get("costmap", {})))


def load_scenario(path: str | os.PathLike[str], *, seed: int | None = None) -> Scenario:
    """Read a scenario file; ``seed`` overrides its seed. ValueError names the bad field."""
    import dataclasses

    import yaml

    path = Path(path)
    try:
        data = yaml.safe_load(path.read_text())
    except OSError as e:
        raise ValueError(f"{path}: cannot read the scenario ({e.strerror})") from None
    except yaml.YAMLError as e:
        raise ValueError(f"{path}: not valid YAML ({e})") from None
    try:
        scenario = parse_scenario(data, path.parent, str(path))
    except ValueError as e:
        raise ValueError(f"{path}: {e}") from None
    if seed is not None:
        if seed < 0:
            raise ValueError(f"seed must be >= 0, got {seed}")
        scenario = dataclasses.replace(scenario, seed=seed)
    return scenario
