"""Map files in and out: ROS map_server YAML + image, plain images, MovingAI ``.map``,
``.npy``, and ROS bags (:mod:`hapf.io.ros_maps`).

Every loader returns a :class:`hapf.GridMap` (obstacle = True) in one convention: grid
row 0 is the image's top row, as numpy and matplotlib show it, and world coordinates are
the ROS map frame, y up, the origin at the lower-left corner of the bottom row. A format
without a placement (images, ``.map``, ``.npy``) has resolution 1 and origin (0, 0).

Image decoding is Pillow's and YAML parsing PyYAML's; hapf only interprets the values.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

import hapf_cpp
from hapf.io import movingai, ros_maps, worlds
from hapf.io.files import atomic_write

#: What a cell between the ROS free and occupied thresholds becomes.
UNKNOWN_CHOICES = ros_maps.UNKNOWN_CHOICES
#: Pixel values written for free, occupied and unknown cells (map_server's trinary values).
ROS_FREE, ROS_OCCUPIED, ROS_UNKNOWN = 254, 0, 205
_IMAGE_SUFFIXES = {".png", ".pgm", ".bmp", ".tif", ".tiff", ".jpg", ".jpeg", ".gif"}
_ROS_REQUIRED = ("image", "resolution", "origin", "occupied_thresh", "free_thresh")
_ROS_MODES = ("trinary", "scale", "raw")


def load_map(
    path: str | os.PathLike[str],
    *,
    unknown: str = "occupied",
    threshold: float = 0.5,
    passable: str = movingai.LAND,
    topic: str = "/map",
) -> hapf_cpp.GridMap:
    """Read a map file, by its suffix:

    - ``.yaml``/``.yml``: ROS map_server metadata and its image; ``unknown`` says what cells
      between the free and occupied thresholds become ("occupied", the safe default, or "free").
      The unknown cells are kept in ``GridMap.unknown``. A nonzero yaw is refused.
    - ``.bag`` or a ROS 2 bag folder: the latest ``nav_msgs/OccupancyGrid`` on ``topic``
      (needs ``pip install 'hapf[ros]'``).
    - ``.png``, ``.pgm`` and other images: dark is obstacle, a pixel below ``threshold`` * 255.
    - ``.map``: MovingAI grid; cells outside ``passable`` are obstacles.
    - ``.npy``: a 2-D bool or integer array, nonzero = obstacle.
    - ``.world``/``.world.gz``: a Gazebo SDF world, by :func:`hapf.load_world` at its
      defaults (0.05 m cells), the exact shapes kept on the map.

    A malformed file raises ValueError naming the file and the problem.
    """
    path = Path(path)
    if ros_maps.is_bag(path):
        return ros_maps.read_bag_map(path, topic, unknown=unknown)
    if not path.is_file():
        raise ValueError(f"{path}: no such map file")
    if worlds.is_world(path):
        return worlds.load_world(path)
    suffix = path.suffix.lower()
    if suffix in (".yaml", ".yml"):
        return _load_ros(path, unknown)
    if suffix in _IMAGE_SUFFIXES:
        if not 0.0 < threshold <= 1.0:
            raise ValueError(f"threshold must be in (0, 1], got {threshold}")
        return hapf_cpp.GridMap(_read_gray(path) < threshold * 255.0)
    if suffix == ".map":
        return hapf_cpp.GridMap(movingai.read_map(path, passable=passable))
    if suffix == ".npy":
        return hapf_cpp.GridMap(_read_npy(path))
    raise ValueError(f"{path}: unknown map format {suffix!r} "
                     "(use .yaml, an image, .map, .npy or a Gazebo .world)")


def load_costmap(path: str | os.PathLike[str]) -> np.ndarray:
    """A Nav2 costmap as a uint8 cost grid (row 0 the image's top row), for planning on.

    An 8-bit grey image (.png, .pgm) holds the cost in each pixel, as Nav2 defines it:
    0 free, 1-252 inflated, 253 inscribed, 254 lethal, 255 unknown; a ``.npy`` holds a
    uint8 array. Plan on it with ``plan_astar(cost >= 253, cost / 252.0, start, goal,
    AStarParams(potential_weight=2.0))``, Smac Planner 2D's objective.
    """
    from PIL import Image, UnidentifiedImageError

    path = Path(path)
    if not path.is_file():
        raise ValueError(f"{path}: no such costmap file")
    if path.suffix.lower() == ".npy":
        cost = _read_npy_array(path)
        if cost.dtype != np.uint8:
            raise ValueError(f"{path}: a costmap array must be uint8, got dtype {cost.dtype}")
        return cost
    try:
        with Image.open(path) as image:
            image.load()
            if image.mode not in ("L", "P"):
                raise ValueError(f"{path}: a costmap image must be 8-bit grey, got mode "
                                 f"{image.mode}")
            return np.array(image.convert("L"), dtype=np.uint8)
    except (UnidentifiedImageError, OSError, SyntaxError) as error:
        raise ValueError(f"{path}: cannot read image: {error}") from None


def load_scenarios(path: str | os.PathLike[str]) -> list[movingai.Scenario]:
    """The rows of a MovingAI ``.scen`` file, start and goal as (row, col)."""
    return movingai.read_scenarios(path)


def save_map(grid: hapf_cpp.GridMap, path: str | os.PathLike[str]) -> Path:
    """Write a grid: ``.yaml`` writes the ROS pair (YAML + PGM beside it), ``.npy`` a bool
    array, ``.png``/``.pgm`` the image alone. Files are written atomically."""
    path = Path(path)
    suffix = path.suffix.lower()
    pixels = np.where(grid.occupancy, ROS_OCCUPIED, ROS_FREE).astype(np.uint8)
    if grid.unknown is not None:
        pixels[grid.unknown] = ROS_UNKNOWN
    if suffix in (".yaml", ".yml"):
        image = path.with_suffix(".pgm")
        _write_image(pixels, image)
        origin_x, origin_y = grid.origin
        text = (
            f"image: {image.name}\n"
            f"resolution: {grid.resolution!r}\n"
            f"origin: [{origin_x!r}, {origin_y!r}, 0.0]\n"
            "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n"
        )
        atomic_write(path, lambda f: f.write(text.encode()))
    elif suffix == ".npy":
        occupancy = np.array(grid.occupancy)
        atomic_write(path, lambda f: np.save(f, occupancy))
    elif suffix in (".png", ".pgm"):
        _write_image(pixels, path)
    else:
        raise ValueError(f"{path}: cannot write {suffix!r} (use .yaml, .npy, .png or .pgm)")
    return path


def _write_image(pixels: np.ndarray, path: Path) -> None:
    from PIL import Image

    image = Image.fromarray(pixels, mode="L")
    fmt = "PPM" if path.suffix.lower() == ".pgm" else "PNG"
    atomic_write(path, lambda f: image.save(f, format=fmt))


def _read_gray(path: Path) -> np.ndarray:
    """The image as float grey levels 0-255 (colour averaged over channels, as map_server does)."""
    from PIL import Image, UnidentifiedImageError

    try:
        with Image.open(path) as image:
            image.load()
            if image.mode in ("I", "I;16", "F"):
                raise ValueError(f"{path}: {image.mode} images are not supported; use 8-bit")
            rgb = np.asarray(image.convert("RGB"), dtype=float)
    except (UnidentifiedImageError, OSError, SyntaxError) as error:
        raise ValueError(f"{path}: cannot read image: {error}") from None
    if rgb.ndim != 3 or rgb.shape[0] == 0 or rgb.shape[1] == 0:
        raise ValueError(f"{path}: image has no pixels")
    return rgb.mean(axis=2)


def _read_npy_array(path: Path) -> np.ndarray:
    try:
        array = np.load(path, allow_pickle=False)
    except (ValueError, OSError, EOFError) as error:
        raise ValueError(f"{path}: cannot read .npy: {error}") from None
    if array.ndim != 2 or array.size == 0:
        raise ValueError(f"{path}: expected a non-empty 2-D array, got shape {array.shape}")
    return array


def _read_npy(path: Path) -> np.ndarray:
    array = _read_npy_array(path)
    if array.dtype.kind not in "biu":
        raise ValueError(f"{path}: expected a bool or integer array, got dtype {array.dtype}")
    return array != 0


def _load_ros(path: Path, unknown: str) -> hapf_cpp.GridMap:
    import yaml

    if unknown not in UNKNOWN_CHOICES:
        raise ValueError(f"unknown must be one of {UNKNOWN_CHOICES}, got {unknown!r}")
    try:
        meta = yaml.safe_load(path.read_text())
    except yaml.YAMLError as error:
        raise ValueError(f"{path}: invalid YAML: {error}") from None
    if not isinstance(meta, dict):
        raise ValueError(f"{path}: expected a YAML mapping of map_server keys")
    missing = [key for key in _ROS_REQUIRED if key not in meta]
    if missing:
        raise ValueError(f"{path}: missing key(s) {', '.join(missing)}")
    mode = meta.get("mode", "trinary")
    if mode not in _ROS_MODES:
        raise ValueError(f"{path}: mode must be one of {_ROS_MODES}, got {mode!r}")
    try:
        resolution = float(meta["resolution"])
        occupied_thresh = float(meta["occupied_thresh"])
        free_thresh = float(meta["free_thresh"])
        negate = int(meta.get("negate", 0))
        origin = [float(v) for v in meta["origin"]]
    except (TypeError, ValueError):
        raise ValueError(
            f"{path}: resolution, thresholds, negate and origin must be numbers"
        ) from None
    if len(origin) != 3:
        raise ValueError(f"{path}: origin must be [x, y, yaw], got {meta['origin']!r}")
    ros_maps.require_no_yaw(origin[2], str(path))
    if not 0.0 <= free_thresh <= occupied_thresh <= 1.0:
        raise ValueError(
            f"{path}: need 0 <= free_thresh <= occupied_thresh <= 1, "
            f"got {free_thresh} and {occupied_thresh}"
        )
    image = Path(str(meta["image"]))
    if not image.is_absolute():
        image = path.parent / image
    if not image.is_file():
        raise ValueError(f"{path}: image file {image} does not exist")
    gray = _read_gray(image)
    if mode == "raw":
        # Raw pixels are the occupancy in percent (255 unknown); thresholds apply to them / 100.
        value = np.where(gray >= 255.0, np.nan, gray / 100.0)
    else:
        value = gray / 255.0 if negate else (255.0 - gray) / 255.0
    occupied = value > occupied_thresh
    free = value < free_thresh
    unknown_cells = ~(occupied | free)
    obstacle = occupied | (unknown_cells & (unknown == "occupied"))
    try:
        return hapf_cpp.GridMap(obstacle, resolution=resolution, origin=(origin[0], origin[1]),
                                unknown=unknown_cells if unknown_cells.any() else None)
    except ValueError as error:
        raise ValueError(f"{path}: {error}") from None


__all__ = ["UNKNOWN_CHOICES", "load_costmap", "load_map", "load_scenarios", "save_map"]
