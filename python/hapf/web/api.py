"""The JSON API behind ``hapf serve``, as plain functions of decoded request bodies.

Each handler takes the request's JSON object and returns JSON-ready data (or PNG bytes
for a field). Every malformed request raises :class:`ApiError` with a 4xx status and a
message naming the problem. The client names maps by the catalog's names and its own
upload ids only: no file-system path is ever taken from a request.
"""

from __future__ import annotations

import base64
import binascii
import io
import math
import tempfile
import threading
import time
import uuid
from collections import OrderedDict
from collections.abc import Mapping
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

import hapf_cpp
from hapf import planners
from hapf.maps import catalogue
from hapf.planning import plan as plan_on

#: The largest request body accepted, in bytes (uploads included).
MAX_BODY_BYTES = 8 << 20
#: The most cells a map may have, uploaded or edited (2000 x 2000).
MAX_CELLS = 4_000_000
#: Uploaded maps kept at once; the oldest is dropped first.
MAX_UPLOADS = 32
#: A plan's time limit in seconds unless the request sets one, and the most it may set.
DEFAULT_TIME_LIMIT = 5.0
MAX_TIME_LIMIT = 30.0
#: The fields /api/fields draws.
FIELDS = ("total", "repulsive", "attractive", "navigation")
#: Simulation steps returned at most (the episode runs to its end; frames are thinned).
MAX_FRAMES = 1500

Cell = tuple[int, int]


class ApiError(Exception):
    """A request the API refuses: an HTTP status (4xx) and a message naming the problem."""

    def __init__(self, status: int, message: str) -> None:
        super().__init__(message)
        self.status = status
        self.message = message


@dataclass(frozen=True)
class MapEntry:
    """A map the API serves: the grid, its start and goal (cells, or None) and its kind."""

    name: str
    kind: str
    grid: hapf_cpp.GridMap
    start: Cell | None
    goal: Cell | None


def _shipped(name: str) -> MapEntry:
    """A shipped map by its catalogue name (:mod:`hapf.maps.catalogue`), never a file."""
    try:
        grid, start, goal = catalogue.shipped_map(name)
    except ValueError:
        raise ApiError(404, f"unknown map {name!r}; GET /api/maps lists them") from None
    return MapEntry(name, catalogue.map_kind(name), grid, start, goal)


def map_names() -> list[str]:
    """Every shipped map's name: the built-in maps, the trap families, the scenario maps."""
    return catalogue.shipped_names()


