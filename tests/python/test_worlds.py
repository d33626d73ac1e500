"""Gazebo worlds as maps (hapf.load_world): hand-written SDF files with known cells, an
oracle for turned boxes, the poses Gazebo would give, refusals, and the BARN worlds."""

from __future__ import annotations

import gzip
import math
import os
import re
from pathlib import Path

import numpy as np
import pytest

import hapf
from hapf import sim
from hapf.io.worlds import WorldShapes, rasterise_shapes, read_world_shapes
from hapf.sim.world import World

DATA = Path(__file__).parent / "data" / "barn"
SHARED_BARN = Path(os.environ.get("HAPF_SHARED", Path(__file__).resolve().parents[3] / "shared")) \
    / "benchmarks" / "barn"


def _collision(name: str, geometry: str, pose: str = "0 0 0 0 0 0") -> str:
    return (f"<collision name='{name}'><pose>{pose}</pose><geometry>{geometry}</geometry>"
            "</collision>")


def _model(name: str, collisions: str, pose: str = "0 0 0 0 0 0", static: bool = True,
           link_pose: str = "0 0 0 0 0 0") -> str:
    return (f"<model name='{name}'><static>{int(static)}</static><pose frame=''>{pose}</pose>"
            f"<link name='link'><pose>{link_pose}</pose>{collisions}</link></model>")


def _world(tmp_path: Path, body: str, name: str = "w.world", state: str = "") -> Path:
    text = (f"<?xml version='1.0'?><sdf version='1.6'><world name='default'>{body}"
            f"{state}</world></sdf>")
    path = tmp_path / name
    path.write_bytes(gzip.compress(text.encode()) if name.endswith(".gz") else text.encode())
    return path


BOX = "<box><size>{} {} 1</size></box>"
CYL = "<cylinder><radius>{}</radius><length>1</length></cylinder>"
GROUND = _model("ground_plane", _collision("c", "<plane><normal>0 0 1</normal></plane>"))


def test_a_box_and_a_cylinder_give_exactly_their_cells(tmp_path):
    # A 0.3 x 0.1 m box from (0, 0) to (0.3, 0.1), at 0.1 m cells with a 0.1 m margin:
    # the grid is 3 x 5 from (-0.1, -0.1), and the box covers the middle row's cells 1-3.
    path = _world(tmp_path, GROUND + _model("b", _collision("c", BOX.format(0.3, 0.1)),
                                             pose="0.15 0.05 0 0 0 0"))
    grid = hapf.load_world(path, resolution=0.1, margin=0.1)
    assert isinstance(grid, hapf.WorldMap) and isinstance(grid, hapf.GridMap)
    assert grid.shape == (3, 5) and grid.origin == pytest.approx((-0.1, -0.1))
    expected = np.zeros((3, 5), dtype=bool)
    expected[1, 1:4] = True
    np.testing.assert_array_equal(grid.occupancy, expected)
    np.testing.assert_allclose(grid.shapes.boxes, [[0.15, 0.05, 0.3, 0.1, 0.0]])
    # A cylinder of radius 0.12 centred on a cell corner (0.2, 0.2) overlaps the four
    # squares about the corner and the four beside them whose nearest edge is 0.1 away;
    # the diagonal squares are sqrt(2) 0.1 = 0.141 away, out of reach.
    path = _world(tmp_path, _model("c", _collision("c", CYL.format(0.12)), pose="0.2 0.2 0 0 0 0"),
                  name="c.world.gz")
    grid = hapf.load_world(path, resolution=0.1, margin=0.08)
    assert grid.shape == (4, 4) and grid.origin == pytest.approx((0.0, 0.0))
    expected = np.zeros((4, 4), dtype=bool)
    expected[0:4, 1:3] = True
    expected[1:3, 0:4] = True
    np.testing.assert_array_equal(grid.occupancy, expected)
    assert grid.shapes.names == ("c/link/c",)


