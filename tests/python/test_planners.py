"""The planner registry: a method name maps to a planner, and a new planner is one entry."""

from __future__ import annotations

import ast
from pathlib import Path

import numpy as np
import pytest

import hapf
import hapf_cpp
from hapf import maps, params, planners
from hapf.experiments import runs, sweeps


def test_the_registry_holds_the_methods():
    escapes = ("apf+random_walk", "apf+virtual_obstacle", "apf+wall_following", "apf+subgoals")
    assert planners.methods() == ("apf", *escapes, "astar", "hybrid", "navfn")
    with pytest.raises(ValueError, match=r"method must be one of apf, apf\+random_walk, "):
        planners.get("dijkstra")
    # Every declared parameter is a run parameter, from the module's tables.
    for cls in (hapf.FieldParams, hapf.ApfParams, hapf.AStarParams, hapf.NavfnParams):
        assert {s[0] for s in cls._parameters} <= set(planners.parameters())
    assert {"fields", "potential"} <= set(planners.parameters())


@pytest.fixture
def four_connected_astar():
    """A new planner, added as one registry entry."""
    def plan(grid, start, goal, values):
        astar = params.build(hapf_cpp.AStarParams, values)
        astar.connectivity = 4
        return hapf_cpp.plan_astar(grid.occupancy, np.zeros(grid.shape), start, goal, astar)

    entry = planners.register(planners.Planner("astar4", "4-connected A*", plan,
                                               lambda values: "astar4"))
    yield entry
    del planners.REGISTRY["astar4"]


def test_a_new_planner_is_one_registry_entry(four_connected_astar):
    grid, start, goal = maps.builtin_map("open")
    row = runs.run(grid, start, goal, "astar4").row
    assert (row["variant"], row["status"], row["iterations"]) == ("astar4", "REACHED", None)
    # Manhattan distance: |90 - 10| + |10 - 140| cells.
    assert row["path_length"] == 80 + 130
    tasks = sweeps.sweep_tasks(["open"], ["astar4", "astar"])
    rows = list(sweeps.sweep(tasks, workers=1))
    assert [r["variant"] for r in rows] == ["astar4", "astar (lambda 0)"]
    with pytest.raises(ValueError, match="registered already"):
        planners.register(four_connected_astar)


def test_unknown_parameters_and_presets_are_named():
    grid, start, goal = maps.builtin_map("open")
    with pytest.raises(ValueError, match="colour"):
        runs.run(grid, start, goal, "hybrid", {"colour": "red"})
    with pytest.raises(ValueError, match="fields must be one of table1, table2"):
        runs.run(grid, start, goal, "hybrid", {"fields": "table3"})
    with pytest.raises(TypeError, match="repulsive_gain"):
        runs.run(grid, start, goal, "hybrid", {"repulsive_gain": "strong"})


def test_the_package_has_no_import_cycle():
    """The import graph of hapf's modules (module level and inside functions, subpackages
    included) is acyclic, uses no moved path, and the file formats (hapf.io) depend on
    nothing above them."""
    package = Path(hapf.__file__).parent
    modules = {}
    for path in package.rglob("*.py"):
        parts = path.relative_to(package).with_suffix("").parts
        if parts[-1] == "__init__":
            parts = parts[:-1]
        if parts and parts != ("__main__",):
            modules[".".join(parts)] = path

    def target(dotted: str) -> str | None:
        while dotted and dotted not in modules:
            dotted = dotted.rpartition(".")[0]
        return dotted or None

    def unit(dotted: str) -> str:
        # The simulator and the web app are one node each, as they have always been
        # (their modules lean on each other inside); every other module is its own.
        return dotted.split(".")[0] if dotted.startswith(("sim.", "web.")) else dotted

    graph: dict[str, set[str]] = {}
    for module, path in modules.items():
        name = unit(module)
        graph.setdefault(name, set())
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom) and node.module and (
                    node.module == "hapf" or node.module.startswith("hapf.")):
                assert node.module not in hapf.MOVED_MODULES, (name, node.module)
                inner = node.module[len("hapf."):] if node.module != "hapf" else ""
                for alias in node.names:
                    full = f"{inner}.{alias.name}" if inner else alias.name
                    assert f"hapf.{full}" not in hapf.MOVED_MODULES, (name, full)
                    dep = full if full in modules else target(inner)
                    if dep is None:
                        continue
                    dep = unit(dep)
                    if dep != name and not module.startswith(dep + "."):
                        graph[name].add(dep)
    state: dict[str, int] = {}

    def visit(module: str, trail: list[str]) -> None:
        if state.get(module) == 2:
            return
        assert state.get(module) != 1, " -> ".join([*trail, module])
        state[module] = 1
        for dep in sorted(graph.get(module, ())):
            visit(dep, [*trail, module])
        state[module] = 2

    for module in sorted(graph):
        visit(module, [])
    for name, deps in graph.items():
        if name == "io" or name.startswith("io."):
            assert not {d for d in deps if not d.startswith("io")}, (name, deps)
    assert "experiments.movingai_check" in graph and "maps.catalogue" in graph
