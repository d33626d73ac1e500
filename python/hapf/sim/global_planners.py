"""The global planners a simulated method composes with a local planner, as Nav2's
planner server serves its controller server: each plans a path of (row, col) cells on
the robot's configuration space (:attr:`hapf.sim.robot_map.RobotMap.cspace`).

- ``hybrid``: the paper's Algorithm 2 (:func:`hapf_cpp.plan_hybrid`, Table 2 fields);
- ``navfn``: Nav2's NavFn, the wavefront on the total field
  (:func:`hapf_cpp.plan_navfn`);
- ``astar``: plain A* (lambda 0), the shortest path;
- ``dstar``: the Replanner (D* Lite), its search repaired after every change of the map.

Each is a mixin that gives a :class:`~hapf.sim.controllers.PathFollower` its ``_plan``
(and, for ``dstar``, its ``reset`` and its replanning rule).
"""

from __future__ import annotations

import numpy as np

import hapf_cpp
from hapf.sim.robot_map import FIELD_PARAMS, RobotMap


class HybridPlanning:
    """The paper's hybrid A* on the configuration space."""

    global_name = "hybrid"

    def _plan(self, belief: RobotMap, start: tuple[int, int]) -> object:
        return hapf_cpp.plan_hybrid(belief.cspace, start, self.goal, FIELD_PARAMS)


class NavfnPlanning:
    """Nav2's NavFn: the wavefront over the configuration space's total field."""

    global_name = "navfn"

    def _plan(self, belief: RobotMap, start: tuple[int, int]) -> object:
        occupancy = belief.cspace
        u = hapf_cpp.potential_field(hapf_cpp.distance_transform(occupancy), self.goal,
                                     FIELD_PARAMS, attractive=True)
        r = hapf_cpp.plan_navfn(occupancy, u, start, self.goal, hapf_cpp.NavfnParams())
        return CellPlan(r.status, np.asarray(r.path))


class CellPlan:
    """A plan as the followers take it: a status and a path of whole (row, col) cells (a
    descent's real-valued points rounded, repeats dropped)."""

    def __init__(self, status: hapf_cpp.PlanStatus, points: np.ndarray) -> None:
        self.status = status
        cells = np.rint(np.asarray(points, dtype=float).reshape(-1, 2)).astype(np.int64)
        keep = np.ones(len(cells), dtype=bool)
        keep[1:] = (np.diff(cells, axis=0) != 0).any(axis=1)
        self.path = cells[keep]


class AstarPlanning:
    """Plain A* (lambda 0): the shortest path on the configuration space."""

    global_name = "astar"

    def _plan(self, belief: RobotMap, start: tuple[int, int]) -> object:
        params = hapf_cpp.AStarParams(potential_weight=0.0)
        return hapf_cpp.plan_astar(belief.cspace, np.zeros(belief.cspace.shape), start,
                                   self.goal, params)


class DstarPlanning:
    """The Replanner (D* Lite), repaired whenever the robot's map changed."""

    global_name = "dstar"

    def reset(self, obs: object) -> None:
        from hapf.sim.controllers import goal_cell

        self.goal = goal_cell(obs)
        # D* Lite: its repairs survive any move of the start.
        self.replanner = hapf_cpp.Replanner(obs.map.cspace_map, self.goal,
                                            field_params=FIELD_PARAMS, search="dstar_lite")
        super().reset(obs)

    def _plan(self, belief: RobotMap, start: tuple[int, int]) -> object:
        return self.replanner.plan(start)

    def needs_replan(self, obs: object) -> bool:
        """After every change: a repair is cheap when little changed."""
        return obs.changed or self.path is None


#: The global planners by name, in the order ``hapf simulate --help`` lists them.
GLOBAL_PLANNERS: dict[str, type] = {
    "hybrid": HybridPlanning, "navfn": NavfnPlanning, "astar": AstarPlanning,
    "dstar": DstarPlanning,
}
