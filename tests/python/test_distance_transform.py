from __future__ import annotations

import itertools

import numpy as np
import pytest
from scipy import ndimage

import hapf
import hapf_cpp


def reference(occupancy: np.ndarray) -> np.ndarray:
    """scipy's exact EDT, with hapf's convention of +inf everywhere on a map without obstacles."""
    occupancy = occupancy.astype(bool)
    if not occupancy.any():
        return np.full(occupancy.shape, np.inf)
    return ndimage.distance_transform_edt(~occupancy)


def random_map(rng: np.random.Generator, rows: int, cols: int, density: float) -> np.ndarray:
    return rng.random((rows, cols)) < density


def test_random_maps_match_scipy(rng):
    # 240 maps, shapes 1x1 to 300x300, densities 0 to 50 %.
    shapes = [(1, 1), (1, 300), (300, 1), (300, 300)]
    shapes += [tuple(rng.integers(1, 301, size=2)) for _ in range(236)]
    for i, (rows, cols) in enumerate(shapes):
        density = 0.5 * i / (len(shapes) - 1)
        occupancy = random_map(rng, rows, cols, density)
        got = hapf.distance_transform(occupancy)
        np.testing.assert_allclose(got, reference(occupancy), rtol=0, atol=1e-9)


def test_every_small_shape_matches_scipy(rng):
    for rows, cols in itertools.product(range(1, 9), repeat=2):
        for density in (0.0, 0.05, 0.3, 0.7, 1.0):
            occupancy = random_map(rng, rows, cols, density)
            np.testing.assert_allclose(
                hapf.distance_transform(occupancy), reference(occupancy), rtol=0, atol=1e-9
            )


def test_sparse_obstacles_on_large_map_match_scipy(rng):
    # Few obstacles make long parabola envelopes: the hard case for the lower envelope.
    occupancy = np.zeros((517, 389), dtype=bool)
    occupancy[rng.integers(0, 517, size=5), rng.integers(0, 389, size=5)] = True
    np.testing.assert_allclose(
        hapf.distance_transform(occupancy), reference(occupancy), rtol=0, atol=1e-9
    )


def test_exact_values_on_hand_made_map():
    occupancy = np.zeros((4, 5), dtype=bool)
    occupancy[0, 0] = True
    want = np.hypot(*np.meshgrid(np.arange(4), np.arange(5), indexing="ij"))
    np.testing.assert_array_equal(hapf.distance_transform(occupancy), want)
    assert hapf.distance_transform(occupancy)[3, 4] == 5.0


def test_no_obstacle_is_inf_and_all_obstacle_is_zero():
    assert np.all(hapf.distance_transform(np.zeros((3, 7), bool)) == np.inf)
    assert np.all(hapf.distance_transform(np.ones((3, 7), bool)) == 0.0)


def test_uint8_nonzero_is_obstacle(rng):
    values = rng.integers(0, 256, size=(40, 50), dtype=np.uint8)
    values[values < 200] = 0
    np.testing.assert_array_equal(
        hapf.distance_transform(values), hapf.distance_transform(values != 0)
    )


@pytest.mark.parametrize(
    "view",
    [
        lambda a: a[::2, ::3],
        lambda a: a.T,
        lambda a: np.asfortranarray(a),
        lambda a: a[::-1, ::-1],
        lambda a: a[5:17, 3:],
    ],
    ids=["strided", "transposed", "fortran", "reversed", "sliced"],
)
def test_non_contiguous_inputs(rng, view):
    base = random_map(rng, 60, 45, 0.2)
    occupancy = view(base)
    np.testing.assert_array_equal(
        hapf.distance_transform(occupancy),
        hapf.distance_transform(np.ascontiguousarray(occupancy)),
    )


def test_c_contiguous_input_is_not_copied(rng):
    for dtype in (bool, np.uint8):
        occupancy = random_map(rng, 30, 20, 0.3).astype(dtype)
        assert hapf_cpp._occupancy_data_address(occupancy) == occupancy.ctypes.data
    # A view with strides cannot be read in place, so it is copied: a different address.
    strided = random_map(rng, 30, 20, 0.3)[::2]
    assert hapf_cpp._occupancy_data_address(strided) != strided.ctypes.data


def test_output_is_handed_over_without_copy():
    d = hapf.distance_transform(np.eye(5, dtype=bool))
    assert d.dtype == np.float64 and d.shape == (5, 5)
    assert d.flags.c_contiguous and d.flags.writeable
    # numpy does not own the memory: the C++ result does, through a capsule.
    assert not d.flags.owndata
    assert type(d.base).__name__ == "PyCapsule"


def test_input_is_not_modified(rng):
    occupancy = random_map(rng, 20, 20, 0.3)
    before = occupancy.copy()
    hapf.distance_transform(occupancy)
    np.testing.assert_array_equal(occupancy, before)


def test_read_only_input_is_accepted():
    occupancy = np.eye(4, dtype=bool)
    occupancy.setflags(write=False)
    assert hapf.distance_transform(occupancy)[0, 1] == 1.0


def test_nested_lists_are_array_like():
    np.testing.assert_array_equal(hapf.distance_transform([[True, False, False]]), [[0, 1, 2]])


@pytest.mark.parametrize(
    ("value", "error", "words"),
    [
        (np.zeros((3, 3), dtype=np.int64), TypeError, "bool or uint8"),
        (np.zeros((3, 3), dtype=np.float32), TypeError, "float32"),
        (np.zeros((3, 3), dtype=np.uint16), TypeError, "uint16"),
        ("not an array", TypeError, "bool or uint8"),
        (None, TypeError, "bool or uint8"),
        (np.zeros(5, dtype=bool), ValueError, "2-D"),
        (np.zeros((2, 2, 2), dtype=bool), ValueError, "2-D"),
        (np.array(True), ValueError, "2-D"),
        (np.zeros((0, 4), dtype=bool), ValueError, "empty"),
        (np.zeros((4, 0), dtype=np.uint8), ValueError, "empty"),
    ],
)
def test_invalid_input(value, error, words):
    with pytest.raises(error, match="occupancy") as info:
        hapf.distance_transform(value)
    assert words in str(info.value)


def test_keyword_argument():
    assert hapf.distance_transform(occupancy=np.ones((1, 1), bool))[0, 0] == 0.0
