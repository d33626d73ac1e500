"""The robot: its state, its footprint and its motion model.

- ``holonomic`` (the default): a disc that moves along any direction at up to
  ``max_speed`` and turns at once; its heading is the direction of its last move.
- ``diff_drive``: a unicycle with the state (x, y, yaw, v, w). A command (v, w) is
  clipped to the dynamic window of the step (the limits, and what the accelerations can
  reach within dt) and the motion is the exact arc, both in the C++ core
  (:func:`hapf_cpp.step_diff_drive`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

import hapf_cpp
from hapf.sim.scenario import RobotSpec


@dataclass(frozen=True)
class Command:
    """What a controller asks of the robot for one step.

    ``v`` (m/s) and ``w`` (rad/s) for a diff drive; a holonomic robot moves at ``v``
    along the unit world vector ``direction`` (x, y), turning to it at once, and stands
    still when ``direction`` is None."""

    v: float = 0.0
    w: float = 0.0
    direction: tuple[float, float] | None = None

    def __post_init__(self) -> None:
        for name in ("v", "w"):
            value = getattr(self, name)
            if not isinstance(value, (int, float)) or not math.isfinite(value):
                raise ValueError(f"Command.{name} must be a finite number, got {value!r}")
        if self.direction is not None and not all(math.isfinite(c) for c in self.direction):
            raise ValueError(f"Command.direction must be finite, got {self.direction!r}")


STOP = Command()


class Robot:
    """A robot of ``spec`` at ``(x, y, yaw)``, at rest."""

    def __init__(self, spec: RobotSpec, start: tuple[float, float], yaw: float = 0.0) -> None:
        self.spec = spec
        self.footprint = spec.shape()
        self.limits = spec.limits() if spec.model == "diff_drive" else None
        self.state = np.array([start[0], start[1], yaw, 0.0, 0.0], dtype=float)

    @property
    def position(self) -> np.ndarray:
        """(x, y), metres."""
        return self.state[:2].copy()

    @property
    def pose(self) -> tuple[float, float, float]:
        """(x, y, yaw)."""
        return (float(self.state[0]), float(self.state[1]), float(self.state[2]))

    @property
    def velocity(self) -> tuple[float, float]:
        """(v, w) it moves at now."""
        return (float(self.state[3]), float(self.state[4]))

    def applied(self, command: Command, dt: float) -> tuple[float, float, float]:
        """The (v, w) the robot will move at for this step, and its heading at the start
        of it: the command within the robot's limits (the dynamic window of a diff drive;
        a holonomic robot turns to its direction at once)."""
        if self.limits is None:
            if command.direction is None:
                return 0.0, 0.0, float(self.state[2])
            dx, dy = command.direction
            return min(command.v, self.spec.max_speed), 0.0, math.atan2(dy, dx)
        v, w = hapf_cpp.clip_to_window(self.state, (command.v, command.w), dt, self.limits)
        return v, w, float(self.state[2])

    def move(self, command: Command, dt: float) -> None:
        """One step of the motion model under ``command``."""
        if self.limits is None:
            if command.direction is None:
                self.state[3:] = 0.0
                return
            # Why the direction times (speed * dt), not the arc: the holonomic disc has
            # always moved so, and its recorded episodes are pinned bit for bit.
            step = min(command.v, self.spec.max_speed) * dt
            direction = np.asarray(command.direction, dtype=float)
            self.state[:2] = self.state[:2] + direction * step
            self.state[2] = math.atan2(direction[1], direction[0])
            self.state[3:] = (step / dt, 0.0)
            return
        self.state[:] = hapf_cpp.step_diff_drive(self.state, (command.v, command.w), dt,
                                                 self.limits)
