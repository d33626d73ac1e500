"""Maps that change: DynamicMap against the full EDT, fields that follow, D* Lite against
A* from scratch, and moving obstacles as cell changes."""

from __future__ import annotations

import numpy as np
import pytest

import hapf
from hapf.sim import obstacles


def test_updates_match_the_full_transform_and_bad_batches_change_nothing():
    rng = np.random.default_rng(5)
    occ = rng.random((40, 50)) < 0.08
    for cap in (np.inf, 6.0):
        m = hapf.DynamicMap(occ, distance_cap=cap)
        previous = m.distance.copy()
        assert not m.distance.flags.writeable and not m.occupancy.flags.writeable
        for step in range(30):
            cells = rng.integers(0, [40, 50], size=(int(rng.integers(1, 9)), 2))
            update = m.set_occupied(cells) if step % 2 else m.set_free(cells)
            want = hapf.distance_transform(m.occupancy)
            exact = want <= cap
            np.testing.assert_array_equal(m.distance[exact], want[exact])
            assert (m.distance[~exact] >= cap).all()
            if update.cells_flipped:
                r0, c0, r1, c1 = update.changed
                moved = np.argwhere(m.distance != previous)
                assert ((moved >= (r0, c0)) & (moved < (r1, c1))).all()
                assert update.version == m.version
            previous = m.distance.copy()
        before = (m.distance.copy(), m.occupancy.copy(), m.version)
        with pytest.raises(IndexError, match=r"cells\[1\] \(40, 0\) is off the 40 x 50 grid"):
            m.set_occupied(np.array([[1, 1], [40, 0]]))
        with pytest.raises(TypeError, match="integers"):
            m.set_free(np.array([[1.0, 1.0]]))
        with pytest.raises(ValueError, match=r"\(N, 2\)"):
            m.set_free(np.array([1, 2, 3]))
        np.testing.assert_array_equal(m.distance, before[0])
        np.testing.assert_array_equal(m.occupancy, before[1])
        assert m.version == before[2]
    with pytest.raises(ValueError, match="distance_cap"):
        hapf.DynamicMap(occ, distance_cap=0.0)


def test_fields_follow_the_map():
    rng = np.random.default_rng(2)
    occ = rng.random((30, 40)) < 0.05
    fp = hapf.FieldParams.paper_table2()
    m = hapf.DynamicMap(occ, distance_cap=20.0)
    f = hapf.DynamicFields(m, (3, 35), fp, nav2={"resolution": 0.05, "inscribed_radius": 0.1})
    for _ in range(10):
        m.set_occupied(rng.integers(0, [30, 40], size=(3, 2)))
        m.set_free(rng.integers(0, [30, 40], size=(3, 2)))
        f.update()
        d = hapf.distance_transform(m.occupancy)
        np.testing.assert_array_equal(f.total, hapf.potential_field(d, (3, 35), fp))
        np.testing.assert_array_equal(f.repulsive,
                                      hapf.potential_field(d, (3, 35), fp, attractive=False))
        np.testing.assert_array_equal(f.nav2_costs, hapf.nav2_inflation(d, 0.05, 0.1))
    with pytest.raises(ValueError, match="below the repulsion's reach"):
        hapf.DynamicFields(hapf.DynamicMap(occ, distance_cap=5.0), (0, 0), fp)
    with pytest.raises(ValueError, match="nav2 has no key 'radius'"):
        hapf.DynamicFields(m, (0, 0), fp, nav2={"radius": 1.0})


