"""
A TurtleBot3 among walkers
==========================

A shipped scenario: a TurtleBot3 crosses a house while people walk; the robot senses them
with its lidar, builds its costmap from the scans and drives with the paper's hybrid and
APF (``hybrid+apf``).
"""

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from hapf import sim
from hapf.plotting import plot_grid

scenarios = Path.cwd().resolve().parents[1] / "maps" / "scenarios"
scenario = sim.load_scenario(scenarios / "tb3_house_walkers.yaml")
episode = sim.run_episode(scenario, "hybrid+apf")
xy = np.array([[s["x"], s["y"]] for s in episode.steps])
ax = plot_grid(scenario.grid, title=f"hybrid+apf: {episode.status}, "
                    f"{episode.metrics['duration']:.1f} s")
ax.plot(xy[:, 0], xy[:, 1], "-", color="tab:blue", linewidth=2, label="robot")
rows = episode.obstacles
for i in sorted({r["id"] for r in rows}):
    own = np.array([[r["x"], r["y"]] for r in rows if r["id"] == i])
    ax.plot(own[:, 0], own[:, 1], ":", color="tab:red", linewidth=1)
ax.plot([], [], ":", color="tab:red", label="walkers")
ax.legend(loc="upper right")
plt.show()