class Uploads:
    """Uploaded maps by id, the newest MAX_UPLOADS of them, safe across threads."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._maps: OrderedDict[str, MapEntry] = OrderedDict()

    def add(self, entry: MapEntry) -> str:
        key = uuid.uuid4().hex[:12]
        with self._lock:
            self._maps[key] = MapEntry(f"upload:{key}", "upload", entry.grid, entry.start,
                                       entry.goal)
            while len(self._maps) > MAX_UPLOADS:
                self._maps.popitem(last=False)
        return key

    def get(self, key: Any) -> MapEntry:
        if not isinstance(key, str):
            raise ApiError(400, "upload must be an upload id (a string)")
        with self._lock:
            entry = self._maps.get(key)
        if entry is None:
            raise ApiError(404, f"unknown upload id {key!r} (uploads expire after "
                                f"{MAX_UPLOADS} newer ones)")
        return entry


UPLOADS = Uploads()


# Decoding the request's pieces, each refusing bad input by name.


def _object(body: Any) -> Mapping[str, Any]:
    if not isinstance(body, Mapping):
        raise ApiError(400, "the request body must be a JSON object")
    return body


def _known(body: Mapping[str, Any], allowed: tuple[str, ...], where: str) -> None:
    extra = sorted(set(body) - set(allowed))
    if extra:
        raise ApiError(400, f"{where}: unknown field(s) {', '.join(extra)}; "
                            f"allowed: {', '.join(allowed)}")


def _map_entry(body: Mapping[str, Any]) -> MapEntry:
    if ("map" in body) == ("upload" in body):
        raise ApiError(400, "give exactly one of map (a name from GET /api/maps) and "
                            "upload (an id)")
    if "upload" in body:
        return UPLOADS.get(body["upload"])
    name = body["map"]
    if not isinstance(name, str):
        raise ApiError(400, "map must be a map name (a string)")
    return _shipped(name)


def _decode_b64(text: Any, what: str) -> bytes:
    if not isinstance(text, str):
        raise ApiError(400, f"{what} must be a base64 string")
    try:
        return base64.b64decode(text, validate=True)
    except (binascii.Error, ValueError):
        raise ApiError(400, f"{what} is not valid base64") from None


def _grid(body: Mapping[str, Any]) -> tuple[MapEntry, hapf_cpp.GridMap]:
    """The map a request names, with its occupancy replaced by the request's edited one."""
    entry = _map_entry(body)
    if body.get("occupancy") is None:
        return entry, entry.grid
    raw = _decode_b64(body["occupancy"], "occupancy")
    rows, cols = entry.grid.shape
    if len(raw) != rows * cols:
        raise ApiError(400, f"occupancy must hold {rows} x {cols} = {rows * cols} bytes (one "
                            f"per cell, row-major), got {len(raw)}")
    occ = np.frombuffer(raw, dtype=np.uint8).reshape(rows, cols) != 0
    grid = hapf_cpp.GridMap(occ, resolution=entry.grid.resolution, origin=entry.grid.origin)
    return entry, grid


def _cell(body: Mapping[str, Any], key: str, grid: hapf_cpp.GridMap,
          default: Cell | None) -> Cell:
    value = body.get(key, default)
    if value is None:
        raise ApiError(400, f"{key} is required: a [row, col] cell")
    if (not isinstance(value, (list, tuple)) or len(value) != 2
            or not all(isinstance(v, int) and not isinstance(v, bool) for v in value)):
        raise ApiError(400, f"{key} must be a [row, col] pair of integers, got {value!r}")
    cell = (int(value[0]), int(value[1]))
    if not grid.in_bounds(cell):
        raise ApiError(400, f"{key} {list(cell)} is off the {grid.rows} x {grid.cols} map")
    return cell


def _params(body: Mapping[str, Any]) -> dict[str, Any]:
    params = body.get("params", {})
    if params is None:
        params = {}
    if not isinstance(params, Mapping):
        raise ApiError(400, "params must be a JSON object of run parameters")
    for key, value in params.items():
        if not isinstance(value, (int, float, str, bool)):
            raise ApiError(400, f"parameter {key} must be a number, a string or a boolean")
    try:
        planners.check_params(params)
    except ValueError as error:
        raise ApiError(400, str(error)) from None
    return dict(params)


def _finite(value: Any) -> Any:
    """JSON has no inf or NaN: they become None."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value




def _packed(mask: np.ndarray) -> str:
    """A bool grid as base64 of its row-major bits (numpy.packbits, most significant first)."""
    return base64.b64encode(np.packbits(np.asarray(mask, dtype=bool).ravel()).tobytes()).decode()


# The endpoints.


def maps() -> dict[str, Any]:
    """GET /api/maps: every shipped map's name and kind, with the limits of uploads."""
    out = []
    for name in map_names():
        e = _shipped(name)
        out.append({"name": name, "kind": e.kind, "rows": e.grid.rows, "cols": e.grid.cols,
                    "resolution": e.grid.resolution})
    from hapf.sim import METHODS

    return {"maps": out, "max_cells": MAX_CELLS, "max_body_bytes": MAX_BODY_BYTES,
            "methods": list(planners.methods()), "fields": list(FIELDS),
            "sim_methods": list(METHODS)}