@pytest.mark.parametrize("search", ["lpa_star", "dstar_lite"])
@pytest.mark.parametrize("cost_model", ["additive", "length_weighted", "trapezoid"])
@pytest.mark.parametrize("connectivity", [4, 8])
def test_replanning_costs_equal_astar_from_scratch(cost_model, connectivity, search):
    rng = np.random.default_rng(connectivity)
    occ = rng.random((30, 45)) < 0.1
    goal, start = (25, 40), (2, 2)
    occ[goal] = occ[start] = False
    fp = hapf.FieldParams(influence_distance=5.0)
    ap = hapf.AStarParams(cost_model=cost_model, connectivity=connectivity)
    m = hapf.DynamicMap(occ, distance_cap=5.0)
    planner = hapf.Replanner(m, goal, field_params=fp, astar_params=ap, search=search)
    assert planner.search == search
    repaired = 0
    last = None
    for step in range(20):
        cells = rng.integers(0, [30, 45], size=(4, 2))
        cells = cells[(cells != goal).any(axis=1)]
        m.set_occupied(cells) if step % 2 else m.set_free(cells)
        if step % 4 == 0:
            start = (min(29, start[0] + 1), start[1])
        elif step % 4 == 2 and last is not None and len(last) > 2:
            start = tuple(int(v) for v in last[2])  # two steps along the last path
        got = planner.plan(start)
        last = got.path if got.status == hapf.PlanStatus.REACHED else None
        repaired += got.repaired
        if m.occupancy[start]:
            assert got.status == hapf.PlanStatus.START_BLOCKED
            continue
        u = hapf.potential_field(hapf.distance_transform(m.occupancy), goal, fp)
        want = hapf.plan_astar(m.occupancy, u, start, goal, ap)
        assert got.status == want.status
        if want.status == hapf.PlanStatus.REACHED:
            assert got.cost == pytest.approx(want.cost, rel=1e-9)
            assert tuple(got.path[0]) == start and tuple(got.path[-1]) == goal
            assert not m.occupancy[got.path[:, 0], got.path[:, 1]].any()
    assert repaired > 5
    with pytest.raises(ValueError, match="heuristic_weight must be 1"):
        hapf.Replanner(m, goal, field_params=fp, astar_params=hapf.AStarParams(heuristic_weight=2))
    with pytest.raises(ValueError, match="potential"):
        hapf.Replanner(m, goal, field_params=fp, potential="nav3")
    with pytest.raises(IndexError):
        planner.plan((30, 0))
    with pytest.raises(ValueError, match="search"):
        hapf.Replanner(m, goal, field_params=fp, search="dstar")
    if search == "lpa_star":
        with pytest.raises(ValueError, match="only a 'dstar_lite' search"):
            _ = planner.cost_to_goal
    else:
        assert planner.cost_to_goal[goal] == 0.0


def test_moving_obstacles_as_cell_changes():
    assert len(obstacles.disc_cells((5.0, 5.0), 1.0, (10, 10))) == 5
    assert len(obstacles.disc_cells((5.5, 5.5), 0.71, (10, 10))) == 4
    assert obstacles.rect_cells((2.0, 3.0), (3.0, 5.0), (10, 10)).shape == (15, 2)
    assert len(obstacles.disc_cells((-5.0, -5.0), 1.0, (10, 10))) == 0  # off the grid
    taken, freed = obstacles.move(obstacles.disc_cells((5, 5), 1, (10, 10)),
                                  obstacles.disc_cells((5, 6), 1, (10, 10)), (10, 10))
    assert {tuple(c) for c in taken} == {(4, 6), (6, 6), (5, 7)}
    assert {tuple(c) for c in freed} == {(4, 5), (6, 5), (5, 4)}
    with pytest.raises(ValueError, match="radius"):
        obstacles.disc_cells((1.0, 1.0), float("nan"), (10, 10))
    # A layer never frees a static obstacle, nor a cell another shape still covers.
    occ = np.zeros((12, 12), bool)
    occ[5, 7] = True
    m = hapf.DynamicMap(occ)
    layer = obstacles.ObstacleLayer(m, [obstacles.Obstacle((5.0, 5.0), radius=2.0),
                                        obstacles.Obstacle((5.0, 4.0), radius=1.0)])
    layer.move_to(0, (5.0, 9.0))
    assert m.occupancy[5, 7] and m.occupancy[5, 4] and m.occupancy[5, 3]
    assert not m.occupancy[5, 6] and m.occupancy[5, 9]
    np.testing.assert_array_equal(m.distance, hapf.distance_transform(m.occupancy))
    # A move within the same cells is no update at all.
    version = m.version
    assert layer.move_to(0, (5.0, 9.0)) is None and m.version == version
    assert layer.move_to(0, (5.0, 10.0)) is not None and m.version > version
