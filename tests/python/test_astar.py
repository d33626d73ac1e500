from __future__ import annotations

import math
import threading

import numpy as np
import pytest
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

import hapf

SQRT2 = math.sqrt(2.0)
MODELS = ["additive", "length_weighted", "trapezoid"]


def grid_graph(occupancy, potential, model, lam, connectivity=8, corner_cutting=False):
    """The explicit graph of the planner's moves and edge costs, built with numpy."""
    rows, cols = occupancy.shape
    free = ~occupancy
    src, dst, weight = [], [], []
    moves = [(-1, 0), (1, 0), (0, -1), (0, 1)]
    if connectivity == 8:
        moves += [(-1, -1), (-1, 1), (1, -1), (1, 1)]
    r, c = np.indices((rows, cols))
    for dr, dc in moves:
        nr, nc = r + dr, c + dc
        inside = (nr >= 0) & (nr < rows) & (nc >= 0) & (nc < cols)
        ok = inside & free
        ok[inside] &= free[nr[inside], nc[inside]]
        if dr and dc and not corner_cutting:
            ok[inside] &= free[nr[inside], c[inside]] & free[r[inside], nc[inside]]
        a = (r * cols + c)[ok]
        b = (nr * cols + nc)[ok]
        length = SQRT2 if dr and dc else 1.0
        ua = potential.ravel()[a]
        ub = potential.ravel()[b]
        if model == "additive":
            w = length + lam * ub
        elif model == "length_weighted":
            w = length * (1 + lam * ub)
        else:
            w = length * (1 + lam * (ua + ub) / 2)
        src.append(a)
        dst.append(b)
        weight.append(w)
    n = rows * cols
    return coo_matrix(
        (np.concatenate(weight), (np.concatenate(src), np.concatenate(dst))), shape=(n, n)
    ).tocsr()


@pytest.mark.parametrize("model", MODELS)
def test_costs_equal_scipy_dijkstra_on_random_maps(rng, model):
    maps = 0
    while maps < 300:
        rows, cols = (int(v) for v in rng.integers(1, 65, size=2))
        if maps < 10:
            rows, cols = [(1, 1), (1, 5), (7, 1), (2, 2), (64, 64)][maps % 5]
        occupancy = rng.random((rows, cols)) < rng.uniform(0.0, 0.35)
        free = np.flatnonzero(~occupancy)
        if free.size == 0:
            continue
        maps += 1
        if maps % 4 == 0:
            potential = np.zeros((rows, cols))
        else:
            potential = rng.uniform(0, 10, size=(rows, cols)) ** rng.uniform(0.5, 2)
        lam = float(rng.choice([0.0, 0.3, 1.0, 4.0]))
        connectivity = 4 if maps % 9 == 0 else 8
        corner_cutting = maps % 11 == 0
        params = hapf.AStarParams(
            cost_model=model,
            potential_weight=lam,
            connectivity=connectivity,
            corner_cutting=corner_cutting,
        )
        graph = grid_graph(occupancy, potential, model, lam, connectivity, corner_cutting)
        s, g = (int(v) for v in rng.choice(free, size=2))
        start, goal = divmod(s, cols), divmod(g, cols)
        want = dijkstra(graph, indices=s)[g]
        result = hapf.plan_astar(occupancy, potential, start, goal, params)
        if math.isinf(want):
            assert result.status == hapf.AStarStatus.NO_PATH
            assert result.cost == math.inf and result.path.shape == (0, 2)
        else:
            assert result.status == hapf.AStarStatus.REACHED, (rows, cols, start, goal)
            assert result.cost == pytest.approx(want, rel=1e-9, abs=1e-9)
            check_path(result.path, occupancy, start, goal, connectivity, corner_cutting)
            # The cost recomputed along the returned path is the reported cost.
            assert path_cost(result.path, potential, model, lam) == pytest.approx(result.cost)
        assert result.expansions <= int((~occupancy).sum())


def check_path(path, occupancy, start, goal, connectivity=8, corner_cutting=False):
    assert tuple(path[0]) == start and tuple(path[-1]) == goal
    assert not occupancy[path[:, 0], path[:, 1]].any()
    steps = np.diff(path, axis=0)
    assert np.abs(steps).max(initial=0) <= 1
    assert (np.abs(steps).sum(axis=1) > 0).all()
    if connectivity == 4:
        assert (np.abs(steps).sum(axis=1) == 1).all()
    if not corner_cutting:
        for (r, c), (dr, dc) in zip(path[:-1], steps):
            if dr and dc:
                assert not occupancy[r + dr, c] and not occupancy[r, c + dc]


