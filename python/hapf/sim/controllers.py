"""The methods a simulated robot can use: each acts on its sensed map, one step at a time.

- ``apf``: the paper's Algorithm 1 online: a step down -grad U of the current field.
- ``apf+<escape>``: APF with one of its escapes (``ApfParams.escape``), run ahead from the
  robot on its current field and followed; run again whenever the map changes.
- ``hybrid-replan``: plan_hybrid on the configuration space, followed by pure pursuit,
  replanned from scratch when the path is blocked or every ``replan_every`` steps.
- ``hybrid-dstar``: the same, with the Replanner (D* Lite) repairing its search whenever
  the map changed.
- ``hybrid+apf``: the global hybrid path and a local APF controller, attracted to a
  carrot on the path and repelled by the current distance field within d0; it replans
  when the path is blocked or progress stalls (the layered form of the paper's title).
- ``<global>+<local>``: a global planner (``hybrid``, ``navfn``, ``astar``, ``dstar``;
  :mod:`hapf.sim.global_planners`) and a local planner (``apf``, ``dwa``, ``mppi``,
  ``rpp``, ``pure_pursuit``; :mod:`hapf.sim.local_planners`), as Nav2's planner server
  and controller server: ``hybrid+apf`` is the paper's layered form, ``navfn+mppi``
  Nav2's default stack. The global path is planned again when it is blocked after a
  change of the map, or when progress along it stalls.

A controller takes an :class:`Observation` (its pose and velocity, its scan, its map,
the goal) and returns a :class:`~hapf.sim.robot.Command`; it never reads the world's
truth. Each method finds the direction it wants to go in; on the holonomic robot that
is the command, and on a diff drive :meth:`Controller.drive` turns it into (v, w) with a
heading controller (``apf``, ``apf+<escape>``, ``hybrid+apf``) or pure pursuit along the
path (``hybrid-replan``, ``hybrid-dstar``), within the limits, and a guard brakes when
the arc ahead would enter the configuration space of the robot's map. The C++ local
planners (``dwa``, ``mppi``, ``rpp``) give (v, w) themselves, on either robot, and the
guard follows them as a collision monitor. Every controller counts its replans and
their latencies.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

import hapf_cpp
from hapf.planners import ESCAPE_MAX_ITERATIONS, ESCAPES
from hapf.sim.global_planners import GLOBAL_PLANNERS, DstarPlanning
from hapf.sim.local_planners import LOCAL_PLANNERS, LocalPlanner
from hapf.sim.robot import STOP, Command
from hapf.sim.robot_map import CSPACE_MARGIN, FIELD_PARAMS, RobotMap
from hapf.sim.scenario import RobotSpec

#: Cells ahead on the path that the robot steers to (pure pursuit's lookahead).
LOOKAHEAD = 6.0
#: A diff drive's lookahead in metres: LOOKAHEAD_BASE + LOOKAHEAD_TIME * max_speed (at
#: least LOOKAHEAD cells); the local APF's carrot takes the current speed instead of the
#: top one (PathFollower.speed_scaled_lookahead), as Regulated Pure Pursuit scales its
#: lookahead with the velocity. Why metres: the robots' maps are 0.05 m grids, on which
#: six cells would be a lookahead shorter than a TurtleBot. Why the current speed for the
#: APF: a pull toward a carrot set for the top speed (1.9 m ahead of a Jackal at 2 m/s)
#: cuts the corners of a winding passage, and a robot the guard has stopped there would
#: aim at it forever. (Pure pursuit keeps the top speed's: a short carrot makes its arcs
#: sharp, and it has no push to keep it off the walls.)
LOOKAHEAD_BASE = 0.3
LOOKAHEAD_TIME = 0.8
#: The APF's push against the carrot's unit pull, at most (hybrid+apf): 2 on the
#: holonomic disc (it may turn back near an obstacle); below 1 on a diff drive, so that
#: the sum always leads toward the carrot and the heading does not flip between the two
#: jambs of a door.
PUSH_CAP = 2.0
PUSH_CAP_DIFF_DRIVE = 0.8
#: A diff drive's repulsion reaches this many robot radii (and at least 0.3 m) beyond the
#: robot's edge.
INFLUENCE_RADII = 2.0
#: A diff drive's heading controller: the turn rate is this gain times the heading
#: error (rad/s per rad), within the limits; the speed falls with the error's cosine and
#: is 0 beyond HEADING_STOP radians (the robot turns on the spot first).
HEADING_GAIN = 2.5
HEADING_STOP = 1.2
#: Marks younger than this (seconds) may be people walking; older ones stand.
MARK_AGE_SECONDS = 1.0
#: Seconds the guard may hold a local planner's robot still for fresh marks before it
#: takes them to stand.
STANDOFF_SECONDS = 2.0
#: Seconds hybrid+apf on a diff drive follows its path by pure pursuit, without the push,
#: once the guard has held it still for STANDOFF_SECONDS while it would go.
PURSUE_SECONDS = 3.0
#: Cells ahead on the path of that pursuit's carrot. Why so near: in a passage a cell or
#: two wide, a farther carrot cuts the path's corner into the configuration space, and
#: the guard holds the robot again.
PURSUE_LOOKAHEAD = 2.0


def summed_push(belief: RobotMap, position: np.ndarray, radius: float) -> np.ndarray:
    """The repulsion on a diff drive, (row, col): Khatib's term summed over every
    occupied cell of the robot's map within d0 = max(0.3 m, INFLUENCE_RADII radii) of its
    edge (:func:`hapf_cpp.summed_repulsion`, which says why a sum and not the nearest
    obstacle's gradient), at most PUSH_CAP_DIFF_DRIVE."""
    d0 = max(0.3, INFLUENCE_RADII * radius)
    return np.array(hapf_cpp.summed_repulsion(belief.grid, belief.map.occupancy, position,
                                              radius, d0, PUSH_CAP_DIFF_DRIVE))


@dataclass
class Observation:
    """What a controller sees at one step: nothing of the world's truth.

    ``pose`` (x, y, yaw) and ``velocity`` (v, w) are the robot's odometry, ``scan`` its
    lidar's ranges (None with the range oracle), ``map`` its belief
    (:class:`~hapf.sim.robot_map.RobotMap`), ``changed`` whether that map changed since
    the last step, ``goal`` the goal (x, y), ``robot`` its own spec (footprint and
    limits), and ``global_plan`` a global planner's path of (row, col) cells when a
    planner runs apart from the controller (None otherwise)."""

    step: int
    t: float
    dt: float
    pose: tuple[float, float, float]
    velocity: tuple[float, float]
    scan: np.ndarray | None
    map: RobotMap
    changed: bool
    goal: tuple[float, float]
    robot: RobotSpec
    global_plan: np.ndarray | None = None
    #: The episode's seed (a local planner's noise is drawn from it).
    seed: int = 0

    @property
    def position(self) -> np.ndarray:
        """(x, y), metres."""
        return np.array(self.pose[:2], dtype=float)


class Controller:
    """A method: reset once, then act every step."""

    name = ""
    #: m/s: on a diff drive with a lidar, the guard takes what the scans marked lately (and
    #: not beside a standing thing) to close in at this speed, about half a walking pace.
    #: Why: a path or a push keeps a cell or so from a person; a person walks into that.
    mark_speed = 0.6
    #: Metres from an obstacle to which the robot's map must keep its distances exact
    #: (a local planner reads its inflation costs that far).
    map_reach = 0.0
    #: How the guard evades the people the scans track (:func:`hapf_cpp.evade_movers`).
    evasion = hapf_cpp.EvasionParams()

    def __init__(self) -> None:
        self.replans = 0
        self.latencies: list[float] = []
        self.held = 0  # steps the guard has held the robot still while it would go
        self.evading: float | None = None  # the heading the guard evades to, or None
        self.path: np.ndarray | None = None  # (row, col) cells of the current plan
        #: The motion the controller intends over the next second, (x, y) points (drawn).
        self.intent: np.ndarray | None = None
        #: A local planner's chosen trajectory, (x, y) points: DWA's best rollout, MPPI's
        #: optimal sequence, RPP's arc (drawn).
        self.trajectory: np.ndarray | None = None

    def reset(self, obs: Observation) -> None:
        """Before the first step."""

    def act(self, obs: Observation) -> Command:
        """The command for this step."""
        return self.drive(obs, self.direction(obs))

    def direction(self, obs: Observation) -> np.ndarray | None:
        """The unit direction (row, col) the method wants to go in, or None to stand."""
        raise NotImplementedError

    def drive(self, obs: Observation, direction: np.ndarray | None,
              carrot: np.ndarray | None = None) -> Command:
        """The command that goes along ``direction`` (row, col): itself on the holonomic
        robot; on a diff drive, pure pursuit to ``carrot`` (a (row, col) point) when
        given, else the heading controller, then the guard."""
        if obs.robot.model != "diff_drive":
            if direction is None:
                return STOP
            return Command(v=obs.robot.max_speed, direction=(float(direction[1]),
                                                             float(-direction[0])))
        if direction is None and carrot is None:
            return self._patient_guard(obs, 0.0, 0.0)
        x, y, yaw = obs.pose
        spec = obs.robot
        goal_gap = float(np.hypot(obs.goal[0] - x, obs.goal[1] - y))
        # Slow to stop at the goal: the speed from which max_decel stops within the gap.
        v_cap = min(spec.max_speed, math.sqrt(2.0 * spec.max_decel * max(goal_gap, 0.0)))
        if carrot is not None:
            cx, cy = obs.map.grid.cells_to_world(np.asarray(carrot, float).reshape(1, 2))[0]
            heading = math.atan2(cy - y, cx - x)
        else:
            heading = math.atan2(-direction[0], direction[1])
        error = hapf_cpp.wrap_angle(heading - yaw)
        if abs(error) >= HEADING_STOP:
            v = 0.0
        else:
            v = v_cap * max(0.0, math.cos(error)) ** 2
        if carrot is not None and v > 0.0:
            # Pure pursuit (Coulter 1992): the arc through the carrot has curvature
            # 2 sin(error) / distance.
            gap = float(np.hypot(cx - x, cy - y))
            w = v * 2.0 * math.sin(error) / max(gap, 1e-9)
            w = float(np.clip(w, -spec.max_angular_speed, spec.max_angular_speed))
        else:
            w = float(np.clip(HEADING_GAIN * error, -spec.max_angular_speed,
                              spec.max_angular_speed))
        return self._patient_guard(obs, v, w)

    def _patient_guard(self, obs: Observation, v: float, w: float,
                       radius: float | None = None) -> Command:
        """The guard (:meth:`_guard`) with patience. Why: the guard keeps from fresh marks
        as from people closing in; when it has held the robot still for STANDOFF_SECONDS
        while the controller would go, those marks did not come (they stand: a lidar's
        noise keeps marking new cells at a cylinder's edge), and it keeps from them as
        from obstacles instead."""
        patient = self.held * obs.dt < STANDOFF_SECONDS
        command = self._guard(obs, v, w, None if patient else 0.0, radius=radius)
        wants, moves = abs(v) > 1e-3 or abs(w) > 1e-3, abs(command.v) > 1e-3
        self.held = self.held + 1 if wants and not moves else 0
        return command

    def _guard(self, obs: Observation, v: float, w: float,
               mark_speed: float | None = None, radius: float | None = None) -> Command:
        """Brake when the arc ahead enters the configuration space
        (:func:`hapf_cpp.guard_command`): the command, or a slower one along the same turn,
        or a stop, whichever first keeps the robot's centre out of it over its stopping
        distance plus two steps. Why: an obstacle the scan has just revealed, or one that
        moved in since the plan, may lie on the way. ``radius`` (metres) is the disc kept
        clear of the map's obstacles, the robot's planning radius unless given; from what
        may walk it keeps the planning radius."""
        belief = obs.map
        planning = obs.map.radius_cells * belief.resolution
        threshold = (planning if radius is None else radius) / belief.resolution + CSPACE_MARGIN
        cv, cw, points = hapf_cpp.guard_command(
            belief.grid, belief.map.distance, threshold, (*obs.pose, *obs.velocity),
            (v, w), obs.dt, self._limits(obs.robot), layer=belief.costmap,
            mark_age=max(1, round(MARK_AGE_SECONDS / obs.dt)), movers=belief.movers,
            radius=planning + belief.resolution,
            mark_speed=self.mark_speed if mark_speed is None else mark_speed)
        if len(belief.tracks):
            # A person walking on may meet the robot that brakes: evade
            # (:func:`hapf_cpp.evade_movers`).
            cv, cw, points, _, self.evading = hapf_cpp.evade_movers(
                belief.grid, belief.map.distance, threshold, (*obs.pose, *obs.velocity),
                (cv, cw), obs.dt, self._limits(obs.robot), radius=planning, movers=belief.tracks,
                params=self.evasion, preferred=self.evading)
        else:
            self.evading = None
        self.intent = np.vstack([obs.pose[:2], points])
        return Command(v=cv, w=cw)

    def _limits(self, spec: RobotSpec) -> hapf_cpp.DiffDriveLimits:
        """The robot's limits, made once."""
        if getattr(self, "_limits_of", None) is not spec:
            self._limits_of, self._limits_value = spec, spec.limits()
        return self._limits_value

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


def goal_cell(obs: Observation) -> tuple[int, int]:
    """The cell of the goal."""
    return nearest(obs.map.to_cell(np.asarray(obs.goal, dtype=float)), obs.map.cspace.shape)


def _unit(v: np.ndarray) -> np.ndarray | None:
    n = float(np.linalg.norm(v))
    return v / n if n > 1e-12 else None


def step_cells(obs: Observation) -> float:
    """The length of one step at full speed, in cells."""
    return obs.robot.max_speed * obs.dt / obs.map.resolution


def safe_direction(obs: Observation, direction: np.ndarray | None) -> np.ndarray | None:
    """``direction``, or the nearest turn of it (up to about) whose step stays out of the
    configuration space's obstacles, or None to stand still when every one would enter
    them. Why: an obstacle that moved in since the plan may now lie on the way. (A diff
    drive is guarded by :meth:`Controller.drive` instead.)"""
    if direction is None or obs.robot.model == "diff_drive":
        return direction
    belief = obs.map
    rc = belief.to_cell(obs.position)
    rows, cols = belief.cspace.shape
    cell = nearest(rc, (rows, cols))
    here = belief.cspace[cell]
    distance = np.asarray(belief.map.distance)
    length = step_cells(obs)
    for turn in (0.0, 0.5, -0.5, 1.0, -1.0, 1.5, -1.5, 2.0, -2.0, math.pi):
        c, s = math.cos(turn), math.sin(turn)
        d = np.array([c * direction[0] - s * direction[1], s * direction[0] + c * direction[1]])
        r, k = np.rint(rc + d * length).astype(int)
        if not (0 <= r < rows and 0 <= k < cols):
            continue
        # Inside the inflation already (an obstacle came close): any step that gets
        # farther from it will do.
        if not belief.cspace[r, k] or (here and distance[r, k] > distance[cell]):
            return d
    return None


class Apf(Controller):
    """The paper's APF, online, on the robot's current field (Table 2)."""

    name = "apf"

    def reset(self, obs: Observation) -> None:
        self.fields = hapf_cpp.DynamicFields(obs.map.cspace_map, goal_cell(obs), FIELD_PARAMS)

    def direction(self, obs: Observation) -> np.ndarray | None:
        if obs.changed:
            self.fields.update()
        return _unit(_gradient(np.asarray(self.fields.total), obs.map.to_cell(obs.position)))


class PathFollower(Controller):
    """Pure pursuit along a planned path of cells, with the planning left to subclasses."""

    replan_every = 0  # steps; 0: only when blocked

    def reset(self, obs: Observation) -> None:
        self.goal = goal_cell(obs)
        self.steps = 0
        self.index = 0
        self._replan(obs)

    def _plan(self, belief: RobotMap, start: tuple[int, int]) -> object:
        raise NotImplementedError

    def _replan(self, obs: Observation) -> None:
        """Plan from the robot's cell; when no plan is found, clear the marks the scans can
        no longer reach (:meth:`RobotMap.clear_stale_marks`, Nav2's recovery) and plan once
        more."""
        self.path = self._plan_path(obs)
        if self.path is None and obs.map.clear_stale_marks(obs.position):
            self.path = self._plan_path(obs)
        self.index = 0

    def _plan_path(self, obs: Observation) -> np.ndarray | None:
        """The planned path of cells from the robot's, or None when there is none."""
        belief = obs.map
        start = nearest(belief.to_cell(obs.position), belief.cspace.shape)
        if belief.cspace[start]:
            # Inside the inflated obstacles (one came close): plan from the nearest free cell.
            free = np.argwhere(~belief.cspace)
            if len(free) == 0:
                return None
            start = tuple(int(v) for v in free[np.argmin(np.abs(free - start).sum(axis=1))])
        r = self._timed(lambda: self._plan(belief, start))
        return np.asarray(r.path) if r.status == hapf_cpp.PlanStatus.REACHED else None

    def blocked(self, belief: RobotMap) -> bool:
        """True when a cell of the path still ahead is in the configuration space's obstacles."""
        if self.path is None:
            return True
        ahead = self.path[self.index:]
        return bool(belief.cspace[ahead[:, 0], ahead[:, 1]].any())

    #: On a diff drive, the lookahead grows with the current speed, not the top one.
    speed_scaled_lookahead = False

    def lookahead(self, obs: Observation) -> float:
        """The carrot's distance ahead, cells: LOOKAHEAD, or on a diff drive the metric
        lookahead when longer."""
        if obs.robot.model != "diff_drive":
            return LOOKAHEAD
        speed = abs(obs.velocity[0]) if self.speed_scaled_lookahead else obs.robot.max_speed
        metres = LOOKAHEAD_BASE + LOOKAHEAD_TIME * speed
        return max(LOOKAHEAD, metres / obs.map.resolution)

    def carrot(self, obs: Observation, lookahead: float | None = None) -> np.ndarray | None:
        """The path point ``lookahead`` cells (by default :meth:`lookahead`) beyond the
        nearest one ahead (row, col)."""
        if self.path is None:
            return None
        rc = obs.map.to_cell(obs.position)
        window = self.path[self.index:self.index + 50]
        nearest = self.index + int(np.argmin(np.linalg.norm(window - rc, axis=1)))
        self.index = nearest
        ahead = self.path[nearest:]
        reach = self.lookahead(obs) if lookahead is None else lookahead
        far = np.linalg.norm(ahead - rc, axis=1) >= reach
        return (ahead[int(np.argmax(far))] if far.any() else ahead[-1]).astype(float)

    #: Steps without getting nearer the goal along the path before a global replan.
    stall_steps = 25

    def watch_progress(self, obs: Observation) -> bool:
        """Progress is the path left; after stall_steps steps without any, plan again.
        True when it did (``best`` and ``since``, set by the subclasses that watch, count)."""
        remaining = len(self.path) - self.index
        if remaining < self.best:
            self.best, self.since = remaining, 0
            return False
        self.since += 1
        if self.since < self.stall_steps:
            return False
        self._replan(obs)
        self.best, self.since = math.inf, 0
        return True

    def needs_replan(self, obs: Observation) -> bool:
        """Plan again now: the path is blocked after a change, is due, or there is none."""
        due = self.replan_every and self.steps % self.replan_every == 0
        return (obs.changed and self.blocked(obs.map)) or bool(due) or self.path is None

    def act(self, obs: Observation) -> Command:
        self.steps += 1
        if self.needs_replan(obs):
            self._replan(obs)
        target = self.carrot(obs)
        if obs.robot.model == "diff_drive":
            return self.drive(obs, None, carrot=target)
        direction = None if target is None else _unit(target - obs.map.to_cell(obs.position))
        return self.drive(obs, safe_direction(obs, direction))


class HybridReplan(PathFollower):
    """plan_hybrid from scratch when the path is blocked, or every 50 steps."""

    name = "hybrid-replan"
    replan_every = 50

    def _plan(self, belief: RobotMap, start: tuple[int, int]) -> object:
        return hapf_cpp.plan_hybrid(belief.cspace, start, self.goal, FIELD_PARAMS)


class HybridDstar(DstarPlanning, PathFollower):
    """The Replanner (D* Lite), repaired whenever the robot's map changed."""

    name = "hybrid-dstar"


class HybridApf(HybridReplan):
    """The global hybrid path and a local APF: a carrot's pull, the current repulsion."""

    name = "hybrid+apf"
    replan_every = 0
    speed_scaled_lookahead = True

    def reset(self, obs: Observation) -> None:
        super().reset(obs)
        # The paper's repulsive field pushes the holonomic disc; a diff drive's push is
        # summed over the map's cells (summed_push) and needs no field.
        self.fields = None if obs.robot.model == "diff_drive" else hapf_cpp.DynamicFields(
            obs.map.cspace_map, self.goal, FIELD_PARAMS)
        self.best = math.inf
        self.since = 0
        self.pursue_until = -math.inf

    def act(self, obs: Observation) -> Command:
        belief = obs.map
        if obs.changed and self.fields is not None:
            self.fields.update()
        if (obs.changed and self.blocked(belief)) or self.path is None:
            self._replan(obs)
        target = self.carrot(obs)
        if target is None:
            return self.drive(obs, None)
        self.watch_progress(obs)
        rc = belief.to_cell(obs.position)
        pull = _unit(target - rc)
        if obs.robot.model == "diff_drive":
            # APF's local minimum against the guard (Koren and Borenstein, "Potential
            # Field Methods and Their Inherent Limitations for Mobile Robot Navigation"):
            # at a door little wider than the robot, the push off the more crowded jamb
            # turns the heading off the path, and the guard holds the robot still at the
            # door, the pull and the push unchanged, for as long as it stands there. The
            # path's cells keep clear of the configuration space, so follow them by pure
            # pursuit to a carrot PURSUE_LOOKAHEAD cells ahead for PURSUE_SECONDS
            # (turning on the spot first), then push again.
            if self.held * obs.dt >= STANDOFF_SECONDS:
                self.pursue_until = obs.t + PURSUE_SECONDS
            if obs.t < self.pursue_until:
                return self.drive(obs, None, carrot=self.carrot(obs, PURSUE_LOOKAHEAD))
            push = summed_push(belief, obs.position, obs.map.radius_cells * belief.resolution)
        else:
            push = _gradient(np.asarray(self.fields.repulsive), rc)
            # The repulsion is felt within d0 (where U_rep > 0); its pull is capped so that
            # it turns the robot aside rather than back, except next to an obstacle.
            norm = float(np.linalg.norm(push))
            if norm > PUSH_CAP:
                push = push / norm * PUSH_CAP
        direction = _unit((pull if pull is not None else 0.0) + push)
        return self.drive(obs, safe_direction(obs, direction))


class ApfEscape(PathFollower):
    """APF with an escape (``ApfParams(escape=...)``), run ahead from the robot on its
    current field as a plan, followed, and run again when the map changed."""

    escape = "none"

    def _plan(self, belief: RobotMap, start: tuple[int, int]) -> object:
        fields = hapf_cpp.compute_fields(belief.cspace, self.goal, FIELD_PARAMS)
        params = hapf_cpp.ApfParams(escape=self.escape, max_iterations=ESCAPE_MAX_ITERATIONS)
        r = hapf_cpp.plan_apf(fields, start, self.goal, params)
        # The descent's positions as cells (a plan to follow), whatever its status: a run
        # that did not reach the goal is followed as far as it got, then run again.
        cells = np.unique(np.rint(np.asarray(r.path)).astype(int), axis=0, return_index=True)
        ordered = np.asarray(r.path)[np.sort(cells[1])]
        return _Plan(np.rint(ordered).astype(int))

    def needs_replan(self, obs: Observation) -> bool:
        """After every change, and at the end of the run ahead."""
        return obs.changed or self.path is None or self.index >= len(self.path) - 1


class _Plan:
    """A followed APF run, in the shape of a search result."""

    status = hapf_cpp.PlanStatus.REACHED

    def __init__(self, path: np.ndarray) -> None:
        self.path = path


def _escape_controller(escape: str) -> type[Controller]:
    doc = f"APF with the {escape} escape, run ahead on the current field and followed."
    return type(f"Apf_{escape}", (ApfEscape,), {"name": f"apf+{escape}", "escape": escape,
                                                "__doc__": doc})


class LocalPlannerFollower(PathFollower):
    """A global path followed by one of the C++ local planners (``local_name``)."""

    local_name = ""
    map_reach = float(hapf_cpp.LocalCostmapParams().inflation_radius)

    def reset(self, obs: Observation) -> None:
        self.local: LocalPlanner = LOCAL_PLANNERS[self.local_name](seed=obs.seed)
        self.local.reset()
        self.held = 0
        self.best = math.inf
        self.since = 0
        super().reset(obs)

    def act(self, obs: Observation) -> Command:
        self.steps += 1
        if self.needs_replan(obs):
            self._replan(obs)
        if self.path is None:
            self.trajectory = None
            return self.drive(obs, None)
        carrot = self.carrot(obs)  # also moves self.index to the path point nearest the robot
        if self.watch_progress(obs):
            if self.path is None:
                self.trajectory = None
                return self.drive(obs, None)
            carrot = self.carrot(obs)
        belief, spec = obs.map, obs.robot
        path = belief.grid.cells_to_world(self.path[self.index:].astype(float))
        diff_drive = spec.model == "diff_drive"
        state = (*obs.pose, *obs.velocity)
        if not diff_drive:
            # A holonomic robot turns at once: it is planned as a unicycle already facing
            # the carrot, at its current speed.
            cx, cy = belief.grid.cells_to_world(np.asarray(carrot, float).reshape(1, 2))[0]
            x, y = obs.pose[:2]
            state = (x, y, math.atan2(cy - y, cx - x), obs.velocity[0], 0.0)
        plan = self.local.compute(belief, spec, self._limits(spec), state, path, obs.goal,
                                  obs.dt)
        self.trajectory = np.asarray(plan.trajectory)[:, :2]
        v, w = plan.command
        if diff_drive:
            # The guard (a collision monitor, patient: _patient_guard) after the local
            # planner. It keeps the inscribed disc clear of the map: the local planner has
            # checked the whole footprint along its trajectory, and the circumscribed disc
            # would stop it in a passage its footprint fits.
            return self._patient_guard(obs, v, w, radius=self._inscribed(spec))
        if abs(v) < 1e-12:
            return STOP
        heading = state[2] + w * obs.dt
        sign = 1.0 if v > 0 else -1.0
        return Command(v=abs(v), direction=(sign * math.cos(heading), sign * math.sin(heading)))


    def _inscribed(self, spec: RobotSpec) -> float:
        """The footprint's inscribed radius, made once."""
        if getattr(self, "_inscribed_of", None) is not spec:
            self._inscribed_of, self._inscribed_value = spec, spec.shape().inscribed_radius
        return self._inscribed_value


def _composition(global_name: str, local_name: str) -> type[Controller]:
    """The method ``<global_name>+<local_name>``: the global planner's mixin over the
    local planner's controller."""
    planning = GLOBAL_PLANNERS[global_name]
    if local_name == "apf":
        base, local_doc = HybridApf, "a local APF (a carrot's pull, the current repulsion)"
    elif local_name == "pure_pursuit":
        base, local_doc = PathFollower, "pure pursuit"
    else:
        base = LocalPlannerFollower
        local_doc = " ".join((LOCAL_PLANNERS[local_name].__doc__ or local_name).split())
        local_doc = local_doc.rstrip(".")
    global_doc = " ".join((planning.__doc__ or global_name).split()).rstrip(".")
    doc = f"{global_doc}, followed by {local_doc}."
    attrs: dict[str, object] = {"name": f"{global_name}+{local_name}", "__doc__": doc,
                                "replan_every": 0}
    if base is LocalPlannerFollower:
        attrs["local_name"] = local_name
    return type(f"{global_name.title()}_{local_name}", (planning, base), attrs)


#: The local planners a global one composes with, in the order --help lists them.
LOCAL_NAMES = ("apf", "dwa", "mppi", "rpp", "pure_pursuit")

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


for _c in (Apf, *(_escape_controller(e) for e in ESCAPES), HybridReplan, HybridDstar,
           HybridApf):
    register(_c)
# The compositions <global>+<local>; hybrid+apf is the class above.
for _g in GLOBAL_PLANNERS:
    for _l in LOCAL_NAMES:
        if f"{_g}+{_l}" not in METHODS:
            register(_composition(_g, _l))


def check_methods(methods: Sequence[str]) -> list[str]:
    """The method names as a list, after checking each (ValueError listing the methods
    for an unknown one, and for none at all)."""
    methods = list(methods)
    if not methods:
        raise ValueError("methods: none given")
    for method in methods:
        if method not in METHODS:
            raise ValueError(f"method must be one of {', '.join(METHODS)}, got {method!r}")
    return methods


def make_controller(method: str | Controller) -> Controller:
    """A fresh controller for the method ``method`` names, or ``method`` itself when it
    is a Controller instance; ValueError lists the methods otherwise."""
    if isinstance(method, Controller):
        return method
    if method not in METHODS:
        raise ValueError(f"method must be one of {', '.join(METHODS)}, got {method!r}")
    return METHODS[method]()
