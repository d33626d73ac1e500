"""A gymnasium environment over hapf's simulator: ``hapf/Navigation-v0``.

    import gymnasium
    import hapf.sim.gym  # registers the environment
    env = gymnasium.make("hapf/Navigation-v0", scenario="jackal_corridor_oncoming")

The scenario (a shipped scenario's name, a scenario file, or a :class:`Scenario`) must
be a diff drive with a lidar. The agent is the robot's controller: it sees what the
robot senses and never the world's truth.

- **Observation** (a Dict): ``scan``, the lidar's ranges (float32 metres, REP 117's
  infinities mapped into the box: +inf to range_max, -inf to 0), taken at the start of
  the step before the robot moved on its action; ``goal``, the goal in the robot's frame
  (x forward, y left, metres); ``velocity``, the robot's (v, w).
- **Action**: a Box of (v, w), m/s and rad/s, within the robot's limits; each step clips
  it to the dynamic window, as the robot does.
- **Reward** per step of dt: the metres gained toward the goal, minus 0.01, minus
  0.5 x (0.2 - clearance) / 0.2 when the footprint's clearance is below 0.2 m; +10 on
  reaching the goal and -10 on a collision.
- **Termination**: REACHED or COLLISION end the episode (``terminated``); TIMEOUT
  (the scenario's time_limit) and STUCK cut it (``truncated``). ``info`` has the
  status, the step's clearance and the distance to the goal.
- **Seeding**: ``reset(seed=...)`` seeds the environment's generator, which draws the
  scenario's seed (the random walks and the lidar's noise) at every reset.
- ``render_mode="rgb_array"``: an RGB frame of the map, the obstacles, the footprint and
  the scan.
"""

from __future__ import annotations

import dataclasses
import math
import os
from pathlib import Path
from typing import Any, ClassVar

import numpy as np

try:
    import gymnasium
    from gymnasium import spaces
except ImportError as e:  # pragma: no cover - the gym extra is not installed
    raise ImportError("hapf.sim.gym needs gymnasium: pip install 'hapf[gym]'") from e

from hapf.sim.episode import Simulation
from hapf.sim.robot import Command
from hapf.sim.scenario import Scenario, load_scenario

ENV_ID = "hapf/Navigation-v0"
#: Reward terms: see the module's docstring.
GOAL_REWARD = 10.0
COLLISION_REWARD = -10.0
STEP_COST = 0.01
NEAR = 0.2
NEAR_COST = 0.5


def _resolve(scenario: str | os.PathLike[str] | Scenario) -> Scenario:
    if isinstance(scenario, Scenario):
        return scenario
    path = Path(scenario)
    if not path.suffix:
        from hapf.sim.study import shipped_scenarios

        named = {p.stem: p for p in shipped_scenarios()}
        if str(scenario) not in named:
            raise ValueError(f"scenario must be a file or one of {', '.join(sorted(named))}, "
                             f"got {scenario!r}")
        path = named[str(scenario)]
    return load_scenario(path)


