"""Built-in maps: the paper's two (built in C++) and four small teaching maps, by name."""

from __future__ import annotations

import numpy as np

import hapf_cpp

#: Names that ``builtin_map`` and the command line accept.
BUILTIN_NAMES = ("map1", "map2", "open", "u_trap", "narrow", "maze")


def builtin_map(name: str) -> tuple[hapf_cpp.GridMap, tuple[int, int], tuple[int, int]]:
    """(grid, start, goal) of a built-in map: ``map1``, ``map2`` (the paper's) or a teaching map."""
    if name in ("map1", "map2"):
        paper = hapf_cpp.paper_map(int(name[-1]))
        return paper.grid, paper.start, paper.goal
    makers = {"open": _open, "u_trap": _u_trap, "narrow": _narrow, "maze": _maze}
    if name not in makers:
        raise ValueError(f"unknown built-in map {name!r}; choose one of {', '.join(BUILTIN_NAMES)}")
    occupancy, start, goal = makers[name]()
    return hapf_cpp.GridMap(occupancy), start, goal


def _open() -> tuple[np.ndarray, tuple[int, int], tuple[int, int]]:
    """100 x 150 with no obstacle: the attractive bowl alone."""
    return np.zeros((100, 150), bool), (90, 10), (10, 140)


def _u_trap() -> tuple[np.ndarray, tuple[int, int], tuple[int, int]]:
    """100 x 150, a U open toward the start on the straight line to the goal: APF's classic trap."""
    occ = np.zeros((100, 150), bool)
    occ[25:76, 90:95] = True  # the bottom of the U, across the line
    occ[25:30, 60:95] = True  # upper arm
    occ[71:76, 60:95] = True  # lower arm
    return occ, (50, 10), (50, 140)


def _narrow() -> tuple[np.ndarray, tuple[int, int], tuple[int, int]]:
    """100 x 150, a wall across the map with a 3-cell gap: clearance against length."""
    occ = np.zeros((100, 150), bool)
    occ[:, 74:77] = True
    occ[48:51, 74:77] = False
    return occ, (20, 10), (80, 140)


def _maze() -> tuple[np.ndarray, tuple[int, int], tuple[int, int]]:
    """65 x 97, a perfect maze of 3-cell corridors (seeded depth-first carving)."""
    cells_r, cells_c, pitch = 16, 24, 4
    occ = np.ones((cells_r * pitch + 1, cells_c * pitch + 1), bool)
    rng = np.random.default_rng(2026)
    seen = np.zeros((cells_r, cells_c), bool)
    stack = [(0, 0)]
    seen[0, 0] = True

    def carve(r: int, c: int) -> None:
        occ[r * pitch + 1 : r * pitch + pitch, c * pitch + 1 : c * pitch + pitch] = False

    carve(0, 0)
    while stack:
        r, c = stack[-1]
        options = [
            (r + dr, c + dc)
            for dr, dc in ((-1, 0), (1, 0), (0, -1), (0, 1))
            if 0 <= r + dr < cells_r and 0 <= c + dc < cells_c and not seen[r + dr, c + dc]
        ]
        if not options:
            stack.pop()
            continue
        nr, nc = options[int(rng.integers(len(options)))]
        seen[nr, nc] = True
        carve(nr, nc)
        # Open the wall between the two cells.
        top, left = min(r, nr) * pitch + 1, min(c, nc) * pitch + 1
        if nr != r:
            occ[top + pitch - 1, left : left + pitch - 1] = False
        else:
            occ[top : top + pitch - 1, left + pitch - 1] = False
        stack.append((nr, nc))
    return occ, (2, 2), (occ.shape[0] - 3, occ.shape[1] - 3)
