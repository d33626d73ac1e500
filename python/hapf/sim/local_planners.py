"""The local planners users run instead of the paper's APF, as Nav2's controller server
runs them: each turns the robot's state, its belief and the global plan into (v, w).

- ``dwa``: the Dynamic Window Approach as DWB runs it (:class:`hapf_cpp.Dwa`);
- ``mppi``: Model Predictive Path Integral control as Nav2's MPPI runs it
  (:class:`hapf_cpp.Mppi`), seeded by the scenario's seed, sized to the robot's top speed
  (:func:`mppi_params_for`);
- ``rpp``: Regulated Pure Pursuit (:func:`hapf_cpp.rpp_compute`).

All three run in the C++ core on the belief's distance field (the costmap built from the
scans, or the range oracle's map), never on the truth. Their parameters are the C++
declarations' (:class:`hapf_cpp.DwaParams`, :class:`hapf_cpp.MppiParams`,
:class:`hapf_cpp.RppParams`), Nav2's names and defaults.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

import hapf_cpp
from hapf.sim.robot_map import RobotMap
from hapf.sim.scenario import RobotSpec

#: How the local planners read the belief's distance: Nav2's inflation defaults, and
#: the configuration space's margin of one cell.
COSTMAP = hapf_cpp.LocalCostmapParams()


class LocalPlanner:
    """A local planner: reset once, then ``compute`` every control step."""

    name = ""

    def __init__(self, seed: int = 0) -> None:
        self.seed = seed

    def reset(self) -> None:
        """Before an episode."""

    def compute(self, belief: RobotMap, robot: RobotSpec, limits: hapf_cpp.DiffDriveLimits,
                state: tuple[float, ...], path: np.ndarray, goal: tuple[float, float],
                dt: float) -> hapf_cpp.LocalPlan:
        """The plan for ``state`` (x, y, yaw, v, w) along ``path`` ((N, 2) metres)."""
        raise NotImplementedError

    def _args(self, belief: RobotMap, robot: RobotSpec) -> tuple[Any, ...]:
        if getattr(self, "_footprint_of", None) is not robot:
            self._footprint_of, self._footprint = robot, robot.shape()
        return belief.grid, belief.map.distance, self._footprint


class _StatefulPlanner(LocalPlanner):
    """A C++ planner object (``make(params)``) kept for the episode and reset with it."""

    make: type = object
    params_type: type = object

    def __init__(self, seed: int = 0, params: object | None = None) -> None:
        super().__init__(seed)
        self.planner = type(self).make(params or self.default_params(seed))

    def default_params(self, seed: int) -> object:
        """The planner's parameters when none are given."""
        return self.params_type()

    def reset(self) -> None:
        self.planner.reset()

    def compute(self, belief: RobotMap, robot: RobotSpec, limits: hapf_cpp.DiffDriveLimits,
                state: tuple[float, ...], path: np.ndarray, goal: tuple[float, float],
                dt: float) -> hapf_cpp.LocalPlan:
        """See :meth:`LocalPlanner.compute`."""
        return self.planner.compute(*self._args(belief, robot), state, path, goal, dt, limits,
                                    costmap=COSTMAP)


class DwaPlanner(_StatefulPlanner):
    """DWA (DWB's critics), 20 x 20 samples rolled out for 1.7 s."""

    name = "dwa"
    make = hapf_cpp.Dwa
    params_type = hapf_cpp.DwaParams


#: m/s: the top speed Nav2's MPPI defaults are tuned for (its ``vx_max`` default).
NAV2_MPPI_VX_MAX = 0.5


def mppi_params_for(max_speed: float, seed: int = 0) -> hapf_cpp.MppiParams:
    """Nav2's MPPI defaults for a robot whose top speed is ``max_speed`` (m/s), the noise
    drawn from ``seed``.

    ``prune_distance`` and ``vx_std`` scale with the top speed from the 0.5 m/s they were
    tuned for, and never fall below Nav2's values. Why: Nav2's tuning guide sizes the
    pruned plan "in proportion to your maximum velocity and prediction horizon", and asks
    for wider velocity sampling the faster the robot goes. At 1 m/s, 1.7 m of plan ends
    before the 2.8 s horizon does, and the path-follow critic then holds a Jackal near
    half its speed, where crossing walkers catch it.
    """
    if not math.isfinite(max_speed) or max_speed <= 0.0:
        raise ValueError(f"max_speed must be finite and positive, got {max_speed}")
    defaults = hapf_cpp.MppiParams()
    scale = max(1.0, max_speed / NAV2_MPPI_VX_MAX)
    return hapf_cpp.MppiParams(seed=seed, prune_distance=defaults.prune_distance * scale,
                               vx_std=defaults.vx_std * scale)


class MppiPlanner(_StatefulPlanner):
    """MPPI with Nav2's defaults (2000 samples of 56 steps of 0.05 s), seeded, the pruned
    plan and the speed sampling scaled to the robot's top speed."""

    name = "mppi"
    make = hapf_cpp.Mppi
    params_type = hapf_cpp.MppiParams

    def __init__(self, seed: int = 0, params: object | None = None) -> None:
        super().__init__(seed, params)
        self._given = params is not None
        self._sized_for: float | None = None

    def default_params(self, seed: int) -> object:
        """Nav2's defaults, the noise drawn from the episode's seed (sized to the robot at
        the first step)."""
        return hapf_cpp.MppiParams(seed=seed)

    def compute(self, belief: RobotMap, robot: RobotSpec, limits: hapf_cpp.DiffDriveLimits,
                state: tuple[float, ...], path: np.ndarray, goal: tuple[float, float],
                dt: float) -> hapf_cpp.LocalPlan:
        """See :meth:`LocalPlanner.compute`."""
        if not self._given and self._sized_for != limits.max_speed:
            self.planner = hapf_cpp.Mppi(mppi_params_for(limits.max_speed, self.seed))
            self._sized_for = limits.max_speed
        return super().compute(belief, robot, limits, state, path, goal, dt)


class RppPlanner(LocalPlanner):
    """Regulated Pure Pursuit with Nav2's defaults."""

    name = "rpp"

    def __init__(self, seed: int = 0, params: hapf_cpp.RppParams | None = None) -> None:
        super().__init__(seed)
        self.params = params or hapf_cpp.RppParams()

    def compute(self, belief: RobotMap, robot: RobotSpec, limits: hapf_cpp.DiffDriveLimits,
                state: tuple[float, ...], path: np.ndarray, goal: tuple[float, float],
                dt: float) -> hapf_cpp.LocalPlan:
        """See :meth:`LocalPlanner.compute`."""
        return hapf_cpp.rpp_compute(self.params, *self._args(belief, robot), state, path, goal,
                                    dt, limits, costmap=COSTMAP)


#: The C++ local planners by name.
LOCAL_PLANNERS: dict[str, type[LocalPlanner]] = {
    "dwa": DwaPlanner, "mppi": MppiPlanner, "rpp": RppPlanner,
}