class NavigationEnv(gymnasium.Env):
    """A diff-drive robot with a lidar reaching its goal among a scenario's obstacles."""

    metadata: ClassVar[dict[str, Any]] = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(self, scenario: str | os.PathLike[str] | Scenario,
                 render_mode: str | None = None) -> None:
        self.scenario = _resolve(scenario)
        s = self.scenario
        if s.robot.model != "diff_drive" or s.sensor.type != "lidar":
            raise ValueError("scenario: the environment needs a diff_drive robot with a lidar, "
                             f"got model {s.robot.model!r} with sensor {s.sensor.type!r}")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        self.render_mode = render_mode
        r = s.robot
        low = np.array([r.min_speed, -r.max_angular_speed], dtype=np.float32)
        high = np.array([r.max_speed, r.max_angular_speed], dtype=np.float32)
        self.action_space = spaces.Box(low, high, dtype=np.float32)
        self.range_max = float(s.sensor.range_max)
        rows, cols = s.grid.shape
        reach = float(math.hypot(rows, cols) * s.grid.resolution)
        self.observation_space = spaces.Dict({
            "scan": spaces.Box(0.0, self.range_max, (s.sensor.beams,), dtype=np.float32),
            # No goal on the map is farther than the map's diagonal.
            "goal": spaces.Box(-reach, reach, (2,), dtype=np.float32),
            "velocity": spaces.Box(low, high, dtype=np.float32),
        })
        self.simulation: Simulation | None = None
        self._distance = 0.0

    def _observation(self) -> dict[str, np.ndarray]:
        sim = self.simulation
        scan = np.nan_to_num(np.asarray(sim.scan, dtype=float), posinf=self.range_max,
                             neginf=0.0)
        x, y, yaw = sim.robot.pose
        gx, gy = self.scenario.goal[0] - x, self.scenario.goal[1] - y
        c, s = math.cos(yaw), math.sin(yaw)
        v, w = sim.robot.velocity
        low, high = self.action_space.low, self.action_space.high
        return {"scan": np.clip(scan, 0.0, self.range_max).astype(np.float32),
                "goal": np.array([c * gx + s * gy, -s * gx + c * gy], dtype=np.float32),
                "velocity": np.clip(np.array([v, w], dtype=np.float32), low, high)}

    def _goal_distance(self) -> float:
        x, y, _ = self.simulation.robot.pose
        return math.hypot(self.scenario.goal[0] - x, self.scenario.goal[1] - y)

    def reset(self, *, seed: int | None = None,
              options: dict[str, Any] | None = None) -> tuple[dict[str, np.ndarray], dict]:
        """A new episode; the scenario's seed is drawn from the environment's generator."""
        super().reset(seed=seed)
        scenario = dataclasses.replace(self.scenario,
                                       seed=int(self.np_random.integers(0, 2 ** 31 - 1)))
        self.simulation = Simulation(scenario)
        self._distance = self._goal_distance()
        return self._observation(), {"status": "RUNNING", "goal_distance": self._distance}

    def step(self, action: np.ndarray) -> tuple[dict[str, np.ndarray], float, bool, bool, dict]:
        """One step of dt under the action (v, w)."""
        if self.simulation is None:
            raise RuntimeError("call reset() before step()")
        a = np.asarray(action, dtype=float).reshape(-1)
        if a.shape != (2,) or not np.isfinite(a).all():
            raise ValueError(f"action must be two finite numbers (v, w), got {action!r}")
        a = np.clip(a, self.action_space.low, self.action_space.high)
        clearance = self.simulation.step(Command(v=float(a[0]), w=float(a[1])))
        distance = self._goal_distance()
        reward = (self._distance - distance) - STEP_COST
        self._distance = distance
        if clearance < NEAR:
            reward -= NEAR_COST * (NEAR - max(clearance, 0.0)) / NEAR
        status = self.simulation.status if self.simulation.done else "RUNNING"
        if status == "REACHED":
            reward += GOAL_REWARD
        elif status == "COLLISION":
            reward += COLLISION_REWARD
        terminated = status in ("REACHED", "COLLISION")
        truncated = status in ("TIMEOUT", "STUCK")
        info = {"status": status, "clearance": clearance, "goal_distance": distance}
        return self._observation(), float(reward), terminated, truncated, info

    def render(self) -> np.ndarray | None:
        """An RGB frame (uint8, H x W x 3) in rgb_array mode; None otherwise."""
        if self.render_mode != "rgb_array" or self.simulation is None:
            return None
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.patches import Circle, Polygon, Rectangle

        from hapf.sim.animation import _footprint_xy

        sim = self.simulation
        grid = self.scenario.grid
        rows, cols = grid.shape
        ox, oy = grid.origin
        res = grid.resolution
        fig = plt.figure(figsize=(6, 6 * rows / cols + 0.4), dpi=80)
        FigureCanvasAgg(fig)
        ax = fig.add_subplot()
        ax.imshow(np.asarray(grid.occupancy), cmap="gray_r", origin="upper", vmin=0, vmax=1.5,
                  extent=(ox, ox + cols * res, oy, oy + rows * res))
        for o in sim.world.obstacles:
            if not sim.world.present[o.index]:
                continue
            p = o.position
            ax.add_patch(Circle(tuple(p), o.spec.radius, color="tab:orange")
                         if o.spec.shape == "disc" else
                         Rectangle((p[0] - o.spec.size[0] / 2, p[1] - o.spec.size[1] / 2),
                                   *o.spec.size, color="tab:orange"))
        x, y, yaw = sim.robot.pose
        ax.add_patch(Polygon(_footprint_xy(self.scenario, x, y, yaw), color="tab:blue"))
        hits = sim.sensor.points(sim.robot.pose, np.asarray(sim.scan))
        ax.plot(hits[:, 0], hits[:, 1], ".", color="tab:red", ms=2)
        ax.plot(*self.scenario.goal, "r*", ms=12)
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        fig.canvas.draw()
        frame = np.asarray(fig.canvas.buffer_rgba())[..., :3].copy()
        plt.close(fig)
        return frame


if ENV_ID not in gymnasium.registry:
    gymnasium.register(id=ENV_ID, entry_point=NavigationEnv)

__all__ = ["ENV_ID", "NavigationEnv"]
