"""Walkers that react: each ``motion: {type: orca}`` obstacle walks to its goal with ORCA
(van den Berg, Guy, Lin and Manocha, "Reciprocal n-Body Collision Avoidance", ISRR 2009),
avoiding the other walkers and treating the robot as one more agent.

ORCA is navground's (``pip install 'hapf[crowds]'``): a maintained implementation that
needs only numpy and PyYAML, rather than one of our own. The walkers are discs with
omnidirectional kinematics at their own speed; the scenes they walk in here have no walls,
so they avoid agents only. The world's truth moves them (:class:`hapf.sim.world.World`);
the robot never reads them but through its sensors.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

#: Metres from its goal at which a walker has arrived and leaves.
ARRIVED = 0.2
#: Metres: a walker due to enter (at its start time) steps in only once its disc is this
#: far clear of the robot's, and waits where it is until then. Why: ORCA's guarantees
#: hold for agents that do not overlap, and a person coming out of a door or round a
#: corner does not step into a robot standing there; the crowd benchmark's draw keeps the
#: robot as far from every pedestrian at the start. A walker there from the start is
#: the scenario's to place.
ENTRY_GAP = 1.0


@dataclass
class _Walker:
    index: int
    start_time: float
    goal: np.ndarray
    behavior: object
    present: bool = False
    done: bool = False


def _core():
    try:
        from navground import core
    except ModuleNotFoundError:
        raise ValueError("motion type 'orca' needs navground: "
                         "pip install 'hapf[crowds]'") from None
    return core


class OrcaCrowd:
    """The ORCA walkers of a world: ``walkers`` are (obstacle index, start position,
    goal, speed, radius, start time), metres, m/s and seconds. A walker enters at its
    start time, or later, once its disc is ``entry_gap`` metres clear of the robot's
    (ENTRY_GAP); one whose start time is 0 or less is there from the start."""

    def __init__(self, walkers: list[tuple[int, tuple[float, float], tuple[float, float],
                                            float, float, float]],
                 entry_gap: float = ENTRY_GAP) -> None:
        if not (math.isfinite(entry_gap) and entry_gap >= 0.0):
            raise ValueError(f"entry_gap: must be finite and >= 0, got {entry_gap!r}")
        core = _core()
        self.entry_gap = float(entry_gap)
        self._core = core
        self.walkers: list[_Walker] = []
        for index, start, goal, speed, radius, start_time in walkers:
            b = core.Behavior.make_type("ORCA")
            b.kinematics = core.kinematics.OmnidirectionalKinematics(float(speed))
            b.radius = float(radius)
            b.optimal_speed = float(speed)
            b.position = np.asarray(start, dtype=float)
            b.velocity = np.zeros(2)
            b.target = core.Target.Point(np.asarray(goal, dtype=float), ARRIVED)
            self.walkers.append(_Walker(index, float(start_time), np.asarray(goal, float), b,
                                        present=start_time <= 0.0))

    def step(self, t: float, dt: float, robot: tuple[float, float, float, float, float] | None
             ) -> list[tuple[int, float, float, float, float, bool]]:
        """Advance to time ``t`` by ``dt``: every present walker's ORCA velocity from the
        same instant (the others and ``robot``, (x, y, vx, vy, radius), as neighbours),
        then all move. Returns (index, x, y, vx, vy, present) for each walker."""
        core = self._core
        here = [w for w in self.walkers if w.present]
        # Each walker as a neighbour, made once a step (every command is computed from the
        # same instant, so the same ones serve every walker). Why: making them anew for
        # each walker costs a walker count squared of Python objects a step, most of a
        # dense scene's time.
        everyone = [core.Neighbor(w.behavior.position, w.behavior.radius, w.behavior.velocity)
                    for w in here]
        if robot is not None:
            everyone.append(core.Neighbor(np.array(robot[:2], dtype=float), float(robot[4]),
                                          np.array(robot[2:4], float)))
        commands = []
        for i, w in enumerate(here):
            b = w.behavior
            b.environment_state.neighbors = everyone[:i] + everyone[i + 1:]
            commands.append(np.asarray(b.compute_cmd(dt).velocity, dtype=float))
        for w, v in zip(here, commands):
            b = w.behavior
            b.velocity = v
            b.position = b.position + v * dt
            if np.linalg.norm(b.position - w.goal) <= ARRIVED:
                w.present, w.done = False, True
                b.velocity = np.zeros(2)
        for w in self.walkers:
            # (The clock is a sum of steps' dt: ten steps of 0.1 s are 0.9999999999999999 s.)
            if not w.present and not w.done and t >= w.start_time - 1e-9 \
                    and self._clear(w, robot):
                w.present = True
        out = []
        for w in self.walkers:
            p, v = w.behavior.position, w.behavior.velocity
            out.append((w.index, float(p[0]), float(p[1]), float(v[0]), float(v[1]), w.present))
        return out

    def _clear(self, w: _Walker, robot: tuple[float, float, float, float, float] | None
               ) -> bool:
        """Whether walker ``w``'s disc, where it would enter, is entry_gap clear of the
        robot's."""
        if robot is None:
            return True
        b = w.behavior
        gap = math.dist(b.position, robot[:2]) - b.radius - float(robot[4])
        return gap >= self.entry_gap
