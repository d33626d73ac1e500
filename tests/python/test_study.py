"""The study on trap maps: Wilson intervals, the summary against hand-made rows, and a run."""

from __future__ import annotations

import json

import pytest

from hapf.cli import main
from hapf.experiments import study


def test_wilson_interval_known_values():
    assert study.wilson_interval(8, 10) == pytest.approx((0.4902, 0.9433), abs=1e-4)
    low, high = study.wilson_interval(10, 10)
    assert high == pytest.approx(1.0) and low == pytest.approx(0.7225, abs=1e-4)
    assert study.wilson_interval(0, 10)[0] == 0.0
    assert study.wilson_interval(0, 0) == (0.0, 1.0)


def row(map_, variant, method, reached, length=None, clearance=None, start=(0, 0)):
    return {"map": map_, "variant": variant, "method": method, "start": list(start),
            "goal": [1, 1], "reached": reached, "path_length": length,
            "min_clearance": clearance, "mean_clearance": clearance, "smoothness": 0.0,
            "time_ms": 1.0, "collision_free": True if reached else None}


def test_summary_counts_only_pairs_astar_reaches():
    rows = [row("trap:cup:0", "astar (lambda 0)", "astar", True, 10.0, 1.0),
            row("trap:cup:0", "apf", "apf", True, 12.0, 3.0),
            row("trap:cup:0", "astar (lambda 0)", "astar", True, 20.0, 1.0, start=(5, 5)),
            row("trap:cup:0", "apf", "apf", False, start=(5, 5)),
            # A pair A* does not reach: not counted.
            row("trap:cup:0", "astar (lambda 0)", "astar", False, start=(9, 9)),
            row("trap:cup:0", "apf", "apf", False, start=(9, 9))]
    summary = {(s["variant"], s["family"]): s for s in study.summarize(rows)}
    apf = summary[("apf", "all")]
    assert (apf["runs"], apf["successes"], apf["success_rate"]) == (2, 1, 0.5)
    assert apf["length_ratio"] == pytest.approx(1.2) and apf["min_clearance"] == 3.0
    assert summary[("apf", "cup")]["runs"] == 2
    assert summary[("astar (lambda 0)", "all")]["success_rate"] == 1.0
    sentences = study.findings(study.summarize(rows))
    assert "apf reaches 1 of 2 reachable pairs (50 %" in sentences[0]
    assert "Every reported success is collision-free." in sentences
    # Quality is compared only among methods that reach every pair: here A* alone.
    assert not any("keeps the most clearance" in s for s in sentences)


def test_a_small_study_end_to_end(tmp_path):
    assert main(["study", "--out", str(tmp_path), "--pairs", "2", "--families", "u_trap",
                 "symmetric", "--workers", "1", "--quiet"]) == 0
    summary = json.loads((tmp_path / "summary.json").read_text())
    overall = {s["variant"]: s for s in summary if s["family"] == "all"}
    apf = {f"{m}{f}" for m in ("apf", "apf+random_walk", "apf+virtual_obstacle",
                               "apf+wall_following", "apf+subgoals") for f in ("", " (table2)")}
    assert set(overall) == apf | {"astar (lambda 0)", "navfn neighbour/total",
                            "navfn gradient/total", "hybrid additive/total",
                            "hybrid length_weighted/total", "hybrid trapezoid/total",
                            "hybrid length_weighted/repulsive"}
    for name, s in overall.items():
        assert s["runs"] == 4 and 0.0 <= s["success_low"] <= s["success_rate"] <= s["success_high"]
        assert s["collision_free"], name
    for name in ("navfn neighbour/total", "navfn gradient/total", "hybrid additive/total"):
        assert overall[name]["success_rate"] == 1.0, name
    assert overall["navfn neighbour/total"]["length_ratio"] >= 1.0
    text = (tmp_path / "results.md").read_text()
    assert "## What it shows" in text and "Every reported success is collision-free." in text
    assert "Among APF's escapes, " in text
    assert overall["apf"]["escape_step_share"] == 0.0
    assert 0.0 < overall["apf+wall_following"]["escape_step_share"] < 1.0
    for name in ("rows.csv", "rows.json", "summary.csv", "success_by_family.png",
                 "length_vs_clearance.png"):
        assert (tmp_path / name).is_file(), name
