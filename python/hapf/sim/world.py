"""The world's truth: the static map and every obstacle's true shape and motion.

Nothing here is the robot's: its state is :mod:`hapf.sim.robot`, what it senses
:mod:`hapf.sim.sensors`, and what it believes :mod:`hapf.sim.robot_map`. The per-step
geometry (a footprint's clearance swept over a motion, the lidar's rays) runs in the C++
core's :class:`hapf_cpp.Scene`, which this module keeps in step with the obstacles.
"""

from __future__ import annotations

import math

import numpy as np

import hapf_cpp
from hapf.sim.scenario import ObstacleSpec, Scenario


class ObstacleState:
    """An obstacle now: its spec (shape and size, metres, held once) and, read from the
    world's motion, its position and velocity (m, m/s)."""

    __slots__ = ("index", "spec", "world")

    def __init__(self, spec: ObstacleSpec, world: World, index: int) -> None:
        self.spec = spec
        self.world = world
        self.index = index

    @property
    def position(self) -> np.ndarray:
        """(x, y) now, metres."""
        return self.world.positions[self.index].copy()

    @property
    def velocity(self) -> np.ndarray:
        """(vx, vy) now, m/s (0 for a patrol or a static obstacle)."""
        return self.world.velocities[self.index].copy()

    @property
    def speed(self) -> float:
        """How fast it moves, m/s."""
        m = self.spec.motion
        return float(np.linalg.norm(self.velocity)) if m.type in ("linear", "random_walk") \
            else m.speed


class World:
    """A scenario's truth in motion: the static map, the obstacles and their scene."""

    def __init__(self, scenario: Scenario) -> None:
        self.scenario = scenario
        grid = scenario.grid
        self.grid = grid
        self.rows, self.cols = grid.shape
        self.resolution = grid.resolution
        self.static = np.array(grid.occupancy, dtype=bool)
        self.static_distance = hapf_cpp.distance_transform(self.static)
        self.rng = np.random.default_rng([scenario.seed, 17])
        specs = []
        for spec in scenario.obstacles:
            v = np.asarray(spec.motion.velocity, dtype=float)
            if spec.motion.type == "random_walk":
                angle = self.rng.uniform(0, 2 * math.pi)
                v = spec.motion.speed * np.array([math.cos(angle), math.sin(angle)])
            shape = {"radius": spec.radius} if spec.shape == "disc" else {"size": spec.size}
            specs.append({"shape": spec.shape, **shape, "position": spec.position,
                          "velocity": v, "type": spec.motion.type, "speed": spec.motion.speed,
                          "waypoints": np.asarray(spec.motion.waypoints, float).reshape(-1, 2)})
        #: The obstacles' motion, in the C++ core.
        self.motion = hapf_cpp.ObstacleMotion(grid, self.static_distance, specs)
        self.positions = self.motion.positions
        self.velocities = self.motion.velocities
        self.obstacles = [ObstacleState(spec, self, i) for i, spec in enumerate(scenario.obstacles)]
        #: The obstacle of each of the scene's shapes: the discs, then the boxes.
        kinds = [spec.shape for spec in scenario.obstacles]
        self.shape_owner = np.array([i for i, k in enumerate(kinds) if k == "disc"]
                                    + [i for i, k in enumerate(kinds) if k == "rect"], dtype=int)
        self._no_turns = np.zeros(0)
        self.scene = hapf_cpp.Scene(grid)
        self.scene.set_shapes_from(self.motion)

    def shapes(self) -> tuple[np.ndarray, np.ndarray]:
        """The true shapes now: discs (N, 3) of (x, y, radius) and boxes (M, 4) of
        (centre x, centre y, width, height), each in the order of the scenario's obstacles."""
        return self.scene.discs, self.scene.boxes

    def move_obstacles(self) -> None:
        """One step of every obstacle's motion (:class:`hapf_cpp.ObstacleMotion`); a random
        walk's heading turns by a draw of about a radian a second."""
        dt = self.scenario.dt
        walks = self.motion.random_walks
        turns = self.rng.normal(0.0, math.sqrt(dt), size=walks) if walks else self._no_turns
        self.motion.step(dt, turns)
        self.positions = self.motion.positions
        self.velocities = self.motion.velocities
        self.scene.set_shapes_from(self.motion)
