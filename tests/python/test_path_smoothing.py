"""Paths a robot can follow: shortcutting and smoothing that keep a clearance bound."""

from __future__ import annotations

import json

import numpy as np
import pytest

import hapf
from hapf.cli import main


def least_clearance(path: np.ndarray, distance: np.ndarray) -> float:
    """Nearest-cell distance at every point and every 1/4 cell along each segment."""
    least = np.inf
    for a, b in zip(path[:-1], path[1:]):
        n = max(1, int(np.ceil(4 * np.hypot(*(b - a)))))
        for t in np.linspace(0.0, 1.0, n + 1):
            r, c = np.floor(a + t * (b - a) + 0.5).astype(int)
            least = min(least, distance[r, c])
    return least


@pytest.mark.parametrize("method", ["apf", "astar", "hybrid", "navfn"])
def test_every_planner_s_path_smooths_within_its_clearance(method):
    m = hapf.paper_map(1)
    raw = hapf.plan(m.grid, m.start, m.goal, method=method)
    smooth = hapf.plan(m.grid, m.start, m.goal, method=method, smooth=True)
    assert raw.reached and smooth.reached
    s = smooth.smoothing
    d = hapf.distance_transform(m.occupancy)
    assert s.after.length <= s.before.length + 1e-9
    assert s.after.collision_free
    raw_path = np.asarray(raw.path, float)
    assert s.min_clearance == s.before.min_clearance  # the raw path's own, as reported
    assert s.after.min_clearance >= s.before.min_clearance
    assert least_clearance(np.asarray(smooth.path, float), d) >= min(
        s.min_clearance, least_clearance(raw_path, d))
    assert smooth.path[0].tolist() == raw_path[0].tolist()
    assert smooth.path[-1].tolist() == raw_path[-1].tolist()
    assert smooth.path_xy.shape == smooth.path.shape


def test_the_staircase_of_the_default_hybrid_on_map_2():
    m = hapf.paper_map(2)
    r = hapf.plan_hybrid(m.occupancy, m.start, m.goal)
    s = hapf.smooth_path(r.path, r.distance, potential=r.potential_field)
    assert s.before.smoothness > 100.0 and s.after.smoothness < 5.0
    assert s.after.length < s.before.length
    assert s.after.min_clearance >= s.before.min_clearance
    bounded = hapf.smooth_path(r.path, r.distance, min_clearance=6.0)
    assert bounded.after.min_clearance >= min(6.0, s.before.min_clearance)


def test_parameters_and_errors():
    path = np.array([[0.0, 0.0], [0.0, 1.0], [0.0, 2.0]])
    d = np.full((3, 3), 5.0)
    assert hapf.smooth_path(path, d).path.tolist()[-1] == [0.0, 2.0]
    with pytest.raises(ValueError, match="smooth_weight"):
        hapf.smooth_path(path, d, smooth_weight=2.0)
    with pytest.raises(TypeError, match="unexpected keyword argument 'weight'"):
        hapf.smooth_path(path, d, weight=1.0)
    with pytest.raises(ValueError, match="leaves the grid"):
        hapf.smooth_path(np.array([[0.0, 0.0], [9.0, 9.0]]), d)
    with pytest.raises(ValueError, match="shape"):
        hapf.smooth_path(np.zeros((3, 3)), d)


def test_smooth_on_the_command_line(capsys):
    assert main(["plan", "map2", "--smooth", "--json"]) == 0
    row = json.loads(capsys.readouterr().out)
    assert row["status"] == "REACHED" and row["smoothness"] < 5.0
    assert main(["plan", "map2", "--smooth"]) == 0
    assert "smoothed: turning 101.3 -> " in capsys.readouterr().out
