"""Checking hapf against the Moving AI benchmark: every scenario row's optimal length.

The parser of the benchmark's files is :mod:`hapf.io.movingai`; this module plans the rows
and compares them with the published lengths, within the tolerances the benchmark's
README gives for each file revision.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np

import hapf_cpp
from hapf.io.movingai import LAND, WATER, Scenario, read_map_text, read_scenarios
from hapf.maps import load_map

#: Files whose lengths were printed with 8 decimals from the diagonal 1.414213562 (the
#: benchmark site's revision); the others are the HOG2 2011 revision (float32, %g or 2 decimals).
SITE_REVISION = {
    "arena2", "maze512-1-0", "random512-10-0", "8room_000", "Berlin_0_256", "Paris_0_1024"
}


def movingai_dir(repo: Path) -> Path:
    """The vendored benchmark: $HAPF_MOVINGAI, else shared/benchmarks/movingai beside ``repo``."""
    env = os.environ.get("HAPF_MOVINGAI")
    if env:
        return Path(env)
    return repo.resolve().parent / "shared" / "benchmarks" / "movingai"


def tolerance(map_name: str, scen_path: Path, length: float) -> float:
    """The agreement tolerance the benchmark's README gives for a stored length."""
    if map_name in SITE_REVISION and scen_path.parent.name != "alt":
        return 1e-6  # double-precision sqrt 2 against 1.414213562: at most 3.2e-7
    return 5e-3 + 1e-5 * length  # single-precision accumulation and 2-decimal printing


@dataclass
class Check:
    """One scenario row compared with hapf's optimal length."""

    scenario: Scenario
    length: float
    error: float
    tolerance: float
    status: str

    @property
    def agrees(self) -> bool:
        return self.status == "REACHED" and self.error <= self.tolerance


def map_for_scenarios(scen_path: str | Path) -> Path:
    """The map of a scenario file: ``maps/<name>`` in the file's folder or up to two folders
    above it (the benchmark's layout), else the file named in its first row beside it."""
    scen_path = Path(scen_path)
    name = scen_path.name.removesuffix(".scen")
    for folder in [scen_path.parent, *list(scen_path.parents)[:3]]:
        for candidate in (folder / "maps" / name, folder / name):
            if candidate.is_file():
                return candidate
    rows = read_scenarios(scen_path)
    if rows:
        named = scen_path.parent / Path(rows[0].map_name).name
        if named.is_file():
            return named
    raise ValueError(f"{scen_path}: cannot find its map; pass it explicitly")


def check_scenarios(
    map_path: Path, scen_path: Path, rows: list[int] | None = None
) -> Iterator[Check]:
    """Plan each scenario row (all, or the indices in ``rows``) with lambda = 0 and compare.

    On a ``.map``, endpoints on trees are skipped, as the benchmark README advises, and
    endpoints in water are planned in the water class, land endpoints in the land class.
    Any other map file (``hapf.load_map``) has one class: its free cells.
    """
    map_path, scen_path = Path(map_path), Path(scen_path)
    if map_path.suffix == ".map":
        chars = read_map_text(map_path)
    else:
        chars = np.where(load_map(map_path).occupancy, "@", ".")
    scenarios = read_scenarios(scen_path)
    params = hapf_cpp.AStarParams(potential_weight=0.0, compute_metrics=False)
    zero = np.zeros(chars.shape)
    planners: dict[str, hapf_cpp.AStarPlanner] = {}
    for index in rows if rows is not None else range(len(scenarios)):
        s = scenarios[index]
        if (s.height, s.width) != chars.shape:
            raise ValueError(f"{scen_path}: row {index + 2} is for a {s.width} x {s.height} map, "
                             f"but {map_path.name} is {chars.shape[1]} x {chars.shape[0]}")
        for cell, what in ((s.start, "start"), (s.goal, "goal")):
            if not (0 <= cell[0] < chars.shape[0] and 0 <= cell[1] < chars.shape[1]):
                raise IndexError(f"{scen_path}: row {index + 2}: {what} {cell} is off the "
                                 f"{chars.shape[0]} x {chars.shape[1]} map {map_path.name}")
        terrain = chars[s.start]
        if terrain in LAND:
            passable = LAND
        elif terrain in WATER:
            passable = WATER
        else:
            continue  # an endpoint on trees: outside the benchmark's semantics
        if passable not in planners:
            occupancy = ~np.isin(chars, list(passable))
            planners[passable] = hapf_cpp.AStarPlanner(occupancy, zero, params)
        result = planners[passable].plan(s.start, s.goal)
        error = abs(result.length - s.optimal_length)
        yield Check(s, result.length, error, tolerance(map_path.stem, scen_path, s.optimal_length),
                    result.status.name)


@dataclass(frozen=True)
class Summary:
    """How the rows of one scenario file came out."""

    rows: int
    agree: int
    max_error: float
    ms_per_query: float

    @property
    def all_agree(self) -> bool:
        return self.agree == self.rows


def summarize(checks: list[Check], seconds: float) -> Summary:
    """Rows, agreeing rows, the largest |difference| and the time per query of ``checks``,
    which took ``seconds`` to plan."""
    return Summary(rows=len(checks), agree=sum(c.agrees for c in checks),
                   max_error=max((c.error for c in checks), default=0.0),
                   ms_per_query=1e3 * seconds / max(1, len(checks)))


def sample_rows(scen_path: Path, count: int, seed: int = 0) -> list[int]:
    """Every row of the hardest bucket plus a seeded random rest, ``count`` rows in all."""
    scenarios = read_scenarios(scen_path)
    top = max(s.bucket for s in scenarios)
    hardest = [i for i, s in enumerate(scenarios) if s.bucket == top]
    rest = [i for i in range(len(scenarios)) if i not in set(hardest)]
    rng = np.random.default_rng(seed)
    extra = rng.choice(rest, size=max(0, min(len(rest), count - len(hardest))), replace=False)
    return sorted(hardest + [int(i) for i in extra])


def scenario_files(root: Path) -> list[tuple[Path, Path]]:
    """(map, scenario) pairs: every scenario file, primary and alt, with its map."""
    pairs = []
    for scen in sorted(root.glob("scen/*.map.scen")) + sorted(root.glob("scen/alt/*.map.scen")):
        pairs.append((root / "maps" / scen.name.removesuffix(".scen"), scen))
    return pairs
