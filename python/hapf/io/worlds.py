"""Gazebo worlds as maps: the collision geometry of an SDF ``.world`` file's static models,
rasterised onto a grid, with the exact shapes kept beside it.

Gazebo's x and y are the ROS map frame's, so the grid needs no transform: its origin is
the lower-left corner of the shapes' extent less ``margin``. A cell is occupied when a
shape overlaps its square (conservative: the robot's map never misses an obstacle), and
the shapes themselves stay on the map (:attr:`WorldMap.shapes`) so that the simulator's
truth collides and scans against them, not against the cells.

XML parsing is the standard library's; hapf interprets only the SDF elements it needs
(``model``, ``static``, ``link``, ``collision``, ``pose``, ``geometry`` and the
``state`` poses), as the SDFormat specification defines them (sdformat.org, 1.6).
"""

from __future__ import annotations

import gzip
import math
import os
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

import hapf_cpp

#: The suffixes that name a Gazebo world file.
WORLD_SUFFIXES = (".world", ".world.gz", ".sdf", ".sdf.gz")
#: Radians: roll or pitch below this counts as upright (SDF writes "-0" and 1e-16s).
_UPRIGHT = 1e-6


def is_world(path: str | os.PathLike[str]) -> bool:
    """True when ``path`` names a Gazebo world file by its suffix."""
    return str(path).lower().endswith(WORLD_SUFFIXES)


@dataclass(frozen=True)
class WorldShapes:
    """A world's static collision shapes in the map frame, metres.

    ``discs`` is (N, 3) of (x, y, radius): cylinders, and spheres cut at their centre.
    ``boxes`` is (M, 5) of (centre x, centre y, width, height, yaw): width along the box's
    own x axis, yaw in radians. ``names`` gives each shape's ``model/link/collision``, the
    discs first.
    """

    discs: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    boxes: np.ndarray = field(default_factory=lambda: np.zeros((0, 5)))
    names: tuple[str, ...] = ()

    def __len__(self) -> int:
        return len(self.discs) + len(self.boxes)

    def extent(self) -> tuple[float, float, float, float]:
        """(x min, y min, x max, y max) of every shape, metres."""
        lo, hi = [], []
        for x, y, r in self.discs:
            lo.append((x - r, y - r))
            hi.append((x + r, y + r))
        for corners in box_corners(self.boxes):
            lo.append(corners.min(axis=0))
            hi.append(corners.max(axis=0))
        lo_a, hi_a = np.min(lo, axis=0), np.max(hi, axis=0)
        return float(lo_a[0]), float(lo_a[1]), float(hi_a[0]), float(hi_a[1])

    def axis_aligned_boxes(self) -> np.ndarray:
        """The boxes whose yaw is a multiple of 90 degrees, as (M, 4) of (centre x, centre
        y, width, height) along the map's axes."""
        out = [(x, y, h, w) if round(yaw / (math.pi / 2)) % 2 else (x, y, w, h)
               for x, y, w, h, yaw in self.boxes if _axis_aligned(yaw)]
        return np.array(out, dtype=float).reshape(-1, 4)

    def turned_boxes(self) -> WorldShapes:
        """The boxes turned off the map's axes, alone."""
        keep = [i for i, b in enumerate(self.boxes) if not _axis_aligned(b[4])]
        names = self.names[len(self.discs):]
        return WorldShapes(boxes=self.boxes[keep].reshape(-1, 5),
                           names=tuple(names[i] for i in keep))


def _axis_aligned(yaw: float) -> bool:
    quarter = round(yaw / (math.pi / 2))
    return abs(yaw - quarter * math.pi / 2) < _UPRIGHT


class WorldMap(hapf_cpp.GridMap):
    """A :class:`hapf.GridMap` read from a Gazebo world, with its exact :attr:`shapes`."""

    shapes: WorldShapes
    #: The file it was read from.
    source: str


