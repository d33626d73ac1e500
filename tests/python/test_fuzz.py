"""Fuzzing with Hypothesis: the map loaders and the bindings' entry points on arbitrary
input. Each may return a valid result or raise ValueError, TypeError, IndexError or
MemoryError naming the problem; nothing else (no crash, no other exception, no hang).

The runs are seeded (derandomize) so that CI is repeatable; HAPF_FUZZ_EXAMPLES scales
how many inputs each property tries (default 2500, about 30 s in all on 2 cores).
"""

from __future__ import annotations

import io
import math
import os
import tempfile
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import hapf
from hapf import maps
from hapf.io import movingai

EXAMPLES = int(os.environ.get("HAPF_FUZZ_EXAMPLES", "2500"))
FUZZ = settings(max_examples=EXAMPLES, deadline=None, derandomize=True, database=None,
                suppress_health_check=list(HealthCheck))
ALLOWED = (ValueError, TypeError, IndexError, MemoryError)


def write(data: bytes, suffix: str) -> Path:
    fd, name = tempfile.mkstemp(suffix=suffix)
    with os.fdopen(fd, "wb") as f:
        f.write(data)
    return Path(name)


def load_or_refuse(path: Path, **kwargs) -> None:
    try:
        grid = maps.load_map(path, **kwargs)
    except ValueError as error:
        assert str(error), "an error message must say what is wrong"
        return
    finally:
        path.unlink(missing_ok=True)
    assert grid.occupancy.ndim == 2 and grid.occupancy.size > 0


# --- Map files.

MAP_HEADER = st.builds(
    lambda t, h, w, rows: f"type {t}\nheight {h}\nwidth {w}\nmap\n" + "\n".join(rows),
    st.sampled_from(["octile", "x"]),
    st.one_of(st.integers(-2, 12), st.just("abc")),
    st.one_of(st.integers(-2, 12), st.just("1e3")),
    st.lists(st.text(alphabet=".@TSWG \t", max_size=14), max_size=14),
)


@FUZZ
@given(text=st.one_of(MAP_HEADER, st.text(max_size=200)))
@example(text="type octile\nheight 2\nwidth 2\nmap\n..\n")  # too few rows
@example(text="type octile\nheight 0\nwidth 3\nmap\n")
def test_movingai_map_text(text):
    load_or_refuse(write(text.encode(), ".map"))


@FUZZ
@given(text=st.one_of(
    st.builds(lambda rows: "version 1\n" + "\n".join(rows),
              st.lists(st.lists(st.one_of(st.integers(-5, 50).map(str), st.text(max_size=4)),
                                max_size=10).map("\t".join), max_size=6)),
    st.text(max_size=200)))
def test_movingai_scenarios(text):
    path = write(text.encode(), ".scen")
    try:
        rows = movingai.read_scenarios(path)
        assert all(isinstance(r.optimal_length, float) for r in rows)
    except ValueError:
        pass
    finally:
        path.unlink()


def image_bytes(array: np.ndarray, fmt: str) -> bytes:
    from PIL import Image

    buffer = io.BytesIO()
    Image.fromarray(array).save(buffer, format=fmt)
    return buffer.getvalue()


@FUZZ
@given(
    pixels=hnp.arrays(np.uint8, hnp.array_shapes(min_dims=2, max_dims=2, max_side=12)),
    fmt=st.sampled_from(["PNG", "PPM"]),
    cut=st.integers(0, 400),
    flips=st.lists(st.tuples(st.integers(0, 400), st.integers(0, 255)), max_size=4),
)
def test_images_truncated_and_corrupted(pixels, fmt, cut, flips):
    data = bytearray(image_bytes(pixels, fmt))
    for at, value in flips:
        if at < len(data):
            data[at] = value
    data = bytes(data[: max(0, len(data) - cut)]) if cut % 3 == 0 else bytes(data)
    load_or_refuse(write(data, ".png" if fmt == "PNG" else ".pgm"))


@FUZZ
@given(data=st.binary(max_size=300), suffix=st.sampled_from([".png", ".pgm", ".npy", ".map"]))
def test_arbitrary_bytes(data, suffix):
    load_or_refuse(write(data, suffix))


YAML_VALUE = st.one_of(st.integers(-3, 300), st.floats(allow_nan=True, allow_infinity=True),
                       st.text(max_size=8), st.just("[0.0, 0.0, 0.0]"), st.just("[1, 2]"),
                       st.just("[a, b, c]"), st.just("{x: 1}"), st.just("trinary"),
                       st.just("raw"), st.just("scale"))