def path_cost(path, potential, model, lam):
    total = 0.0
    for a, b in zip(path[:-1], path[1:]):
        length = SQRT2 if (a != b).all() else 1.0
        ua, ub = potential[tuple(a)], potential[tuple(b)]
        if model == "additive":
            total += length + lam * ub
        elif model == "length_weighted":
            total += length * (1 + lam * ub)
        else:
            total += length * (1 + lam * (ua + ub) / 2)
    return total


def test_exact_costs_on_hand_made_map():
    occupancy = np.zeros((2, 2), bool)
    potential = np.array([[1.0, 2.0], [3.0, 4.0]])
    cost = {}
    for m in MODELS:
        params = hapf.AStarParams(cost_model=m)
        cost[m] = hapf.plan_astar(occupancy, potential, (0, 0), (1, 1), params).cost
    assert cost["additive"] == SQRT2 + 4
    assert cost["length_weighted"] == SQRT2 * 5
    assert cost["trapezoid"] == SQRT2 * 3.5


def test_length_is_exact_octile_count():
    params = hapf.AStarParams(potential_weight=0)
    result = hapf.plan_astar(np.zeros((4, 9), bool), np.zeros((4, 9)), (0, 0), (3, 8), params)
    assert result.length == 5 + 3 * SQRT2
    assert result.cost == pytest.approx(5 + 3 * SQRT2)


def test_statuses():
    occupancy = np.array([[1, 0, 0], [1, 1, 1], [0, 0, 0]], bool)
    potential = np.zeros((3, 3))
    assert hapf.plan_astar(occupancy, potential, (0, 0), (2, 2)).status.name == "START_BLOCKED"
    assert hapf.plan_astar(occupancy, potential, (2, 2), (1, 1)).status.name == "GOAL_BLOCKED"
    none = hapf.plan_astar(occupancy, potential, (0, 1), (2, 2))
    assert none.status == hapf.AStarStatus.NO_PATH and none.length == math.inf
    same = hapf.plan_astar(occupancy, potential, (2, 1), (2, 1))
    assert same.status.name == "REACHED" and same.cost == 0 and same.path.tolist() == [[2, 1]]


@pytest.mark.parametrize(
    ("call", "error", "words"),
    [
        (lambda o, p: hapf.plan_astar(o, p, (5, 0), (0, 0)), IndexError, "start"),
        (lambda o, p: hapf.plan_astar(o, p, (0, 0), (0, -1)), IndexError, "goal"),
        (lambda o, p: hapf.plan_astar(o, p[:, :3], (0, 0), (1, 1)), ValueError, "shape"),
        (lambda o, p: hapf.plan_astar(o, -p - 1, (0, 0), (1, 1)), ValueError, "potential"),
        (lambda o, p: hapf.plan_astar(o, p * np.nan, (0, 0), (1, 1)), ValueError, "potential"),
        (lambda o, p: hapf.plan_astar(o, p.astype(bool), (0, 0), (1, 1)), TypeError, "potential"),
        (lambda o, p: hapf.plan_astar(o, p, (0.5, 0), (1, 1)), TypeError, "start"),
        (lambda o, p: hapf.AStarParams(cost_model="euclid"), ValueError, "cost_model"),
        (lambda o, p: hapf.AStarParams(connectivity=6), ValueError, "connectivity"),
        (lambda o, p: hapf.AStarParams(potential_weight=-1), ValueError, "potential_weight"),
        (lambda o, p: hapf.AStarParams(potential_weight=math.nan), ValueError, "potential_weight"),
        (lambda o, p: hapf.AStarParams(heuristic_weight=0.9), ValueError, "heuristic_weight"),
    ],
)
def test_invalid_input(call, error, words):
    occupancy = np.zeros((4, 4), bool)
    potential = np.zeros((4, 4))
    with pytest.raises(error, match=words):
        call(occupancy, potential)