def box_corners(boxes: np.ndarray) -> np.ndarray:
    """The four corners of each box (M, 5) as (M, 4, 2), counter-clockwise."""
    boxes = np.asarray(boxes, dtype=float).reshape(-1, 5)
    half = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]], dtype=float) * 0.5
    local = half[None] * boxes[:, None, 2:4]
    c, s = np.cos(boxes[:, 4])[:, None], np.sin(boxes[:, 4])[:, None]
    x = boxes[:, None, 0] + c * local[..., 0] - s * local[..., 1]
    y = boxes[:, None, 1] + s * local[..., 0] + c * local[..., 1]
    return np.stack([x, y], axis=-1)


# -- reading the SDF -----------------------------------------------------------------------

def _read_root(path: Path) -> ET.Element:
    try:
        data = gzip.decompress(path.read_bytes()) if path.name.lower().endswith(".gz") \
            else path.read_bytes()
        return ET.fromstring(data)
    except (OSError, EOFError, gzip.BadGzipFile) as error:
        raise ValueError(f"{path}: cannot read the world file ({error})") from None
    except ET.ParseError as error:
        raise ValueError(f"{path}: not an XML world file ({error})") from None


Pose6 = tuple[float, float, float, float, float, float]
Pose3 = tuple[float, float, float]


def _pose(element: ET.Element | None, where: str) -> Pose6:
    """An SDF ``<pose>`` (x y z roll pitch yaw); the identity when absent."""
    if element is None:
        return (0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    relative = element.get("relative_to") or element.get("frame")
    if relative:
        raise ValueError(f"{where}: a pose relative to frame {relative!r} is not supported")
    try:
        values = [float(v) for v in (element.text or "").split()]
    except ValueError:
        raise ValueError(f"{where}: pose {element.text!r} is not six numbers") from None
    if len(values) != 6 or not all(math.isfinite(v) for v in values):
        raise ValueError(f"{where}: pose {element.text!r} is not six finite numbers")
    return tuple(values)  # type: ignore[return-value]


def _compose(a: Pose3, b: Pose3) -> Pose3:
    """Planar pose a then b (b in a's frame)."""
    c, s = math.cos(a[2]), math.sin(a[2])
    return (a[0] + c * b[0] - s * b[1], a[1] + s * b[0] + c * b[1], a[2] + b[2])


def _positive(element: ET.Element | None, what: str, where: str, count: int = 1) -> list[float]:
    if element is None or not (element.text or "").split():
        raise ValueError(f"{where}: {what} is missing")
    try:
        values = [float(v) for v in element.text.split()]
    except ValueError:
        raise ValueError(f"{where}: {what} {element.text!r} is not a number") from None
    if len(values) != count or not all(math.isfinite(v) and v > 0 for v in values):
        raise ValueError(f"{where}: {what} {element.text!r} must be {count} finite positive "
                         "number" + ("s" if count > 1 else ""))
    return values


def read_world_shapes(path: str | os.PathLike[str]) -> WorldShapes:
    """The static collision shapes of the SDF world at ``path`` (``.world``, or gzip-
    compressed ``.world.gz``). A ValueError names an ``<include>``, a mesh or any other
    geometry it cannot take, and a malformed element."""
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"{path}: no such world file")
    root = _read_root(path)
    world = root if root.tag == "world" else root.find("world")
    if world is None:
        raise ValueError(f"{path}: no <world> element")
    include = world.find(".//include")
    if include is not None:
        uri = (include.findtext("uri") or "").strip()
        raise ValueError(f"{path}: an <include> ({uri or 'no uri'}) is not supported: "
                         "inline the model's collision geometry")
    # 1. The state's model poses win over the models' own, as Gazebo loads them.
    state_poses: dict[str, ET.Element] = {}
    for state in world.findall("state"):
        for model in state.findall("model"):
            pose = model.find("pose")
            if pose is not None and model.get("name"):
                state_poses[model.get("name", "")] = pose
    discs: list[tuple[float, float, float]] = []
    boxes: list[tuple[float, float, float, float, float]] = []
    disc_names: list[str] = []
    box_names: list[str] = []
    for model in world.findall("model"):
        name = model.get("name", "?")
        # 2. Static models only: a moving model is no part of the map.
        if (model.findtext("static") or "0").strip().lower() not in ("1", "true"):
            continue
        where = f"{path}: model {name!r}"
        if model.find("model") is not None:
            raise ValueError(f"{where}: a nested model is not supported")
        m = _pose(state_poses.get(name, model.find("pose")), where)
        for link in model.findall("link"):
            lk = _pose(link.find("pose"), f"{where} link {link.get('name', '?')!r}")
            for collision in link.findall("collision"):
                label = f"{name}/{link.get('name', '?')}/{collision.get('name', '?')}"
                here = f"{path}: collision {label!r}"
                cl = _pose(collision.find("pose"), here)
                geometry = collision.find("geometry")
                if geometry is None or len(geometry) == 0:
                    raise ValueError(f"{here}: no <geometry>")
                shape = geometry[0]
                if shape.tag == "plane":
                    continue  # the ground
                # 3. The collision's pose in the world: model, then link, then collision.
                x, y, yaw = _compose(_compose((m[0], m[1], m[5]), (lk[0], lk[1], lk[5])),
                                     (cl[0], cl[1], cl[5]))
                tilted = any(abs(v) > _UPRIGHT for v in (m[3], m[4], lk[3], lk[4], cl[3], cl[4]))
                if shape.tag == "sphere":
                    (r,) = _positive(shape.find("radius"), "sphere radius", here)
                    discs.append((x, y, r))
                    disc_names.append(label)
                    continue
                if shape.tag not in ("cylinder", "box"):
                    raise ValueError(f"{here}: {shape.tag!r} geometry is not supported "
                                     "(cylinders, boxes and spheres are)")
                if tilted:
                    raise ValueError(f"{here}: a tilted {shape.tag} (roll or pitch) is not "
                                     "supported")
                if shape.tag == "cylinder":
                    (r,) = _positive(shape.find("radius"), "cylinder radius", here)
                    discs.append((x, y, r))
                    disc_names.append(label)
                else:
                    w, h, _ = _positive(shape.find("size"), "box size", here, count=3)
                    boxes.append((x, y, w, h, math.remainder(yaw, 2 * math.pi)))
                    box_names.append(label)
    return WorldShapes(np.array(discs, dtype=float).reshape(-1, 3),
                       np.array(boxes, dtype=float).reshape(-1, 5),
                       tuple(disc_names + box_names))


