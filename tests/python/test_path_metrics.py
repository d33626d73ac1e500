from __future__ import annotations

import math

import numpy as np
import pytest

import hapf


def test_hand_computed_metrics():
    occupancy = np.zeros((5, 5), bool)
    occupancy[4, 4] = True
    distance = hapf.distance_transform(occupancy)
    potential = np.zeros((5, 5))
    potential[0, 2], potential[2, 2] = 2.0, 4.0
    m = hapf.path_metrics([[0, 0], [0, 2], [2, 2]], distance, potential)
    assert m.length == 4.0
    assert m.smoothness == pytest.approx(math.pi / 2)
    assert m.min_clearance == pytest.approx(math.hypot(2, 2))
    assert m.potential_cost == 8.0
    assert m.collision_free
    assert repr(m).startswith("PathMetrics(length=4.0,")


def test_collision_check():
    occupancy = np.zeros((1, 5), bool)
    occupancy[0, 2] = True
    distance = hapf.distance_transform(occupancy)
    assert not hapf.path_collision_free([[0, 0], [0, 4]], distance)
    assert hapf.path_collision_free([[0, 0], [0, 1]], distance)
    assert not hapf.path_collision_free([[0, 9]], distance)


def test_metrics_come_with_every_plan():
    m = hapf.paper_map(1)
    r = hapf.plan_hybrid(m.occupancy, m.start, m.goal)
    again = hapf.path_metrics(r.path, r.distance, r.potential_field)
    assert again.length == pytest.approx(r.length)
    assert again.min_clearance == r.metrics.min_clearance
    assert again.potential_cost == r.metrics.potential_cost


def test_bad_paths():
    d = np.ones((3, 3))
    with pytest.raises(ValueError, match=r"\(N, 2\)"):
        hapf.path_metrics(np.zeros((3, 3)), d, d)
    with pytest.raises(TypeError, match="path"):
        hapf.path_metrics(np.array([["a", "b"]]), d, d)
    with pytest.raises(ValueError, match="shape"):
        hapf.path_metrics(np.zeros((1, 2)), d, np.ones((2, 3)))