def _describe(entry: MapEntry) -> dict[str, Any]:
    g = entry.grid
    occ = np.ascontiguousarray(np.asarray(g.occupancy, dtype=np.uint8))
    return {"name": entry.name, "kind": entry.kind, "rows": g.rows, "cols": g.cols,
            "resolution": g.resolution, "origin": list(g.origin),
            "start": None if entry.start is None else list(entry.start),
            "goal": None if entry.goal is None else list(entry.goal),
            "occupancy": base64.b64encode(occ.tobytes()).decode()}


def map_detail(name: str) -> dict[str, Any]:
    """GET /api/maps/{name}: the map's frame, start, goal and occupancy (base64, a byte a cell)."""
    if name.startswith("upload:"):
        return _describe(UPLOADS.get(name[7:]))
    return _describe(_shipped(name))


def upload(body: Any) -> dict[str, Any]:
    """POST /api/upload: an image (base64), alone or with its ROS map YAML (text)."""
    body = _object(body)
    _known(body, ("image", "yaml", "threshold"), "upload")
    image = _decode_b64(body.get("image"), "image")
    if not image:
        raise ApiError(400, "image is empty")
    from PIL import Image, UnidentifiedImageError

    try:
        with Image.open(io.BytesIO(image)) as im:
            width, height = im.size
            if width * height > MAX_CELLS:
                raise ApiError(413, f"the image has {width} x {height} = {width * height} "
                                    f"pixels, more than the limit of {MAX_CELLS} cells")
            fmt = (im.format or "PNG").lower()
    except (UnidentifiedImageError, OSError, Image.DecompressionBombError):
        raise ApiError(400, "image is not a readable image (PNG, PGM, BMP, ...)") from None
    from hapf.maps import load_map

    suffix = {"jpeg": ".jpg", "ppm": ".pgm"}.get(fmt, "." + fmt)
    with tempfile.TemporaryDirectory(prefix="hapf-upload-") as tmp:
        image_path = Path(tmp) / f"map{suffix}"
        image_path.write_bytes(image)
        try:
            if body.get("yaml") is None:
                threshold = body.get("threshold", 0.5)
                if not isinstance(threshold, (int, float)) or isinstance(threshold, bool):
                    raise ApiError(400, "threshold must be a number in (0, 1]")
                grid = load_map(image_path, threshold=float(threshold))
            else:
                grid = load_map(_ros_yaml(body["yaml"], image_path, tmp))
        except ValueError as error:
            # The loader names the temporary file: the client knows it as its upload.
            raise ApiError(400, str(error).replace(str(tmp) + "/", "")) from None
    key = UPLOADS.add(MapEntry("", "upload", grid, None, None))
    detail = _describe(UPLOADS.get(key))
    return {"upload": key, **detail}


def _ros_yaml(text: Any, image: Path, tmp: str) -> Path:
    """The client's map_server YAML, its image key pointed at the uploaded image."""
    import yaml

    if not isinstance(text, str):
        raise ApiError(400, "yaml must be the map's YAML text")
    try:
        meta = yaml.safe_load(text)
    except yaml.YAMLError as error:
        raise ApiError(400, f"yaml is not valid YAML: {error}") from None
    if not isinstance(meta, dict):
        raise ApiError(400, "yaml must be a mapping of map_server keys")
    # Why rewritten: the YAML names its image by path, and the server reads no path
    # that a client chose; the uploaded image takes its place.
    meta["image"] = image.name
    path = Path(tmp) / "map.yaml"
    path.write_text(yaml.safe_dump(meta))
    return path


