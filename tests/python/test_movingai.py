from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from hapf.experiments import movingai_check
from hapf.io import movingai

ROOT = movingai_check.movingai_dir(Path(__file__).resolve().parents[2])
PAIRS = movingai_check.scenario_files(ROOT) if ROOT.is_dir() else []

# The benchmark is part of the workplace, beside the repository; CI must have it.
if not PAIRS:
    if os.environ.get("CI"):
        raise RuntimeError(f"Moving AI benchmark not found at {ROOT}")
    pytest.skip(f"Moving AI benchmark not found at {ROOT}", allow_module_level=True)

# Passable cells per map in the land class, from the benchmark's README (nighthaven: land only).
PASSABLE = {
    "arena2": (209, 281, 24311),
    "brc202d": (481, 530, 43151),
    "den312d": (81, 65, 2445),
    "AR0011SR": (512, 512, 120458),
    "maze512-1-0": (512, 512, 131071),
    "random512-10-0": (512, 512, 235900),
    "8room_000": (512, 512, 206642),
    "Berlin_0_256": (256, 256, 48147),
    "Paris_0_1024": (1024, 1024, 795749),
    "nighthaven": (512, 512, 123895),
}


@pytest.mark.parametrize("name", sorted(PASSABLE))
def test_maps_load_with_published_sizes(name):
    height, width, passable = PASSABLE[name]
    occupancy = movingai.read_map(ROOT / "maps" / f"{name}.map")
    assert occupancy.shape == (height, width) and occupancy.dtype == np.bool_
    assert int((~occupancy).sum()) == passable


def test_nighthaven_water_class():
    water = movingai.read_map(ROOT / "maps" / "nighthaven.map", passable=movingai.WATER)
    assert int((~water).sum()) == 51779


@pytest.mark.parametrize(
    ("map_path", "scen_path"), PAIRS, ids=[f"{s.parent.name}/{s.stem}" for _, s in PAIRS]
)
def test_sample_of_every_scenario_file_matches_published_optimum(map_path, scen_path):
    rows = movingai_check.sample_rows(scen_path, count=24)
    checks = list(movingai_check.check_scenarios(map_path, scen_path, rows))
    assert len(checks) >= 12
    for check in checks:
        assert check.agrees, (check.scenario, check.length, check.error, check.status)


def test_scenario_rows_parse():
    scenarios = movingai.read_scenarios(ROOT / "scen" / "arena2.map.scen")
    assert len(scenarios) == 910
    first = scenarios[0]
    assert first.width == 281 and first.height == 209
    # (x, y) in the file is (col, row) in hapf.
    assert all(0 <= s.start[0] < 209 and 0 <= s.start[1] < 281 for s in scenarios)


def test_malformed_files(tmp_path):
    bad = tmp_path / "bad.map"
    bad.write_text("type octile\nheight 2\nwidth 3\nmap\n...\n..\n")
    with pytest.raises(ValueError, match="row 1 has 2 characters"):
        movingai.read_map(bad)
    bad.write_text("type octile\nheight 3\nwidth 3\nmap\n...\n")
    with pytest.raises(ValueError, match="header says 3 rows"):
        movingai.read_map(bad)
    bad.write_text("type octile\nwidth 3\nmap\n...\n")
    with pytest.raises(ValueError, match="height"):
        movingai.read_map(bad)
    scen = tmp_path / "bad.scen"
    scen.write_text("version 1\n0\tx.map\t3\t3\t0\t0\t1\n")
    with pytest.raises(ValueError, match="7 fields"):
        movingai.read_scenarios(scen)
    scen.write_text("no version\n")
    with pytest.raises(ValueError, match="version"):
        movingai.read_scenarios(scen)


def test_summarize_counts_agreement_error_and_time():
    s = movingai.read_scenarios(ROOT / "scen" / "arena2.map.scen")[0]
    checks = [
        movingai_check.Check(s, s.optimal_length, 0.0, 1e-6, "REACHED"),
        movingai_check.Check(s, s.optimal_length + 0.5, 0.5, 1e-6, "REACHED"),  # too far off
        movingai_check.Check(s, float("inf"), float("inf"), 1e-6, "NO_PATH"),
        movingai_check.Check(s, s.optimal_length + 1e-7, 1e-7, 1e-6, "REACHED"),
    ]
    summary = movingai_check.summarize(checks, seconds=0.002)
    assert (summary.rows, summary.agree) == (4, 2)
    assert summary.max_error == float("inf")
    assert summary.ms_per_query == 0.5
    assert not summary.all_agree
    empty = movingai_check.summarize([], seconds=0.0)
    assert (empty.rows, empty.agree, empty.max_error, empty.ms_per_query) == (0, 0, 0.0, 0.0)
    assert empty.all_agree
