"""Moving obstacles as cell changes for a :class:`hapf.DynamicMap`.

Shapes sit at float (row, col) positions in cells. A cell belongs to a shape when its
centre lies inside it (on the boundary counts). :func:`disc_cells` and :func:`rect_cells`
give a shape's cells; :func:`move` gives the cells a move from one pose to the next
occupies and frees; :class:`ObstacleLayer` applies moves to a map without freeing a
static obstacle or a cell another shape still covers.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

import hapf_cpp

Point = tuple[float, float]
Shape = tuple[int, int]

_EMPTY = np.empty((0, 2), dtype=np.int64)


def _box_cells(
    shape: Shape, r0: float, r1: float, c0: float, c1: float
) -> tuple[np.ndarray, np.ndarray]:
    rows, cols = shape
    rr = np.arange(max(0, math.ceil(r0)), min(rows - 1, math.floor(r1)) + 1)
    cc = np.arange(max(0, math.ceil(c0)), min(cols - 1, math.floor(c1)) + 1)
    return np.meshgrid(rr, cc, indexing="ij")


def _check(name: str, value: float, *, positive: bool = False) -> float:
    value = float(value)
    if not math.isfinite(value) or (value <= 0 if positive else False):
        raise ValueError(f"{name} must be finite{' and > 0' if positive else ''}, got {value}")
    return value


def disc_cells(center: Point, radius: float, shape: Shape) -> np.ndarray:
    """(N, 2) int64 cells of a ``shape`` grid whose centres lie within ``radius`` of ``center``."""
    r, c = (_check("center", v) for v in center)
    radius = _check("radius", radius, positive=True)
    # The one rasteriser, with the boundary moving obstacles are drawn with (inclusive).
    return hapf_cpp.disc_cells((r, c), radius, tuple(shape), inclusive=True)


def rect_cells(center: Point, size: tuple[float, float], shape: Shape) -> np.ndarray:
    """(N, 2) int64 cells of an axis-aligned rectangle, ``size`` = (height, width) in cells."""
    r, c = (_check("center", v) for v in center)
    h, w = (_check("size", v, positive=True) for v in size)
    rr, cc = _box_cells(shape, r - h / 2, r + h / 2, c - w / 2, c + w / 2)
    return np.stack([rr.ravel(), cc.ravel()], axis=1).astype(np.int64) if rr.size else _EMPTY


def _keys(cells: np.ndarray, cols: int) -> np.ndarray:
    return cells[:, 0] * cols + cells[:, 1]


def _cells(keys: np.ndarray, cols: int) -> np.ndarray:
    if not keys.size:
        return _EMPTY
    return np.stack([keys // cols, keys % cols], axis=1).astype(np.int64)


def move(before: np.ndarray, after: np.ndarray, shape: Shape) -> tuple[np.ndarray, np.ndarray]:
    """(occupied, freed): cells of ``after`` not in ``before``, and of ``before`` not in
    ``after``."""
    cols = shape[1]
    a, b = _keys(np.asarray(before), cols), _keys(np.asarray(after), cols)
    return _cells(np.setdiff1d(b, a), cols), _cells(np.setdiff1d(a, b), cols)


@dataclass
class Obstacle:
    """A disc (``radius``) or an axis-aligned rectangle (``size`` = (height, width)) at
    ``position``, in cells."""

    position: Point
    radius: float | None = None
    size: tuple[float, float] | None = None

    def cells(self, shape: Shape) -> np.ndarray:
        """The cells it covers on a ``shape`` grid."""
        if (self.radius is None) == (self.size is None):
            raise ValueError("an obstacle is a disc (radius) or a rectangle (size), not both")
        if self.radius is not None:
            return disc_cells(self.position, self.radius, shape)
        return rect_cells(self.position, self.size, shape)  # type: ignore[arg-type]


class ObstacleLayer:
    """Shapes over a :class:`hapf.DynamicMap` whose own obstacles are static.

    Each shape holds the cells it covers; a change frees only cells that no static
    obstacle and no other shape holds. Each change is its own map update, so that the
    recomputed window stays around that shape.
    """

    def __init__(
        self, dynamic_map: hapf_cpp.DynamicMap, obstacles: Sequence[Obstacle] = ()
    ) -> None:
        self.map = dynamic_map
        self.static = np.array(dynamic_map.occupancy, copy=True)
        self.obstacles = list(obstacles)
        self._count = np.zeros(dynamic_map.shape, dtype=np.int32)  # shapes covering each cell
        self._held: dict[int, np.ndarray] = {}  # per shape, the keys row * cols + col it holds
        for i, o in enumerate(self.obstacles):
            self.set_cells(i, o.cells(dynamic_map.shape))

    def set_cells(self, index: int, cells: np.ndarray) -> hapf_cpp.MapUpdate | None:
        """Shape ``index`` now covers ``cells`` (N, 2) (none: it left the map); the map's
        update, or None when no cell changed."""
        cols = self.map.shape[1]
        now = np.unique(_keys(np.asarray(cells, dtype=np.int64).reshape(-1, 2), cols))
        before = self._held.get(index, np.zeros(0, dtype=np.int64))
        if np.array_equal(now, before):
            return None  # the same cells (a shape that moved less than a cell, or stands)
        self._held[index] = now
        came = np.setdiff1d(now, before, assume_unique=True)
        left = np.setdiff1d(before, now, assume_unique=True)
        count = self._count.ravel()
        np.subtract.at(count, left, 1)
        np.add.at(count, came, 1)
        static = self.static.ravel()
        taken = came[(count[came] == 1) & ~static[came]]  # no one else held it
        freed = left[(count[left] == 0) & ~static[left]]  # no one holds it now
        if not len(taken) and not len(freed):
            return None
        return self.map.update(occupied=_cells(taken, cols), free=_cells(freed, cols))

    def move_to(self, index: int, position: Point) -> hapf_cpp.MapUpdate | None:
        """Move obstacle ``index`` to ``position``; the map's update of the cells it took and
        freed (None when none changed)."""
        moved = Obstacle(position, self.obstacles[index].radius, self.obstacles[index].size)
        self.obstacles[index] = moved
        return self.set_cells(index, moved.cells(self.map.shape))
