"""The robot's belief: its map of the world, and the configuration space it plans on.

The map is a :class:`hapf.DynamicMap` (an occupancy and its exact distance transform
under changes) of the known static map plus what the robot has sensed:

- with the range oracle, each reported obstacle's exact cells: known static ones from
  the start, hidden static ones once sensed (they stay), and moving ones while they are
  reported, grown by the way they can go in PREDICT_STEPS steps;
- with a lidar, the costmap that Nav2's obstacle layer builds from the scans
  (:class:`hapf_cpp.ObstacleLayer`: each scan clears along its rays, then marks its
  hits), over the static map and the static obstacles known from the start.

The configuration space is the cells within the robot's planning radius plus
CSPACE_MARGIN of an obstacle (:func:`configuration_space`); it is a second DynamicMap,
followed incrementally where the map's distances changed, that the planners plan on.
"""

from __future__ import annotations

import numpy as np

import hapf_cpp
from hapf.sim import obstacles as shapes
from hapf.sim.scenario import ObstacleSpec, Scenario
from hapf.sim.sensors import Detection

#: Cells added to the robot's radius in the configuration space: a cell's centre may lie
#: up to half a diagonal (0.71 cell) from an obstacle's true edge.
CSPACE_MARGIN = 1.0

#: Steps of a moving obstacle's motion by which its shape grows in the robot's map.
PREDICT_STEPS = 5

#: The fields the robot's planners use (Table 2), and their reach in cells: the distance
#: cap of the robot's maps, so that updates stay local and the fields exact.
FIELD_PARAMS = hapf_cpp.FieldParams.paper_table2()
FIELD_REACH = 20.0

#: Cells beyond the configuration space's threshold to which a lidar map's distances are
#: exact.
LIDAR_CAP_MARGIN = 2.0

_NONE = np.zeros((0, 2), dtype=np.int64)


def configuration_space(distance: np.ndarray, radius_cells: float) -> np.ndarray:
    """The cells a disc of ``radius_cells`` centred there would overlap an obstacle in:
    those within the radius plus CSPACE_MARGIN of one, by the distance transform
    (:func:`hapf_cpp.configuration_space`)."""
    return hapf_cpp.configuration_space(distance, radius_cells + CSPACE_MARGIN)


def shape_cells(grid: hapf_cpp.GridMap, spec: ObstacleSpec, position: np.ndarray,
                grow: float = 0.0) -> np.ndarray:
    """The cells an obstacle's shape covers at ``position``, grown by ``grow`` metres."""
    rc = grid.world_to_cells(np.asarray(position, dtype=float).reshape(1, 2))[0]
    res = grid.resolution
    if spec.shape == "disc":
        return shapes.disc_cells((rc[0], rc[1]), (spec.radius + grow) / res, grid.shape)
    w, h = spec.size
    return shapes.rect_cells((rc[0], rc[1]), ((h + 2 * grow) / res, (w + 2 * grow) / res),
                             grid.shape)


#: The people tracker's parameters.
TRACKER = hapf_cpp.TrackerParams()


