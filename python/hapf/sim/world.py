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
from hapf.io.worlds import WorldShapes, rasterise_shapes
from hapf.sim.orca import OrcaCrowd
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
        return float(np.linalg.norm(self.velocity)) \
            if m.type in ("linear", "random_walk", "replay", "orca") \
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
            # An ORCA walker is scripted: the crowd (hapf.sim.orca) moves it.
            kind = "scripted" if spec.motion.type == "orca" else spec.motion.type
            specs.append({"shape": spec.shape, **shape, "position": spec.position,
                          "velocity": v, "type": kind, "speed": spec.motion.speed,
                          "present": spec.motion.start_time <= 0.0,
                          "waypoints": np.asarray(spec.motion.waypoints, float).reshape(-1, 2),
                          "track": np.asarray(spec.motion.track, float).reshape(-1, 3)})
        #: The obstacles' motion, in the C++ core.
        self.motion = hapf_cpp.ObstacleMotion(grid, self.static_distance, specs)
        self.positions = self.motion.positions
        self.velocities = self.motion.velocities
        self.obstacles = [ObstacleState(spec, self, i) for i, spec in enumerate(scenario.obstacles)]
        walkers = [(i, spec.position, spec.motion.goal, spec.motion.speed,
                    spec.radius if spec.shape == "disc" else 0.5 * math.hypot(*spec.size),
                    spec.motion.start_time)
                   for i, spec in enumerate(scenario.obstacles) if spec.motion.type == "orca"]
        #: The ORCA walkers, if any (they take the robot as an agent).
        self.crowd = OrcaCrowd(walkers) if walkers else None
        # A Gazebo world's map keeps its exact shapes: the truth collides and scans
        # against them, and against cells only for a box turned off the grid's axes (the
        # scene's boxes are axis-aligned), whose cells cover it.
        self.static_discs, self.static_boxes, truth = _static_shapes(grid)
        #: The cells the truth collides and scans against (the map's own, but for a world).
        self.truth_grid = truth
        kinds = np.array([spec.shape for spec in scenario.obstacles], dtype=object)
        self._disc_obstacles = np.flatnonzero(kinds == "disc")
        self._box_obstacles = np.flatnonzero(kinds == "rect")
        self._no_turns = np.zeros(0)
        self.scene = hapf_cpp.Scene(truth)
        #: Which obstacles are in the world now (a replay is only within its track).
        self.present = self.motion.present
        self._set_scene()

    def _set_scene(self) -> None:
        """The scene's shapes from the obstacles present now, then the static shapes; and
        :attr:`shape_owner`, the obstacle of each of the scene's shapes (-1: static)."""
        self.scene.set_shapes_from(self.motion)
        discs = self._disc_obstacles[self.present[self._disc_obstacles]]
        boxes = self._box_obstacles[self.present[self._box_obstacles]]
        self.shape_owner = np.concatenate([discs, -np.ones(len(self.static_discs), int), boxes,
                                           -np.ones(len(self.static_boxes), int)]).astype(int)
        if len(self.static_discs) or len(self.static_boxes):
            self.scene.set_shapes(np.vstack([self.scene.discs, self.static_discs]),
                                  np.vstack([self.scene.boxes, self.static_boxes]))

    def shapes(self) -> tuple[np.ndarray, np.ndarray]:
        """The true shapes now: discs (N, 3) of (x, y, radius) and boxes (M, 4) of
        (centre x, centre y, width, height), each in the order of the scenario's obstacles,
        then a world map's static shapes."""
        return self.scene.discs, self.scene.boxes

    def move_obstacles(self, robot: tuple[float, float, float, float, float] | None = None
                       ) -> tuple[np.ndarray, np.ndarray]:
        """One step of every obstacle's motion (:class:`hapf_cpp.ObstacleMotion`); a random
        walk's heading turns by a draw of about a radian a second, and ORCA walkers take
        ``robot`` ((x, y, vx, vy, radius), the truth's robot) as an agent.

        Returns the scene's shapes as they were before the step, in the order and number
        of the shapes now (:meth:`shapes`): an obstacle that has just appeared stands
        where it appeared, so that the motion swept is each shape's own."""
        dt = self.scenario.dt
        walks = self.motion.random_walks
        turns = self.rng.normal(0.0, math.sqrt(dt), size=walks) if walks else self._no_turns
        before, was_present = self.positions, self.present
        self.motion.step(dt, turns)
        if self.crowd is not None:
            for i, x, y, vx, vy, here in self.crowd.step(self.motion.time, dt, robot):
                self.motion.set_scripted(i, x, y, vx, vy, here)
        self.positions = self.motion.positions
        self.velocities = self.motion.velocities
        self.present = self.motion.present
        self._set_scene()
        discs, boxes = self.shapes()
        discs_before, boxes_before = discs.copy(), boxes.copy()
        moving_discs = int(self.present[self._disc_obstacles].sum())
        for k, i in enumerate(self.shape_owner[:moving_discs]):
            if was_present[i]:
                discs_before[k, :2] = before[i]
        first_box = moving_discs + len(self.static_discs)
        for k, i in enumerate(self.shape_owner[first_box:first_box + len(boxes)
                                               - len(self.static_boxes)]):
            if was_present[i]:
                boxes_before[k, :2] = before[i]
        return discs_before, boxes_before


def _static_shapes(grid: hapf_cpp.GridMap) -> tuple[np.ndarray, np.ndarray, hapf_cpp.GridMap]:
    """A world map's static discs (N, 3) and axis-aligned boxes (M, 4), and the grid the
    truth keeps (the cells of its other boxes only); for any other map, none and itself."""
    shapes = getattr(grid, "shapes", None)
    if not isinstance(shapes, WorldShapes):
        return np.zeros((0, 3)), np.zeros((0, 4)), grid
    rows, cols = grid.shape
    cells = rasterise_shapes(shapes.turned_boxes(), rows, cols, grid.resolution, grid.origin)
    truth = hapf_cpp.GridMap(cells, resolution=grid.resolution, origin=grid.origin)
    return shapes.discs.copy(), shapes.axis_aligned_boxes(), truth
