"""
The cost models side by side
============================

The hybrid's A* adds the potential to each edge's cost (the paper's Algorithm 2) in one of
three forms of :class:`hapf.AStarParams`: ``additive`` (the paper's), ``length_weighted``
and ``trapezoid``. On map 2 each keeps its own distance from the walls.
"""

import matplotlib.pyplot as plt

import hapf
from hapf.plotting import plot_map

m = hapf.paper_map(2)
fig, ax = plt.subplots(figsize=(9, 6))
plot_map(m.occupancy, m.start, m.goal, ax=ax)
for model, colour in (("additive", "tab:blue"), ("length_weighted", "tab:orange"),
                      ("trapezoid", "tab:green")):
    r = hapf.plan_hybrid(m.occupancy, m.start, m.goal,
                         astar_params=hapf.AStarParams(cost_model=model))
    ax.plot(r.path[:, 1], r.path[:, 0], "-", color=colour, linewidth=2,
            label=f"{model}: {r.length:.0f} cells, clearance {r.metrics.min_clearance:.1f}")
ax.legend(loc="lower left", fontsize=8)
ax.set_title("The hybrid on map 2 with each cost model (distances in cells)")
plt.show()
