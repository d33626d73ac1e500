"""The navigation-function planner: an exact cost-to-goal field and its descent."""

from __future__ import annotations

import numpy as np
import pytest

import hapf
from hapf.experiments import runs


def finite(field: np.ndarray) -> np.ndarray:
    return np.where(np.isfinite(field), field, 0.0)  # obstacles may hold any value


@pytest.mark.parametrize("number", [1, 2])
@pytest.mark.parametrize("model", ["additive", "length_weighted", "trapezoid"])
def test_neighbour_descent_costs_what_astar_costs(number, model):
    m = hapf.paper_map(number)
    u = finite(hapf.compute_fields(m.occupancy, m.goal).repulsive)
    nav = hapf.plan_navfn(m.occupancy, u, m.start, m.goal, hapf.NavfnParams(cost_model=model))
    astar = hapf.plan_astar(m.occupancy, u, m.start, m.goal, hapf.AStarParams(cost_model=model))
    assert nav.status == astar.status == hapf.PlanStatus.REACHED
    assert nav.cost == pytest.approx(astar.cost, rel=1e-12)
    assert nav.metrics.collision_free and nav.path[0].tolist() == list(m.start)
    g = nav.cost_to_goal
    assert g[m.goal] == 0.0 and g[m.start] == nav.cost and np.isinf(g[m.occupancy]).all()


def test_the_field_has_no_local_minimum_and_the_gradient_descent_escapes_the_apf_trap():
    m = hapf.paper_map(2)
    u = finite(hapf.compute_fields(m.occupancy, m.goal).repulsive)
    r = hapf.plan_navfn(m.occupancy, u, m.start, m.goal, hapf.NavfnParams(descent="gradient"))
    assert r.status == hapf.PlanStatus.REACHED and r.metrics.collision_free
    assert r.path[-1].tolist() == list(m.goal)
    assert (r.path % 1 != 0).any()  # real steps along the gradient, not cell to cell
    g = r.cost_to_goal
    rows, cols = g.shape
    padded = np.pad(g, 1, constant_values=np.inf)
    lowest = np.min([padded[1 + dr:1 + dr + rows, 1 + dc:1 + dc + cols]
                     for dr in (-1, 0, 1) for dc in (-1, 0, 1) if (dr, dc) != (0, 0)], axis=0)
    reachable = np.isfinite(g)
    reachable[m.goal] = False
    assert (lowest[reachable] < g[reachable]).all()  # every cell but the goal descends


def test_navfn_is_a_registered_method():
    m = hapf.paper_map(2)
    row = runs.run(m.grid, m.start, m.goal, "navfn", {"potential": "repulsive"}).row
    assert row["status"] == "REACHED" and row["variant"] == "navfn neighbour/repulsive"
    assert row["expansions"] > 0 and row["iterations"] > 0
    p = hapf.plan(m.grid, m.start, m.goal, method="navfn", params={"descent": "gradient"})
    assert p.reached and p.path_xy.shape == p.path.shape


def test_bad_input_is_named():
    occ = np.zeros((4, 4), bool)
    with pytest.raises(ValueError, match="potential must be finite"):
        hapf.plan_navfn(occ, -np.ones((4, 4)), (0, 0), (3, 3))
    with pytest.raises(ValueError, match="descent"):
        hapf.NavfnParams(descent="downhill")
    with pytest.raises(IndexError, match="goal"):
        hapf.plan_navfn(occ, np.zeros((4, 4)), (0, 0), (4, 3))


@pytest.mark.parametrize("descent", ["neighbour", "gradient"])
def test_metrics_are_read_lazily_and_equal_a_recompute(descent):
    m = hapf.paper_map(2)
    occ = np.ascontiguousarray(m.occupancy)
    d = hapf.distance_transform(occ)
    u = finite(hapf.compute_fields(occ, m.goal).repulsive)
    mine_occ, mine_u = occ.copy(), u.copy()
    r = hapf.plan_navfn(mine_occ, mine_u, m.start, m.goal, hapf.NavfnParams(descent=descent))
    assert r.status == hapf.PlanStatus.REACHED
    mine_occ[:] = True  # the metrics are of the map and field as they were at the call
    mine_u[:] = 7.0
    want = hapf.path_metrics(np.asarray(r.path), d, u)
    got = r.metrics
    for name in ("length", "min_clearance", "mean_clearance", "smoothness", "potential_cost",
                 "collision_free"):
        assert getattr(got, name) == getattr(want, name), name
    assert want.potential_cost > 0 and want.min_clearance >= 1
    off = hapf.plan_navfn(occ, u, m.start, m.goal,
                          hapf.NavfnParams(descent=descent, compute_metrics=False))
    assert off.metrics.length == 0.0 and off.cost == r.cost
