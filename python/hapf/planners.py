"""The planner registry: a method name maps to a planner, and a new planner is one entry.

A :class:`Planner` says how to plan once from a map, a start, a goal and a flat dict of
run parameters (:mod:`hapf.params` names, plus the planner's own options), and how to
label the run in a table. :func:`hapf.experiments.runs.run` looks the method up here and has no
per-method branch.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

import hapf_cpp
from hapf import params as hp

Cell = tuple[int, int]

#: The field presets a run can start from, by name (the paper's two tables).
FIELD_PRESETS: dict[str, Callable[[], hapf_cpp.FieldParams]] = {
    "table1": hapf_cpp.FieldParams.paper_table1,
    "table2": hapf_cpp.FieldParams.paper_table2,
}


@dataclass(frozen=True)
class Option:
    """A run option beyond the declared parameters: its type, default, allowed values and doc."""

    kind: type
    default: Any
    doc: str
    choices: tuple[Any, ...] = ()


#: Options every planner takes.
COMMON_OPTIONS: dict[str, Option] = {
    "robot_radius": Option(float, 0.0, "the robot's radius in cells: every cell whose centre lies "
                           "within it of an obstacle cell's centre is untraversable"),
}


def blocked_cells(grid: hapf_cpp.GridMap, robot_radius: float) -> np.ndarray:
    """The configuration space: obstacles, and cells within ``robot_radius`` (cells) of one.

    Derived from the distance transform (no second dilation pass) by the one
    configuration-space function, :func:`hapf_cpp.configuration_space`, that the
    simulator's robot map uses too (with its rasterisation margin added to the radius).
    """
    if not (robot_radius >= 0.0 and np.isfinite(robot_radius)):
        raise ValueError(f"robot_radius must be finite and >= 0, got {robot_radius}")
    if robot_radius == 0.0:
        return np.asarray(grid.occupancy)
    return hapf_cpp.configuration_space(hapf_cpp.distance_transform(grid.occupancy),
                                        robot_radius)


def configuration_space(grid: hapf_cpp.GridMap, values: Mapping[str, Any]) -> hapf_cpp.GridMap:
    """``grid`` with the robot's footprint (option robot_radius) made untraversable."""
    radius = float(values.get("robot_radius", 0.0))
    if radius == 0.0:
        return grid
    return hapf_cpp.GridMap(blocked_cells(grid, radius), resolution=grid.resolution,
                            origin=grid.origin, unknown=grid.unknown)


@dataclass(frozen=True)
class Planner:
    """One method a run can use."""

    name: str
    summary: str
    #: plan(grid, start, goal, values) -> a hapf_cpp result (status, path, metrics, counters).
    plan: Callable[[hapf_cpp.GridMap, Cell, Cell, Mapping[str, Any]], Any]
    #: label(values) -> the short name of the run in a table.
    label: Callable[[Mapping[str, Any]], str]
    #: The field preset the run starts from unless the values name one ("fields").
    field_preset: str = "table2"
    #: The planner's own options, beyond the declared parameters and COMMON_OPTIONS.
    options: Mapping[str, Option] = field(default_factory=dict)

    def field_params(self, values: Mapping[str, Any]) -> hapf_cpp.FieldParams:
        """The FieldParams of a run: the preset ("fields", else this planner's) with overrides."""
        preset = values.get("fields", self.field_preset)
        if preset not in FIELD_PRESETS:
            raise ValueError(f"fields must be one of {', '.join(FIELD_PRESETS)}, got {preset!r}")
        return hp.build(hapf_cpp.FieldParams, values, FIELD_PRESETS[preset]())


#: Every registered planner, by name, in registration order.
REGISTRY: dict[str, Planner] = {}


def register(planner: Planner) -> Planner:
    """Add ``planner`` to the registry (a name may be registered once)."""
    if planner.name in REGISTRY:
        raise ValueError(f"a planner named {planner.name!r} is registered already")
    REGISTRY[planner.name] = planner
    return planner


def get(name: str) -> Planner:
    """The planner registered as ``name``; ValueError lists the methods otherwise."""
    try:
        return REGISTRY[name]
    except KeyError:
        raise ValueError(f"method must be one of {', '.join(REGISTRY)}, got {name!r}") from None


