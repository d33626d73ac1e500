from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

import hapf
from hapf import maps
from hapf.experiments import movingai_check


def write_ros(tmp_path, pixels, **meta):
    image = tmp_path / meta.pop("image_name", "m.pgm")
    Image.fromarray(np.asarray(pixels, dtype=np.uint8), mode="L").save(image)
    fields = {"image": image.name, "resolution": 0.05, "origin": "[1.0, -2.0, 0.0]",
              "negate": 0, "occupied_thresh": 0.65, "free_thresh": 0.196, "mode": "trinary"}
    fields.update(meta)
    text = "".join(f"{k}: {v}\n" for k, v in fields.items() if v is not None)
    path = tmp_path / "m.yaml"
    path.write_text(text)
    return path


PIXELS = [[0, 254, 205], [255, 100, 0]]  # occupied, free, unknown / free, occupied, occupied


def test_ros_trinary_with_unknown_option(tmp_path):
    path = write_ros(tmp_path, PIXELS)
    grid = maps.load_map(path)
    assert grid.resolution == 0.05 and grid.origin == (1.0, -2.0)
    np.testing.assert_array_equal(grid.occupancy, [[1, 0, 1], [0, 1, 1]])
    free_unknown = maps.load_map(path, unknown="free")
    # 205 and 100 lie between the thresholds (occupancy 0.196 and 0.608): unknown.
    np.testing.assert_array_equal(free_unknown.occupancy, [[1, 0, 0], [0, 0, 1]])
    with pytest.raises(ValueError, match="unknown"):
        maps.load_map(path, unknown="maybe")


def test_ros_negate_and_modes(tmp_path):
    negated = maps.load_map(write_ros(tmp_path, PIXELS, negate=1))
    # negate: occupancy = p / 255, so white is occupied and black free.
    np.testing.assert_array_equal(negated.occupancy, [[0, 1, 1], [1, 1, 0]])
    scale = maps.load_map(write_ros(tmp_path, PIXELS, mode="scale"))
    np.testing.assert_array_equal(scale.occupancy, [[1, 0, 1], [0, 1, 1]])
    raw = maps.load_map(write_ros(tmp_path, [[0, 100, 255], [50, 70, 10]], mode="raw"))
    # raw: the pixel is the occupancy in percent; 255 is unknown.
    np.testing.assert_array_equal(raw.occupancy, [[0, 1, 1], [1, 1, 0]])


def test_round_trip_through_ros_pair(tmp_path, rng):
    occupancy = rng.random((37, 53)) < 0.3
    grid = hapf.GridMap(occupancy, resolution=0.1, origin=(-3.5, 2.25))
    path = maps.save_map(grid, tmp_path / "out.yaml")
    assert (tmp_path / "out.pgm").is_file()
    back = maps.load_map(path)
    np.testing.assert_array_equal(back.occupancy, occupancy)
    assert back.resolution == 0.1 and back.origin == (-3.5, 2.25)


@pytest.mark.parametrize("suffix", [".npy", ".png", ".pgm"])
def test_round_trip_other_formats(tmp_path, rng, suffix):
    occupancy = rng.random((20, 30)) < 0.4
    path = maps.save_map(hapf.GridMap(occupancy), tmp_path / f"grid{suffix}")
    np.testing.assert_array_equal(maps.load_map(path).occupancy, occupancy)


def test_plain_image_threshold(tmp_path):
    path = tmp_path / "gray.png"
    Image.fromarray(np.array([[0, 100, 200, 255]], dtype=np.uint8)).save(path)
    np.testing.assert_array_equal(maps.load_map(path).occupancy, [[1, 1, 0, 0]])
    np.testing.assert_array_equal(maps.load_map(path, threshold=0.3).occupancy, [[1, 0, 0, 0]])
    rgb = tmp_path / "rgb.png"
    Image.fromarray(np.array([[[0, 0, 0], [255, 255, 255]]], dtype=np.uint8)).save(rgb)
    np.testing.assert_array_equal(maps.load_map(rgb).occupancy, [[1, 0]])


def test_movingai_map_and_scenarios(tmp_path):
    path = tmp_path / "t.map"
    path.write_text("type octile\nheight 2\nwidth 3\nmap\n.@T\nSW.\n")
    np.testing.assert_array_equal(maps.load_map(path).occupancy, [[0, 1, 1], [0, 1, 0]])
    scen = tmp_path / "t.map.scen"
    scen.write_text("version 1\n0\tt.map\t3\t2\t0\t0\t0\t1\t1.00000000\n")
    (s,) = maps.load_scenarios(scen)
    assert s.start == (0, 0) and s.goal == (1, 0) and s.optimal_length == 1.0


@pytest.mark.parametrize("name", maps.BUILTIN_NAMES)
def test_shipped_maps_equal_builtins_with_their_scenarios(repo, name):
    grid, start, goal = maps.builtin_map(name)
    loaded = maps.load_map(repo / "maps" / f"{name}.yaml")
    np.testing.assert_array_equal(loaded.occupancy, grid.occupancy)
    (scenario,) = maps.load_scenarios(repo / "maps" / f"{name}.scen")
    assert scenario.start == start and scenario.goal == goal
    assert grid.is_free(start) and grid.is_free(goal)
    checks = list(movingai_check.check_scenarios(repo / "maps" / f"{name}.yaml",
                                           repo / "maps" / f"{name}.scen"))
    assert len(checks) == 1 and checks[0].agrees