# -- rasterising ---------------------------------------------------------------------------

def rasterise_shapes(shapes: WorldShapes, rows: int, cols: int, resolution: float,
                     origin: tuple[float, float]) -> np.ndarray:
    """The (rows, cols) occupancy whose cells' squares overlap a shape: a disc whose
    centre lies nearer than its radius to the square, or a box that no axis of the two
    separates (the separating-axis theorem)."""
    occ = np.zeros((rows, cols), dtype=bool)
    ox, oy = origin

    def window(x0: float, y0: float, x1: float, y1: float):
        c0 = max(0, math.floor((x0 - ox) / resolution))
        c1 = min(cols, math.floor((x1 - ox) / resolution) + 1)
        r0 = max(0, rows - 1 - math.floor((y1 - oy) / resolution))
        r1 = min(rows, rows - math.floor((y0 - oy) / resolution))
        if c0 >= c1 or r0 >= r1:
            return None
        r = np.arange(r0, r1)
        c = np.arange(c0, c1)
        # Each cell's square: x from ox + c res, y from oy + (rows - 1 - r) res.
        lo_x = ox + c * resolution
        lo_y = oy + (rows - 1 - r) * resolution
        return r0, r1, c0, c1, lo_x, lo_y

    if len(shapes.discs):
        # Every disc at once: the cells of a (2k + 1)-square window about its centre's cell.
        d = shapes.discs
        k = math.ceil(d[:, 2].max() / resolution) + 1
        offsets = np.arange(-k, k + 1)
        c = np.floor((d[:, 0] - ox) / resolution).astype(np.int64)[:, None, None] \
            + offsets[None, None, :]
        r = (rows - 1 - np.floor((d[:, 1] - oy) / resolution).astype(np.int64))[:, None, None] \
            + offsets[None, :, None]
        lo_x = ox + c * resolution
        lo_y = oy + (rows - 1 - r) * resolution
        x, y, radius = (d[:, i][:, None, None] for i in range(3))
        dx = np.clip(x, lo_x, lo_x + resolution) - x
        dy = np.clip(y, lo_y, lo_y + resolution) - y
        hit = (dx * dx + dy * dy < radius * radius) & (r >= 0) & (r < rows) & (c >= 0) & (c < cols)
        rr, cc = np.broadcast_arrays(r, c)
        occ[rr[hit], cc[hit]] = True
    for box, corners in zip(shapes.boxes, box_corners(shapes.boxes)):
        lo, hi = corners.min(axis=0), corners.max(axis=0)
        win = window(lo[0], lo[1], hi[0], hi[1])
        if win is None:
            continue
        r0, r1, c0, c1, lo_x, lo_y = win
        # Separating axes: the map's two (the square against the box's bounding
        # rectangle), then the box's own two. Touching counts as apart.
        X0, Y0 = np.meshgrid(lo_x, lo_y)
        inside = (X0 < hi[0]) & (X0 + resolution > lo[0]) & (Y0 < hi[1]) & (Y0 + resolution > lo[1])
        yaw = box[4]
        for axis in (np.array([math.cos(yaw), math.sin(yaw)]),
                     np.array([-math.sin(yaw), math.cos(yaw)])):
            proj = corners @ axis
            # The square's projection onto the axis: its centre's, plus half its extent.
            centre = (X0 + resolution / 2) * axis[0] + (Y0 + resolution / 2) * axis[1]
            half = resolution / 2 * (abs(axis[0]) + abs(axis[1]))
            inside &= (centre - half < proj.max()) & (centre + half > proj.min())
        occ[r0:r1, c0:c1] |= inside
    return occ


