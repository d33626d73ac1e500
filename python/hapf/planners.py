"""The planner registry: a method name maps to a planner, and a new planner is one entry.

A :class:`Planner` says how to plan once from a map, a start, a goal and a flat dict of
run parameters (:mod:`hapf.params` names, plus the planner's own options), and how to
label the run in a table. :func:`hapf.runs.run` looks the method up here and has no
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
    #: The planner's own options (name -> allowed values), beyond the declared parameters.
    options: Mapping[str, tuple[str, ...]] = field(default_factory=dict)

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


def options() -> dict[str, tuple[str, ...]]:
    """Every planner option (name -> allowed values), across the registry."""
    out: dict[str, tuple[str, ...]] = {}
    for planner in REGISTRY.values():
        out.update(planner.options)
    return out


def parameters() -> tuple[str, ...]:
    """Every name a run accepts: the field preset, planner options, declared parameters."""
    return tuple(dict.fromkeys(("fields", *options(), *(s.name for s in hp.all_specs()))))


# The methods.


def _plan_apf(grid: hapf_cpp.GridMap, start: Cell, goal: Cell, values: Mapping[str, Any]) -> Any:
    fields = hapf_cpp.compute_fields(grid.occupancy, goal, APF.field_params(values))
    return hapf_cpp.plan_apf(fields, start, goal, hp.build(hapf_cpp.ApfParams, values))


def _plan_astar(grid: hapf_cpp.GridMap, start: Cell, goal: Cell, values: Mapping[str, Any]) -> Any:
    params = hp.build(hapf_cpp.AStarParams, values)
    params.potential_weight = 0.0  # plain shortest paths, whatever the values say
    return hapf_cpp.plan_astar(grid.occupancy, np.zeros(grid.shape), start, goal, params)


def _plan_hybrid(grid: hapf_cpp.GridMap, start: Cell, goal: Cell, values: Mapping[str, Any]) -> Any:
    return hapf_cpp.plan_hybrid(grid.occupancy, start, goal, HYBRID.field_params(values),
                                hp.build(hapf_cpp.AStarParams, values),
                                potential=values.get("potential", "total"))


def _hybrid_label(values: Mapping[str, Any]) -> str:
    cost_model = values.get("cost_model", hapf_cpp.AStarParams().cost_model)
    return f"hybrid {cost_model}/{values.get('potential', 'total')}"


APF = register(Planner(
    "apf", "the paper's Algorithm 1: gradient descent on the total field (Table 1 fields)",
    _plan_apf, lambda values: "apf", field_preset="table1"))
ASTAR = register(Planner(
    "astar", "plain A* (lambda 0): the shortest path, for comparison",
    _plan_astar, lambda values: "astar (lambda 0)"))
HYBRID = register(Planner(
    "hybrid", "the paper's Algorithm 2: A* on the potential (Table 2 fields)",
    _plan_hybrid, _hybrid_label, options={"potential": hapf_cpp._HYBRID_POTENTIALS}))
