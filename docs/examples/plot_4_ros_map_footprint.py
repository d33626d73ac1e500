"""
A ROS map in metres, with a robot's radius
==========================================

:func:`hapf.load_map` reads a ROS ``map_server`` YAML; :func:`hapf.plan` takes start and goal
in the map frame (metres) and keeps the robot's radius from the walls.
"""

from pathlib import Path

import matplotlib.pyplot as plt
from matplotlib.patches import Circle

import hapf
from hapf.plotting import plot_grid, plot_path_xy

# The gallery runs each example in docs/examples: the repository is two levels up.
maps = Path.cwd().resolve().parents[1] / "maps"
grid = hapf.load_map(maps / "narrow.yaml")
radius_m = 1.5 * grid.resolution
p = hapf.plan(grid, start_xy=(10.5, 79.5), goal_xy=(140.5, 19.5), method="hybrid",
              robot_radius=1.5, goal_tolerance=3.0, snap_start=True)
ax = plot_grid(grid, title=f"hybrid on narrow.yaml: {p.status.name}")
plot_path_xy(p.path_xy, ax=ax, label="path")
for x, y in p.path_xy[:: max(1, len(p.path_xy) // 12)]:
    ax.add_patch(Circle((x, y), radius_m, fill=False, color="tab:orange"))
ax.legend(loc="upper right")
plt.show()