def load_world(path: str | os.PathLike[str], *, resolution: float = 0.05,
               margin: float = 1.0, cover: Sequence[tuple[float, float]] = ()) -> WorldMap:
    """A Gazebo SDF world (``.world`` or ``.world.gz``) as a map.

    The grid covers the static models' collision shapes (cylinders, boxes and spheres, at
    their poses and yaw; a ``<state>`` pose wins over a model's) plus ``margin`` metres on
    every side, at ``resolution`` metres a cell, in the world's frame. A cell is occupied
    when a shape overlaps its square; the exact shapes are :attr:`WorldMap.shapes`. An
    ``<include>`` or a mesh raises ValueError naming it, as does a world with no shape.
    ``cover`` lists (x, y) points the grid covers too, with the same margin (a start
    and a goal beyond the shapes, as BARN's goal lies beyond its obstacles).
    """
    if not (isinstance(resolution, (int, float)) and math.isfinite(resolution) and resolution > 0):
        raise ValueError(f"resolution must be finite and > 0, got {resolution!r}")
    if not (isinstance(margin, (int, float)) and math.isfinite(margin) and margin >= 0):
        raise ValueError(f"margin must be finite and >= 0, got {margin!r}")
    shapes = read_world_shapes(path)
    if len(shapes) == 0:
        raise ValueError(f"{path}: no static collision shape (cylinder, box or sphere)")
    x0, y0, x1, y1 = shapes.extent()
    for point in cover:
        px, py = (float(v) for v in point)
        if not (math.isfinite(px) and math.isfinite(py)):
            raise ValueError(f"cover: the point {point!r} is not finite")
        x0, y0, x1, y1 = min(x0, px), min(y0, py), max(x1, px), max(y1, py)
    origin = (x0 - margin, y0 - margin)
    cols = math.ceil((x1 + margin - origin[0]) / resolution - 1e-9)
    rows = math.ceil((y1 + margin - origin[1]) / resolution - 1e-9)
    if rows * cols > 400_000_000:
        raise ValueError(f"{path}: a {rows} x {cols} grid at {resolution} m is too large")
    occupancy = rasterise_shapes(shapes, rows, cols, float(resolution), origin)
    grid = WorldMap(occupancy, resolution=float(resolution), origin=origin)
    grid.shapes = shapes
    grid.source = str(path)
    return grid


__all__ = ["WORLD_SUFFIXES", "WorldMap", "WorldShapes", "box_corners", "is_world",
           "load_world", "rasterise_shapes", "read_world_shapes"]
