"""An episode as an animation (GIF, or MP4 where ffmpeg is installed): the map, the
obstacles (solid once in the robot's map, outlined while unseen), the robot's disc and
track, and its current plan."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np

from hapf.sim.episode import Episode
from hapf.sim.scenario import Scenario

#: At most this many frames; longer episodes are subsampled evenly.
MAX_FRAMES = 80


def ffmpeg_available() -> bool:
    """True when an ``ffmpeg`` executable is on the PATH (what an MP4 needs)."""
    return shutil.which("ffmpeg") is not None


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
    from matplotlib.patches import Circle, Rectangle

    grid = scenario.grid
    rows, cols = grid.shape
    res = grid.resolution
    ox, oy = grid.origin
    extent = (ox, ox + cols * res, oy, oy + rows * res)
    xy = np.array([[s["x"], s["y"]] for s in episode.steps])
    by_step: dict[int, list[dict]] = {}
    for o in episode.obstacles:
        by_step.setdefault(o["step"], []).append(o)
    frames = np.unique(np.linspace(0, len(xy) - 1, min(MAX_FRAMES, len(xy))).astype(int))
    fig, ax = plt.subplots(figsize=(7, 7 * rows / cols + 0.6))
    ax.imshow(np.asarray(grid.occupancy), cmap="gray_r", extent=extent, origin="upper",
              vmin=0, vmax=1.5)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.plot(*scenario.goal, "r*", ms=12, label="goal")
    track, = ax.plot([], [], "b-", lw=1, label="robot")
    plan, = ax.plot([], [], "g--", lw=1, label="plan")
    robot = Circle(tuple(xy[0]), scenario.robot_radius, color="b", alpha=0.8)
    ax.add_patch(robot)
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
        robot.center = tuple(xy[k])
        track.set_data(xy[:k + 1, 0], xy[:k + 1, 1])
        cells = episode.plans[k - 1] if 0 < k <= len(episode.plans) else None
        if cells is not None and len(cells):
            px = ox + (cells[:, 1] + 0.5) * res
            py = oy + (rows - cells[:, 0] - 0.5) * res
            plan.set_data(px, py)
        else:
            plan.set_data([], [])
        title.set_text(f"{episode.method}: t = {episode.steps[k]['t']:.1f} s"
                       + (f" ({episode.status})" if k == len(xy) - 1 else ""))
        return [robot, track, plan, title, *patches]

    anim = FuncAnimation(fig, draw, frames=frames, blit=False)
    writer = PillowWriter(fps=fps) if path.suffix == ".gif" else FFMpegWriter(fps=fps)
    anim.save(path, writer=writer, dpi=70)
    plt.close(fig)
    return path
