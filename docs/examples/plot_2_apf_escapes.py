"""
APF trapped, and each escape
============================

On the U-shaped trap, the paper's APF descends into the pocket and stops (``escape="none"``).
Each escape of :class:`hapf.ApfParams` gets out its own way; the hybrid plans around the
trap from the start.
"""

import matplotlib.pyplot as plt

import hapf
from hapf.plotting import plot_map

t = hapf.maps.trap_map("u_trap")
fields = hapf.compute_fields(t.grid.occupancy, t.goal, hapf.FieldParams.paper_table1())
escapes = ["none", "random_walk", "virtual_obstacle", "wall_following", "subgoals"]
fig, axes = plt.subplots(2, 3, figsize=(13, 8))
for ax, escape in zip(axes.flat, escapes):
    r = hapf.plan_apf(fields, t.start, t.goal,
                      hapf.ApfParams(escape=escape, max_iterations=20000, seed=1))
    plot_map(t.grid.occupancy, t.start, t.goal, ax=ax)
    if len(r.path):
        ax.plot(r.path[:, 1], r.path[:, 0], "-", color="tab:blue", linewidth=2)
    ax.set_title(f"APF, escape={escape}: {r.status.name}", fontsize=10)
hybrid = hapf.plan_hybrid(t.grid.occupancy, t.start, t.goal)
ax = axes.flat[-1]
plot_map(t.grid.occupancy, t.start, t.goal, ax=ax)
ax.plot(hybrid.path[:, 1], hybrid.path[:, 0], "-", color="tab:purple", linewidth=2)
ax.set_title(f"hybrid: {hybrid.status.name}", fontsize=10)
fig.tight_layout()
plt.show()