def _clip_area(square: np.ndarray, polygon: np.ndarray) -> float:
    """The area of a square clipped by a convex polygon (Sutherland-Hodgman): the oracle."""
    out = [tuple(p) for p in square]
    for i in range(len(polygon)):
        a, b = polygon[i], polygon[(i + 1) % len(polygon)]
        edge = b - a
        inside = [edge[0] * (p[1] - a[1]) - edge[1] * (p[0] - a[0]) >= 0 for p in out]
        clipped = []
        for j, p in enumerate(out):
            q = out[(j + 1) % len(out)]
            if inside[j]:
                clipped.append(p)
            if inside[j] != inside[(j + 1) % len(out)]:
                dp = (p[0] - a[0], p[1] - a[1])
                dq = (q[0] - a[0], q[1] - a[1])
                cp = edge[0] * dp[1] - edge[1] * dp[0]
                cq = edge[0] * dq[1] - edge[1] * dq[0]
                t = cp / (cp - cq)
                clipped.append((p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
        out = clipped
        if not out:
            return 0.0
    xs, ys = np.array(out).T
    return 0.5 * abs(float(np.dot(xs, np.roll(ys, 1)) - np.dot(ys, np.roll(xs, 1))))


@pytest.mark.parametrize("seed", range(6))
def test_turned_boxes_cover_the_cells_they_overlap_and_no_other(seed):
    rng = np.random.default_rng(seed)
    boxes = np.column_stack([rng.uniform(0.8, 1.2, 3), rng.uniform(0.8, 1.2, 3),
                             rng.uniform(0.1, 0.9, 3), rng.uniform(0.05, 0.6, 3),
                             rng.uniform(-math.pi, math.pi, 3)])
    shapes = WorldShapes(boxes=boxes)
    res, rows, cols = 0.1, 20, 20
    occ = rasterise_shapes(shapes, rows, cols, res, (0.0, 0.0))
    corners = hapf.io.worlds.box_corners(boxes)
    for r in range(rows):
        for c in range(cols):
            x0, y0 = c * res, (rows - 1 - r) * res
            square = np.array([[x0, y0], [x0 + res, y0], [x0 + res, y0 + res], [x0, y0 + res]])
            area = max(_clip_area(square, poly) for poly in corners)
            if area > 1e-9:
                assert occ[r, c], (r, c, area)
            elif area == 0.0:
                assert not occ[r, c], (r, c)


def test_poses_compose_and_a_state_pose_wins(tmp_path):
    # The model turned 90 degrees at (2, 1); its link 1 m ahead (so at (2, 2)), the
    # collision 0.5 m to the link's left (so at (1.5, 2)), the box turned with them.
    body = _model("m", _collision("c", BOX.format(0.4, 0.2), pose="0 0.5 0 0 0 0"),
                  pose=f"2 1 0 0 0 {math.pi / 2}", link_pose="1 0 0 0 0 0")
    shapes = read_world_shapes(_world(tmp_path, body))
    np.testing.assert_allclose(shapes.boxes, [[1.5, 2.0, 0.4, 0.2, math.pi / 2]], atol=1e-12)
    np.testing.assert_allclose(shapes.axis_aligned_boxes(), [[1.5, 2.0, 0.2, 0.4]], atol=1e-12)
    # Gazebo places a model where the world's <state> says, not where <model> does.
    state = ("<state world_name='default'><model name='m'><pose frame=''>5 5 0 0 0 0</pose>"
             "</model></state>")
    shapes = read_world_shapes(_world(tmp_path, body, name="s.world", state=state))
    # (the link 1 m ahead of (5, 5), the collision 0.5 m to its left: (6, 5.5))
    np.testing.assert_allclose(shapes.boxes, [[6.0, 5.5, 0.4, 0.2, 0.0]], atol=1e-12)
    # A sphere is its disc at the centre; a model that is not static is no part of the map.
    sphere = _collision("c", "<sphere><radius>0.3</radius></sphere>")
    body = (_model("s", sphere, pose="1 2 0.3 1 1 0")
            + _model("robot", _collision("c", CYL.format(0.2)), static=False))
    shapes = read_world_shapes(_world(tmp_path, body, name="sp.world"))
    np.testing.assert_allclose(shapes.discs, [[1.0, 2.0, 0.3]])
    assert len(shapes.boxes) == 0 and len(shapes) == 1


@pytest.mark.parametrize("body, message", [
    ("<include><uri>model://jackal</uri></include>", r"<include> \(model://jackal\)"),
    (_model("m", _collision("c", "<mesh><uri>a.dae</uri></mesh>")), r"'m/link/c'.*'mesh'"),
    (_model("m", _collision("c", CYL.format(-1))), "cylinder radius '-1' must be"),
    (_model("m", _collision("c", BOX.format(1, 1)), pose="0 0 0 0.5 0 0"), "tilted box"),
    (_model("m", _collision("c", BOX.format(1, 1)), pose="0 0 x 0 0 0"), "not six numbers"),
    (GROUND, "no static collision shape"),
])
def test_what_it_cannot_take_is_refused_by_name(tmp_path, body, message):
    with pytest.raises(ValueError, match=message):
        hapf.load_world(_world(tmp_path, body))


def test_bad_files_and_arguments_get_a_value_error(tmp_path):
    with pytest.raises(ValueError, match="no such world file"):
        hapf.load_world(tmp_path / "none.world")
    (tmp_path / "bad.world").write_text("<sdf><world>")
    with pytest.raises(ValueError, match="not an XML world file"):
        hapf.load_world(tmp_path / "bad.world")
    (tmp_path / "bad.world.gz").write_bytes(b"not gzip")
    with pytest.raises(ValueError, match="cannot read"):
        hapf.load_world(tmp_path / "bad.world.gz")
    good = _world(tmp_path, _model("b", _collision("c", BOX.format(1, 1))), name="g.world")
    for kw, name in (({"resolution": 0.0}, "resolution"), ({"margin": -1.0}, "margin"),
                     ({"resolution": math.nan}, "resolution")):
        with pytest.raises(ValueError, match=name):
            hapf.load_world(good, **kw)


def test_load_map_and_scenarios_read_world_files():
    grid = hapf.load_map(DATA / "worlds" / "world_0.world.gz")
    assert isinstance(grid, hapf.WorldMap) and grid.resolution == 0.05
    text = gzip.decompress((DATA / "worlds" / "world_0.world.gz").read_bytes()).decode()
    cylinders = len(re.findall(r"<collision name=[^>]*>\s*<geometry>\s*<cylinder>", text))
    assert len(grid.shapes) == len(grid.shapes.discs) == cylinders == 209
    # BARN's obstacles are cylinders of 0.075 m on a 0.15 m lattice (its README).
    np.testing.assert_allclose(grid.shapes.discs[:, 2], 0.075)
    lattice = (grid.shapes.discs[:, :2] - [-0.075, 0.075]) / 0.15
    np.testing.assert_allclose(lattice, np.round(lattice), atol=1e-6)
    # Every cell whose centre lies in a cylinder is occupied, and the start is free.
    centres = grid.cells_to_world(np.argwhere(np.ones(grid.shape, bool)).astype(float))
    d = np.min(np.linalg.norm(centres[:, None] - grid.shapes.discs[None, :, :2], axis=2)
               - grid.shapes.discs[None, :, 2], axis=1).reshape(grid.shape)
    assert np.asarray(grid.occupancy)[d < 0].all()
    assert not grid.occupancy[grid.world_to_cell(-2.25, 3.0)]


def test_the_simulator_collides_against_the_worlds_true_shapes(tmp_path):
    world = DATA / "worlds" / "world_0.world.gz"
    scenario = sim.parse_scenario({
        "map": str(world), "robot": {"preset": "jackal"}, "start": [-2.25, 3.0, 1.57],
        "goal": [-2.25, 4.5], "dt": 0.1, "time_limit": 10,
        "sensor": {"type": "lidar", "beams": 720, "fov": 4.71238898038469, "range_min": 0.1,
                   "range_max": 30.0, "noise_std": 0.0},
    }, base=tmp_path)
    w = World(scenario)
    grid = scenario.grid
    # The truth holds the 209 cylinders as discs and none of the map's cells.
    assert len(w.static_discs) == 209 and not np.asarray(w.truth_grid.occupancy).any()
    np.testing.assert_allclose(w.shapes()[0], grid.shapes.discs)
    # A footprint's clearance is the exact distance to the nearest cylinder, not to a cell.
    import hapf_cpp

    disc = hapf_cpp.Footprint.disc(0.1)
    x, y, r = grid.shapes.discs[np.argmin(np.hypot(grid.shapes.discs[:, 0] + 2.25,
                                                   grid.shapes.discs[:, 1] - 3.0))]
    probe = (x + r + 0.1 + 0.03, y, 0.0)
    exact = min(np.hypot(grid.shapes.discs[:, 0] - probe[0], grid.shapes.discs[:, 1] - probe[1])
                - grid.shapes.discs[:, 2]) - 0.1
    assert w.scene.clearance(disc, probe, reach=1.0) == pytest.approx(exact, abs=1e-9)
    # The lidar sees the cylinders: a beam at a cylinder's centre ends on its surface.
    sensor = (x + 1.0, y, math.pi)
    params = hapf_cpp.LidarParams(beams=3, fov=0.02, range_min=0.1, range_max=30.0)
    ranges = w.scene.scan(sensor, params)
    assert ranges[1] == pytest.approx(1.0 - r, abs=1e-9)


@pytest.mark.skipif(not (SHARED_BARN / "worlds").is_dir(),
                    reason="the shared BARN worlds are absent")
def test_every_shared_barn_world_loads_with_its_cylinders():
    files = sorted((SHARED_BARN / "worlds").glob("world_*.world.gz"))
    assert len(files) >= 250
    for path in files:
        grid = hapf.load_map(path)
        text = gzip.decompress(path.read_bytes()).decode()
        cylinders = len(re.findall(r"<collision name=[^>]*>\s*<geometry>\s*<cylinder>", text))
        assert len(grid.shapes) == len(grid.shapes.discs) == cylinders, path.name
        assert not grid.occupancy[grid.world_to_cell(-2.25, 3.0)], path.name
