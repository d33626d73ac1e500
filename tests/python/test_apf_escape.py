"""APF's escapes from its traps: parameters, the registry entries, and the suite target."""

from __future__ import annotations

import pickle

import numpy as np
import pytest

import hapf
import hapf_cpp
from hapf import maps, planners
from hapf.experiments import study
from hapf.maps import traps as trap_maps

ESCAPES = ("random_walk", "virtual_obstacle", "wall_following", "subgoals")


def test_the_escape_is_a_declared_parameter():
    spec = {s[0]: s for s in hapf.ApfParams._parameters}["escape"]
    assert spec[2] == "none" and spec[5] == ("none", *ESCAPES)
    assert planners.ESCAPES == ESCAPES
    p = hapf.ApfParams(escape="wall_following", seed=3, subgoal_lookahead=12.5)
    assert "escape='wall_following'" in repr(p) and "seed=3" in repr(p)
    assert pickle.loads(pickle.dumps(p)) == p
    with pytest.raises(ValueError, match="escape"):
        hapf.ApfParams(escape="teleport")
    with pytest.raises(ValueError, match="escape_steps must be >= 1, got 0"):
        hapf.ApfParams(escape_steps=0)
    with pytest.raises(ValueError, match="wall_clearance"):
        hapf.ApfParams(wall_clearance=-1.0)


def _u_trap():
    grid, start, goal = maps.resolve_map("trap:u_trap:0")
    return grid, start, goal


@pytest.mark.parametrize("fields", ["table1", "table2"])
def test_subgoals_and_wall_following_leave_the_u_trap_that_stops_plain_apf(fields):
    grid, start, goal = _u_trap()
    plain = hapf.plan(grid, start, goal, method="apf", params={"fields": fields})
    assert plain.status in (hapf.PlanStatus.OSCILLATION, hapf.PlanStatus.LOCAL_MINIMUM)
    distance = hapf_cpp.distance_transform(grid.occupancy)
    for method in ("apf+subgoals", "apf+wall_following"):
        out = hapf.plan(grid, start, goal, method=method, params={"fields": fields})
        r = out.result
        assert out.status == hapf.PlanStatus.REACHED, (method, fields)
        assert r.escapes >= 1 and r.iterations == r.descent_steps + r.escape_steps
        assert r.escape_points.shape == (r.escapes, 2)
        # The first escape starts where plain APF stopped.
        np.testing.assert_allclose(r.escape_points[0], plain.result.stop_point)
        # An independent check: every step is one step long and crosses no obstacle.
        steps = np.linalg.norm(np.diff(r.path, axis=0), axis=1)
        assert steps.max() <= 1.0 + 1e-9
        assert hapf_cpp.path_collision_free(r.path, distance)
        # The same run through hapf.plan's escape parameter.
        again = hapf.plan(grid, start, goal, method="apf",
                          params={"fields": fields, "escape": method[4:]})
        np.testing.assert_array_equal(again.path, out.path)


def test_every_escape_is_bounded_and_counted():
    grid, start, goal = _u_trap()
    for escape in ESCAPES:
        out = hapf.plan(grid, start, goal, method=f"apf+{escape}",
                        params={"max_escapes": 2, "max_iterations": 3000})
        r = out.result
        assert r.escapes <= 2 and r.iterations <= 3000, escape
        assert r.iterations == r.descent_steps + r.escape_steps
        if out.status != hapf.PlanStatus.REACHED:
            assert out.status in (hapf.PlanStatus.OSCILLATION, hapf.PlanStatus.LOCAL_MINIMUM,
                                  hapf.PlanStatus.COLLISION, hapf.PlanStatus.MAX_ITERATIONS)
    # The random walk is the same for a seed, and another seed walks elsewhere.
    runs = [hapf.plan(grid, start, goal, method="apf+random_walk", params={"seed": s}).path
            for s in (4, 4, 5)]
    np.testing.assert_array_equal(runs[0], runs[1])
    assert runs[0].shape != runs[2].shape or not np.array_equal(runs[0], runs[2])


def test_labels_and_metre_parameters():
    grid, start, goal = _u_trap()
    assert planners.get("apf+subgoals").label({}) == "apf+subgoals"
    assert planners.get("apf+subgoals").label({"fields": "table2"}) == "apf+subgoals (table2)"
    assert planners.get("apf").label({"escape": "random_walk"}) == "apf+random_walk"
    # subgoal_lookahead_m is metres: the map's resolution turns it into cells.
    a = hapf.plan(grid, start, goal, method="apf+subgoals",
                  params={"subgoal_lookahead_m": 10 * grid.resolution})
    b = hapf.plan(grid, start, goal, method="apf+subgoals", params={"subgoal_lookahead": 10.0})
    np.testing.assert_array_equal(a.path, b.path)


@pytest.mark.parametrize("seed", [0, 7])
def test_subgoals_reach_ninety_percent_of_the_suite(seed):
    """The issue's target, on the shipped suite (seed 0) and on one generated afresh."""
    reached = total = 0
    for family in trap_maps.FAMILIES:
        trap = trap_maps.trap_map(family, seed)
        distance = hapf_cpp.distance_transform(trap.grid.occupancy)
        for start, goal in study.study_pairs(trap, 3, seed):
            out = hapf.plan(trap.grid, start, goal, method="apf+subgoals")
            total += 1
            if out.status == hapf.PlanStatus.REACHED:
                reached += 1
                assert hapf_cpp.path_collision_free(out.path, distance), (family, start, goal)
    assert reached >= 0.9 * total, (reached, total)
