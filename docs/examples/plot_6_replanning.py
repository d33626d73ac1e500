"""
Replanning on a changing map
============================

A :class:`hapf.DynamicMap` keeps its distances exact as cells change, and a
:class:`hapf.Replanner` (LPA*) repairs its last search instead of starting over. A wall
closes the first path's way; the repaired path goes round.
"""

import matplotlib.pyplot as plt
import numpy as np

import hapf

occ = np.zeros((60, 90), bool)
occ[10:50, 45] = True
m = hapf.DynamicMap(occ, distance_cap=20.0)
r = hapf.Replanner(m, (30, 85))
first = r.plan((30, 3))
below = np.array([[row, 45] for row in range(50, 60)])
m.set_occupied(below)  # the way below the wall, which the first plan takes, is closed
again = r.plan((30, 3))
fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
for ax, result, title in ((axes[0], first, "first plan"),
                          (axes[1], again, f"after the change (repaired: {again.repaired})")):
    ax.imshow(np.asarray(m.occupancy) if result is again else occ, cmap="gray_r",
              interpolation="nearest")
    ax.plot(result.path[:, 1], result.path[:, 0], "-", color="tab:blue", linewidth=2)
    ax.set_title(title)
    ax.set_xlabel("col")
    ax.set_ylabel("row")
fig.tight_layout()
plt.show()
