"""Single runs: plan once with a registered method and describe the run as a row.

A row is a plain dict that loads straight into pandas (``pandas.DataFrame(rows)``). Path
metrics in a row are measured on one yardstick for every method, the Table 2 total
field of the map and goal, so rows are comparable.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

import hapf_cpp
from hapf import planners
from hapf.planners import check_params
from hapf.planning import Plan, plan

Cell = tuple[int, int]

#: Columns of a result row, in order.
COLUMNS = ("map", "method", "variant", "start", "goal", "status", "reached", "path_length",
           "min_clearance", "mean_clearance", "path_length_m", "min_clearance_m",
           "mean_clearance_m", "smoothness", "potential_cost", "collision_free",
           "iterations", "escapes", "escape_steps", "expansions", "time_ms", "params")


@dataclass
class Outcome:
    """One run: its row, the planner's result (for plots; None when no planner ran) and the plan."""

    row: dict[str, Any]
    result: Any
    plan: Plan


def yardstick(occupancy: np.ndarray, goal: Cell) -> hapf_cpp.Fields:
    """The fields every row's metrics are measured on: Table 2 for the map and goal."""
    return hapf_cpp.compute_fields(occupancy, goal, hapf_cpp.FieldParams.paper_table2())


def variant_name(method: str, params: Mapping[str, Any]) -> str:
    """The short label of a run: 'apf', 'astar (lambda 0)', 'hybrid <cost_model>/<potential>'."""
    return planners.get(method).label(params)


def run(
    grid: hapf_cpp.GridMap,
    start: Cell | None,
    goal: Cell | None,
    method: str,
    params: Mapping[str, Any] | None = None,
    *,
    map_name: str = "",
    reference: hapf_cpp.Fields | None = None,
    **plan_options: Any,
) -> Outcome:
    """Plan once with the registered ``method`` (:func:`hapf.planners.methods`) through
    :func:`hapf.plan`, and describe the run as a row.

    ``params`` takes any of :func:`hapf.planners.parameters` (distances also as
    ``<name>_m``). ``plan_options`` go to :func:`hapf.plan` (``start_xy``, ``goal_xy``,
    ``goal_tolerance``, ``snap_start``, ...). ``reference`` (default: the Table 2 fields
    of the map and goal) is the yardstick for the row's clearance and potential cost.
    """
    params = dict(params or {})
    check_params(params)  # before any work; hapf.plan checks again after the unit conversion
    planners.get(method)
    t0 = time.perf_counter()
    outcome = plan(grid, start, goal, method=method, params=params, **plan_options)
    elapsed = time.perf_counter() - t0
    result = outcome.result
    start, goal = outcome.requested_start, outcome.requested_goal
    if reference is None:
        reference = yardstick(grid.occupancy, goal)
    reached = outcome.reached
    # Measures of a path that did not reach the goal would compare unlike with like: absent.
    metrics = None
    if reached:
        path = np.asarray(outcome.path, dtype=float)
        metrics = hapf_cpp.path_metrics(path, reference.distance, reference.total)
    row = {
        "map": map_name,
        "method": method,
        "variant": planners.get(method).label(params),
        "start": list(start),
        "goal": list(goal),
        "status": outcome.status.name,
        "reached": reached,
        "path_length": metrics.length if metrics else None,
        "min_clearance": metrics.min_clearance if metrics else None,
        "mean_clearance": metrics.mean_clearance if metrics else None,
        # The same lengths in metres: cells times the map's resolution.
        "path_length_m": metrics.length * grid.resolution if metrics else None,
        "min_clearance_m": metrics.min_clearance * grid.resolution if metrics else None,
        "mean_clearance_m": metrics.mean_clearance * grid.resolution if metrics else None,
        "smoothness": metrics.smoothness if metrics else None,
        "potential_cost": metrics.potential_cost if metrics else None,
        "collision_free": metrics.collision_free if metrics else None,
        # A counter the planner does not keep (a search's steps, a descent's expansions) is None.
        "iterations": result.iterations if result is not None else None,
        # APF's escapes (hapf_cpp.ApfResult) and their share of the iterations.
        "escapes": getattr(result, "escapes", None),
        "escape_steps": getattr(result, "escape_steps", None),
        "expansions": result.expansions if result is not None else None,
        "time_ms": 1e3 * elapsed,
        "params": params,
    }
    return Outcome(row, result, outcome)
