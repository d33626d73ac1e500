"""An episode as an animation (GIF, or MP4 where ffmpeg is installed): the map, the
obstacles (solid once in the robot's map, outlined while unseen), the robot's footprint at
its heading and its track, a subset of the lidar's rays, the costmap's marks built from
the scans, the current global plan, the controller's intended motion and a local
planner's chosen trajectory (DWA's best rollout, MPPI's optimal sequence).

With ``record_plans`` the episode carries the plans, rays, marks, intents and
trajectories; without it
only the track and the obstacles are drawn.
"""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import numpy as np

from hapf.sim.episode import RAY_STRIDE, Episode
from hapf.sim.scenario import Scenario

#: At most this many frames; longer episodes are subsampled evenly.
MAX_FRAMES = 80
#: The long side of a frame, in pixels (at DPI dots per inch).
LONG_SIDE_PX = 900
DPI = 100


def ffmpeg_available() -> bool:
    """True when an ``ffmpeg`` executable is on the PATH (what an MP4 needs)."""
    return shutil.which("ffmpeg") is not None


def _at(items: list, k: int):
    """The record after step k (items[k - 1]), or None before the first step or past them."""
    return items[k - 1] if 0 < k <= len(items) else None


def _footprint_xy(scenario: Scenario, x: float, y: float, yaw: float) -> np.ndarray:
    """The footprint polygon in the world at (x, y, yaw), or a 24-gon for a disc."""
    if scenario.robot.footprint is not None:
        pts = np.asarray(scenario.robot.footprint, dtype=float)
    else:
        a = np.linspace(0, 2 * math.pi, 24, endpoint=False)
        pts = scenario.robot_radius * np.stack([np.cos(a), np.sin(a)], axis=1)
    c, s = math.cos(yaw), math.sin(yaw)
    return np.stack([x + c * pts[:, 0] - s * pts[:, 1], y + s * pts[:, 0] + c * pts[:, 1]], axis=1)


