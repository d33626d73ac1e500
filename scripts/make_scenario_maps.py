"""Write the maps of the diff-drive scenarios in maps/scenarios/ (ROS YAML + PGM pairs).

    .venv/bin/python scripts/make_scenario_maps.py

Each map is drawn from wall rectangles in metres, in the ROS map frame (origin at the
lower-left corner), at 0.05 m per cell: a house, a wall with a doorway, an L-shaped
corridor round a corner, and an open hall.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

import hapf_cpp
from hapf.maps import save_map

OUT = Path(__file__).resolve().parents[1] / "maps" / "scenarios"
RES = 0.05


def blank(width: float, height: float, border: float = 0.1) -> np.ndarray:
    """An empty map of width x height metres with walls of ``border`` round it."""
    occ = np.zeros((round(height / RES), round(width / RES)), dtype=bool)
    b = max(1, round(border / RES))
    occ[:b], occ[-b:], occ[:, :b], occ[:, -b:] = True, True, True, True
    return occ


def fill(occ: np.ndarray, x0: float, y0: float, x1: float, y1: float, value: bool = True) -> None:
    """Set the cells of the rectangle [x0, x1] x [y0, y1] (metres)."""
    rows = occ.shape[0]
    c0, c1 = math.floor(x0 / RES + 1e-9), math.ceil(x1 / RES - 1e-9)
    r0, r1 = rows - math.ceil(y1 / RES - 1e-9), rows - math.floor(y0 / RES + 1e-9)
    occ[max(r0, 0):max(r1, 0), max(c0, 0):max(c1, 0)] = value


def house() -> np.ndarray:
    """12 x 9 m: three rooms below a hallway (y 3.5 to 5), two above, 0.9 m doors."""
    occ = blank(12.0, 9.0)
    fill(occ, 0, 3.45, 12, 3.55)                      # hallway's lower wall
    fill(occ, 0, 4.95, 12, 5.05)                      # hallway's upper wall
    for x0 in (1.5, 5.5, 9.5):
        fill(occ, x0, 3.4, x0 + 0.9, 3.6, False)       # doors into the rooms below
    for x0 in (2.5, 8.0):
        fill(occ, x0, 4.9, x0 + 0.9, 5.1, False)       # doors into the rooms above
    fill(occ, 3.95, 0, 4.05, 3.5)                     # walls between the rooms below
    fill(occ, 7.95, 0, 8.05, 3.5)
    fill(occ, 5.95, 5.0, 6.05, 9.0)                   # wall between the rooms above
    fill(occ, 10.0, 6.8, 11.2, 7.4)                   # a table in the room above right
    fill(occ, 0.4, 7.6, 1.6, 8.6)                     # a bed in the room above left
    return occ


def doorway() -> np.ndarray:
    """10 x 6 m, split by a wall at x = 5 with a 1 m door at y 2.5 to 3.5."""
    occ = blank(10.0, 6.0)
    fill(occ, 4.9, 0, 5.1, 2.5)
    fill(occ, 4.9, 3.5, 5.1, 6.0)
    return occ


def corner() -> np.ndarray:
    """10 x 10 m of walls with an L-shaped corridor 2 m wide: east along y 1 to 3, then
    north along x 6 to 8."""
    occ = np.ones((round(10.0 / RES), round(10.0 / RES)), dtype=bool)
    fill(occ, 0.1, 1.0, 8.0, 3.0, False)
    fill(occ, 6.0, 1.0, 8.0, 9.9, False)
    return occ


def hall() -> np.ndarray:
    """An open hall of 14 x 10 m."""
    return blank(14.0, 10.0)


def main() -> None:
    for name, occ in (("house", house()), ("doorway", doorway()), ("corner", corner()),
                      ("hall", hall())):
        path = save_map(hapf_cpp.GridMap(occ, resolution=RES), OUT / f"{name}_map.yaml")
        print(path)


if __name__ == "__main__":
    main()
