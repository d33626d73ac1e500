"""The robot's belief from scans: Nav2's marking and clearing on hand-made scenes, and
the map's distances against a from-scratch transform of the static map and the marks."""

from __future__ import annotations

import numpy as np
import pytest

import hapf


def _scene(occ, discs, res=0.05):
    scene = hapf.Scene(hapf.GridMap(occ, resolution=res))
    scene.set_shapes(np.asarray(discs, float).reshape(-1, 3), None)
    return scene


def test_a_person_is_marked_and_leaves_no_trail_once_rays_pass_again():
    occ = np.zeros((80, 120), bool)
    occ[:, -2:] = True  # a wall at x = 5.9 m
    lidar = hapf.LidarParams(beams=720, fov=2 * np.pi, range_min=0.1, range_max=10.0)
    layer = hapf.ObstacleLayer(occ, resolution=0.05,
                               params=hapf.ObstacleLayerParams(obstacle_max_range=2.5,
                                                               raytrace_max_range=3.0))
    belief = hapf.DynamicMap(occ)
    sensor = (1.0, 2.0, 0.0)
    seen = _scene(occ, [[2.5, 2.0, 0.25]])
    layer.update(belief, sensor, seen.scan(sensor, lidar), lidar)
    marks = np.argwhere(layer.marks)
    assert len(marks) > 0
    xy = hapf.GridMap(occ, resolution=0.05).cells_to_world(marks.astype(float))
    # Every mark is a cell of the person's near side: within a cell of its circle.
    assert np.abs(np.hypot(xy[:, 0] - 2.5, xy[:, 1] - 2.0) - 0.25).max() <= 0.05 * 0.75
    assert (xy[:, 0] < 2.5).all()
    # The person walks off sideways; the next scan's rays pass where they stood.
    gone = _scene(occ, [[2.5, 3.6, 0.25]])
    layer.update(belief, sensor, gone.scan(sensor, lidar), lidar)
    xy = hapf.GridMap(occ, resolution=0.05).cells_to_world(
        np.argwhere(layer.marks).astype(float))
    assert (np.hypot(xy[:, 0] - 2.5, xy[:, 1] - 3.6) <= 0.25 + 0.05).all()
    # The wall is static: beyond obstacle_max_range, never marked, always in the map.
    assert not layer.marks[:, -2:].any() and belief.occupancy[:, -2:].all()


def test_the_map_is_the_static_map_and_the_marks_with_exact_distances():
    rng = np.random.default_rng(2)
    occ = rng.random((60, 60)) < 0.02
    occ[28:33, 28:33] = False
    lidar = hapf.LidarParams(beams=360, fov=2 * np.pi, range_min=0.05, range_max=4.0,
                             noise_std=0.01, seed=1)
    layer = hapf.ObstacleLayer(occ, resolution=0.05)
    belief = hapf.DynamicMap(occ)
    for k in range(12):
        discs = [[1.5 + 0.4 * np.cos(k / 2), 1.5 + 0.4 * np.sin(k / 2), 0.15],
                 [0.6 + 0.1 * k, 2.4, 0.1]]
        lidar.seed = k
        sensor = (1.52, 1.52, 0.3 * k)
        layer.update(belief, sensor, _scene(occ, discs).scan(sensor, lidar), lidar)
        want = occ | np.asarray(layer.marks)
        assert np.array_equal(np.asarray(belief.occupancy), want)
        assert np.array_equal(np.asarray(belief.distance), hapf.distance_transform(want))


def test_bad_updates_change_nothing():
    occ = np.zeros((10, 10), bool)
    layer = hapf.ObstacleLayer(occ, resolution=0.1)
    lidar = hapf.LidarParams(beams=4)
    belief = hapf.DynamicMap(occ)
    with pytest.raises(ValueError, match="3 ranges for 4 beams"):
        layer.update(belief, (0.5, 0.5, 0.0), [0.2, 0.2, 0.2], lidar)
    with pytest.raises(ValueError, match="shape differs"):
        layer.update(hapf.DynamicMap(np.zeros((5, 5), bool)), (0.5, 0.5, 0.0), [0.2] * 4, lidar)
    assert not np.asarray(layer.marks).any() and belief.version == 0
    with pytest.raises(ValueError, match="obstacle_max_range must be finite and > 0"):
        hapf.ObstacleLayerParams(obstacle_max_range=0.0)