@FUZZ
@given(
    fields=st.dictionaries(st.sampled_from(["image", "resolution", "origin", "negate",
                                            "occupied_thresh", "free_thresh", "mode"]),
                           YAML_VALUE, max_size=7),
    keep_image=st.booleans(),
    unknown=st.sampled_from(["occupied", "free", "maybe"]),
)
def test_ros_yaml(fields, keep_image, unknown):
    folder = Path(tempfile.mkdtemp())
    image = folder / "m.pgm"
    image.write_bytes(image_bytes(np.array([[0, 254, 205]], dtype=np.uint8), "PPM"))
    if keep_image:
        fields = dict(fields, image="m.pgm")
    text = "".join(f"{k}: {v}\n" for k, v in fields.items())
    path = folder / "m.yaml"
    path.write_text(text)
    load_or_refuse(path, unknown=unknown)


# --- The bindings' array entry points.

DTYPES = [np.bool_, np.uint8, np.int8, np.int64, np.float32, np.float64, np.complex64, object]


def arrays():
    return st.builds(
        lambda dtype, shape, order, step: np.asarray(
            np.zeros(shape, dtype=dtype), order=order)[tuple(slice(None, None, step)
                                                            for _ in shape)],
        st.sampled_from(DTYPES),
        hnp.array_shapes(min_dims=0, max_dims=3, min_side=0, max_side=9),
        st.sampled_from(["C", "F"]),
        st.sampled_from([1, 2, -1]),
    )


CELLS = st.one_of(
    st.tuples(st.integers(-3, 12), st.integers(-3, 12)),
    st.tuples(st.floats(), st.integers(0, 3)),
    st.just((2**70, 0)), st.just(None), st.just("ab"), st.just((1,)), st.just((True, 1)),
)


def call(fn, *args, **kwargs):
    try:
        return fn(*args, **kwargs)
    except ALLOWED as error:
        assert str(error)
        return None


@FUZZ
@given(occupancy=arrays(), goal=CELLS)
def test_distance_transform_and_fields_on_any_array(occupancy, goal):
    d = call(hapf.distance_transform, occupancy)
    if d is not None:
        assert d.shape == occupancy.shape and (d >= 0).all()
    f = call(hapf.compute_fields, occupancy, goal)
    if f is not None:
        assert f.total.shape == occupancy.shape


PARAM_FLOATS = st.floats(allow_nan=True, allow_infinity=True, width=64)


@FUZZ
@given(
    grid=hnp.arrays(np.bool_, st.tuples(st.integers(1, 9), st.integers(1, 9))),
    potential=st.one_of(
        hnp.arrays(np.float64, st.tuples(st.integers(1, 9), st.integers(1, 9)),
                   elements=st.one_of(st.floats(-2, 1e6), st.sampled_from(
                       [math.nan, math.inf, -math.inf]))),
        hnp.arrays(np.float64, st.tuples(st.integers(1, 9), st.integers(1, 9)),
                   elements=st.floats(0, 100))),
    start=CELLS, goal=CELLS,
    model=st.sampled_from(["additive", "length_weighted", "trapezoid", "bogus"]),
    weight=PARAM_FLOATS, connectivity=st.sampled_from([4, 8, 6]),
)
def test_planners_on_any_input(grid, potential, start, goal, model, weight, connectivity):
    params = call(hapf.AStarParams, cost_model=model, potential_weight=weight,
                  connectivity=connectivity)
    result = call(hapf.plan_astar, grid, potential, start, goal, params)
    if result is not None and result.status.name == "REACHED":
        path = result.path
        assert tuple(path[0]) == tuple(start) and tuple(path[-1]) == tuple(goal)
        assert not grid[path[:, 0], path[:, 1]].any()
        assert math.isfinite(result.cost)
    fields = call(hapf.compute_fields, grid, goal)
    if fields is not None:
        apf = call(hapf.plan_apf, fields, start, goal, hapf.ApfParams(max_iterations=50))
        if apf is not None:
            assert apf.iterations <= 50
    hybrid = call(hapf.plan_hybrid, grid, start, goal)
    if hybrid is not None and hybrid.status.name == "REACHED":
        assert hybrid.metrics.collision_free


@FUZZ
@example(values={"distance_offset": 2.2250738585072014e-308, "attractive_gain": 0.0,
                 "repulsive_gain": 0.0})  # found by this test: 1 / rho overflowed, 0 * inf = NaN
@example(values={"influence_distance": 2.225073858507e-311, "attractive_gain": 0.0,
                 "distance_offset": 2.225073858507e-311})  # found too: inf - inf = NaN
@given(values=st.dictionaries(
    st.sampled_from(["attractive_gain", "repulsive_gain", "influence_distance",
                     "distance_scale", "distance_offset"]), PARAM_FLOATS, max_size=5))
def test_field_params_accept_or_name_the_parameter(values):
    try:
        p = hapf.FieldParams(**values)
    except ValueError as error:
        assert any(name in str(error) for name in values)
        return
    f = hapf.compute_fields(np.eye(4, dtype=bool), (0, 3), p)
    assert not np.isnan(f.total).any()


def test_fuzz_budget_is_positive():
    # The harness must run inputs: a zero budget would make every property vacuous.
    assert EXAMPLES > 0
    pytest.importorskip("hypothesis")
