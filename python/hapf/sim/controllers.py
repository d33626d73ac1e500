"""The methods a simulated robot can use: each acts on its sensed map, one step at a time.

- ``apf``: the paper's Algorithm 1 online: a step down -grad U of the current field.
- ``apf+<escape>``: APF with one of issue 12's escapes, run ahead from the robot on its
  current field and followed; run again whenever the map changes.
- ``hybrid-replan``: plan_hybrid on the configuration space, followed by pure pursuit,
  replanned from scratch when the path is blocked or every ``replan_every`` steps.
- ``hybrid-dstar``: the same, with the Replanner (D* Lite) repairing its search whenever
  the map changed.
- ``hybrid+apf``: the global hybrid path and a local APF controller, attracted to a
  carrot on the path and repelled by the current distance field within d0; it replans
  when the path is blocked or progress stalls (the layered form of the paper's title).

Every controller returns the direction of its next step (or None to stand still) and
counts its replans and their latencies.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable

import numpy as np

import hapf_cpp
from hapf.sim.world import FIELD_PARAMS, World

#: Cells ahead on the path that the robot steers to (pure pursuit's lookahead).
LOOKAHEAD = 6.0


class Controller:
    """A method: reset once, then act every step."""

    name = ""

    def __init__(self) -> None:
        self.replans = 0
        self.latencies: list[float] = []
        self.path: np.ndarray | None = None  # (row, col) cells of the current plan

    def reset(self, world: World, robot: np.ndarray) -> None:
        """Before the first step."""

    def act(self, world: World, robot: np.ndarray, changed: bool) -> np.ndarray | None:
        """The unit direction (row, col) of the next step, or None to stand still."""
        raise NotImplementedError

    def _timed(self, plan: Callable[[], object]) -> object:
        t0 = time.perf_counter()
        out = plan()
        self.latencies.append(time.perf_counter() - t0)
        self.replans += 1
        return out


def nearest(rc: np.ndarray, shape: tuple[int, int]) -> tuple[int, int]:
    """The cell nearest a real (row, col), clamped to the grid."""
    r, c = np.clip(np.rint(rc), 0, np.array(shape) - 1).astype(int)
    return int(r), int(c)


def _gradient(field: np.ndarray, rc: np.ndarray) -> np.ndarray:
    """-grad of ``field`` at the nearest cell of ``rc``, central differences, barriers as +-1."""
    rows, cols = field.shape
    r, c = nearest(rc, field.shape)
    g = np.zeros(2)
    for axis, (lo, hi) in enumerate((((max(r - 1, 0), c), (min(r + 1, rows - 1), c)),
                                     ((r, max(c - 1, 0)), (r, min(c + 1, cols - 1))))):
        a, b = field[lo], field[hi]
        if math.isinf(a) and math.isinf(b):
            g[axis] = 0.0
        elif math.isinf(b):
            g[axis] = -1e12
        elif math.isinf(a):
            g[axis] = 1e12
        else:
            g[axis] = -(b - a) / max(1, (hi[axis] - lo[axis]))
    if np.isinf(g).any() or np.abs(g).max() >= 1e12:
        g = np.sign(g) * (np.abs(g) >= 1e12)
    return g


def goal_cell(world: World) -> tuple[int, int]:
    """The cell of the scenario's goal."""
    return nearest(world.to_cell(np.asarray(world.scenario.goal)), world.cspace.shape)


def _unit(v: np.ndarray) -> np.ndarray | None:
    n = float(np.linalg.norm(v))
    return v / n if n > 1e-12 else None


def safe_direction(world: World, robot: np.ndarray, direction: np.ndarray | None,
                   step_cells: float) -> np.ndarray | None:
    """``direction``, or the nearest turn of it (up to about) whose step stays out of the
    configuration space's obstacles, or None to stand still when every one would enter
    them. Why: an obstacle that moved in since the plan may now lie on the way."""
    if direction is None:
        return None
    rc = world.to_cell(robot)
    rows, cols = world.cspace.shape
    cell = nearest(rc, (rows, cols))
    here = world.cspace[cell]
    distance = np.asarray(world.map.distance)
    for turn in (0.0, 0.5, -0.5, 1.0, -1.0, 1.5, -1.5, 2.0, -2.0, math.pi):
        c, s = math.cos(turn), math.sin(turn)
        d = np.array([c * direction[0] - s * direction[1], s * direction[0] + c * direction[1]])
        r, k = np.rint(rc + d * step_cells).astype(int)
        if not (0 <= r < rows and 0 <= k < cols):
            continue
        # Inside the inflation already (an obstacle came close): any step that gets
        # farther from it will do.
        if not world.cspace[r, k] or (here and distance[r, k] > distance[cell]):
            return d
    return None