def plan(body: Any) -> dict[str, Any]:
    """POST /api/plan: one plan with a registered method on a shipped or uploaded map."""
    body = _object(body)
    _known(body, ("map", "upload", "occupancy", "start", "goal", "method", "params",
                  "expanded"), "plan")
    entry, grid = _grid(body)
    start = _cell(body, "start", grid, entry.start)
    goal = _cell(body, "goal", grid, entry.goal)
    method = body.get("method", "hybrid")
    if not isinstance(method, str) or method not in planners.methods():
        raise ApiError(400, f"method must be one of {', '.join(planners.methods())}, "
                            f"got {method!r}")
    params = _params(body)
    time_limit = params.get("time_limit", DEFAULT_TIME_LIMIT)
    if (not isinstance(time_limit, (int, float)) or isinstance(time_limit, bool)
            or not 0 < time_limit <= MAX_TIME_LIMIT):
        raise ApiError(400, f"time_limit must be in (0, {MAX_TIME_LIMIT}] seconds")
    params["time_limit"] = float(time_limit)
    want_expanded = body.get("expanded", False)
    if not isinstance(want_expanded, bool):
        raise ApiError(400, "expanded must be true or false")
    if want_expanded:
        params["record_expanded"] = True
    t0 = time.perf_counter()
    try:
        result = plan_on(grid, start, goal, method=method, params=params)
    except (ValueError, IndexError, TypeError) as error:
        raise ApiError(400, str(error)) from None
    elapsed = time.perf_counter() - t0
    r = result.result
    out: dict[str, Any] = {
        **result.to_dict(),  # status, method, start, goal, path, path_xy, metrics
        "expansions": getattr(r, "expansions", None) if r is not None else None,
        "iterations": getattr(r, "iterations", None) if r is not None else None,
        "cost": _finite(float(r.cost)) if r is not None and hasattr(r, "cost") else None,
        "time_ms": 1e3 * elapsed,
    }
    stop = getattr(r, "stop_point", None)
    out["stop_point"] = None if stop is None else [float(stop[0]), float(stop[1])]
    expanded = getattr(r, "expanded", None)
    if want_expanded and expanded is not None and np.asarray(expanded).size:
        out["expanded"] = _packed(expanded)
    return out


def _field_values(body: Mapping[str, Any], grid: hapf_cpp.GridMap, goal: Cell,
                  which: str) -> np.ndarray:
    params = _params(body)
    try:
        if which == "navigation":
            nav = plan_on(grid, goal, goal, method="navfn",
                          params={**params, "time_limit": MAX_TIME_LIMIT})
            values = nav.result.cost_to_goal if nav.result is not None else None
            if values is None:
                raise ApiError(400, f"no navigation function: {nav.status.name}")
            return np.asarray(values, dtype=float)
        field_params = planners.HYBRID.field_params(params)
        occupancy = np.asarray(grid.occupancy)
        if which == "attractive":
            return np.asarray(hapf_cpp.compute_fields(occupancy, goal, field_params).attractive)
        # Why not compute_fields for these: it builds six grids (gradients too) for one.
        distance = hapf_cpp.distance_transform(occupancy)
        return np.asarray(hapf_cpp.potential_field(distance, goal, field_params,
                                                   attractive=which == "total"))
    except (ValueError, IndexError, TypeError) as error:
        raise ApiError(400, str(error)) from None


@lru_cache(maxsize=1)
def _viridis() -> np.ndarray:
    from matplotlib import colormaps

    return (colormaps["viridis"](np.linspace(0.0, 1.0, 256))[:, :3] * 255).astype(np.uint8)


def fields(body: Any) -> tuple[bytes, dict[str, str]]:
    """POST /api/fields: the chosen field as a PNG, with its colour scale in the headers.

    The finite values from their minimum to their 99th percentile map linearly onto
    viridis, higher values saturate, and cells where the field is infinite or undefined
    (obstacles) are black.
    """
    body = _object(body)
    _known(body, ("map", "upload", "occupancy", "goal", "field", "params"), "fields")
    entry, grid = _grid(body)
    goal = _cell(body, "goal", grid, entry.goal)
    which = body.get("field", "total")
    if which not in FIELDS:
        raise ApiError(400, f"field must be one of {', '.join(FIELDS)}, got {which!r}")
    values = _field_values(body, grid, goal, which)
    finite = np.isfinite(values)
    lo = float(values[finite].min()) if finite.any() else 0.0
    hi = float(np.percentile(values[finite], 99)) if finite.any() else 1.0
    span = hi - lo if hi > lo else 1.0
    index = np.zeros(values.shape, dtype=np.uint8)
    scaled = np.clip((values[finite] - lo) / span, 0.0, 1.0)
    index[finite] = np.round(scaled * 255).astype(np.uint8)
    rgb = _viridis()[index]
    rgb[~finite] = 0
    from PIL import Image

    buffer = io.BytesIO()
    Image.fromarray(rgb, "RGB").save(buffer, format="PNG", compress_level=1)
    headers = {"X-Field": which, "X-Field-Min": repr(lo), "X-Field-Max": repr(hi),
               "X-Field-Scale": "linear", "X-Field-Colormap": "viridis",
               "X-Field-Saturated": repr(float(np.mean(values[finite] > hi))
                                         if finite.any() else 0.0)}
    return buffer.getvalue(), headers


