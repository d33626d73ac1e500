from __future__ import annotations

import numpy as np
import pytest
import yaml
from PIL import Image

import hapf


def map1_from_spec() -> np.ndarray:
    """Map 1 from its written specification, independently of the C++ construction."""
    r, c = np.indices((400, 600))
    occupancy = np.zeros((400, 600), bool)
    occupancy[299:400, 99:250] = True
    occupancy[149:200, 399:500] = True
    occupancy |= (r - 49) ** 2 + (c - 199) ** 2 < 50**2
    occupancy |= (r - 299) ** 2 + (c - 399) ** 2 < 100**2
    return occupancy


def test_map1_matches_its_specification():
    m = hapf.paper_map(1)
    assert m.number == 1
    assert m.occupancy.shape == (400, 600)
    np.testing.assert_array_equal(m.occupancy, map1_from_spec())
    assert m.start == (350, 50) and m.goal == (50, 350)
    assert m.grid.is_free(m.start) and m.grid.is_free(m.goal)
    assert m.grid.resolution == 1.0
    assert repr(m) == "PaperMap(number=1, shape=(400, 600), start=(350, 50), goal=(50, 350))"


def map2_from_spec() -> np.ndarray:
    """Map 2 from maps/README.md."""
    r, c = np.indices((400, 600))
    occupancy = np.zeros((400, 600), bool)
    occupancy[130:160, 150:330] = True
    occupancy[130:310, 300:330] = True
    occupancy |= (r - 49) ** 2 + (c - 450) ** 2 < 40**2
    occupancy |= (r - 300) ** 2 + (c - 480) ** 2 < 60**2
    return occupancy


def test_map2_matches_its_specification():
    m = hapf.paper_map(2)
    np.testing.assert_array_equal(m.occupancy, map2_from_spec())
    assert m.start == (350, 50) and m.goal == (50, 350)
    assert m.grid.is_free(m.start) and m.grid.is_free(m.goal)


@pytest.mark.parametrize("number", [1, 2])
def test_map_files_in_maps_folder_match_builtin(repo, number):
    meta = yaml.safe_load((repo / "maps" / f"map{number}.yaml").read_text())
    assert meta["image"] == f"map{number}.pgm" and meta["resolution"] == 1.0
    assert meta["negate"] == 0
    pixels = np.asarray(Image.open(repo / "maps" / meta["image"]))
    # ROS trinary: occupancy probability (255 - p) / 255 above occupied_thresh is an obstacle.
    occupied = (255 - pixels.astype(float)) / 255.0 > meta["occupied_thresh"]
    np.testing.assert_array_equal(occupied, hapf.paper_map(number).occupancy)


@pytest.mark.parametrize("number", [0, 3, -1])
def test_unknown_map_number(number):
    with pytest.raises(ValueError, match="number"):
        hapf.paper_map(number)
