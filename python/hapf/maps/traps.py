"""A suite of trap maps: the places where artificial potential fields get stuck.

Every map is 400 x 600 cells, like the paper's, with the start on the left and the goal
on the right. Each family is one classic failure of gradient descent on U_att + U_rep:

- ``u_trap`` and ``cup``: a U or a cup open toward the start, across the line to the
  goal: the attractive pull holds the robot inside (Khatib 1986; Koren & Borenstein 1991);
- ``symmetric``: start, a disc and the goal on one line: the repulsion cancels the pull
  on the axis;
- ``goal_near_obstacle``: the goal beside a wall, inside the wall's repulsion (GNRON,
  Ge & Cui 2000): the potential is not lowest at the goal;
- ``narrow_passage``: a wall whose only gap is narrower than the repulsion's reach;
- ``concave_room``: the goal in a room whose one door faces away from the start;
- ``forest_sparse``, ``forest_medium``, ``forest_dense``: random discs at three densities.

The sizes and places vary with the seed; the start and goal are always free and
reachable with 8-connected moves. ``trap_suite(0)`` is shipped in ``maps/traps/``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

import hapf_cpp

Cell = tuple[int, int]
ROWS, COLS = 400, 600

#: The families, in the suite's order.
FAMILIES = ("u_trap", "cup", "symmetric", "goal_near_obstacle", "narrow_passage",
            "concave_room", "forest_sparse", "forest_medium", "forest_dense")


@dataclass(frozen=True)
class TrapMap:
    """One map of the suite: its family, grid, start and goal."""

    name: str
    family: str
    grid: hapf_cpp.GridMap
    start: Cell
    goal: Cell


def _disc(occ: np.ndarray, centre: tuple[float, float], radius: float) -> None:
    # The one rasteriser, with the boundary the trap suite was drawn with.
    hapf_cpp.fill_disc(occ, centre, radius, inclusive=False)


def _u_trap(rng: np.random.Generator) -> tuple[np.ndarray, Cell, Cell]:
    occ = np.zeros((ROWS, COLS), bool)
    mid, depth, half, t = int(rng.integers(170, 230)), int(rng.integers(90, 150)), \
        int(rng.integers(60, 100)), int(rng.integers(6, 12))
    back = int(rng.integers(330, 380))
    occ[mid - half : mid + half, back : back + t] = True  # the bottom, across the line
    occ[mid - half : mid - half + t, back - depth : back + t] = True  # the arms, toward
    occ[mid + half - t : mid + half, back - depth : back + t] = True  # the start
    return occ, (mid, 40), (mid, 560)


def _cup(rng: np.random.Generator) -> tuple[np.ndarray, Cell, Cell]:
    occ = np.zeros((ROWS, COLS), bool)
    mid, radius, t = int(rng.integers(170, 230)), float(rng.integers(70, 110)), \
        float(rng.integers(6, 12))
    centre = (mid, float(rng.integers(300, 350)))
    rr, cc = np.ogrid[:ROWS, :COLS]
    ring = np.hypot(rr - centre[0], cc - centre[1])
    occ[(ring >= radius) & (ring < radius + t) & (cc >= centre[1])] = True  # open to the left
    return occ, (mid, 40), (mid, 560)


def _symmetric(rng: np.random.Generator) -> tuple[np.ndarray, Cell, Cell]:
    occ = np.zeros((ROWS, COLS), bool)
    mid = int(rng.integers(170, 230))
    _disc(occ, (mid, float(rng.integers(280, 320))), float(rng.integers(40, 70)))
    return occ, (mid, 40), (mid, 560)


def _goal_near_obstacle(rng: np.random.Generator) -> tuple[np.ndarray, Cell, Cell]:
    occ = np.zeros((ROWS, COLS), bool)
    mid, wall = int(rng.integers(150, 250)), int(rng.integers(470, 520))
    occ[mid - 120 : mid + 120, wall : wall + 10] = True
    gap = int(rng.integers(3, 8))  # the goal this many cells in front of the wall
    return occ, (mid + int(rng.integers(-60, 60)), 40), (mid, wall - gap)


def _narrow_passage(rng: np.random.Generator) -> tuple[np.ndarray, Cell, Cell]:
    occ = np.zeros((ROWS, COLS), bool)
    col, width = int(rng.integers(280, 320)), int(rng.integers(3, 7))
    occ[:, col : col + 8] = True
    at = int(rng.integers(40, 120)) if rng.random() < 0.5 else int(rng.integers(280, 360))
    occ[at : at + width, col : col + 8] = False  # the gap, away from the straight line
    return occ, (200, 40), (200, 560)


def _concave_room(rng: np.random.Generator) -> tuple[np.ndarray, Cell, Cell]:
    occ = np.zeros((ROWS, COLS), bool)
    top, bottom = int(rng.integers(100, 140)), int(rng.integers(260, 300))
    left, right, t = int(rng.integers(330, 380)), int(rng.integers(500, 540)), 8
    occ[top : bottom, left : left + t] = True  # the wall facing the start
    occ[top : top + t, left : right] = True
    occ[bottom - t : bottom, left : right] = True
    occ[top : bottom, right - t : right] = True
    door = int(rng.integers(top + 30, bottom - 50))
    occ[door : door + 20, right - t : right] = False  # the one door, on the far side
    return occ, ((top + bottom) // 2, 40), ((top + bottom) // 2, (left + right) // 2)


def _forest(density: float) -> Callable[[np.random.Generator], tuple[np.ndarray, Cell, Cell]]:
    def make(rng: np.random.Generator) -> tuple[np.ndarray, Cell, Cell]:
        occ = np.zeros((ROWS, COLS), bool)
        start, goal = (int(rng.integers(40, 360)), 30), (int(rng.integers(40, 360)), 570)
        covered = 0.0
        while covered < density:
            _disc(occ, (rng.uniform(0, ROWS), rng.uniform(80, COLS - 80)), rng.uniform(8, 25))
            covered = occ.mean()
        for cell in (start, goal):  # the endpoints and a margin around them stay clear
            occ[max(cell[0] - 6, 0) : cell[0] + 7, max(cell[1] - 6, 0) : cell[1] + 7] = False
        return occ, start, goal

    return make


_MAKERS: dict[str, Callable[[np.random.Generator], tuple[np.ndarray, Cell, Cell]]] = {
    "u_trap": _u_trap, "cup": _cup, "symmetric": _symmetric,
    "goal_near_obstacle": _goal_near_obstacle, "narrow_passage": _narrow_passage,
    "concave_room": _concave_room, "forest_sparse": _forest(0.08),
    "forest_medium": _forest(0.16), "forest_dense": _forest(0.24),
}


def trap_map(family: str, seed: int = 0) -> TrapMap:
    """One map of ``family`` for ``seed``; a forest is redrawn until its goal is reachable."""
    if family not in _MAKERS:
        raise ValueError(f"family must be one of {', '.join(FAMILIES)}, got {family!r}")
    rng = np.random.default_rng([seed, FAMILIES.index(family)])
    for _ in range(100):
        occ, start, goal = _MAKERS[family](rng)
        if hapf_cpp.reachable(occ, start)[goal]:
            return TrapMap(f"{family}_{seed}", family, hapf_cpp.GridMap(occ), start, goal)
    raise RuntimeError(f"{family}: no reachable map in 100 draws for seed {seed}")


def trap_suite(seed: int = 0) -> list[TrapMap]:
    """One map of every family for ``seed``, in the order of FAMILIES."""
    return [trap_map(family, seed) for family in FAMILIES]
