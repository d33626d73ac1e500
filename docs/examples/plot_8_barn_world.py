"""
A BARN world with navfn+dwa and hybrid+apf
==========================================

BARN's worlds are Gazebo worlds of cylinders (:func:`hapf.load_world` reads them). A Jackal
with BARN's lidar drives from the start to 10 m ahead; ``navfn+dwa`` is BARN's baseline and
``hybrid+apf`` the paper's layered method. The BARN metric rewards a time near the optimal.
"""

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Circle

from hapf import sim
from hapf.experiments import barn
from hapf.io.worlds import read_world_shapes

# BARN's world 0 and its path file, the repository's test fixture.
data = Path.cwd().resolve().parents[1] / "tests" / "python" / "data" / "barn"
fig, ax = plt.subplots(figsize=(5, 8))
for x, y, radius in read_world_shapes(barn.world_file(data, 0)).discs:
    ax.add_patch(Circle((x, y), radius, color="0.3"))
ot = barn.optimal_time(data, 0)
for method, colour in (("navfn+dwa", "tab:orange"), ("hybrid+apf", "tab:blue")):
    episode = sim.run_episode(barn.barn_scenario(data, 0), method)
    xy = np.array([[s["x"], s["y"]] for s in episode.steps])
    t = episode.metrics["duration"]
    metric = barn.barn_metric(episode.status == "REACHED", t, ot)
    ax.plot(xy[:, 0], xy[:, 1], "-", color=colour, linewidth=2,
            label=f"{method}: {episode.status}, {t:.1f} s, metric {metric:.2f}")
ax.plot(*barn.START[:2], "o", color="tab:green")
ax.plot(*barn.GOAL, "*", color="tab:red", markersize=14)
ax.set_aspect("equal")
ax.set_xlim(-5, 1)
ax.set_ylim(-1, 15)
ax.set_xlabel("x (m)")
ax.set_ylabel("y (m)")
ax.legend(loc="lower center", fontsize=8)
ax.set_title("BARN world 0")
plt.show()