def simulate(body: Any) -> dict[str, Any]:
    """POST /api/simulate: one episode of a shipped dynamic scenario, frame by frame."""
    from hapf.sim import METHODS, load_scenario, run_episode

    body = _object(body)
    _known(body, ("scenario", "method", "seed"), "simulate")
    scenarios = catalogue.scenario_files()
    name = body.get("scenario")
    if isinstance(name, str) and not name.startswith("scenario:"):
        name = f"scenario:{name}"  # the bare name as well as the catalog's
    if not isinstance(name, str) or name not in scenarios:
        raise ApiError(400, f"scenario must be one of {', '.join(scenarios)}, got {name!r}")
    method = body.get("method", "hybrid-replan")
    if not isinstance(method, str) or method not in METHODS:
        raise ApiError(400, f"method must be one of {', '.join(METHODS)}, got {method!r}")
    seed = body.get("seed")
    if seed is not None and (not isinstance(seed, int) or isinstance(seed, bool) or seed < 0):
        raise ApiError(400, "seed must be a non-negative integer")
    scenario = load_scenario(scenarios[name], seed=seed)
    t0 = time.perf_counter()
    episode = run_episode(scenario, method, record_plans=True)
    elapsed = time.perf_counter() - t0
    grid = scenario.grid
    by_step: dict[int, list[dict[str, Any]]] = {}
    for row in episode.obstacles:
        by_step.setdefault(int(row["step"]), []).append(
            {k: row[k] for k in ("id", "shape", "x", "y", "radius", "width", "height", "in_map")})
    stride = max(1, math.ceil(len(episode.steps) / MAX_FRAMES))
    frames = []
    last_plan: list[list[float]] | None = None
    for i, step in enumerate(episode.steps):
        if i % stride and i != len(episode.steps) - 1:
            continue
        k = int(step["step"])
        plan_rc = episode.plans[k - 1] if 0 < k <= len(episode.plans) else None
        plan_xy = None
        if plan_rc is not None and len(plan_rc):
            xy = grid.cells_to_world(np.asarray(plan_rc, dtype=float))
            plan_xy = np.asarray(xy).round(3).tolist()
        frame = {"step": k, "t": step["t"], "x": step["x"], "y": step["y"],
                 "clearance": _finite(step["clearance"]), "obstacles": by_step.get(k, [])}
        if plan_xy != last_plan:
            frame["plan"] = plan_xy  # only when it changed: the page keeps the last one
            last_plan = plan_xy
        frames.append(frame)
    metrics = {k: _finite(v) if isinstance(v, float) else v for k, v in episode.metrics.items()}
    occ = np.ascontiguousarray(np.asarray(grid.occupancy, dtype=np.uint8))
    return {"status": episode.status, "method": method, "scenario": name, "metrics": metrics,
            "map": {"rows": grid.rows, "cols": grid.cols, "resolution": grid.resolution,
                    "origin": list(grid.origin),
                    "occupancy": base64.b64encode(occ.tobytes()).decode()},
            "robot_radius": scenario.robot_radius, "goal": list(scenario.goal),
            "sensor_range": scenario.sensor_range, "frames": frames, "time_ms": 1e3 * elapsed}
