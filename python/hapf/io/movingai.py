"""Moving AI Lab grid benchmark files: ``.map`` grids and ``.map.scen`` scenarios.

Format and semantics as documented with the benchmark (N. Sturtevant, "Benchmarks for
Grid-Based Pathfinding", IEEE TCIAIG 4(2), 2012): 8-connected octile grids, straight
steps 1, diagonal steps sqrt 2, no corner cutting. Ground (``.``, ``G``) and swamp
(``S``) form one passable class; water (``W``) is its own class, reachable only from
water; ``@``, ``O`` and trees (``T``) are obstacles. Scenario coordinates are (x, y) =
(col, row) with the origin top-left; hapf converts them to (row, col).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

#: Characters of the land class (ground and swamp), passable to each other at normal cost.
LAND = ".GS"
#: Characters of the water class.
WATER = "W"


@dataclass(frozen=True)
class Scenario:
    """One scenario row: a start and goal (row, col) with the published optimal length."""

    bucket: int
    map_name: str
    width: int
    height: int
    start: tuple[int, int]
    goal: tuple[int, int]
    optimal_length: float


def read_map_text(path: str | Path) -> np.ndarray:
    """The map's characters as an (H, W) array of single-character strings."""
    path = Path(path)
    lines = path.read_text().splitlines()
    header: dict[str, str] = {}
    index = 0
    while index < len(lines) and lines[index].strip() != "map":
        parts = lines[index].split()
        if len(parts) == 2:
            header[parts[0]] = parts[1]
        elif parts:
            raise ValueError(f"{path}: malformed header line {index + 1}: {lines[index]!r}")
        index += 1
    if index == len(lines):
        raise ValueError(f"{path}: no 'map' line")
    for key in ("type", "height", "width"):
        if key not in header:
            raise ValueError(f"{path}: header has no '{key}'")
    try:
        height, width = int(header["height"]), int(header["width"])
    except ValueError:
        raise ValueError(f"{path}: height and width must be integers") from None
    if height <= 0 or width <= 0:
        raise ValueError(f"{path}: height and width must be positive, got {height} x {width}")
    rows = lines[index + 1 : index + 1 + height]
    if len(rows) != height:
        raise ValueError(f"{path}: header says {height} rows, file has {len(rows)}")
    for number, row in enumerate(rows):
        if len(row) != width:
            raise ValueError(
                f"{path}: row {number} has {len(row)} characters, header says {width}"
            )
    return np.array([list(row) for row in rows], dtype="<U1")


def read_map(path: str | Path, *, passable: str = LAND) -> np.ndarray:
    """The (H, W) bool occupancy of a ``.map`` file: True where a cell is not ``passable``."""
    chars = read_map_text(path)
    return ~np.isin(chars, list(passable))


def read_scenarios(path: str | Path) -> list[Scenario]:
    """The rows of a ``.map.scen`` file (``version 1`` tab- or ``version 1.0`` space-separated)."""
    path = Path(path)
    lines = path.read_text().splitlines()
    if not lines or not lines[0].startswith("version"):
        raise ValueError(f"{path}: first line must be 'version ...'")
    scenarios = []
    for number, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        fields = line.split("\t") if "\t" in line else line.split()
        if len(fields) != 9:
            raise ValueError(f"{path}: line {number} has {len(fields)} fields, expected 9")
        try:
            bucket, width, height = int(fields[0]), int(fields[2]), int(fields[3])
            sx, sy, gx, gy = (int(v) for v in fields[4:8])
            length = float(fields[8])
        except ValueError:
            raise ValueError(f"{path}: line {number} has a malformed number") from None
        scenarios.append(
            Scenario(bucket, fields[1], width, height, (sy, sx), (gy, gx), length)
        )
    return scenarios
