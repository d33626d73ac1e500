"""
Nav2 costs
==========

:func:`hapf.nav2_inflation` gives Nav2's inflation layer costs (0-254) from the distance
transform; A* then plans on them as Nav2's planners do, with the lethal cells blocked.
"""

import matplotlib.pyplot as plt

import hapf

m = hapf.paper_map(2)
grid = m.grid
cost = hapf.nav2_inflation(hapf.distance_transform(grid.occupancy), grid.resolution, 0.1)
r = hapf.plan_astar(cost >= 253, cost / 252.0, m.start, m.goal,
                    hapf.AStarParams(potential_weight=2.0))
fig, ax = plt.subplots(figsize=(9, 6))
im = ax.imshow(cost, cmap="magma_r", interpolation="nearest")
fig.colorbar(im, ax=ax, label="Nav2 cost (0 free, 253 inscribed, 254 lethal)")
ax.plot(r.path[:, 1], r.path[:, 0], "-", color="tab:cyan", linewidth=2,
        label=f"A* on the costs: {r.status.name}")
ax.set_xlabel("col")
ax.set_ylabel("row")
ax.legend(loc="lower left")
plt.show()