def methods() -> tuple[str, ...]:
    """The registered method names."""
    return tuple(REGISTRY)


def options() -> dict[str, Option]:
    """Every run option: the common ones and each planner's own, across the registry."""
    out = dict(COMMON_OPTIONS)
    for planner in REGISTRY.values():
        out.update(planner.options)
    return out


def parameters() -> tuple[str, ...]:
    """Every name a run accepts: the field preset, planner options, declared parameters."""
    return tuple(dict.fromkeys(("fields", *options(), *(s.name for s in hp.all_specs()))))


#: Run parameters that are distances in cells, and so may be given in metres as <name>_m.
#: influence_distance is in rho units: converted through the field's distance mapping.
DISTANCE_PARAMETERS = ("robot_radius", "step", "goal_tolerance", "oscillation_radius",
                       "influence_distance", "trap_radius", "wall_clearance", "subgoal_lookahead")


def check_params(params: Mapping[str, Any]) -> None:
    """ValueError naming any name that no planner or parameter struct declares."""
    known = (*parameters(), *(f"{name}_m" for name in DISTANCE_PARAMETERS))
    unknown = sorted(set(params) - set(known))
    if unknown:
        raise ValueError(f"unknown parameter(s) {', '.join(unknown)}; known: {', '.join(known)}")


# The methods.


def _plan_apf(grid: hapf_cpp.GridMap, start: Cell, goal: Cell, values: Mapping[str, Any]) -> Any:
    if values.get("escape", "none") != "none":
        values = {"max_iterations": ESCAPE_MAX_ITERATIONS, **values}
    grid = configuration_space(grid, values)
    fields = hapf_cpp.compute_fields(grid.occupancy, goal, APF.field_params(values))
    return hapf_cpp.plan_apf(fields, start, goal, hp.build(hapf_cpp.ApfParams, values))


def _apf_label(name: str, values: Mapping[str, Any]) -> str:
    """``name`` (with its escape when the values name one), and the field preset when it is
    not APF's Table 1."""
    escape = values.get("escape", "none")
    if name == "apf" and escape != "none":
        name = f"apf+{escape}"
    preset = values.get("fields", "table1")
    return name if preset == "table1" else f"{name} ({preset})"


#: The escapes of ApfParams (apf_escape.hpp), each a planner "apf+<escape>".
ESCAPES: tuple[str, ...] = tuple(
    c for c in next(s for s in hp.specs(hapf_cpp.ApfParams) if s.name == "escape").choices
    if c != "none")

#: The step budget of an APF run with an escape (method apf+<escape>, or apf with an
#: escape) unless the values give one. Why more than the paper's 1000: an escape's detour
#: (out of a U and round it) is itself that long.
ESCAPE_MAX_ITERATIONS = 20000

_ESCAPE_SUMMARIES = {
    "random_walk": "APF; at a trap, a seeded random walk, then descent again (Barraquand & "
                   "Latombe)",
    "virtual_obstacle": "APF; at a trap, a virtual obstacle at the minimum fills its basin "
                        "(Park & Lee)",
    "wall_following": "APF; at a trap, follow the obstacle until closer to the goal (Bug2)",
    "subgoals": "APF; at a trap, the hybrid's path, and descent toward a carrot on it "
                "(global/local)",
}


def _escape_planner(escape: str) -> Planner:
    name = f"apf+{escape}"

    def plan(grid: hapf_cpp.GridMap, start: Cell, goal: Cell, values: Mapping[str, Any]) -> Any:
        return _plan_apf(grid, start, goal, {**values, "escape": escape})

    return Planner(name, _ESCAPE_SUMMARIES.get(escape, f"APF with the {escape} escape"), plan,
                   lambda values: _apf_label(name, values), field_preset="table1")


def _plan_astar(grid: hapf_cpp.GridMap, start: Cell, goal: Cell, values: Mapping[str, Any]) -> Any:
    grid = configuration_space(grid, values)
    params = hp.build(hapf_cpp.AStarParams, values)
    params.potential_weight = 0.0  # plain shortest paths, whatever the values say
    return hapf_cpp.plan_astar(grid.occupancy, np.zeros(grid.shape), start, goal, params)


