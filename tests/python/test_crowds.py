"""Real crowds: the ETH/UCY reader (hapf.crowds) and the replay motion that puts recorded
pedestrians into a scenario."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from hapf import sim
from hapf.crowds import load_eth_ucy
from hapf.sim.world import World

SCENARIOS = Path(__file__).resolve().parents[2] / "maps" / "scenarios"


def _file(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "scene.txt"
    path.write_text(text)
    return path


def test_samples_are_timed_from_their_frame_and_split_at_gaps(tmp_path):
    # Pedestrian 1: frames 780, 790, 800 (then a gap) 840; pedestrian 2 alone at 800.
    path = _file(tmp_path, "800\t1.0\t3.0\t4.0\n780\t1.0\t1.0\t2.0\n790\t1.0\t2.0\t3.0\n"
                           "800\t2.0\t13.64\t5.8\n\n840.0\t1.0\t9.0\t9.0\n")
    crowd = load_eth_ucy(path)
    assert [p.id for p in crowd.pedestrians] == [1, 1, 2]
    first, back, other = crowd.pedestrians
    # 0.04 s a frame: 780 -> 31.2 s.
    np.testing.assert_allclose(first.track, [[31.2, 1, 2], [31.6, 2, 3], [32.0, 3, 4]])
    np.testing.assert_allclose(back.track, [[33.6, 9, 9]])
    np.testing.assert_allclose(other.track, [[32.0, 13.64, 5.8]])
    assert first.radius == 0.3 and crowd.name == "scene"
    np.testing.assert_allclose(first.position(31.4), [1.5, 2.5])
    assert first.position(31.0) is None and first.position(32.1) is None
    assert first.mean_speed() == pytest.approx(2 * math.sqrt(2) / 0.8)
    assert crowd.extent() == (1.0, 2.0, 13.64, 9.0)
    np.testing.assert_allclose(crowd.positions(32.0), [[3, 4], [13.64, 5.8]])
    # Another frame step scales every time.
    slow = load_eth_ucy(path, frame_step_s=0.8, radius=0.25)
    assert slow.pedestrians[0].start == pytest.approx(62.4) and slow.pedestrians[0].radius == 0.25


@pytest.mark.parametrize("text, message", [
    ("780\t1\t1.0\n", "four finite numbers"),
    ("780\tone\t1.0\t2.0\n", "expected numbers"),
    ("780\t1.5\t1.0\t2.0\n", "integer id"),
    ("780\t1\tnan\t2.0\n", "four finite numbers"),
    ("780\t1\t1\t2\n780\t1\t1\t2\n", "two samples at frame 780"),
    ("\n", "no samples"),
])
def test_malformed_files_are_refused_by_line(tmp_path, text, message):
    with pytest.raises(ValueError, match=message):
        load_eth_ucy(_file(tmp_path, text))


def test_bad_arguments(tmp_path):
    with pytest.raises(ValueError, match="no such crowd file"):
        load_eth_ucy(tmp_path / "none.txt")
    path = _file(tmp_path, "0 1 0 0\n")
    for kw in ({"frame_step_s": 0.0}, {"radius": -0.3}, {"radius": math.inf}):
        with pytest.raises(ValueError, match=next(iter(kw))):
            load_eth_ucy(path, **kw)


def _scenario(track, position=None, **extra):
    obstacle = {"shape": "disc", "radius": 0.3, "motion": {"type": "replay", "track": track}}
    if position is not None:
        obstacle["position"] = position
    return sim.parse_scenario({
        "map": "hall_map.yaml", "robot": {"preset": "jackal", "max_speed": 1.0},
        "start": [1.5, 5.0, 0.0], "goal": [12.5, 5.0], "dt": 0.1, "time_limit": 30,
        "sensor": {"type": "lidar", "beams": 360, "fov": 2 * math.pi, "range_min": 0.1,
                   "range_max": 10.0}, "obstacles": [obstacle], **extra}, base=SCENARIOS)


def test_a_replay_appears_at_its_first_sample_and_leaves_after_its_last():
    scenario = _scenario([[0.3, 5.0, 2.0], [1.3, 5.0, 7.0]])
    spec = scenario.obstacles[0]
    assert spec.position == (5.0, 2.0) and spec.motion.track[1] == (1.3, 5.0, 7.0)
    world = World(scenario)
    seen = []
    for _ in range(16):
        discs_before, _ = world.move_obstacles()
        discs, _ = world.shapes()
        seen.append((round(world.motion.time, 6), bool(world.present[0]), len(discs)))
        # The motion swept is each shape's own: from where it was, or where it appeared.
        assert len(discs_before) == len(discs)
        if world.present[0]:
            t = world.motion.time
            np.testing.assert_allclose(discs[0, :2], [5.0, 2.0 + 5.0 * (t - 0.3)], atol=1e-9)
            if t > 0.35:
                np.testing.assert_allclose(discs_before[0, :2],
                                           [5.0, 2.0 + 5.0 * (t - 0.1 - 0.3)], atol=1e-9)
    present = [t for t, here, _ in seen if here]
    assert present[0] == pytest.approx(0.3) and present[-1] == pytest.approx(1.3)
    assert all(n == (1 if here else 0) for _, here, n in seen)


def test_a_replayed_pedestrian_is_seen_recorded_and_collided_with():
    # A pedestrian walks through the robot's start from t = 0.5 s to 1.5 s.
    track = [[0.5, 1.5, 3.0], [1.5, 1.5, 7.0]]
    scenario = _scenario(track)
    simulation = sim.Simulation(scenario, None)
    stop = sim.Command(v=0.0, w=0.0)
    while not simulation.done:
        simulation.step(stop)
    episode = simulation.episode()
    assert episode.metrics["status"] == "COLLISION"
    rows = episode.obstacles
    # Absent before its first sample: no rows until then.
    assert min(r["step"] for r in rows) == 5
    first = min(rows, key=lambda r: r["step"])
    assert (first["x"], first["y"]) == pytest.approx((1.5, 3.0))
    # The robot (a Jackal: 0.21 m ahead of its centre, 0.165 m to a side) is hit when the
    # disc's edge reaches its side, y = 5 - 0.165 - 0.3: at 4.535 m, t = 0.5 + 1.535 / 4.
    hit = 0.5 + (5.0 - 0.165 - 0.3 - 3.0) / 4.0
    assert episode.metrics["duration"] == pytest.approx(math.ceil(hit / 0.1) * 0.1)


def test_bad_replays_are_refused_by_name():
    with pytest.raises(ValueError, match=r"track: a replay needs a track"):
        _scenario([])
    with pytest.raises(ValueError, match=r"track\[1\]: the times must increase"):
        _scenario([[1.0, 2.0, 3.0], [1.0, 2.0, 4.0]])
    with pytest.raises(ValueError, match=r"track\[0\]: expected \[t, x, y\]"):
        _scenario([[1.0, 2.0]])
