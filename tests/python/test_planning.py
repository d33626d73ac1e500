"""hapf.plan: cells or metres, the robot's footprint, Nav2 costs, tolerant start and goal."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import hapf
import hapf.experiments.runs
from hapf import planners

S = hapf.PlanStatus


def wall_map() -> hapf.GridMap:
    """20 x 30 at 0.1 m, origin (-1, -1): a wall at columns 14-15, rows 5-14."""
    occ = np.zeros((20, 30), bool)
    occ[5:15, 14:16] = True
    return hapf.GridMap(occ, resolution=0.1, origin=(-1.0, -1.0))


def test_cells_and_metres_give_the_same_plan_and_path_xy_is_the_frame():
    grid = wall_map()
    by_cells = hapf.plan(grid, (10, 2), (9, 27))
    by_metres = hapf.plan(grid, start_xy=(-0.75, -0.05), goal_xy=(1.75, 0.05))
    assert by_cells.status == S.REACHED and by_metres.start == (10, 2)
    assert by_metres.goal == (9, 27)
    assert np.array_equal(by_cells.path, by_metres.path)
    for (row, col), (x, y) in zip(by_cells.path.tolist(), by_cells.path_xy.tolist()):
        assert (x, y) == grid.cell_to_world((row, col))
    assert by_cells.path_xy[0].tolist() == pytest.approx([-0.75, -0.05], abs=1e-12)
    with pytest.raises(ValueError, match="exactly one"):
        hapf.plan(grid, (10, 2), (9, 27), goal_xy=(0.0, 0.0))
    with pytest.raises(IndexError, match="off the map"):
        hapf.plan(grid, start_xy=(5.0, 0.0), goal=(9, 27))


def test_the_footprint_is_the_distance_transform_and_the_path_keeps_out_of_it():
    grid = wall_map()
    occ = np.asarray(grid.occupancy)
    blocked = planners.blocked_cells(grid, 2.5)
    obstacles = np.argwhere(occ)
    for r in range(grid.rows):  # brute force: a centre within 2.5 cells of an obstacle centre
        for c in range(grid.cols):
            near = np.min(np.hypot(obstacles[:, 0] - r, obstacles[:, 1] - c)) <= 2.5
            assert blocked[r, c] == near, (r, c)
    for method in planners.methods():
        result = hapf.plan(grid, (10, 2), (10, 27), method=method, robot_radius_m=0.25,
                           params={"fields": "table2"} if method == "apf" else None)
        if result.reached:
            cells = np.round(result.path).astype(int)
            assert not blocked[cells[:, 0], cells[:, 1]].any(), method


def test_a_start_or_goal_in_the_inflation_has_its_own_status():
    grid = wall_map()
    assert hapf.plan(grid, (10, 13), (10, 27), robot_radius=2).status == S.START_IN_INFLATION
    assert hapf.plan(grid, (10, 2), (10, 17), robot_radius=2).status == S.GOAL_IN_INFLATION
    assert hapf.plan(grid, (10, 14), (10, 27), robot_radius=2).status == S.START_BLOCKED
    assert hapf.plan(grid, (10, 2), (10, 15)).status == S.GOAL_BLOCKED
    # Without a radius the cell next to the wall is free.
    assert hapf.plan(grid, (10, 13), (10, 27)).status == S.REACHED


def test_snap_start_steps_to_the_nearest_free_cell():
    grid = wall_map()
    p = hapf.plan(grid, (10, 13), (10, 27), robot_radius=2, snap_start=True)
    assert p.status == S.REACHED and p.start == (10, 11) and p.start_snapped
    assert p.requested_start == (10, 13) and p.path[0].tolist() == [10, 11]
    inside = hapf.plan(grid, (10, 14), (10, 27), snap_start=True)
    assert inside.status == S.REACHED and inside.start == (10, 13)


def test_goal_tolerance_plans_to_the_nearest_reachable_cell():
    grid = wall_map()
    p = hapf.plan(grid, (10, 2), (10, 14), goal_tolerance=3)
    assert p.status == S.REACHED and p.goal == (10, 13) and p.goal_adjusted
    assert p.path[-1].tolist() == [10, 13]
    assert hapf.plan(grid, (10, 2), (10, 14), goal_tolerance_m=0.05).status == S.GOAL_BLOCKED
    # An unreachable goal: a closed box around it; the tolerance finds the cell outside.
    occ = np.zeros((15, 15), bool)
    occ[4:11, 4] = occ[4:11, 10] = occ[4, 4:11] = occ[10, 4:11] = True
    boxed = hapf.GridMap(occ)
    assert hapf.plan(boxed, (0, 0), (7, 7)).status == S.NO_PATH
    reached = hapf.plan(boxed, (0, 0), (7, 7), goal_tolerance=4)
    # (3, 7) and (7, 3) are both 4 cells away: the first in row-major order wins.
    assert reached.status == S.REACHED and reached.goal == (3, 7)
    assert hapf.plan(boxed, (0, 0), (7, 7), goal_tolerance=3.5).status == S.NO_PATH


def test_distances_in_metres_convert_by_the_resolution():
    grid = wall_map()
    a = hapf.plan(grid, (10, 2), (9, 27), method="apf",
                  params={"goal_tolerance_m": 0.3, "step_m": 0.05})
    b = hapf.plan(grid, (10, 2), (9, 27), method="apf",
                  params={"goal_tolerance": 3.0, "step": 0.5})
    assert np.array_equal(a.path, b.path) and a.status == b.status
    # influence_distance is on rho = d / distance_scale + distance_offset: Table 1 is d / 100 + 1.
    from hapf.planning import in_cells

    assert in_cells(grid, {"influence_distance_m": 1.0, "fields": "table1"})[
        "influence_distance"] == pytest.approx(10.0 / 100.0 + 1.0)
    # Each method's own preset: APF's is Table 1, the hybrid's Table 2 (rho = d).
    assert in_cells(grid, {"influence_distance_m": 1.0}, planners.APF)[
        "influence_distance"] == pytest.approx(10.0 / 100.0 + 1.0)
    assert in_cells(grid, {"influence_distance_m": 1.0}, planners.HYBRID)[
        "influence_distance"] == pytest.approx(10.0)
    with pytest.raises(ValueError, match="not both"):
        in_cells(grid, {"step": 1.0, "step_m": 0.1})
    with pytest.raises(ValueError, match="only distances"):
        in_cells(grid, {"repulsive_gain_m": 1.0})


def test_nav2_inflation_values():
    d = np.array([[0.0, 1.0, 2.0, 3.0, 4.0, 12.0]])
    cost = hapf.nav2_inflation(d, 0.05, 0.1)
    assert cost.dtype == np.uint8
    assert cost.tolist() == [[254, 253, 253, int(252 * math.exp(-10 * 0.05)),
                              int(252 * math.exp(-10 * 0.1)), 0]]
    assert cost[0, 3] == 152 and cost[0, 4] == 92
    assert hapf.NAV2_INSCRIBED_COST == 253 and hapf.NAV2_LETHAL_COST == 254
    with pytest.raises(ValueError, match="resolution"):
        hapf.nav2_inflation(d, 0.0, 0.1)


def test_the_nav2_potential_is_smac_2d_s_objective():
    """The plan's cost equals an independent Dijkstra over Smac 2D's edge costs."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import dijkstra

    rng = np.random.default_rng(11)
    occ = rng.random((24, 31)) < 0.05
    occ[2, 2] = occ[21, 28] = False
    grid = hapf.GridMap(occ, resolution=0.05)
    values = {"potential": "nav2", "inflation_radius": 0.4, "robot_radius": 1.0}
    p = hapf.plan(grid, (2, 2), (21, 28), params=values)
    cost = planners.nav2_costs(grid, values)
    assert cost[2, 2] < 253 and cost[21, 28] < 253, "the seeded map keeps the endpoints free"
    u, free = cost / 252.0, cost < 253
    rows, cols = occ.shape
    src, dst, w = [], [], []
    for r in range(rows):
        for c in range(cols):
            for dr in (-1, 0, 1):
                for dc in (-1, 0, 1):
                    nr, nc = r + dr, c + dc
                    if (dr, dc) == (0, 0) or not (0 <= nr < rows and 0 <= nc < cols):
                        continue
                    if not (free[r, c] and free[nr, nc]):
                        continue
                    if dr and dc and not (free[r + dr, c] and free[r, c + dc]):
                        continue
                    length = math.hypot(dr, dc)
                    src.append(r * cols + c)
                    dst.append(nr * cols + nc)
                    w.append(length * (1.0 + 2.0 * u[nr, nc]))  # cost_travel_multiplier 2
    graph = coo_matrix((w, (src, dst)), shape=(rows * cols, rows * cols)).tocsr()
    want = dijkstra(graph, indices=2 * cols + 2)[21 * cols + 28]
    assert np.isfinite(want) and p.status == S.REACHED
    assert p.result.cost == pytest.approx(want, rel=1e-12)
    assert (cost[p.path[:, 0], p.path[:, 1]] < 253).all()


