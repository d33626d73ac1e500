"""The BARN benchmark (hapf.experiments.barn and ``hapf benchmark barn``): the protocol, the metric
recomputed from the path file, the outputs, resuming, and saved episodes re-checked for
collisions against the world's cylinders independently of the simulator."""

from __future__ import annotations

import csv
import json
import math
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from hapf.experiments import barn

DATA = Path(__file__).parent / "data" / "barn"


def test_worlds_are_parsed_in_order_and_bad_ones_named():
    assert barn.parse_worlds("0-3") == [0, 1, 2, 3]
    assert barn.parse_worlds("0,6,12") == [0, 6, 12]
    assert barn.parse_worlds("5, 0-2,1") == [5, 0, 1, 2]
    for bad in ("a", "3-1", "1-", ""):
        with pytest.raises(ValueError, match="worlds"):
            barn.parse_worlds(bad)


def test_the_metric_is_the_readmes_formula():
    path = np.load(DATA / "path_files" / "path_0.npy")
    xy = [(-2.25, 3.0)] + [(0.15 * a - 4.575, 0.15 * b + 5.075) for a, b in path] + [(-2.25, 13.0)]
    length = sum(math.dist(p, q) for p, q in zip(xy, xy[1:]))
    ot = barn.optimal_time(DATA, 0)
    assert ot == pytest.approx(length / 2.0, rel=1e-12)
    # clip(AT, 2 OT, 8 OT): faster than 2 OT scores the maximum 0.5, slower than 8 OT 0.125.
    assert barn.barn_metric(True, 15.0, 10.0) == 0.5
    assert barn.barn_metric(True, 50.0, 10.0) == 0.2
    assert barn.barn_metric(True, 100.0, 10.0) == 0.125
    assert barn.barn_metric(False, 30.0, 10.0) == 0.0


def test_the_scenario_is_the_protocols():
    s = barn.barn_scenario(DATA, 0, seed=3)
    assert (s.start, s.start_yaw, s.goal) == ((-2.25, 3.0), 1.57, (-2.25, 13.0))
    assert (s.goal_tolerance, s.time_limit, s.seed) == (1.0, 100.0, 3)
    assert s.robot.model == "diff_drive" and s.robot.max_speed == 2.0
    np.testing.assert_allclose(s.robot.footprint, [[-0.21, -0.165], [-0.21, 0.165],
                                                    [0.21, 0.165], [0.21, -0.165]])
    lidar = s.sensor
    assert (lidar.type, lidar.beams, lidar.range_min, lidar.range_max, lidar.noise_std) == \
        ("lidar", 720, 0.1, 30.0, 0.001)
    assert lidar.fov == pytest.approx(math.radians(270)) and tuple(lidar.offset) == (-0.065, 0.0)
    # The grid covers the goal, 3.4 m beyond the last cylinder, and keeps the 209 cylinders.
    assert not s.grid.occupancy[s.grid.world_to_cell(-2.25, 13.0)]
    assert len(s.grid.shapes) == 209
    with pytest.raises(ValueError, match="world_7"):
        barn.barn_scenario(DATA, 7)


def _footprint_clearance(footprint: np.ndarray, pose: tuple[float, float, float],
                         discs: np.ndarray) -> float:
    """The least signed gap between the footprint at ``pose`` and the discs: an
    independent oracle (the polygon's edges against each centre)."""
    x, y, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    poly = np.array([[x + c * px - s * py, y + s * px + c * py] for px, py in footprint])
    best = math.inf
    for cx, cy, r in discs:
        d = math.inf
        sides = []
        for a, b in zip(poly, np.roll(poly, -1, axis=0)):
            ab, ap = b - a, np.array([cx, cy]) - a
            t = min(1.0, max(0.0, float(ap @ ab) / float(ab @ ab)))
            d = min(d, float(np.linalg.norm(ap - t * ab)))
            sides.append(ab[0] * ap[1] - ab[1] * ap[0])
        inside = all(v <= 0 for v in sides) or all(v >= 0 for v in sides)  # convex footprint
        best = min(best, (-d if inside else d) - r)
    return best