def nav2_costs(grid: hapf_cpp.GridMap, values: Mapping[str, Any]) -> np.ndarray:
    """Nav2's inflation costs of ``grid``, the robot's radius as the inscribed radius."""
    option = HYBRID.options
    return hapf_cpp.nav2_inflation(
        hapf_cpp.distance_transform(grid.occupancy), grid.resolution,
        float(values.get("robot_radius", 0.0)) * grid.resolution,
        float(values.get("inflation_radius", option["inflation_radius"].default)),
        float(values.get("cost_scaling_factor", option["cost_scaling_factor"].default)))


def nav2_problem(
    grid: hapf_cpp.GridMap, values: Mapping[str, Any]
) -> tuple[np.ndarray, np.ndarray, dict[str, Any]]:
    """Smac Planner 2D's objective on ``grid``: the occupancy (costs >= 253 untraversable),
    U = cost / 252, and the values with lambda = cost_travel_multiplier (2.0 unless given)."""
    cost = nav2_costs(grid, values)
    return cost >= hapf_cpp.NAV2_INSCRIBED_COST, cost / 252.0, {"potential_weight": 2.0, **values}


def _plan_hybrid(grid: hapf_cpp.GridMap, start: Cell, goal: Cell, values: Mapping[str, Any]) -> Any:
    potential = values.get("potential", "total")
    if potential == "nav2":
        occupancy, u, values = nav2_problem(grid, values)
        return hapf_cpp.plan_astar(occupancy, u, start, goal,
                                   hp.build(hapf_cpp.AStarParams, values))
    grid = configuration_space(grid, values)
    return hapf_cpp.plan_hybrid(grid.occupancy, start, goal, HYBRID.field_params(values),
                                hp.build(hapf_cpp.AStarParams, values), potential=potential)


def _plan_navfn(grid: hapf_cpp.GridMap, start: Cell, goal: Cell, values: Mapping[str, Any]) -> Any:
    potential = values.get("potential", "total")
    if potential == "nav2":
        occupancy, u, values = nav2_problem(grid, values)
    else:
        occupancy = configuration_space(grid, values).occupancy
        u = hapf_cpp.potential_field(hapf_cpp.distance_transform(occupancy), goal,
                                     NAVFN.field_params(values), attractive=potential == "total")
    return hapf_cpp.plan_navfn(occupancy, u, start, goal, hp.build(hapf_cpp.NavfnParams, values))


def _hybrid_label(values: Mapping[str, Any]) -> str:
    cost_model = values.get("cost_model", hapf_cpp.AStarParams().cost_model)
    return f"hybrid {cost_model}/{values.get('potential', 'total')}"


APF = register(Planner(
    "apf", "the paper's Algorithm 1: gradient descent on the total field (Table 1 fields)",
    _plan_apf, lambda values: _apf_label("apf", values), field_preset="table1"))
APF_ESCAPES = tuple(register(_escape_planner(escape)) for escape in ESCAPES)
ASTAR = register(Planner(
    "astar", "plain A* (lambda 0): the shortest path, for comparison",
    _plan_astar, lambda values: "astar (lambda 0)"))
HYBRID = register(Planner(
    "hybrid", "the paper's Algorithm 2: A* on the potential (Table 2 fields), or on Nav2's costs",
    _plan_hybrid, _hybrid_label, options={
        "potential": Option(str, "total", "the field in the cost: the paper's total, the repulsive "
                            "part alone, or Nav2's inflation costs (Smac 2D's objective)",
                            (*hapf_cpp._HYBRID_POTENTIALS, "nav2")),
        "inflation_radius": Option(float, 0.55, "metres: Nav2's inflation radius (potential nav2)"),
        "cost_scaling_factor": Option(float, 10.0, "Nav2's exponential decay factor (potential "
                                      "nav2)"),
    }))
NAVFN = register(Planner(
    "navfn", "a navigation function: the cost-to-goal field by Dijkstra, then its descent (no "
    "local minimum but the goal)",
    _plan_navfn,
    lambda values: f"navfn {values.get('descent', 'neighbour')}/{values.get('potential', 'total')}",
    options={"potential": HYBRID.options["potential"]}))