class RobotMap:
    """What the robot believes: its map, its configuration space and what is in them."""

    def __init__(self, scenario: Scenario, reach: float = 0.0) -> None:
        """The belief for ``scenario``; ``reach`` (metres) is how far from an obstacle its
        distances must be exact at least (a local planner's inflation radius)."""
        # Kept private: the scenario holds the truth, which a controller must not read.
        self._scenario = scenario
        self.dt = scenario.dt
        grid = scenario.grid
        self.grid = grid
        self.rows, self.cols = grid.shape
        self.resolution = grid.resolution
        self.radius_cells = scenario.robot_radius / self.resolution
        static = np.array(grid.occupancy, dtype=bool)
        specs = scenario.obstacles
        #: Static obstacles known from the start (and, with the oracle, once sensed).
        self.known = [s.motion.type == "static" and not s.hidden for s in specs]
        #: Whether each obstacle is in the map after the last sensing.
        self.in_map = [False] * len(specs)
        #: The moving obstacles the range oracle reports now, as discs (x, y, radius; a
        #: box's bounding circle): the guard keeps from them as from what walks.
        self.movers = np.zeros((0, 3))
        self.lidar = scenario.sensor.type == "lidar"
        if self.lidar:
            # The known static obstacles are part of the static layer: never cleared.
            for spec, known in zip(specs, self.known):
                if known:
                    cells = shape_cells(grid, spec, np.asarray(spec.position, float))
                    static[cells[:, 0], cells[:, 1]] = True
        self.static = static
        self.cspace_threshold = self.radius_cells + CSPACE_MARGIN
        # The map's distances are read against the configuration space's threshold: with
        # the scans' costmap (a new change every step) they are kept exact only a little
        # beyond it, so that each update recomputes a small window. The range oracle's
        # map keeps its reach of FIELD_REACH beyond the robot.
        cap = (self.cspace_threshold + LIDAR_CAP_MARGIN if self.lidar
               else FIELD_REACH + self.radius_cells + CSPACE_MARGIN)
        cap = max(cap, reach / self.resolution + 1.0)
        self.map = hapf_cpp.DynamicMap(static, distance_cap=cap)
        self.layer = shapes.ObstacleLayer(self.map)  # the oracle's obstacle cells
        self.costmap = None
        #: The people the scans track (:class:`hapf_cpp.PeopleTracker`), with the lidar.
        self.tracker = None
        #: The tracked people now: (N, 5) discs that move, x, y, vx, vy, radius (metres,
        #: m/s); the guard evades those that walk.
        self.tracks = np.zeros((0, 5))
        if self.lidar:
            # The static map is the tracker's background: the faces of walls and posts (a
            # wall seen at a grazing angle breaks into person-wide runs) are not people.
            self.tracker = hapf_cpp.PeopleTracker(
                params=TRACKER, background=hapf_cpp.GridMap(static, resolution=grid.resolution,
                                                            origin=grid.origin))
            params = hapf_cpp.ObstacleLayerParams(
                obstacle_max_range=scenario.costmap.obstacle_max_range,
                raytrace_max_range=scenario.costmap.raytrace_max_range)
            self.costmap = hapf_cpp.ObstacleLayer(static, resolution=grid.resolution,
                                                  origin=grid.origin, params=params)
        self.cspace = configuration_space(self.map.distance, self.radius_cells)
        self._cspace_map = None
        if not self.lidar:
            self._cspace_map = hapf_cpp.DynamicMap(self.cspace, distance_cap=FIELD_REACH)
        self._version = self.map.version

    @property
    def cspace_map(self) -> hapf_cpp.DynamicMap:
        """The configuration space as a DynamicMap (its distances exact to FIELD_REACH),
        for the field-based controllers and the Replanner; made when first asked for, then
        followed."""
        if self._cspace_map is None:
            self._cspace_map = hapf_cpp.DynamicMap(self.cspace, distance_cap=FIELD_REACH)
        return self._cspace_map

    def to_cell(self, p: np.ndarray) -> np.ndarray:
        """World (x, y) to real (row, col), through the map's GridMap."""
        p = np.asarray(p, dtype=float)
        return self.grid.world_to_cells(p.reshape(-1, 2)).reshape(p.shape)

    def apply_detections(self, detections: list[Detection]) -> bool:
        """The range oracle's report into the map; True when the map changed."""
        reported = {d.index: d for d in detections}
        self.movers = np.array([[*d.position, d.spec.radius if d.spec.shape == "disc"
                                 else 0.5 * float(np.hypot(*d.spec.size))]
                                for d in detections if d.spec.motion.type != "static"],
                               dtype=float).reshape(-1, 3)
        changed = False
        for i, spec in enumerate(self._scenario.obstacles):
            d = reported.get(i)
            if spec.motion.type == "static":
                self.known[i] = self.known[i] or d is not None
                self.in_map[i] = self.known[i]
            else:
                self.in_map[i] = d is not None
            if self.in_map[i] and d is None:
                position = np.asarray(spec.position, float)  # a static one, known
                speed = 0.0
            elif d is not None:
                position, speed = d.position, d.speed
            # A moving obstacle enters the map grown by the way it can go in PREDICT_STEPS
            # steps: the planners then keep that far from it.
            if self.in_map[i]:
                grow = speed * self.dt * PREDICT_STEPS
                cells = shape_cells(self.grid, spec, position, grow)
            else:
                cells = _NONE
            if self.layer.set_cells(i, cells):
                self._follow_cspace()
                changed = True
        return changed

    def apply_scan(self, sensor_pose: tuple[float, float, float], ranges: np.ndarray,
                   params: hapf_cpp.LidarParams) -> bool:
        """A lidar scan into the costmap (clear, then mark) and the people tracker; True
        when the map changed."""
        update = self.costmap.update(self.map, sensor_pose, ranges, params)
        self.tracker.update(sensor_pose, ranges, params, (self.tracker.updates + 1) * self.dt)
        self.tracks = self.tracker.tracks()[:, 1:6]
        if update.cells_flipped:
            self._follow_cspace()
            return True
        return False

    def clear_stale_marks(self, position: np.ndarray) -> bool:
        """Clear the scans' marks farther from ``position`` (x, y) than the rays clear
        (raytrace_max_range), as Nav2's navigator clears its costmap when no plan is found
        (ClearCostmapExceptRegion); True when the map changed. Why: marks out of the rays'
        reach (people who stood or walked by there) stay until the robot comes near, and
        may close every way to the goal; what is really there is marked again from 2.5 m
        (obstacle_max_range). Without a lidar there are no marks: False."""
        if self.costmap is None:
            return False
        update = self.costmap.clear_beyond(self.map, np.asarray(position, float)[:2],
                                           self.costmap.params.raytrace_max_range)
        if update.cells_flipped:
            self._follow_cspace()
            return True
        return False

    def _follow_cspace(self) -> None:
        """The configuration space, where the map's distance changed since the last time."""
        box = self.map.changed_since(self._version)
        self._version = self.map.version
        if box is None:
            return
        on, off = hapf_cpp.follow_configuration_space(self.map.distance, self.cspace_threshold,
                                                      box, self.cspace)
        if (len(on) or len(off)) and self._cspace_map is not None:
            self._cspace_map.update(occupied=on, free=off)