class Apf(Controller):
    """The paper's APF, online, on the robot's current field (Table 2)."""

    name = "apf"

    def reset(self, world: World, robot: np.ndarray) -> None:
        goal = goal_cell(world)
        self.fields = hapf_cpp.DynamicFields(world.cspace_map, goal, FIELD_PARAMS)

    def act(self, world: World, robot: np.ndarray, changed: bool) -> np.ndarray | None:
        if changed:
            self.fields.update()
        return _unit(_gradient(np.asarray(self.fields.total), world.to_cell(robot)))


class PathFollower(Controller):
    """Pure pursuit along a planned path of cells, with the planning left to subclasses."""

    replan_every = 0  # steps; 0: only when blocked

    def reset(self, world: World, robot: np.ndarray) -> None:
        self.goal = goal_cell(world)
        self.steps = 0
        self.index = 0
        self._replan(world, robot)

    def _start(self, world: World, robot: np.ndarray) -> tuple[int, int]:
        return nearest(world.to_cell(robot), world.cspace.shape)

    def _plan(self, world: World, start: tuple[int, int]) -> object:
        raise NotImplementedError

    def _replan(self, world: World, robot: np.ndarray) -> None:
        start = self._start(world, robot)
        if world.cspace[start]:
            # Inside the inflated obstacles (one came close): plan from the nearest free cell.
            free = np.argwhere(~world.cspace)
            if len(free) == 0:
                self.path = None
                return
            start = tuple(int(v) for v in free[np.argmin(np.abs(free - start).sum(axis=1))])
        r = self._timed(lambda: self._plan(world, start))
        self.path = np.asarray(r.path) if r.status == hapf_cpp.PlanStatus.REACHED else None
        self.index = 0

    def blocked(self, world: World) -> bool:
        """True when a cell of the path still ahead is in the configuration space's obstacles."""
        if self.path is None:
            return True
        ahead = self.path[self.index:]
        return bool(world.cspace[ahead[:, 0], ahead[:, 1]].any())

    def carrot(self, world: World, robot: np.ndarray) -> np.ndarray | None:
        """The path point LOOKAHEAD cells beyond the nearest one ahead (row, col)."""
        if self.path is None:
            return None
        rc = world.to_cell(robot)
        window = self.path[self.index:self.index + 50]
        nearest = self.index + int(np.argmin(np.linalg.norm(window - rc, axis=1)))
        self.index = nearest
        ahead = self.path[nearest:]
        far = np.linalg.norm(ahead - rc, axis=1) >= LOOKAHEAD
        return (ahead[int(np.argmax(far))] if far.any() else ahead[-1]).astype(float)

    def needs_replan(self, world: World, changed: bool) -> bool:
        """Plan again now: the path is blocked after a change, is due, or there is none."""
        due = self.replan_every and self.steps % self.replan_every == 0
        return (changed and self.blocked(world)) or bool(due) or self.path is None

    def act(self, world: World, robot: np.ndarray, changed: bool) -> np.ndarray | None:
        self.steps += 1
        if self.needs_replan(world, changed):
            self._replan(world, robot)
        target = self.carrot(world, robot)
        direction = None if target is None else _unit(target - world.to_cell(robot))
        return safe_direction(world, robot, direction, self.step_cells(world))

    def step_cells(self, world: World) -> float:
        """The length of one step, in cells."""
        return world.scenario.max_speed * world.scenario.dt / world.resolution


class HybridReplan(PathFollower):
    """plan_hybrid from scratch when the path is blocked, or every 50 steps."""

    name = "hybrid-replan"
    replan_every = 50

    def _plan(self, world: World, start: tuple[int, int]) -> object:
        return hapf_cpp.plan_hybrid(world.cspace, start, self.goal, FIELD_PARAMS)


class HybridDstar(PathFollower):
    """The Replanner (D* Lite), repaired whenever the robot's map changed."""

    name = "hybrid-dstar"

    def reset(self, world: World, robot: np.ndarray) -> None:
        self.goal = goal_cell(world)
        # D* Lite, as the method's name says: its repairs survive any move of the start,
        # where LPA* (the Replanner's default) starts afresh off its search tree.
        self.replanner = hapf_cpp.Replanner(world.cspace_map, self.goal, field_params=FIELD_PARAMS,
                                            search="dstar_lite")
        super().reset(world, robot)

    def _plan(self, world: World, start: tuple[int, int]) -> object:
        return self.replanner.plan(start)

    def needs_replan(self, world: World, changed: bool) -> bool:
        """After every change: a repair is cheap when little changed."""
        return changed or self.path is None