def test_a_run_writes_its_rows_summary_figures_and_episodes(tmp_path):
    out = tmp_path / "out"
    written = barn.run_barn_benchmark(DATA, out, worlds="0", methods=["navfn+dwa"],
                                      save_episodes=True, workers=1)
    names = {p.name for p in written}
    assert {"rows.csv", "rows.json", "summary.csv", "summary.json", "results.md",
            "gallery.png", "difficulty.png"} <= names
    rows = json.loads((out / "rows.json").read_text())
    assert len(rows) == 1
    row = rows[0]
    assert list(row) == list(barn.ROW_COLUMNS)
    assert (row["world"], row["method"], row["run"]) == (0, "navfn+dwa", 0)
    assert row["status"] == "REACHED" and row["cylinders"] == 209
    assert row["metric"] == pytest.approx(barn.barn_metric(True, row["time"],
                                                           barn.optimal_time(DATA, 0)))
    summary = json.loads((out / "summary.json").read_text())[0]
    assert summary["success_rate"] + summary["collision_rate"] + summary["timeout_rate"] == 1.0
    text = (out / "results.md").read_text()
    assert "navfn+dwa succeeds in 100.0 % of 1 runs" in text
    assert "BARN's DWA (Gazebo)" not in text  # the fixture has no dwa_out.txt
    assert not (out / "rows.partial.jsonl").exists()
    # The saved episode: re-checked against the true cylinders, pose by pose.
    episode = out / "episodes" / "navfn+dwa" / "world_0"
    summary_json = json.loads((episode / "summary.json").read_text())
    footprint = np.array(summary_json["footprint"])
    with (episode / "steps.csv").open() as f:
        steps = list(csv.DictReader(f))
    assert {"yaw", "v", "w"} <= set(steps[0])
    discs = barn.barn_scenario(DATA, 0).grid.shapes.discs
    gaps = [_footprint_clearance(footprint, (float(s["x"]), float(s["y"]), float(s["yaw"])),
                                 discs) for s in steps]
    assert min(gaps) > 0.0
    assert all(abs(float(s["v"])) <= 2.0 + 1e-9 for s in steps)
    last = steps[-1]
    assert math.dist((float(last["x"]), float(last["y"])), (-2.25, 13.0)) <= 1.0


def test_a_killed_run_resumes_from_its_journal(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    # A journal as a killed run leaves it: one finished row (marked, so that it shows
    # whether it was kept or run again) and a line cut short.
    kept = {"world": 0, "method": "navfn+dwa", "run": 0, "status": "TIMEOUT", "time": 100.0,
            "metric": 0.0, "min_clearance": 0.5, "path_length": 1.0, "cylinders": 209,
            "reference_length": 13.59, "trajectory": [[-2.25, 3.0]]}
    (out / "rows.partial.jsonl").write_text(json.dumps(kept) + "\n" + '{"world": 0, "met')
    barn.run_barn_benchmark(DATA, out, worlds="0", methods=["navfn+dwa"], runs=2, workers=1)
    rows = json.loads((out / "rows.json").read_text())
    assert len(rows) == 2 and (rows[0]["run"], rows[0]["status"]) == (0, "TIMEOUT")
    assert rows[1]["run"] == 1 and rows[1]["status"] == "REACHED"


def test_the_gazebo_record_is_summarised_beside_the_runs(tmp_path):
    shutil.copytree(DATA, tmp_path / "barn")
    (tmp_path / "barn" / "dwa_out.txt").write_text(
        "0 1 0 0 20.0 4.1\n0 0 1 0 5.0 0\n0 0 0 1 100.0 0\n0 1 0 0 30.0 4.0\n")
    record = barn.gazebo_dwa_record(tmp_path / "barn")
    ot = barn.optimal_time(DATA, 0)
    assert (record["runs"], record["success_rate"], record["collision_rate"],
            record["timeout_rate"]) == (4, 0.5, 0.25, 0.25)
    assert record["mean_time"] == 25.0
    assert record["mean_metric"] == pytest.approx(
        (barn.barn_metric(True, 20.0, ot) + barn.barn_metric(True, 30.0, ot)) / 4)


def test_bad_requests_are_refused_before_anything_runs(tmp_path):
    with pytest.raises(ValueError, match="method must be one of"):
        barn.run_barn_benchmark(DATA, tmp_path, worlds="0", methods=["dwa+navfn"])
    with pytest.raises(ValueError, match="world_1"):
        barn.run_barn_benchmark(DATA, tmp_path, worlds="0-1", methods=["navfn+dwa"])
    with pytest.raises(ValueError, match="runs"):
        barn.run_barn_benchmark(DATA, tmp_path, worlds="0", methods=["navfn+dwa"], runs=0)
    assert not (tmp_path / "rows.json").exists()


def test_the_command_line():
    help_text = subprocess.run([sys.executable, "-m", "hapf", "benchmark", "barn", "--help"],
                               capture_output=True, text=True, check=True).stdout
    for flag in ("--barn-dir", "--worlds", "--methods", "--runs", "--workers", "--engine",
                 "--out", "--save-episodes"):
        assert flag in help_text
    bad = subprocess.run([sys.executable, "-m", "hapf", "benchmark", "barn", "--barn-dir",
                          str(DATA), "--worlds", "x", "--methods", "navfn+dwa", "--out", "o"],
                         capture_output=True, text=True)
    assert bad.returncode != 0 and "worlds: 'x' is not N or N-M" in bad.stderr