def test_young_marks_are_what_moves_not_the_noise_at_a_standing_face():
    occ = np.zeros((60, 60), bool)
    occ[:, 50] = True  # a wall at x = 2.5 m
    lidar = hapf.LidarParams(beams=720, fov=2 * np.pi, range_min=0.05, range_max=10.0,
                             noise_std=0.002)
    layer = hapf.ObstacleLayer(occ, resolution=0.05)
    belief = hapf.DynamicMap(occ)
    sensor = (1.0, 1.5, 0.0)
    crate = [0.5, 2.6, 0.3, 0.3]  # a box that stands
    for k in range(30):
        person = [[1.0 + 0.03 * k, 0.6, 0.2]]  # walking east at 0.3 m/s (dt 0.1 s)
        scene = _scene(occ, person)
        scene.set_shapes(np.array(person), np.array([crate]))
        lidar.seed = k
        layer.update(belief, sensor, scene.scan(sensor, lidar), lidar)
    young = np.asarray(layer.young_marks(10))
    grid = hapf.GridMap(occ, resolution=0.05)
    xy = grid.cells_to_world(np.argwhere(young).astype(float))
    assert len(xy) > 0
    # Every young mark is on the walking person (near its circle now), none on the wall's
    # face or the crate's, though noise marks cells in front of them on every scan.
    assert (np.hypot(xy[:, 0] - (1.0 + 0.03 * 29), xy[:, 1] - 0.6) <= 0.2 + 0.15).all()
    marks = np.asarray(layer.marks)
    assert marks[:, 46:50].any()  # the noise marks cells at the wall's face...
    assert not young[:, 46:].any()  # ...but none of them is young
    assert layer.updates == 30
    with pytest.raises(ValueError, match="updates must be >= 0"):
        layer.young_marks(-1)


def test_the_guard_gives_way_to_what_walks_but_passes_what_stands():
    occ = np.zeros((80, 80), bool)
    grid = hapf.GridMap(occ, resolution=0.05)
    lidar = hapf.LidarParams(beams=720, fov=2 * np.pi, range_min=0.05, range_max=10.0)
    limits = hapf.DiffDriveLimits(max_speed=1.0, max_accel=5.0, max_decel=2.0,
                                  max_angular_speed=2.0, max_angular_accel=5.0)

    def guarded(shapes_at, steps):
        layer = hapf.ObstacleLayer(occ, resolution=0.05)
        belief = hapf.DynamicMap(occ, distance_cap=10.0)
        sensor = (1.0, 2.0, 0.0)
        for k in range(steps):
            discs = np.array([shapes_at(k)])
            layer.update(belief, sensor, _scene(occ, discs).scan(sensor, lidar), lidar)
        v, _, _ = hapf.guard_command(grid, belief.distance, 3.0, (1.0, 2.0, 0.0, 1.0, 0.0),
                                     (1.0, 0.0), 0.1, limits, layer=layer, mark_age=10,
                                     radius=0.2, mark_speed=0.6)
        return v

    # A person walking toward the robot, its near side 1.2 m ahead now: the robot slows.
    assert guarded(lambda k: (2.4 + 0.05 * (17 - k), 2.0, 0.2), 18) < 1.0
    # A bin that has stood just there for two seconds: full speed (the map's own check,
    # which keeps the robot off it, sees it far enough).
    assert guarded(lambda k: (2.4, 2.0, 0.2), 20) == 1.0


def test_no_plan_clears_the_marks_the_rays_cannot_reach_and_plans_again():
    import math
    from pathlib import Path

    from hapf import sim

    scenarios = Path(__file__).resolve().parents[2] / "maps" / "scenarios"
    scenario = sim.parse_scenario({
        "map": "hall_map.yaml", "robot": {"preset": "jackal", "max_speed": 1.0},
        "start": [2.0, 5.0, 0.0], "goal": [12.5, 5.0], "dt": 0.1, "time_limit": 30,
        "sensor": {"type": "lidar", "beams": 360, "fov": 2 * math.pi, "range_min": 0.1,
                   "range_max": 10.0}}, base=scenarios)
    simulation = sim.Simulation(scenario, "hybrid+apf")
    belief, controller, obs = simulation.belief, simulation.controller, simulation.observation
    assert controller.path is not None
    # A ring of marks 0.6 m round the goal (as people standing there left them), 10 m
    # from the robot, and one 1 m ahead of it: the goal is closed off.
    lidar = simulation.sensor.params
    belief.apply_scan((12.5, 5.0, 0.0), np.full(lidar.beams, 0.6), lidar)
    one_hit = np.where(np.arange(lidar.beams) == lidar.beams // 2, 1.0, math.inf)
    belief.apply_scan((2.0, 5.0, math.pi), one_hit, lidar)
    grid = belief.grid
    xy = grid.cells_to_world(np.argwhere(belief.costmap.marks).astype(float))
    far = np.hypot(xy[:, 0] - 2.0, xy[:, 1] - 5.0) > 3.0
    assert far.sum() > 0 and (~far).sum() > 0
    assert controller._plan_path(obs) is None
    controller._replan(obs)
    # The far marks are cleared, the near one stays, and the plan reaches the goal.
    xy = grid.cells_to_world(np.argwhere(belief.costmap.marks).astype(float))
    assert len(xy) > 0 and (np.hypot(xy[:, 0] - 2.0, xy[:, 1] - 5.0) <= 3.0).all()
    assert controller.path is not None
    end = grid.cells_to_world(controller.path[-1:].astype(float))[0]
    assert math.dist(end, (12.5, 5.0)) <= grid.resolution
    # Nothing left to clear: no change.
    assert not belief.clear_stale_marks(np.array([2.0, 5.0]))
