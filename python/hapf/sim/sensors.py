"""What the robot senses of the truth.

- :class:`RangeSensor`, ``type: range``: an oracle that no robot has. Every obstacle
  whose true shape lies within ``sensor_range`` of the robot's centre is reported with
  its exact shape and position, through walls.
- :class:`Lidar`, ``type: lidar``: a 2-D lidar whose rays stop at the first cell, disc or
  box they meet (:func:`hapf_cpp.lidar_scan`, in the C++ core), so that what stands
  behind a wall or a person is unseen. Its ranges follow REP 117.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hapf.sim.geometry import point_segment_distance_scalar, segment_box_distance
from hapf.sim.scenario import ObstacleSpec, Scenario
from hapf.sim.world import World


@dataclass(frozen=True)
class Detection:
    """An obstacle the range oracle reports: its index, true shape, position and speed."""

    index: int
    spec: ObstacleSpec
    position: np.ndarray
    speed: float


class RangeSensor:
    """The range oracle: exact shapes within ``sensor_range``, walls notwithstanding."""

    def __init__(self, scenario: Scenario) -> None:
        self.range = scenario.sensor_range

    @staticmethod
    def distance(spec: ObstacleSpec, position: np.ndarray, point: np.ndarray) -> float:
        """Distance from ``point`` to the obstacle's true shape (0 inside)."""
        if spec.shape == "disc":
            d = point_segment_distance_scalar(float(position[0]), float(position[1]),
                                              float(point[0]), float(point[1]),
                                              float(point[0]), float(point[1]))
            return max(0.0, d - spec.radius)
        half = np.asarray(spec.size) / 2
        return float(segment_box_distance(point, point, (position - half)[None],
                                          (position + half)[None])[0])

    def sense(self, world: World, position: np.ndarray) -> list[Detection]:
        """The obstacles within range of ``position``, each with its truth."""
        return [Detection(i, o.spec, o.position.copy(), o.speed)
                for i, o in enumerate(world.obstacles)
                if world.present[i] and self.distance(o.spec, o.position, position) <= self.range]


class Lidar:
    """A 2-D lidar mounted at ``offset`` (x forward, y left) on the robot."""

    def __init__(self, scenario: Scenario) -> None:
        self.spec = scenario.sensor
        self.seed = scenario.seed
        self.params = scenario.sensor.lidar_params(seed=scenario.seed)
        self.angles_offset = -0.5 * self.spec.fov + np.arange(self.spec.beams) * (
            self.spec.fov / (self.spec.beams - 1))

    def sensor_pose(self, pose: tuple[float, float, float]) -> tuple[float, float, float]:
        """The sensor's pose in the map frame for the robot at ``pose``."""
        x, y, yaw = pose
        ox, oy = self.spec.offset
        c, s = math.cos(yaw), math.sin(yaw)
        return (x + c * ox - s * oy, y + s * ox + c * oy, yaw)

    def scan(self, world: World, pose: tuple[float, float, float],
             step: int) -> tuple[np.ndarray, np.ndarray]:
        """The ranges (metres, REP 117) of the scan at ``step`` from the robot at ``pose``,
        its noise drawn from the scenario's seed and the step; and, for the record (not for
        the controller), the indices of the obstacles its rays hit."""
        if self.spec.noise_std > 0:
            self.params.seed = (self.seed * 1_000_003 + step) % (2 ** 62)
        ranges, hits = world.scene.scan_hits(self.sensor_pose(pose), self.params)
        owners = world.shape_owner[np.unique(hits[hits >= 0])]
        return ranges, owners[owners >= 0]

    def points(self, pose: tuple[float, float, float], ranges: np.ndarray) -> np.ndarray:
        """The (x, y) of the finite hits of a scan taken at ``pose``."""
        x, y, yaw = self.sensor_pose(pose)
        ok = np.isfinite(ranges)
        a = yaw + self.angles_offset[ok]
        return np.stack([x + ranges[ok] * np.cos(a), y + ranges[ok] * np.sin(a)], axis=1)


def make_sensor(scenario: Scenario) -> RangeSensor | Lidar:
    """The scenario's sensor."""
    return Lidar(scenario) if scenario.sensor.type == "lidar" else RangeSensor(scenario)