def test_infinite_potential_on_obstacles_is_allowed():
    occupancy = np.eye(4, dtype=bool)
    potential = np.where(occupancy, np.inf, 1.0)
    assert hapf.plan_astar(occupancy, potential, (0, 1), (1, 0), hapf.AStarParams(
        corner_cutting=True)).status.name == "REACHED"


def test_params_repr_and_setters():
    p = hapf.AStarParams()
    assert repr(p) == (
        "AStarParams(cost_model='length_weighted', potential_weight=1.0, connectivity=8, "
        "corner_cutting=False, heuristic_weight=1.0, record_expanded=False, compute_metrics=True, "
        "max_expansions=0, time_limit=0.0)"
    )
    p.cost_model = "trapezoid"
    assert p.cost_model == "trapezoid"
    with pytest.raises(ValueError, match="connectivity"):
        p.connectivity = 5
    assert p.connectivity == 8


def test_planner_reuse_matches_fresh_queries(rng):
    m = hapf.paper_map(2)
    fields = hapf.compute_fields(m.occupancy, m.goal)
    planner = hapf.AStarPlanner(m.occupancy, fields.repulsive, hapf.AStarParams())
    free = np.argwhere(~m.occupancy)
    for _ in range(6):
        s, g = (tuple(int(v) for v in free[i]) for i in rng.choice(len(free), size=2))
        reused = planner.plan(s, g)
        fresh = hapf.plan_astar(m.occupancy, fields.repulsive, s, g)
        assert reused.cost == fresh.cost
        np.testing.assert_array_equal(reused.path, fresh.path)
    assert planner.shape == (400, 600)
    assert repr(planner).startswith("AStarPlanner(shape=(400, 600)")


def test_planner_reads_arrays_in_place_and_keeps_them_alive():
    occupancy = np.zeros((20, 20), bool)
    potential = np.zeros((20, 20))
    planner = hapf.AStarPlanner(occupancy, potential)
    del occupancy, potential
    assert planner.plan((0, 0), (19, 19)).length == pytest.approx(19 * SQRT2)


def test_expanded_mask_and_deterministic_ties():
    params = hapf.AStarParams(potential_weight=0, record_expanded=True)
    a = hapf.plan_astar(np.zeros((30, 30), bool), np.zeros((30, 30)), (0, 0), (29, 15), params)
    b = hapf.plan_astar(np.zeros((30, 30), bool), np.zeros((30, 30)), (0, 0), (29, 15), params)
    assert a.expanded.dtype == np.bool_ and a.expanded.sum() == a.expansions
    np.testing.assert_array_equal(a.path, b.path)
    plain = hapf.plan_astar(np.zeros((3, 3), bool), np.zeros((3, 3)), (0, 0), (2, 2))
    assert plain.expanded is None


def test_weighted_astar_is_bounded_by_the_weight(rng):
    occupancy = rng.random((60, 60)) < 0.25
    occupancy[0, 0] = occupancy[59, 59] = False
    potential = rng.uniform(0, 2, size=(60, 60))
    optimal = hapf.plan_astar(occupancy, potential, (0, 0), (59, 59))
    assert optimal.status.name == "REACHED"
    fast = hapf.plan_astar(
        occupancy, potential, (0, 0), (59, 59), hapf.AStarParams(heuristic_weight=3.0)
    )
    assert optimal.cost <= fast.cost <= 3.0 * optimal.cost + 1e-9


