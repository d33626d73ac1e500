from __future__ import annotations

import numpy as np
import pytest

import hapf

MODELS = ["additive", "length_weighted", "trapezoid"]


@pytest.mark.parametrize("number", [1, 2])
@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("potential", ["total", "repulsive"])
def test_hybrid_reaches_both_paper_maps(number, model, potential):
    m = hapf.paper_map(number)
    r = hapf.plan_hybrid(
        m.occupancy,
        m.start,
        m.goal,
        hapf.FieldParams.paper_table2(),
        hapf.AStarParams(cost_model=model),
        potential=potential,
    )
    assert r.status == hapf.AStarStatus.REACHED
    assert tuple(r.path[0]) == m.start and tuple(r.path[-1]) == m.goal
    assert not m.occupancy[r.path[:, 0], r.path[:, 1]].any()
    assert np.abs(np.diff(r.path, axis=0)).max() == 1  # 8-connected steps
    assert r.metrics.collision_free
    assert r.potential == potential
    assert r.fields.goal == m.goal


def test_hybrid_on_map1_keeps_at_least_the_clearance_of_plain_astar():
    m = hapf.paper_map(1)
    zero = np.zeros(m.occupancy.shape)
    shortest = hapf.AStarParams(potential_weight=0)
    plain = hapf.plan_astar(m.occupancy, zero, m.start, m.goal, shortest)
    for model in MODELS:
        for potential in ("total", "repulsive"):
            hybrid = hapf.plan_hybrid(
                m.occupancy, m.start, m.goal, None, hapf.AStarParams(cost_model=model),
                potential=potential,
            )
            assert hybrid.metrics.min_clearance >= plain.metrics.min_clearance
            assert hybrid.length >= plain.length - 1e-9  # the price of the clearance


def test_hybrid_equals_astar_on_its_own_fields():
    m = hapf.paper_map(2)
    params = hapf.AStarParams(cost_model="trapezoid", potential_weight=0.5)
    hybrid = hapf.plan_hybrid(m.occupancy, m.start, m.goal, None, params, potential="repulsive")
    fields = hapf.compute_fields(m.occupancy, m.goal, hapf.FieldParams.paper_table2())
    direct = hapf.plan_astar(m.occupancy, fields.repulsive, m.start, m.goal, params)
    assert hybrid.cost == direct.cost
    np.testing.assert_array_equal(hybrid.path, direct.path)
    np.testing.assert_array_equal(hybrid.fields.total, fields.total)


def test_hybrid_defaults_and_errors():
    m = hapf.paper_map(1)
    r = hapf.plan_hybrid(m.occupancy, m.start, m.goal)
    assert r.status.name == "REACHED" and r.fields.params == hapf.FieldParams.paper_table2()
    assert repr(r).startswith("HybridResult(status=REACHED")
    with pytest.raises(ValueError, match="potential"):
        hapf.plan_hybrid(m.occupancy, m.start, m.goal, potential="attractive")
    with pytest.raises(IndexError, match="goal"):
        hapf.plan_hybrid(m.occupancy, m.start, (400, 0))
    blocked = hapf.plan_hybrid(m.occupancy, (350, 150), m.goal)
    assert blocked.status.name == "START_BLOCKED"