def test_a_nav2_costmap_image_is_a_cost_grid(tmp_path):
    from PIL import Image

    from hapf import maps

    grid = hapf.GridMap(np.pad(np.ones((2, 2), bool), 6), resolution=0.05)
    cost = hapf.nav2_inflation(hapf.distance_transform(grid.occupancy), 0.05, 0.05)
    Image.fromarray(cost, mode="L").save(tmp_path / "costmap.png")
    loaded = maps.load_costmap(tmp_path / "costmap.png")
    assert loaded.dtype == np.uint8 and np.array_equal(loaded, cost)
    # Planning on the image is the nav2 potential's plan.
    on_image = hapf.plan_astar(loaded >= 253, loaded / 252.0, (0, 0), (13, 13),
                               hapf.AStarParams(potential_weight=2.0))
    nav2 = hapf.plan(grid, (0, 0), (13, 13), params={"potential": "nav2", "robot_radius": 1.0})
    assert on_image.cost == nav2.result.cost and np.array_equal(on_image.path, nav2.path)
    with pytest.raises(ValueError, match="8-bit grey"):
        Image.new("RGB", (3, 3)).save(tmp_path / "rgb.png")
        maps.load_costmap(tmp_path / "rgb.png")


def test_lengths_come_in_metres_beside_cells_on_a_metric_map():
    # A ROS map at 0.05 m a cell: every length's metres form is the cells times 0.05.
    repo = Path(__file__).resolve().parents[2]
    grid = hapf.load_map(repo / "maps" / "scenarios" / "hall_map.yaml")
    assert grid.resolution == 0.05
    p = hapf.plan(grid, start_xy=(1.5, 5.0), goal_xy=(12.5, 5.0), method="hybrid")
    assert p.reached
    m = p.metrics
    cells = p.result.metrics
    assert m["length"] == cells.length and m["min_clearance"] == cells.min_clearance
    assert m["path_length_m"] == pytest.approx(cells.length * 0.05)
    assert m["min_clearance_m"] == pytest.approx(cells.min_clearance * 0.05)
    assert m["mean_clearance_m"] == pytest.approx(cells.mean_clearance * 0.05)
    # The path's length in metres is also the polyline's through path_xy.
    steps = np.diff(p.path_xy, axis=0)
    assert m["path_length_m"] == pytest.approx(np.hypot(steps[:, 0], steps[:, 1]).sum())
    d = p.to_dict()
    assert d["metrics"] == m and d["resolution"] == 0.05
    row = hapf.experiments.runs.run(grid, None, None, "hybrid", start_xy=(1.5, 5.0),
                        goal_xy=(12.5, 5.0)).row
    assert row["path_length_m"] == pytest.approx(row["path_length"] * 0.05)
    assert row["min_clearance_m"] == pytest.approx(row["min_clearance"] * 0.05)
