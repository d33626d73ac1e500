"""People from scans (hapf_cpp.PeopleTracker) and the guard's evasion of them
(hapf_cpp.evade_movers), alone and in the simulator's belief and controllers."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import hapf
import hapf_cpp
from hapf import sim

SCENARIOS = Path(__file__).resolve().parents[2] / "maps" / "scenarios"
LIDAR = hapf.LidarParams(beams=720, fov=2 * math.pi, range_min=0.05, range_max=10.0)


def _scan(discs, sensor=(0.0, 0.0, 0.0)):
    # The analytic scan of discs on an empty 20 m square centred on the origin.
    scene = hapf.Scene(hapf.GridMap(np.zeros((200, 200), bool), resolution=0.1,
                                    origin=(-10.0, -10.0)))
    scene.set_shapes(np.asarray(discs, float).reshape(-1, 3), None)
    return scene.scan(sensor, LIDAR)


def test_clusters_of_a_hand_made_scan():
    lidar = hapf.LidarParams(beams=3, fov=math.pi / 2)
    clusters = hapf_cpp.scan_clusters((0.0, 0.0, 0.0), [math.inf, 1.0, math.inf], lidar)
    np.testing.assert_allclose(clusters, [[1.1, 0.0, 0.1]], atol=1e-12)
    with pytest.raises(ValueError, match="2 ranges for a lidar of 3 beams"):
        hapf_cpp.scan_clusters((0.0, 0.0, 0.0), [1.0, 1.0], lidar)


def test_the_tracker_follows_a_walker_at_its_velocity():
    tracker = hapf_cpp.PeopleTracker(params=hapf_cpp.TrackerParams(min_hits=2))
    for k in range(10):
        t = 0.1 * (k + 1)
        tracker.update((0.0, 0.0, 0.0), _scan([(2.0 - 0.6 * t, 1.0 + 0.9 * t, 0.25)]), LIDAR, t)
    tracks = tracker.tracks()
    assert tracks.shape == (1, 8) and tracker.updates == 10
    ident, x, y, vx, vy, radius, hits, missed = tracks[0]
    assert (ident, hits, missed) == (0, 10, 0)
    assert math.hypot(x - 1.4, y - 1.9) < 0.05
    assert vx == pytest.approx(-0.6, abs=0.1) and vy == pytest.approx(0.9, abs=0.1)
    assert 0.2 < radius <= 0.25
    with pytest.raises(ValueError, match="after the last"):
        tracker.update((0.0, 0.0, 0.0), _scan([]), LIDAR, 0.5)
    assert tracker.updates == 10
    with pytest.raises(ValueError, match="window must be >= 2"):
        hapf_cpp.PeopleTracker(params=hapf_cpp.TrackerParams(window=1))


def test_the_evasion_swerves_from_a_walker_coming_head_on():
    grid = hapf.GridMap(np.zeros((200, 200), bool), resolution=0.05, origin=(-5.0, -5.0))
    distance = hapf.distance_transform(np.zeros((200, 200), bool))
    limits = hapf.DiffDriveLimits(max_speed=1.0)
    walker = np.array([[2.5, 0.0, -1.0, 0.0, 0.3]])
    state = (0.0, 0.0, 0.0, 0.5, 0.0)
    v, w, points, gap, heading = hapf_cpp.evade_movers(
        grid, distance, 6.0, state, (0.5, 0.0), 0.1, limits, radius=0.3, movers=walker,
        preferred=-math.pi / 2)
    assert heading is not None and heading < 0 and w < 0
    assert 0.0 <= v <= limits.max_speed
    spread = hapf_cpp.EvasionParams().spread
    assert gap == pytest.approx(hapf_cpp.mover_gap(points, 0.1, 0.3, walker, spread=spread))
    # The grown discs narrow the gap by spread t.
    assert hapf_cpp.mover_gap(points, 0.1, 0.3, walker) > gap
    # Going on, the robot meets the walker.
    _, _, ahead, _, none = hapf_cpp.evade_movers(
        grid, distance, 6.0, state, (0.5, 0.0), 0.1, limits, radius=0.3, movers=walker[:0])
    assert none is None and hapf_cpp.mover_gap(ahead, 0.1, 0.3, walker) < 0 < gap
    with pytest.raises(ValueError, match=r"movers"):
        hapf_cpp.evade_movers(grid, distance, 6.0, state, (0.5, 0.0), 0.1, limits, radius=0.3,
                              movers=np.zeros((1, 4)))


def _head_on(speed: float, start: float = 12.0) -> sim.Scenario:
    # A pedestrian, unaware of the robot, walks the robot's line towards it.
    track = [[0.0, start, 5.0], [(start - 0.5) / speed, 0.5, 5.0]]
    return sim.parse_scenario({
        "map": "hall_map.yaml", "robot": {"preset": "jackal", "max_speed": 1.0},
        "start": [1.5, 5.0, 0.0], "goal": [12.5, 5.0], "dt": 0.1, "time_limit": 40,
        "sensor": {"type": "lidar", "beams": 360, "fov": 2 * math.pi, "range_min": 0.1,
                   "range_max": 10.0},
        "obstacles": [{"shape": "disc", "radius": 0.3,
                       "motion": {"type": "replay", "track": track}}]}, base=SCENARIOS)


def test_the_belief_tracks_a_replayed_pedestrian():
    simulation = sim.Simulation(_head_on(1.0, start=7.0), None)
    for _ in range(10):
        simulation.step(sim.Command(v=0.0, w=0.0))
    tracks = simulation.belief.tracks
    assert tracks.shape == (1, 5)  # the walls' faces are not people
    # Walking -x at 1 m/s from (7, 5) since t = 0: at (6, 5) after 1 s.
    x, y, vx, vy, _ = tracks[0]
    assert math.hypot(x - 6.0, y - 5.0) < 0.1
    assert vx == pytest.approx(-1.0, abs=0.15) and vy == pytest.approx(0.0, abs=0.15)


@pytest.mark.parametrize("method", ["hybrid+apf", "navfn+dwa"])
def test_a_robot_evades_a_runner_coming_head_on(method, monkeypatch):
    # A runner at 3 m/s along the robot's line, unaware of it: the costmap's marks and the
    # guard's braking are too slow for it...
    runner = _head_on(3.0, start=9.0)
    monkeypatch.setattr(sim.Controller, "evasion",
                        hapf_cpp.EvasionParams(min_mover_speed=100.0))  # no one walks
    assert sim.run_episode(runner, method).metrics["status"] == "COLLISION"
    monkeypatch.undo()
    # ...and a guard that evades what its scans track gets out of the way.
    controller = sim.make_controller(method)
    evaded = []
    guard = controller._guard

    def recording(*args, **kwargs):
        command = guard(*args, **kwargs)
        evaded.append(controller.evading is not None)
        return command

    controller._guard = recording
    episode = sim.run_episode(runner, controller)
    assert episode.metrics["status"] == "REACHED", episode.metrics
    assert any(evaded)
