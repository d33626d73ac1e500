"""One high-level entry over every planner for a GridMap: cells or metres in, both out.

:func:`plan` takes the start and goal as cells or as world positions in the ROS map
frame (metres), any distance in cells or in metres (a name ending in ``_m``), the
robot's radius (its configuration space), and Nav2's tolerant start and goal:
``snap_start`` steps out of an obstacle or its inflation to the nearest free cell, and
``goal_tolerance`` plans to the reachable free cell nearest a blocked or unreachable
goal within that distance, as NavFn does. Every outcome is a :class:`hapf.PlanStatus`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

import hapf_cpp
from hapf import params as hp
from hapf import planners

Cell = tuple[int, int]

DISTANCE_PARAMETERS = planners.DISTANCE_PARAMETERS


@dataclass
class Plan:
    """The outcome of :func:`plan`."""

    status: hapf_cpp.PlanStatus
    path: np.ndarray  # (N, 2) cells, start first
    path_xy: np.ndarray  # (N, 2) metres in the map frame
    start: Cell  # the start planned from (after snapping)
    goal: Cell  # the goal planned to (after the tolerance)
    requested_start: Cell
    requested_goal: Cell
    method: str
    result: Any  # the planner's own result (cost, metrics, counters), or None if none ran
    smoothing: hapf_cpp.SmoothResult | None = None  # with smooth=True: before/after metrics
    resolution: float = 1.0  # the map's metres per cell

    @property
    def metrics(self) -> dict[str, Any] | None:
        """The planner's path metrics in cells and, beside each length, metres
        (:func:`metrics_dict`); None when no planner ran or it reports none."""
        metrics = getattr(self.result, "metrics", None)
        return None if metrics is None else metrics_dict(metrics, self.resolution)

    @property
    def start_snapped(self) -> bool:
        """True when the start was moved out of an obstacle or its inflation."""
        return self.start != self.requested_start

    @property
    def goal_adjusted(self) -> bool:
        """True when a nearby reachable cell stood in for the goal."""
        return self.goal != self.requested_goal

    @property
    def reached(self) -> bool:
        """True when the path reaches the goal planned to."""
        return self.status == hapf_cpp.PlanStatus.REACHED

    def to_dict(self) -> dict[str, Any]:
        """The plan as plain data (JSON-ready): status, cells, metres, and the metrics with
        their metres forms (``path_length_m``, ``min_clearance_m``, ``mean_clearance_m``)."""
        return {"status": self.status.name, "method": self.method,
                "start": list(self.start), "goal": list(self.goal),
                "requested_start": list(self.requested_start),
                "requested_goal": list(self.requested_goal),
                "resolution": self.resolution,
                "path": np.asarray(self.path).tolist(), "path_xy": self.path_xy.tolist(),
                "metrics": self.metrics}


#: The path metrics that are lengths (cells), each with a metres form named ``<name>_m``
#: (``length``'s is ``path_length_m``).
METRE_NAMES = {"length": "path_length_m", "min_clearance": "min_clearance_m",
               "mean_clearance": "mean_clearance_m"}


def metrics_dict(metrics: Any, resolution: float) -> dict[str, Any]:
    """hapf_cpp.PathMetrics as plain data: every metric as the planner gives it (lengths
    in cells), each length's metres form beside it (cells times ``resolution``), and
    None for a value JSON cannot hold (inf, NaN)."""
    def finite(value: Any) -> Any:
        return None if isinstance(value, float) and not np.isfinite(value) else value

    out: dict[str, Any] = {}
    for name in ("length", "min_clearance", "mean_clearance", "potential_cost", "smoothness",
                 "collision_free"):
        value = getattr(metrics, name)
        out[name] = finite(value)
        if name in METRE_NAMES:
            out[METRE_NAMES[name]] = finite(value * resolution)
    return out


def _cell(grid: hapf_cpp.GridMap, cell: Any, xy: Any, what: str) -> Cell:
    if (cell is None) == (xy is None):
        raise ValueError(f"give {what} as cells or as {what}_xy in metres, exactly one of them")
    if xy is not None:
        x, y = (float(v) for v in xy)
        return grid.world_to_cell(x, y)
    cell = tuple(int(v) for v in cell)
    if not grid.in_bounds(cell):
        raise IndexError(f"{what} {cell} is off the {grid.rows} x {grid.cols} grid")
    return cell  # type: ignore[return-value]


def in_cells(grid: hapf_cpp.GridMap, values: Mapping[str, Any],
             planner: planners.Planner | None = None) -> dict[str, Any]:
    """``values`` with every ``<distance>_m`` converted to cells by the map's resolution.

    ``influence_distance_m`` goes through the distance mapping of ``planner``'s field
    (default: the hybrid's), since rho0 is on rho = d / distance_scale + distance_offset.
    """
    out = {k: v for k, v in values.items() if not k.endswith("_m")}
    for key, value in values.items():
        if not key.endswith("_m"):
            continue
        name = key[:-2]
        if name not in DISTANCE_PARAMETERS:
            raise ValueError(
                f"{key}: only distances take metres ({', '.join(DISTANCE_PARAMETERS)})")
        if name in values:
            raise ValueError(f"give {name} in cells or {key} in metres, not both")
        out[name] = float(value) / grid.resolution
    if "influence_distance_m" in values:
        field = (planner or planners.HYBRID).field_params(
            {k: v for k, v in out.items() if k != "influence_distance"})
        out["influence_distance"] = (out["influence_distance"] / field.distance_scale
                                     + field.distance_offset)
    return out


def _nearest(mask: np.ndarray, cell: Cell, within: float = np.inf) -> Cell | None:
    """The True cell of ``mask`` nearest ``cell`` (ties: the first in row-major order)."""
    rows, cols = np.nonzero(mask)
    if rows.size == 0:
        return None
    d2 = (rows - cell[0]) ** 2 + (cols - cell[1]) ** 2
    best = int(np.argmin(d2))
    if d2[best] > within * within:
        return None
    return int(rows[best]), int(cols[best])


def plan(
    grid: hapf_cpp.GridMap,
    start: Cell | None = None,
    goal: Cell | None = None,
    *,
    method: str = "hybrid",
    start_xy: tuple[float, float] | None = None,
    goal_xy: tuple[float, float] | None = None,
    params: Mapping[str, Any] | None = None,
    robot_radius: float | None = None,
    robot_radius_m: float | None = None,
    goal_tolerance: float | None = None,
    goal_tolerance_m: float | None = None,
    snap_start: bool = False,
    smooth: bool = False,
    smooth_params: hapf_cpp.SmoothParams | None = None,
) -> Plan:
    """Plan on ``grid`` with the registered ``method`` (:func:`hapf.planners.methods`).

    Start and goal are (row, col) cells or ``*_xy`` world positions in metres. ``params``
    takes any run parameter (:func:`hapf.planners.parameters`), distances also as
    ``<name>_m`` in metres. ``robot_radius`` (cells, or ``robot_radius_m``) makes every
    cell within it of an obstacle untraversable; a start or goal blocked only by it is
    START_IN_INFLATION / GOAL_IN_INFLATION. ``goal_tolerance`` (cells, or
    ``goal_tolerance_m``; default 0) and ``snap_start`` (default False) are Nav2's
    tolerant start and goal; the defaults keep START_BLOCKED and GOAL_BLOCKED.
    ``smooth`` shortcuts and smooths a reached path (:func:`hapf.smooth_path` on the map's
    distance transform, ``smooth_params`` or the defaults: never closer to an obstacle
    than the raw path); ``.smoothing`` then holds the metrics before and after.
    """
    planner = planners.get(method)
    first = _cell(grid, start, start_xy, "start")
    last = _cell(grid, goal, goal_xy, "goal")
    values = dict(params or {})
    for name, cells, metres in (("robot_radius", robot_radius, robot_radius_m),
                                ("goal_tolerance", goal_tolerance, goal_tolerance_m)):
        if cells is not None and metres is not None:
            raise ValueError(f"give {name} in cells or {name}_m in metres, not both")
    if robot_radius is not None:
        values["robot_radius"] = robot_radius
    if robot_radius_m is not None:
        values["robot_radius_m"] = robot_radius_m
    values = in_cells(grid, values, planner)
    tolerance = 0.0
    if goal_tolerance is not None or goal_tolerance_m is not None:
        tolerance = (goal_tolerance if goal_tolerance is not None
                     else float(goal_tolerance_m) / grid.resolution)  # type: ignore[arg-type]
        if not (np.isfinite(tolerance) and tolerance >= 0.0):
            raise ValueError(f"goal_tolerance must be finite and >= 0, got {tolerance}")
    planners.check_params(values)
    obstacle = np.asarray(grid.occupancy)
    blocked = planners.blocked_cells(grid, float(values.get("robot_radius", 0.0)))
    status: hapf_cpp.PlanStatus | None = None

    def blocked_status(cell: Cell, on_obstacle: hapf_cpp.PlanStatus,
                       in_inflation: hapf_cpp.PlanStatus) -> hapf_cpp.PlanStatus | None:
        if obstacle[cell]:
            return on_obstacle
        return in_inflation if blocked[cell] else None

    S = hapf_cpp.PlanStatus
    result = None
    used_start, used_goal = first, last
    # A start or goal on an obstacle goes to the planner, which reports it; only the
    # robot's inflation, the snapping and the tolerance are decided here.
    if blocked[first] and (snap_start or not obstacle[first]):
        snapped = _nearest(~blocked, first) if snap_start else None
        if snapped is None:
            status = blocked_status(first, S.START_BLOCKED, S.START_IN_INFLATION)
        else:
            used_start = snapped
    if status is None and blocked[last] and tolerance == 0.0 and not obstacle[last]:
        status = S.GOAL_IN_INFLATION
    if status is None and not (blocked[last] and tolerance > 0.0):
        result = planner.plan(grid, used_start, used_goal, values)
        status = result.status
    if tolerance > 0.0 and (status is None or status == S.NO_PATH):
        # NavFn's tolerance: the reachable free cell nearest the goal, within the tolerance.
        astar = hp.build(hapf_cpp.AStarParams, values)
        reach = hapf_cpp.reachable(blocked, used_start, connectivity=astar.connectivity,
                                   corner_cutting=astar.corner_cutting)
        nearby = _nearest(reach, last, within=tolerance)
        if nearby is None:
            if status is None:  # the goal is blocked, and no cell near it can stand in
                status = blocked_status(last, S.GOAL_BLOCKED, S.GOAL_IN_INFLATION)
        else:
            used_goal = nearby
            result = planner.plan(grid, used_start, used_goal, values)
            status = result.status
    path = np.asarray(result.path) if result is not None else np.zeros((0, 2), np.int64)
    smoothing = None
    if smooth and status == S.REACHED:
        smoothing = hapf_cpp.smooth_path(path, hapf_cpp.distance_transform(obstacle),
                                         params=smooth_params or hapf_cpp.SmoothParams())
        path = np.asarray(smoothing.path)
    return Plan(status=status, path=path, path_xy=grid.cells_to_world(path.reshape(-1, 2)),
                start=used_start, goal=used_goal, requested_start=first, requested_goal=last,
                method=method, result=result, smoothing=smoothing,
                resolution=float(grid.resolution))
