"""The map catalogue: one name for every map hapf ships or reads. A built-in name
(:data:`hapf.maps.BUILTIN_NAMES`), a trap map ``trap:<family>:<seed>``, or a map file
(:func:`hapf.load_map`), with the start and goal that come with it."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import hapf_cpp
from hapf.io import movingai
from hapf.io.map_files import load_map
from hapf.maps.builtin import BUILTIN_NAMES, builtin_map
from hapf.maps.traps import trap_map

#: The prefix of a trap map's name (``trap:<family>`` or ``trap:<family>:<seed>``).
TRAP_PREFIX = "trap:"
#: The prefix of a shipped scenario's map (``scenario:<scenario name>``).
SCENARIO_PREFIX = "scenario:"

Cell = tuple[int, int]
Entry = tuple[hapf_cpp.GridMap, "Cell | None", "Cell | None"]


#: The scenarios the package ships (installed beside it: CMake copies maps/scenarios).
SHIPPED_SCENARIOS = Path(__file__).resolve().parents[1] / "scenarios"
#: The map files the package ships (the repository's maps/: YAML + PGM, .scen, traps/).
SHIPPED_MAPS = Path(__file__).resolve().parents[1] / "map_files"


def scenario_files() -> dict[str, Path]:
    """The shipped scenarios' files by their maps' names (``scenario:<name>``); none in a
    source tree without the installed scenarios."""
    return {f"{SCENARIO_PREFIX}{p.stem}": p for p in sorted(SHIPPED_SCENARIOS.glob("*.yaml"))
            if not p.name.endswith("_map.yaml")}


def _scenario_map(path: Path) -> tuple[hapf_cpp.GridMap, Cell, Cell]:
    """A scenario file's map, start and goal (cells), read as the simulator reads them:
    the map a file beside the scenario or a catalogue name. Why not hapf.sim: the
    catalogue is below the simulator, which takes its maps from here."""
    import yaml

    data = yaml.safe_load(path.read_text())
    spec = data["map"]
    candidate = path.parent / spec
    grid = resolve_map(str(candidate) if candidate.exists() else spec)[0]
    return grid, _cell_of(grid, data["start"]), _cell_of(grid, data["goal"])


def shipped_names() -> list[str]:
    """Every map hapf ships, by name: the built-in maps, each trap family (seed 0) and each
    shipped scenario's map."""
    from hapf.maps.traps import FAMILIES

    return [*BUILTIN_NAMES, *(f"{TRAP_PREFIX}{f}" for f in FAMILIES), *scenario_files()]


def map_kind(name: str) -> str:
    """What a shipped map is: ``paper`` (maps 1 and 2), ``teaching`` (the other built-in
    maps), ``trap`` or ``scenario``."""
    if name in BUILTIN_NAMES:
        return "paper" if name in ("map1", "map2") else "teaching"
    return "trap" if name.startswith(TRAP_PREFIX) else "scenario"


@lru_cache(maxsize=64)
def shipped_map(name: str) -> tuple[hapf_cpp.GridMap, Cell | None, Cell | None]:
    """(grid, start, goal) of a shipped map's name (:func:`shipped_names`, and a trap map
    of any seed, ``trap:<family>:<seed>``); start and goal in cells. ValueError naming the
    shipped maps for any other name (a file is :func:`resolve_map`'s)."""
    if name in BUILTIN_NAMES:
        grid, start, goal = builtin_map(name)
        return grid, tuple(start), tuple(goal)  # type: ignore[return-value]
    if name.startswith(TRAP_PREFIX):
        _, family, seed = [*name.split(":"), "0"][:3]
        if not seed.isdigit():
            raise ValueError(f"{name}: a trap map is trap:<family>:<seed>, the seed a number")
        trap = trap_map(family, int(seed))
        return trap.grid, tuple(trap.start), tuple(trap.goal)  # type: ignore[return-value]
    scenarios = scenario_files()
    if name in scenarios:
        return _scenario_map(scenarios[name])
    raise ValueError(f"{name}: not a shipped map ({', '.join(shipped_names())})")


def _cell_of(grid: hapf_cpp.GridMap, xy: object) -> Cell:
    r, c = grid.world_to_cell(float(xy[0]), float(xy[1]))  # type: ignore[index]
    return int(r), int(c)


@lru_cache(maxsize=32)
def resolve_map(
    spec: str,
) -> tuple[hapf_cpp.GridMap, Cell | None, Cell | None]:
    """(grid, start, goal) of a shipped map's name (:func:`shipped_map`) or a map file;
    a file's start and goal come from the first row of a ``.scen`` beside it (else None)."""
    path = Path(spec)
    named = spec in BUILTIN_NAMES or spec.startswith((TRAP_PREFIX, SCENARIO_PREFIX))
    if named:
        return shipped_map(spec)
    if not path.is_file():
        raise ValueError(f"{spec}: neither a shipped map ({', '.join(shipped_names())}) "
                         "nor a map file")
    grid = load_map(path)
    for scen in (path.with_suffix(".scen"), path.with_name(path.name + ".scen")):
        if scen.is_file():
            rows = movingai.read_scenarios(scen)
            if rows:
                return grid, rows[0].start, rows[0].goal
    return grid, None, None


__all__ = ["SCENARIO_PREFIX", "SHIPPED_MAPS", "SHIPPED_SCENARIOS", "TRAP_PREFIX", "map_kind",
           "resolve_map", "scenario_files", "shipped_map", "shipped_names"]
