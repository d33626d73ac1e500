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
    assert r.goal == m.goal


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
    np.testing.assert_array_equal(hybrid.potential_field, fields.repulsive)
    np.testing.assert_array_equal(hybrid.distance, fields.distance)


def test_hybrid_defaults_and_errors():
    m = hapf.paper_map(1)
    r = hapf.plan_hybrid(m.occupancy, m.start, m.goal)
    assert r.status.name == "REACHED" and r.field_params == hapf.FieldParams.paper_table2()
    assert repr(r).startswith("HybridResult(status=REACHED")
    with pytest.raises(ValueError, match="potential"):
        hapf.plan_hybrid(m.occupancy, m.start, m.goal, potential="attractive")
    with pytest.raises(IndexError, match="goal"):
        hapf.plan_hybrid(m.occupancy, m.start, (400, 0))
    blocked = hapf.plan_hybrid(m.occupancy, (350, 150), m.goal)
    assert blocked.status.name == "START_BLOCKED"


@pytest.mark.parametrize("model", MODELS)
def test_attractive_bound_keeps_the_hybrid_optimal_on_the_total_field(rng, model):
    # The hybrid on the total field uses a tighter heuristic (astar.hpp); its cost must
    # still be the optimum that plain A* (octile heuristic only) finds on the same field.
    maps = [hapf.paper_map(1).occupancy, hapf.paper_map(2).occupancy]
    maps += [rng.random((int(rng.integers(2, 60)), int(rng.integers(2, 60)))) < 0.25
             for _ in range(40)]
    for i, occupancy in enumerate(maps):
        free = np.argwhere(~occupancy)
        if len(free) < 2:
            continue
        s, g = (tuple(int(v) for v in free[j]) for j in rng.choice(len(free), 2, replace=False))
        if i < 2:
            s, g = (350, 50), (50, 350)
        fp = hapf.FieldParams(attractive_gain=float(rng.choice([0.0025, 0.05, 1.0])),
                              repulsive_gain=float(rng.choice([0.0, 10.0, 1000.0])),
                              influence_distance=float(rng.choice([2.0, 20.0])))
        ap = hapf.AStarParams(cost_model=model, potential_weight=float(rng.choice([0.5, 1, 3])),
                              connectivity=int(rng.choice([4, 8])))
        hybrid = hapf.plan_hybrid(occupancy, s, g, fp, ap)
        total = hapf.compute_fields(occupancy, g, fp).total
        plain = hapf.plan_astar(occupancy, total, s, g, ap)
        assert hybrid.status == plain.status
        if plain.status.name == "REACHED":
            assert hybrid.cost == pytest.approx(plain.cost, rel=1e-12)
            assert hybrid.expansions <= plain.expansions