class HybridApf(HybridReplan):
    """The global hybrid path and a local APF: a carrot's pull, the current repulsion."""

    name = "hybrid+apf"
    replan_every = 0
    #: Steps without getting nearer the goal along the path before a global replan.
    stall_steps = 25

    def reset(self, world: World, robot: np.ndarray) -> None:
        super().reset(world, robot)
        self.fields = hapf_cpp.DynamicFields(world.cspace_map, self.goal, FIELD_PARAMS)
        self.best = math.inf
        self.since = 0

    def act(self, world: World, robot: np.ndarray, changed: bool) -> np.ndarray | None:
        if changed:
            self.fields.update()
        if (changed and self.blocked(world)) or self.path is None:
            self._replan(world, robot)
        target = self.carrot(world, robot)
        if target is None:
            return None
        # Progress: the remaining path; a stall triggers a global replan.
        remaining = len(self.path) - self.index
        if remaining < self.best:
            self.best, self.since = remaining, 0
        else:
            self.since += 1
            if self.since >= self.stall_steps:
                self._replan(world, robot)
                self.best, self.since = math.inf, 0
        rc = world.to_cell(robot)
        pull = _unit(target - rc)
        push = _gradient(np.asarray(self.fields.repulsive), rc)
        # The repulsion is felt within d0 (where U_rep > 0); its pull is capped so that it
        # turns the robot aside rather than back, except next to an obstacle.
        norm = float(np.linalg.norm(push))
        if norm > 2.0:
            push = push / norm * 2.0
        return safe_direction(world, robot, _unit((pull if pull is not None else 0.0) + push),
                              self.step_cells(world))


class ApfEscape(PathFollower):
    """APF with an escape (issue 12's ``ApfParams(escape=...)``), run ahead from the robot
    on its current field as a plan, followed, and run again when the map changed."""

    escape = "none"

    def _plan(self, world: World, start: tuple[int, int]) -> object:
        fields = hapf_cpp.compute_fields(world.cspace, self.goal, FIELD_PARAMS)
        params = hapf_cpp.ApfParams(escape=self.escape, max_iterations=20000)
        r = hapf_cpp.plan_apf(fields, start, self.goal, params)
        # The descent's positions as cells (a plan to follow), whatever its status: a run
        # that did not reach the goal is followed as far as it got, then run again.
        cells = np.unique(np.rint(np.asarray(r.path)).astype(int), axis=0, return_index=True)
        ordered = np.asarray(r.path)[np.sort(cells[1])]
        return _Plan(np.rint(ordered).astype(int))

    def needs_replan(self, world: World, changed: bool) -> bool:
        """After every change, and at the end of the run ahead."""
        return changed or self.path is None or self.index >= len(self.path) - 1


class _Plan:
    """A followed APF run, in the shape of a search result."""

    status = hapf_cpp.PlanStatus.REACHED

    def __init__(self, path: np.ndarray) -> None:
        self.path = path


def _escape_controller(escape: str) -> type[Controller]:
    doc = f"APF with the {escape} escape, run ahead on the current field and followed."
    return type(f"Apf_{escape}", (ApfEscape,), {"name": f"apf+{escape}", "escape": escape,
                                                "__doc__": doc})


#: The simulator's registry: every method by name, in registration order.
METHODS: dict[str, type[Controller]] = {}


def register(controller: type[Controller]) -> type[Controller]:
    """Add a controller class under its ``name`` (once): a new method is one call of this."""
    if not controller.name or controller.name in METHODS:
        raise ValueError(f"a method needs a new name, got {controller.name!r}")
    METHODS[controller.name] = controller
    return controller


def summary(method: str) -> str:
    """The first line of the method's docstring: what ``hapf simulate --help`` lists."""
    doc = METHODS[method].__doc__ or ""
    return " ".join(doc.split("\n\n")[0].split()).rstrip(".")


for _c in (Apf, *(_escape_controller(e) for e in ("random_walk", "virtual_obstacle",
                                                  "wall_following", "subgoals")),
           HybridReplan, HybridDstar, HybridApf):
    register(_c)


def make_controller(method: str) -> Controller:
    """A fresh controller for ``method``; ValueError lists the methods otherwise."""
    if method not in METHODS:
        raise ValueError(f"method must be one of {', '.join(METHODS)}, got {method!r}")
    return METHODS[method]()
