"""Write every built-in map to maps/, and the trap suite of seed 0 to maps/traps/, as ROS
map_server pairs (YAML + PGM) with a MovingAI scenario file each: its start, goal and
optimal 8-connected length (lambda 0).

Run from the repository root after installing hapf: ``python scripts/make_maps.py``.
The files are committed; tests check that they equal the built-in maps.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

import hapf
from hapf import maps
from hapf.maps import traps as trap_maps


def scenario_line(name: str, grid: hapf.GridMap, start, goal) -> str:
    """One MovingAI scenario row (tab-separated, x = col, y = row) with the optimal length."""
    params = hapf.AStarParams(potential_weight=0.0, compute_metrics=False)
    length = hapf.plan_astar(grid.occupancy, np.zeros(grid.shape), start, goal, params).length
    return "\t".join(
        str(v)
        for v in (int(length // 4), f"{name}.yaml", grid.cols, grid.rows,
                  start[1], start[0], goal[1], goal[0], f"{length:.8f}")
    )


def write(out: Path, name: str, grid: hapf.GridMap, start, goal) -> None:
    """The YAML + PGM pair and the .scen of one map."""
    print(maps.save_map(grid, out / f"{name}.yaml"))
    scen = out / f"{name}.scen"
    scen.write_text("version 1\n" + scenario_line(name, grid, start, goal) + "\n")
    print(scen)


def main() -> int:
    out = Path(__file__).resolve().parent.parent / "maps"
    for name in maps.BUILTIN_NAMES:
        write(out, name, *maps.builtin_map(name))
    for trap in trap_maps.trap_suite(0):
        write(out / "traps", trap.family, trap.grid, trap.start, trap.goal)
    return 0


if __name__ == "__main__":
    sys.exit(main())