def animate(episode: Episode, scenario: Scenario, path: Path, *, fps: int = 10) -> Path:
    """Write the animation and return its path: a GIF (matplotlib's Pillow writer) for a
    ``.gif`` path, an MP4 (its ffmpeg writer) for ``.mp4``; ValueError for another suffix,
    RuntimeError for an MP4 without ffmpeg."""
    path = Path(path)
    if path.suffix not in (".gif", ".mp4"):
        raise ValueError(f"animate: the path must end in .gif or .mp4, got {path.name!r}")
    if path.suffix == ".mp4" and not ffmpeg_available():
        raise RuntimeError("animate: an MP4 needs ffmpeg on the PATH (apt install ffmpeg)")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.animation import FFMpegWriter, FuncAnimation, PillowWriter
    from matplotlib.collections import LineCollection
    from matplotlib.patches import Circle, Polygon, Rectangle

    grid = scenario.grid
    rows, cols = grid.shape
    res = grid.resolution
    ox, oy = grid.origin
    extent = (ox, ox + cols * res, oy, oy + rows * res)
    steps = episode.steps
    xy = np.array([[s["x"], s["y"]] for s in steps])
    yaw = np.array([float(s.get("yaw") or 0.0) for s in steps])
    by_step: dict[int, list[dict]] = {}
    for o in episode.obstacles:
        by_step.setdefault(o["step"], []).append(o)
    frames = np.unique(np.linspace(0, len(xy) - 1, min(MAX_FRAMES, len(xy))).astype(int))
    aspect = rows / cols
    long_in = LONG_SIDE_PX / DPI
    size = (long_in, long_in * aspect + 0.6) if aspect <= 1 else (long_in / aspect, long_in)
    fig, ax = plt.subplots(figsize=size)
    ax.imshow(np.asarray(grid.occupancy), cmap="gray_r", extent=extent, origin="upper",
              vmin=0, vmax=1.5)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_xlim(extent[0], extent[1])
    ax.set_ylim(extent[2], extent[3])
    ax.plot(*scenario.goal, "r*", ms=14, label="goal")
    rays = LineCollection([], colors="tab:red", linewidths=0.4, alpha=0.35)
    ax.add_collection(rays)
    marks, = ax.plot([], [], "s", color="tab:purple", ms=max(1.0, 72 * res * DPI / 100 / 2),
                     alpha=0.6, label="costmap marks")
    track, = ax.plot([], [], "b-", lw=1, label="robot")
    plan, = ax.plot([], [], "g--", lw=1.2, label="global plan")
    intent, = ax.plot([], [], "-", color="tab:cyan", lw=2.5, label="intended motion")
    chosen, = ax.plot([], [], "-", color="tab:olive", lw=1.8,
                      label="local planner's trajectory")
    robot = Polygon(_footprint_xy(scenario, *xy[0], yaw[0]), closed=True, color="b", alpha=0.8)
    ax.add_patch(robot)
    heading, = ax.plot([], [], "w-", lw=1.5)
    patches: list = []
    title = ax.set_title("")
    ax.legend(loc="upper right", fontsize=7)

    def draw(k: int) -> list:
        for p in patches:
            p.remove()
        patches.clear()
        for o in by_step.get(int(k), []):
            style = {"color": "tab:orange", "alpha": 0.8} if o["in_map"] else \
                {"fill": False, "ec": "tab:orange", "ls": "--"}
            if o["shape"] == "disc":
                p = Circle((o["x"], o["y"]), o["radius"], **style)
            else:
                p = Rectangle((o["x"] - o["width"] / 2, o["y"] - o["height"] / 2), o["width"],
                              o["height"], **style)
            ax.add_patch(p)
            patches.append(p)
        robot.set_xy(_footprint_xy(scenario, *xy[k], yaw[k]))
        nose = scenario.robot_radius * 1.2
        heading.set_data([xy[k, 0], xy[k, 0] + nose * math.cos(yaw[k])],
                         [xy[k, 1], xy[k, 1] + nose * math.sin(yaw[k])])
        track.set_data(xy[:k + 1, 0], xy[:k + 1, 1])
        cells = _at(episode.plans, k)
        if cells is not None and len(cells):
            p = grid.cells_to_world(np.asarray(cells, dtype=float))
            plan.set_data(p[:, 0], p[:, 1])
        else:
            plan.set_data([], [])
        way = _at(episode.intents, k)
        intent.set_data(*(way.T if way is not None and len(way) else ([], [])))
        best = _at(episode.trajectories, k)
        chosen.set_data(*(best.T if best is not None and len(best) else ([], [])))
        scan = _at(episode.rays, k)
        if scan is not None:
            (sx, sy, syaw), ranges = scan
            fov = scenario.sensor.fov
            beam = np.arange(len(ranges)) * RAY_STRIDE
            angles = syaw - fov / 2 + beam * fov / (scenario.sensor.beams - 1)
            reach = np.where(np.isfinite(ranges), ranges, scenario.sensor.range_max)
            reach = np.clip(reach, 0, scenario.sensor.range_max)
            ends = np.stack([sx + reach * np.cos(angles), sy + reach * np.sin(angles)], axis=1)
            rays.set_segments([[(sx, sy), tuple(e)] for e in ends])
        else:
            rays.set_segments([])
        marked = _at(episode.marks, k)
        if marked is not None and len(marked):
            m = grid.cells_to_world(np.asarray(marked, dtype=float))
            marks.set_data(m[:, 0], m[:, 1])
        else:
            marks.set_data([], [])
        title.set_text(f"{episode.method} ({scenario.robot.model}): t = {steps[k]['t']:.1f} s"
                       + (f" ({episode.status})" if k == len(xy) - 1 else ""))
        return [robot, track, plan, intent, chosen, rays, marks, heading, title, *patches]

    anim = FuncAnimation(fig, draw, frames=frames, blit=False)
    writer = PillowWriter(fps=fps) if path.suffix == ".gif" else FFMpegWriter(fps=fps)
    anim.save(path, writer=writer, dpi=DPI)
    plt.close(fig)
    return path
