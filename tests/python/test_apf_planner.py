from __future__ import annotations

import math

import numpy as np
import pytest

import hapf

TRAPPED = {"LOCAL_MINIMUM", "OSCILLATION"}


def table1(number):
    m = hapf.paper_map(number)
    return m, hapf.compute_fields(m.occupancy, m.goal, hapf.FieldParams.paper_table1())


def test_map1_reaches_the_goal():
    m, fields = table1(1)
    r = hapf.plan_apf(fields, m.start, m.goal)
    assert r.status == hapf.ApfStatus.REACHED
    assert math.dist(r.stop_point, m.goal) <= 2.0
    assert r.path.shape == (r.iterations + 1, 2) and tuple(r.path[0]) == m.start
    assert np.allclose(np.linalg.norm(np.diff(r.path, axis=0), axis=1), 1.0)
    assert r.metrics.collision_free and r.metrics.length == pytest.approx(r.iterations)


@pytest.mark.parametrize("sampling", ["nearest", "bilinear"])
def test_map2_is_trapped_soon_and_says_so(sampling):
    m, fields = table1(2)
    r = hapf.plan_apf(fields, m.start, m.goal, hapf.ApfParams(sampling=sampling))
    assert r.status.name in TRAPPED
    assert math.dist(r.stop_point, m.goal) > 100
    # Trapped, it stops within a window of the trap instead of running on to 1000.
    assert r.iterations < 400
    assert r.metrics.collision_free
    # The stop point lies inside the concave corner (rows 130-309, cols 150-329).
    row, col = r.stop_point
    assert 160 <= row <= 309 and 150 <= col < 300


def test_straight_line_exact_iterations():
    fields = hapf.compute_fields(
        np.zeros((1, 11), bool), (0, 10), hapf.FieldParams(attractive_gain=1.0, repulsive_gain=0.0)
    )
    r = hapf.plan_apf(fields, (0, 0), (0, 10))
    assert r.status.name == "REACHED" and r.iterations == 8
    np.testing.assert_array_equal(r.path, [[0, c] for c in range(9)])


def test_every_status_is_reachable():
    no_barrier = hapf.FieldParams(attractive_gain=1.0, repulsive_gain=0.0, distance_offset=1.0)
    occ = np.zeros((1, 11), bool)
    occ[0, 5] = True
    f = hapf.compute_fields(occ, (0, 10), no_barrier)
    assert hapf.plan_apf(f, (0, 5), (0, 10)).status.name == "START_BLOCKED"
    assert hapf.plan_apf(f, (0, 0), (0, 10)).status.name == "COLLISION"
    open_map = hapf.compute_fields(np.zeros((1, 11), bool), (0, 10), no_barrier)
    short = hapf.plan_apf(open_map, (0, 0), (0, 10), hapf.ApfParams(max_iterations=3))
    assert short.status.name == "MAX_ITERATIONS" and short.iterations == 3
    no_pull = hapf.FieldParams(attractive_gain=0.0)
    flat = hapf.compute_fields(np.zeros((4, 4), bool), (3, 3), no_pull)
    assert hapf.plan_apf(flat, (0, 0), (3, 3)).status.name == "LOCAL_MINIMUM"


def test_params_defaults_validation_and_repr():
    p = hapf.ApfParams()
    assert (p.step, p.max_iterations, p.goal_tolerance, p.sampling) == (1.0, 1000, 2.0, "nearest")
    assert repr(p).startswith("ApfParams(step=1.0, max_iterations=1000, goal_tolerance=2.0")
    for name, value in [
        ("step", 0.0),
        ("step", math.nan),
        ("max_iterations", -1),
        ("goal_tolerance", -0.1),
        ("oscillation_window", 0),
        ("oscillation_radius", -1.0),
        ("gradient_tolerance", math.inf),
    ]:
        with pytest.raises(ValueError, match=name):
            hapf.ApfParams(**{name: value})
    with pytest.raises(ValueError, match="sampling"):
        hapf.ApfParams(sampling="cubic")
    with pytest.raises(TypeError):
        hapf.ApfParams(1.0)  # type: ignore[misc]


def test_invalid_start_and_goal():
    _, fields = table1(1)
    with pytest.raises(IndexError, match="start"):
        hapf.plan_apf(fields, (400, 0), (50, 350))
    with pytest.raises(IndexError, match="goal"):
        hapf.plan_apf(fields, (350, 50), (50, 600))
    with pytest.raises(TypeError, match="start"):
        hapf.plan_apf(fields, (350.5, 50), (50, 350))


def test_result_path_is_a_read_only_view_and_repr():
    m, fields = table1(1)
    r = hapf.plan_apf(fields, m.start, m.goal)
    assert r.path.base is r and not r.path.flags.writeable and r.path.dtype == np.float64
    assert repr(r).startswith("ApfResult(status=REACHED, iterations=")


def test_time_limit_returns_a_status():
    m, fields = table1(1)
    r = hapf.plan_apf(fields, m.start, m.goal, hapf.ApfParams(time_limit=1e-9))
    assert r.status == hapf.ApfStatus.TIME_LIMIT and r.iterations == 0
    with pytest.raises(ValueError, match="time_limit"):
        hapf.ApfParams(time_limit=-1.0)