def test_planner_calls_from_threads_are_consistent():
    m = hapf.paper_map(1)
    fields = hapf.compute_fields(m.occupancy, m.goal)
    planner = hapf.AStarPlanner(m.occupancy, fields.repulsive)
    expected = planner.plan(m.start, m.goal).cost
    costs = []

    def work():
        costs.append(planner.plan(m.start, m.goal).cost)

    threads = [threading.Thread(target=work) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert costs == [expected] * 4


def test_path_is_a_read_only_view():
    r = hapf.plan_astar(np.zeros((3, 3), bool), np.zeros((3, 3)), (0, 0), (2, 2))
    assert r.path.dtype == np.int64 and r.path.base is r and not r.path.flags.writeable
    assert repr(r).startswith("AStarResult(status=REACHED, cost=")


def test_attractive_bound_is_optimal_and_checked(rng):
    m = hapf.paper_map(2)
    fp = hapf.FieldParams.paper_table2()
    total = hapf.compute_fields(m.occupancy, m.goal, fp).total
    for model in MODELS:
        params = hapf.AStarParams(cost_model=model)
        plain = hapf.plan_astar(m.occupancy, total, m.start, m.goal, params)
        bounded = hapf.plan_astar(m.occupancy, total, m.start, m.goal, params,
                                  attractive_gain=fp.attractive_gain)
        assert bounded.cost == pytest.approx(plain.cost, rel=1e-12)
        assert bounded.expansions < plain.expansions  # fewer, at the same (optimal) cost
        planner = hapf.AStarPlanner(m.occupancy, total, params)
        again = planner.plan(m.start, m.goal, attractive_gain=fp.attractive_gain)
        assert again.cost == bounded.cost
    with pytest.raises(ValueError, match="attractive_gain"):
        hapf.plan_astar(m.occupancy, total, m.start, m.goal, attractive_gain=-1.0)


def test_bounded_work_returns_a_status_instead_of_running_on():
    m = hapf.paper_map(1)
    total = hapf.compute_fields(m.occupancy, m.goal).total
    capped = hapf.plan_astar(m.occupancy, total, m.start, m.goal,
                             hapf.AStarParams(max_expansions=10))
    assert capped.status == hapf.AStarStatus.EXPANSION_LIMIT
    assert capped.expansions == 10 and capped.cost == math.inf and len(capped.path) == 0
    # A limit above what the search needs changes nothing.
    full = hapf.plan_astar(m.occupancy, total, m.start, m.goal)
    roomy = hapf.plan_astar(m.occupancy, total, m.start, m.goal,
                            hapf.AStarParams(max_expansions=full.expansions))
    assert roomy.status.name == "REACHED" and roomy.cost == full.cost
    # One nanosecond has always passed by the first check of the clock.
    timed = hapf.plan_astar(m.occupancy, total, m.start, m.goal, hapf.AStarParams(time_limit=1e-9))
    assert timed.status == hapf.AStarStatus.TIME_LIMIT
    for name, value in (("max_expansions", -1), ("time_limit", -1.0), ("time_limit", math.nan)):
        with pytest.raises(ValueError, match=name):
            hapf.AStarParams(**{name: value})


def test_one_shot_metrics_are_read_lazily_and_equal_the_eager_ones():
    m = hapf.paper_map(1)
    occ = np.ascontiguousarray(m.occupancy)
    d = hapf.distance_transform(occ)
    u = hapf.potential_field(d, m.goal, hapf.FieldParams(), attractive=False)
    params = hapf.AStarParams(cost_model="length_weighted")
    want = hapf.path_metrics(np.asarray(hapf.plan_astar(occ, u, m.start, m.goal, params).path,
                                        float), d, u)
    one_shot = hapf.plan_astar(occ.copy(), u.copy(), m.start, m.goal, params)
    planner = hapf.AStarPlanner(occ.copy(), u.copy(), params)
    reused = [planner.plan(m.start, m.goal) for _ in range(2)]
    del planner  # the results keep what their metrics need alive
    for r in (one_shot, *reused):
        got = r.metrics
        for name in ("length", "min_clearance", "mean_clearance", "smoothness",
                     "potential_cost", "collision_free"):
            assert getattr(got, name) == getattr(want, name), name
    assert want.potential_cost > 0 and want.min_clearance >= 1
    off = hapf.plan_astar(occ, u, m.start, m.goal,
                          hapf.AStarParams(cost_model="length_weighted", compute_metrics=False))
    assert off.metrics.length == 0.0 and off.cost == one_shot.cost
    blocked = occ.copy()
    blocked[:, 200:202] = True  # a wall across the map: no path, no metrics to defer
    none = hapf.plan_astar(blocked, u, m.start, m.goal, params)
    assert none.status == hapf.PlanStatus.NO_PATH and none.metrics.length == 0.0


def test_a_failed_planner_query_leaves_its_parameters_as_they_were():
    occ = np.zeros((3, 4), bool)
    u = np.zeros((3, 4))
    u[0, 1] = np.nan  # read by the first expansion
    planner = hapf.AStarPlanner(occ, u, hapf.AStarParams(compute_metrics=True))
    with pytest.raises(ValueError, match=r"at \(0, 1\)"):
        planner.plan((0, 0), (2, 3))
    assert planner.params.compute_metrics is True
