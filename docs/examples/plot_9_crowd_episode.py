"""
A crowd episode
===============

Real pedestrians (an excerpt of the UCY ZARA1 scene) replayed around a robot that crosses
the scene, unaware of it, as SocNavBench does. The robot (CrowdNav's disc of 0.3 m at
1 m/s) senses them with a 360-degree lidar, tracks them and evades those who walk at it.
"""

import tempfile
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from hapf import sim
from hapf.experiments import crowd_benchmark

data = Path.cwd().resolve().parents[1] / "tests" / "python" / "data" / "crowds"
out = Path(tempfile.mkdtemp())
rows = crowd_benchmark.write_episode_scenarios(data / "zara01_excerpt.txt", out, episodes=1,
                                               seed=3, robot=None, reactive="none")
scenario = sim.load_scenario(rows[0]["scenario"])
episode = sim.run_episode(scenario, "hybrid+apf")
xy = np.array([[s["x"], s["y"]] for s in episode.steps])
fig, ax = plt.subplots(figsize=(9, 7))
obstacles = episode.obstacles
for i in sorted({r["id"] for r in obstacles}):
    own = np.array([[r["x"], r["y"]] for r in obstacles if r["id"] == i])
    ax.plot(own[:, 0], own[:, 1], "-", color="0.7", linewidth=1)
ax.plot([], [], "-", color="0.7", label="pedestrians (recorded)")
ax.plot(xy[:, 0], xy[:, 1], "-", color="tab:blue", linewidth=2.5,
        label=f"robot, hybrid+apf: {episode.status}")
ax.plot(*xy[0], "o", color="tab:green")
ax.plot(*scenario.goal, "*", color="tab:red", markersize=14)
ax.set_aspect("equal")
ax.set_xlabel("x (m)")
ax.set_ylabel("y (m)")
ax.legend(loc="upper right", fontsize=8)
ax.set_title(f"ZARA1 excerpt, t0 = {rows[0]['t0']:.1f} s")
plt.show()
