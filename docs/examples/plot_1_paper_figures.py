"""
The paper's Figs. 1-8
=====================

``hapf reproduce`` (here :func:`hapf.experiments.reproduction.reproduce`) writes the
paper's figures: the repulsive, attractive and total potentials of map 1 (Figs. 1-3), APF
on maps 1 and 2 (Figs. 4 and 5: trapped on map 2), and the hybrid on both (Figs. 6-8).
Each caption states the outcome as it happened.
"""

import tempfile
from pathlib import Path

import matplotlib.image as mpimg
import matplotlib.pyplot as plt

from hapf.experiments.reproduction import reproduce

out = Path(tempfile.mkdtemp())
figures = sorted(p for p in reproduce(out) if p.suffix == ".png")
fig, axes = plt.subplots(3, 3, figsize=(13, 11))
for ax, path in zip(axes.flat, figures):
    ax.imshow(mpimg.imread(path))
    ax.set_title(path.stem, fontsize=9)
for ax in axes.flat:
    ax.axis("off")
fig.tight_layout()
plt.show()