@pytest.mark.parametrize(
    ("setup", "words"),
    [
        (lambda d: write_ros(d, PIXELS, resolution=None), "missing key.*resolution"),
        (lambda d: write_ros(d, PIXELS, image="absent.pgm"), "does not exist"),
        (lambda d: write_ros(d, PIXELS, mode="fancy"), "mode"),
        (lambda d: write_ros(d, PIXELS, origin="[1, 2]"), "origin"),
        (lambda d: write_ros(d, PIXELS, free_thresh=0.9), "free_thresh"),
        (lambda d: write_ros(d, PIXELS, resolution=-1), "resolution"),
        (lambda d: write_ros(d, PIXELS, resolution="fine"), "numbers"),
        (lambda d: (d / "bad.yaml").write_text("image: [unclosed\n") and d / "bad.yaml", "YAML"),
        (lambda d: (d / "list.yaml").write_text("- 1\n- 2\n") and d / "list.yaml", "mapping"),
    ],
)
def test_malformed_ros_files(tmp_path, setup, words):
    path = setup(tmp_path)
    with pytest.raises(ValueError, match=words) as info:
        maps.load_map(path)
    assert str(path.name) in str(info.value) or "m.yaml" in str(info.value)


def test_malformed_images_and_arrays(tmp_path):
    good = tmp_path / "good.png"
    noise = np.random.default_rng(0).integers(0, 256, size=(40, 40), dtype=np.uint8)
    Image.fromarray(noise).save(good)  # noise does not compress: cutting it truncates data
    truncated = tmp_path / "truncated.png"
    truncated.write_bytes(good.read_bytes()[: len(good.read_bytes()) // 2])
    with pytest.raises(ValueError, match=r"truncated\.png"):
        maps.load_map(truncated)
    header = tmp_path / "header.pgm"
    header.write_bytes(b"P9\n3 3\n255\n" + bytes(9))
    with pytest.raises(ValueError, match=r"header\.pgm"):
        maps.load_map(header)
    short = tmp_path / "short.pgm"
    short.write_bytes(b"P5\n30 30\n255\n" + bytes(10))  # the header promises 900 pixels
    with pytest.raises(ValueError, match=r"short\.pgm"):
        maps.load_map(short)
    np.save(tmp_path / "three.npy", np.zeros((2, 2, 2), bool))
    with pytest.raises(ValueError, match="2-D"):
        maps.load_map(tmp_path / "three.npy")
    np.save(tmp_path / "float.npy", np.zeros((2, 2)))
    with pytest.raises(ValueError, match="dtype"):
        maps.load_map(tmp_path / "float.npy")
    (tmp_path / "junk.npy").write_bytes(b"not numpy")
    with pytest.raises(ValueError, match=r"junk\.npy"):
        maps.load_map(tmp_path / "junk.npy")
    with pytest.raises(ValueError, match="no such map file"):
        maps.load_map(tmp_path / "missing.yaml")
    (tmp_path / "m.txt").write_text("x")
    with pytest.raises(ValueError, match="unknown map format"):
        maps.load_map(tmp_path / "m.txt")


def test_scenario_and_map_sizes_must_agree(tmp_path):
    path = tmp_path / "t.map"
    path.write_text("type octile\nheight 2\nwidth 3\nmap\n...\n...\n")
    scen = tmp_path / "t.map.scen"
    scen.write_text("version 1\n0\tt.map\t4\t2\t0\t0\t1\t1\t1.41421356\n")
    with pytest.raises(ValueError, match="4 x 2 map"):
        list(movingai_check.check_scenarios(path, scen))


def test_save_map_refuses_unknown_format(tmp_path):
    with pytest.raises(ValueError, match="cannot write"):
        maps.save_map(hapf.GridMap(np.zeros((2, 2), bool)), tmp_path / "m.bmp")


def test_unknown_builtin():
    with pytest.raises(ValueError, match="built-in"):
        maps.builtin_map("atlantis")


def test_one_catalogue_serves_the_cli_and_the_web_api():
    from hapf.maps import catalogue
    from hapf.web import api

    names = catalogue.shipped_names()
    assert api.map_names() == names
    assert {"map1", "map2", "trap:u_trap"} <= set(names)
    assert any(n.startswith("scenario:") for n in names)
    for name in names:
        grid, start, goal = maps.resolve_map(name)  # what the CLI takes
        entry = api._shipped(name)  # what the web API serves
        assert entry.grid is grid and entry.start == start and entry.goal == goal
        assert entry.kind == catalogue.map_kind(name)
        assert grid.is_free(start) and grid.is_free(goal)
    # A trap map of another seed, and names that are no map.
    assert maps.resolve_map("trap:u_trap:3")[0].rows > 0
    with pytest.raises(ValueError, match="not a shipped map"):
        maps.resolve_map("scenario:nowhere")
    with pytest.raises(ValueError, match="neither a shipped map"):
        maps.resolve_map("no_such_map")
