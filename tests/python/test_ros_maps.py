"""Real robots' maps: the ROS map frame, OccupancyGrid messages, bags, round trips."""

from __future__ import annotations

import math
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

import hapf
from hapf.io import ros_maps


def write_ros_map(folder: Path, pixels: np.ndarray, resolution: float, origin: str) -> Path:
    from PIL import Image

    Image.fromarray(pixels.astype(np.uint8), mode="L").save(folder / "m.pgm")
    (folder / "m.yaml").write_text(f"image: m.pgm\nresolution: {resolution}\norigin: {origin}\n"
                                   "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
    return folder / "m.yaml"


def test_a_yaml_map_places_its_obstacles_in_the_ros_frame(tmp_path):
    pixels = np.full((6, 8), 254)
    pixels[1, 6] = 0  # image row 1 (second from the top), column 6
    pixels[5, 0] = 0  # the bottom-left pixel
    pixels[0, 0] = 205  # unknown
    grid = hapf.load_map(write_ros_map(tmp_path, pixels, 0.5, "[-2.0, -1.0, 0.0]"))
    # Centre of (1, 6): x = -2 + 6.5 * 0.5, y = -1 + (6 - 1 - 0.5) * 0.5.
    assert grid.cell_to_world((1, 6)) == (1.25, 1.25)
    assert grid.world_to_cell(1.25, 1.25) == (1, 6) and grid.occupancy[1, 6]
    assert grid.world_to_cell(-2.0, -1.0) == (5, 0) and grid.occupancy[5, 0]  # origin corner
    assert grid.world_to_cell(-2.0 + 0.49, -1.0 + 2.99) == (0, 0)  # top-left pixel
    assert grid.unknown[0, 0] and grid.unknown.sum() == 1 and grid.occupancy[0, 0]
    with pytest.raises(IndexError, match="off the map"):
        grid.world_to_cell(2.0, 0.0)  # x = -2 + 8 * 0.5 is the far edge


def test_the_robot_of_the_issue_lands_on_row_193():
    grid = hapf.GridMap(np.zeros((384, 384), bool), resolution=0.05, origin=(-10.0, -10.0))
    assert grid.world_to_cell(-2.0, -0.5) == (193, 160)


def test_world_coordinates_survive_save_and_load(tmp_path):
    rng = np.random.default_rng(3)
    occupancy = rng.random((9, 13)) < 0.3
    unknown = rng.random((9, 13)) < 0.1
    grid = hapf.GridMap(occupancy | unknown, resolution=0.05, origin=(-3.2, 7.15),
                        unknown=unknown)
    back = hapf.load_map(hapf.save_map(grid, tmp_path / "copy.yaml"))
    assert np.array_equal(back.occupancy, grid.occupancy)
    assert np.array_equal(back.unknown, unknown)
    assert back.origin == grid.origin and back.resolution == grid.resolution
    for cell in [(0, 0), (8, 12), (4, 7)]:
        assert back.cell_to_world(cell) == grid.cell_to_world(cell)
        assert back.world_to_cell(*grid.cell_to_world(cell)) == cell


def test_a_rotated_map_is_refused_not_misplaced(tmp_path):
    with pytest.raises(ValueError, match=r"yaw of 0\.5"):
        hapf.load_map(write_ros_map(tmp_path, np.full((3, 3), 254), 0.1, "[0.0, 0.0, 0.5]"))


def occupancy_grid(data, width, height, resolution=0.5, origin=(-1.0, 2.0), yaw=0.0):
    q = SimpleNamespace(x=0.0, y=0.0, z=math.sin(yaw / 2), w=math.cos(yaw / 2))
    pose = SimpleNamespace(position=SimpleNamespace(x=origin[0], y=origin[1], z=0.0), orientation=q)
    info = SimpleNamespace(width=width, height=height, resolution=resolution, origin=pose)
    return SimpleNamespace(info=info, data=np.asarray(data, dtype=np.int8))


def test_an_occupancy_grid_is_bottom_up_with_map_server_thresholds():
    # Bottom row first: (0, 100, -1), then (65, 66, 19), then the top row (20, 0, 0).
    msg = occupancy_grid([0, 100, -1, 65, 66, 19, 20, 0, 0], 3, 3)
    grid = ros_maps.occupancy_grid_to_map(msg)
    assert grid.occupancy.astype(int).tolist() == [[1, 0, 0], [1, 1, 0], [0, 1, 1]]
    # 65 % is not above 0.65 and 20 % not below 0.196: both unknown, like -1.
    assert grid.unknown.astype(int).tolist() == [[1, 0, 0], [1, 0, 0], [0, 0, 1]]
    free = ros_maps.occupancy_grid_to_map(msg, unknown="free")
    assert free.occupancy.astype(int).tolist() == [[0, 0, 0], [0, 1, 0], [0, 1, 0]]
    assert grid.origin == (-1.0, 2.0) and grid.world_to_cell(-1.0, 2.0) == (2, 0)
    with pytest.raises(ValueError, match="yaw"):
        ros_maps.occupancy_grid_to_map(occupancy_grid([0] * 4, 2, 2, yaw=0.3))
    with pytest.raises(ValueError, match="4 cells for width 3"):
        ros_maps.occupancy_grid_to_map(occupancy_grid([0] * 4, 3, 2))


def grid_message(ts, data, width, height, resolution, origin, ros1):
    t = ts.types
    stamp = t["builtin_interfaces/msg/Time"](sec=1, nanosec=0)
    header = (t["std_msgs/msg/Header"](seq=0, stamp=stamp, frame_id="map") if ros1
              else t["std_msgs/msg/Header"](stamp=stamp, frame_id="map"))
    pose = t["geometry_msgs/msg/Pose"](
        position=t["geometry_msgs/msg/Point"](x=origin[0], y=origin[1], z=0.0),
        orientation=t["geometry_msgs/msg/Quaternion"](x=0.0, y=0.0, z=0.0, w=1.0))
    info = t["nav_msgs/msg/MapMetaData"](map_load_time=stamp, resolution=resolution,
                                         width=width, height=height, origin=pose)
    return t["nav_msgs/msg/OccupancyGrid"](header=header, info=info,
                                           data=np.asarray(data, dtype=np.int8))


MSGTYPE = "nav_msgs/msg/OccupancyGrid"


def write_bag(path: Path, ros1: bool) -> None:
    """Two maps on /map (the later one is the one to load) and one on /other."""
    pytest.importorskip("rosbags")
    from rosbags.typesys import Stores, get_typestore

    if ros1:
        from rosbags.rosbag1 import Writer

        ts, serialize, writer = get_typestore(Stores.ROS1_NOETIC), "serialize_ros1", Writer(path)
    else:
        from rosbags.rosbag2 import Writer

        ts, serialize = get_typestore(Stores.ROS2_HUMBLE), "serialize_cdr"
        writer = Writer(path, version=9)
    with writer as w:
        maps = w.add_connection("/map", MSGTYPE, typestore=ts)
        other = w.add_connection("/other", MSGTYPE, typestore=ts)
        old = grid_message(ts, [100] * 6, 3, 2, 0.1, (0.0, 0.0), ros1)
        new = grid_message(ts, [0, 100, -1, 0, 0, 0], 3, 2, 0.5, (-1.0, 2.0), ros1)
        w.write(maps, 10, getattr(ts, serialize)(old, MSGTYPE))
        w.write(other, 15, getattr(ts, serialize)(old, MSGTYPE))
        w.write(maps, 20, getattr(ts, serialize)(new, MSGTYPE))


@pytest.mark.parametrize("ros1", [True, False], ids=["ros1-bag", "ros2-bag"])
def test_load_map_reads_the_latest_grid_of_a_bag(tmp_path, ros1):
    path = tmp_path / ("run.bag" if ros1 else "run2")
    write_bag(path, ros1)
    grid = hapf.load_map(path, topic="/map")
    assert grid.shape == (2, 3) and grid.resolution == 0.5 and grid.origin == (-1.0, 2.0)
    assert grid.occupancy.astype(int).tolist() == [[0, 0, 0], [0, 1, 1]]
    assert grid.unknown.astype(int).tolist() == [[0, 0, 0], [0, 0, 1]]
    assert hapf.load_map(path, topic="/map", unknown="free").occupancy.sum() == 1
    with pytest.raises(ValueError, match=r"no nav_msgs/OccupancyGrid on '/scan'.*/map"):
        hapf.load_map(path, topic="/scan")


def test_the_top_level_names():
    from hapf import maps

    assert hapf.load_map is maps.load_map and hapf.save_map is maps.save_map
    assert hapf.load_scenarios is maps.load_scenarios
