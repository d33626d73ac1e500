from __future__ import annotations

import math

import numpy as np
import pytest

import hapf


def test_grid_copies_and_normalises_occupancy():
    source = np.array([[0, 7, 0], [255, 0, 0]], dtype=np.uint8)
    grid = hapf.GridMap(source)
    source[0, 0] = 1  # the grid holds its own copy
    assert grid.shape == (2, 3) and grid.rows == 2 and grid.cols == 3
    assert grid.occupancy.dtype == np.bool_
    np.testing.assert_array_equal(grid.occupancy, [[False, True, False], [True, False, False]])
    assert grid.free_count() == 4


def test_occupancy_view_is_read_only_and_not_copied():
    grid = hapf.GridMap(np.eye(3, dtype=bool))
    view = grid.occupancy
    assert view.base is grid and not view.flags.writeable
    assert grid.occupancy.ctypes.data == view.ctypes.data
    with pytest.raises(ValueError):
        view[0, 1] = True


def test_bounds_and_free_checks():
    grid = hapf.GridMap(np.array([[0, 1], [0, 0]], dtype=bool))
    assert grid.in_bounds((1, 1)) and not grid.in_bounds((2, 0)) and not grid.in_bounds((0, -1))
    assert grid.is_free((0, 0)) and not grid.is_free((0, 1)) and not grid.is_free((5, 5))


def test_world_conversion_is_the_ros_map_frame():
    grid = hapf.GridMap(np.zeros((4, 5), bool), resolution=0.5, origin=(-1.0, 2.0))
    assert grid.resolution == 0.5 and grid.origin == (-1.0, 2.0)
    x, y = grid.cell_to_world((1, 3))
    assert (x, y) == (-1.0 + 3.5 * 0.5, 2.0 + 2.5 * 0.5)  # y grows upward from the bottom row
    assert grid.world_to_cell(x, y) == (1, 3)
    assert grid.world_to_cell(-1.0, 2.0) == (3, 0)  # the origin is the lower-left corner
    with pytest.raises(IndexError, match=r"world point \(-1, 4\) is off the map: x in \[-1, 1.5\)"):
        grid.world_to_cell(-1.0, 4.0)
    with pytest.raises(IndexError):
        grid.world_to_cell(-1.0 + 5 * 0.5, 2.0)
    with pytest.raises(IndexError):
        grid.cell_to_world((4, 0))
    with pytest.raises(ValueError, match="NaN"):
        grid.world_to_cell(math.nan, 0.0)


def test_round_trip_every_cell(rng):
    grid = hapf.GridMap(np.zeros((7, 9), bool), resolution=0.05, origin=(3.2, -1.7))
    for row in range(7):
        for col in range(9):
            assert grid.world_to_cell(*grid.cell_to_world((row, col))) == (row, col)


@pytest.mark.parametrize(
    ("kwargs", "error", "words"),
    [
        ({"occupancy": np.zeros((0, 2), bool)}, ValueError, "empty"),
        ({"occupancy": np.zeros(3, bool)}, ValueError, "2-D"),
        ({"occupancy": np.zeros((2, 2), float)}, TypeError, "dtype"),
        ({"occupancy": np.zeros((2, 2), bool), "resolution": 0.0}, ValueError, "resolution"),
        ({"occupancy": np.zeros((2, 2), bool), "resolution": math.nan}, ValueError, "resolution"),
        ({"occupancy": np.zeros((2, 2), bool), "origin": (math.inf, 0.0)}, ValueError, "origin"),
    ],
)
def test_invalid_construction(kwargs, error, words):
    with pytest.raises(error, match=words):
        hapf.GridMap(**kwargs)


def test_options_are_keyword_only():
    with pytest.raises(TypeError):
        hapf.GridMap(np.zeros((2, 2), bool), 0.5)  # type: ignore[misc]


def test_repr():
    grid = hapf.GridMap(np.eye(2, dtype=bool), resolution=0.25, origin=(1.0, -2.0))
    assert repr(grid) == "GridMap(shape=(2, 2), obstacles=2, resolution=0.25, origin=(1.0, -2.0))"


def test_cell_arguments_are_checked():
    grid = hapf.GridMap(np.zeros((2, 2), bool))
    with pytest.raises(TypeError, match="cell"):
        grid.is_free((0.5, 1))
    with pytest.raises(TypeError, match="cell"):
        grid.in_bounds(3)
