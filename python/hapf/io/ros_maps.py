"""Maps from ROS: ``nav_msgs/OccupancyGrid`` messages and the bags that record them.

An OccupancyGrid's data is int8, row-major from the bottom row up: -1 is unknown and
0-100 the occupancy in percent. map_server's thresholds apply to it (occupied above
0.65, free below 0.196, unknown between). Its origin is the pose of the lower-left
corner, which is hapf's ROS map frame, so world coordinates carry over unchanged; a map
rotated by a nonzero yaw is refused rather than silently misplaced.

Bags are read with the ``rosbags`` library (``pip install 'hapf[ros]'``), which needs no
ROS installation: ROS 1 ``.bag`` files and ROS 2 bag folders alike.
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any

import numpy as np

import hapf_cpp

#: map_server's default thresholds on the occupancy probability.
OCCUPIED_THRESH, FREE_THRESH = 0.65, 0.196
#: What a cell of unknown occupancy can become.
UNKNOWN_CHOICES = ("occupied", "free")


def yaw_of(quaternion: Any) -> float:
    """The yaw (radians) of a quaternion with fields x, y, z, w."""
    x, y, z, w = (float(getattr(quaternion, k)) for k in ("x", "y", "z", "w"))
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def require_no_yaw(yaw: float, where: str) -> None:
    """ValueError unless ``yaw`` is 0: hapf's grids are axis-aligned with the map frame."""
    if abs(yaw) > 1e-9:
        raise ValueError(f"{where}: the map's origin has a yaw of {yaw!r} rad; hapf grids are "
                         "axis-aligned with the map frame, so a rotated map is refused (rotate "
                         "the image, or re-save the map with yaw 0)")


def occupancy_grid_to_map(
    msg: Any,
    *,
    unknown: str = "occupied",
    occupied_thresh: float = OCCUPIED_THRESH,
    free_thresh: float = FREE_THRESH,
) -> hapf_cpp.GridMap:
    """A GridMap from a ``nav_msgs/OccupancyGrid`` (any object with its fields, ROS 1 or 2).

    Rows are flipped so that row 0 is the top row; unknown cells (-1, or between the
    thresholds) become ``unknown`` ("occupied", the safe default, or "free") and are kept
    in ``GridMap.unknown``.
    """
    if unknown not in UNKNOWN_CHOICES:
        raise ValueError(f"unknown must be one of {UNKNOWN_CHOICES}, got {unknown!r}")
    info = msg.info
    width, height = int(info.width), int(info.height)
    data = np.asarray(msg.data).astype(np.int16, copy=False).reshape(-1)
    if width <= 0 or height <= 0 or data.size != width * height:
        raise ValueError(f"OccupancyGrid: {data.size} cells for width {width} x height {height}")
    if np.any((data < -1) | (data > 100)):
        raise ValueError("OccupancyGrid: data must be -1 (unknown) or 0 to 100")
    require_no_yaw(yaw_of(info.origin.orientation), "OccupancyGrid")
    # The message's first row is the bottom one; hapf's row 0 is the top one.
    values = np.flipud(data.reshape(height, width))
    probability = values / 100.0
    occupied = probability > occupied_thresh
    unknown_cells = (values < 0) | ~(occupied | (probability < free_thresh))
    obstacle = occupied | (unknown_cells & (unknown == "occupied"))
    return hapf_cpp.GridMap(obstacle, resolution=float(info.resolution),
                            origin=(float(info.origin.position.x), float(info.origin.position.y)),
                            unknown=unknown_cells if unknown_cells.any() else None)


def is_bag(path: Path) -> bool:
    """True for a ROS 1 ``.bag`` file or a ROS 2 bag folder (with its metadata.yaml)."""
    return (path.is_file() and path.suffix.lower() == ".bag") or (
        path.is_dir() and (path / "metadata.yaml").is_file())


def read_bag_map(
    path: str | os.PathLike[str], topic: str = "/map", **options: Any
) -> hapf_cpp.GridMap:
    """The latest ``nav_msgs/OccupancyGrid`` on ``topic`` in a bag, as a GridMap.

    ``options`` go to :func:`occupancy_grid_to_map`. ValueError names the topics the bag
    has when ``topic`` holds no OccupancyGrid.
    """
    try:
        from rosbags.highlevel import AnyReader
        from rosbags.typesys import Stores, get_typestore
    except ImportError:
        raise ValueError(
            "reading bags needs the rosbags library: pip install 'hapf[ros]'") from None
    path = Path(path)
    latest = None
    with AnyReader([path], default_typestore=get_typestore(Stores.ROS2_HUMBLE)) as reader:
        grids = [c for c in reader.connections if c.topic == topic
                 and c.msgtype in ("nav_msgs/msg/OccupancyGrid", "nav_msgs/OccupancyGrid")]
        if not grids:
            topics = sorted({f"{c.topic} ({c.msgtype})" for c in reader.connections})
            raise ValueError(f"{path}: no nav_msgs/OccupancyGrid on {topic!r}; the bag has: "
                             f"{', '.join(topics) or 'no topics'}")
        for connection, timestamp, raw in reader.messages(connections=grids):
            if latest is None or timestamp >= latest[0]:
                latest = (timestamp, connection, raw)
        if latest is None:
            raise ValueError(f"{path}: the topic {topic!r} has no message")
        msg = reader.deserialize(latest[2], latest[1].msgtype)
    return occupancy_grid_to_map(msg, **options)
