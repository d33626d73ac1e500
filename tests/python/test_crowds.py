"""Real crowds: the ETH/UCY reader (hapf.io.crowds) and the replay motion that puts recorded
pedestrians into a scenario."""

from __future__ import annotations

import math
from pathlib import Path
from typing import ClassVar

import numpy as np
import pytest

from hapf import sim
from hapf.experiments.crowd_benchmark import collider_age, findings, summarize
from hapf.io.crowds import load_eth_ucy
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
    # It had been in the scene from its first sample (0.5 s) to the contact (0.9 s).
    assert collider_age(episode, scenario) == pytest.approx(0.4)


def test_the_collider_age_counts_from_the_start_for_one_there_already():
    # The same walk, begun 1 s before the episode: at y = 3.0 when it starts, hit at 0.4 s.
    scenario = _scenario([[-1.0, 1.5, -1.0], [1.5, 1.5, 9.0]])
    simulation = sim.Simulation(scenario, None)
    while not simulation.done:
        simulation.step(sim.Command(v=0.0, w=0.0))
    episode = simulation.episode()
    assert episode.metrics["status"] == "COLLISION"
    assert collider_age(episode, scenario) == pytest.approx(0.4)
    # An episode that ends otherwise has no collider.
    clear = _scenario([[0.0, 10.0, 9.0], [1.0, 10.0, 9.5]], time_limit=0.5)
    simulation = sim.Simulation(clear, None)
    while not simulation.done:
        simulation.step(sim.Command(v=0.0, w=0.0))
    assert collider_age(simulation.episode(), clear) is None


def test_sudden_collisions_are_counted_and_said():
    rows = [{"method": "m", "status": s, "time": 10.0, "path_length": 9.0,
             "min_separation": 0.1, "discomfort": 0.0, "steps": 100, "collider_age": age}
            for s, age in (("REACHED", None), ("COLLISION", 0.4), ("COLLISION", 0.999),
                           ("COLLISION", 1.0), ("TIMEOUT", None))]
    summary = summarize(rows)
    assert summary[0]["sudden_collision_rate"] == pytest.approx(2 / 5)
    assert summary[0]["collision_rate"] == pytest.approx(3 / 5)
    said = findings(summary)
    assert "2 of m's 3 collisions were with a pedestrian who had been in the scene less " \
           "than 1 s" in " ".join(said)


def test_discomfort_pools_the_steps_of_every_episode_as_crowdnav_does():
    # 2 of 10 steps close in a collision, 3 of 290 in a success, none of 100: CrowdNav's
    # frequency is 5 steps in danger of 400, not the mean of the episodes' shares.
    rows = [{"method": "m", "status": s, "time": n / 10, "path_length": 1.0,
             "min_separation": 0.1, "discomfort": close / n, "steps": n, "collider_age": None}
            for s, close, n in (("COLLISION", 2, 10), ("REACHED", 3, 290), ("REACHED", 0, 100))]
    assert summarize(rows)[0]["discomfort"] == pytest.approx(5 / 400)
    assert summarize(rows)[0]["discomfort_percent"] == pytest.approx(1.25)
    assert summarize(rows[2:])[0]["discomfort"] == 0.0


def test_bad_replays_are_refused_by_name():
    with pytest.raises(ValueError, match=r"track: a replay needs a track"):
        _scenario([])
    with pytest.raises(ValueError, match=r"track\[1\]: the times must increase"):
        _scenario([[1.0, 2.0, 3.0], [1.0, 2.0, 4.0]])
    with pytest.raises(ValueError, match=r"track\[0\]: expected \[t, x, y\]"):
        _scenario([[1.0, 2.0]])


# -- the crowd benchmark ---------------------------------------------------------------------

SCENE = "".join(f"{f}\t{pid}\t{x:.2f}\t{y:.2f}\n" for pid, (x0, y0, vx, vy) in
                enumerate([(0.0, 0.0, 1.0, 0.5), (12.0, 9.0, -1.0, -0.5), (6.0, 0.0, 0.0, 1.0)], 1)
                for f in range(0, 400, 10)
                for x, y in [(x0 + vx * 0.04 * f / 4, y0 + vy * 0.04 * f / 4)])


def _scene(tmp_path: Path) -> Path:
    return _file(tmp_path, SCENE)


def test_episodes_are_drawn_as_the_protocol_says(tmp_path):
    from hapf.experiments.crowd_benchmark import INSET, MIN_CROSSING, draw_episode

    crowd = load_eth_ucy(_scene(tmp_path))
    x0, y0, x1, y1 = crowd.extent()
    first, last = crowd.duration()
    for k in range(20):
        e = draw_episode(crowd, 7, k, 0.3, 1.0)
        start, goal = (e["start_x"], e["start_y"]), (e["goal_x"], e["goal_y"])
        assert math.dist(start, goal) >= MIN_CROSSING
        # On opposite edges, INSET inside the extent.
        xs, ys = {round(start[0], 9), round(goal[0], 9)}, {round(start[1], 9), round(goal[1], 9)}
        on_x = xs == {round(x0 + INSET, 9), round(x1 - INSET, 9)}
        on_y = ys == {round(y0 + INSET, 9), round(y1 - INSET, 9)}
        assert on_x or on_y
        for p in (start, goal):
            assert x0 + INSET - 1e-9 <= p[0] <= x1 - INSET + 1e-9
            assert y0 + INSET - 1e-9 <= p[1] <= y1 - INSET + 1e-9
        assert first <= e["t0"] <= last
        # 1 m between the robot's edge and every pedestrian's at t0.
        for q in crowd.positions(e["t0"]):
            assert np.linalg.norm(q - start) - 0.3 - 0.3 >= INSET - 1e-9
    assert draw_episode(crowd, 7, 3, 0.3, 1.0) == draw_episode(crowd, 7, 3, 0.3, 1.0)
    assert draw_episode(crowd, 7, 3, 0.3, 1.0) != draw_episode(crowd, 8, 3, 0.3, 1.0)


def test_separation_and_discomfort_from_a_hand_made_episode():
    import hapf_cpp
    from hapf.experiments.crowd_benchmark import separations

    class Episode:
        steps: ClassVar = [{"step": 0, "x": 0.0, "y": 0.0, "yaw": 0.0},
                 {"step": 1, "x": 0.0, "y": 0.0, "yaw": 0.0},
                 {"step": 2, "x": 1.0, "y": 0.0, "yaw": 0.0},
                 {"step": 3, "x": 2.0, "y": 0.0, "yaw": 0.0}]
        obstacles: ClassVar = [{"step": 1, "x": 3.0, "y": 0.0, "radius": 0.3},
                     {"step": 2, "x": 1.0, "y": 0.7, "radius": 0.3},
                     {"step": 2, "x": 5.0, "y": 0.0, "radius": 0.3}]

    gaps = separations(Episode(), hapf_cpp.Footprint.disc(0.3))
    np.testing.assert_allclose(gaps, [2.4, 0.1, math.inf])


def test_a_benchmark_run_writes_scenarios_that_run_alone(tmp_path):
    import csv
    import json
    import subprocess
    import sys

    from hapf.experiments.crowd_benchmark import run_crowd_benchmark

    out = tmp_path / "out"
    written = run_crowd_benchmark(_scene(tmp_path), out, methods=["navfn+dwa"], episodes=2,
                                  seed=1, workers=1, save_episodes=True)
    assert {"rows.csv", "episodes.csv", "summary.json", "results.md", "outcomes.png"} <= \
        {p.name for p in written}
    with (out / "episodes.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert list(rows[0])[:7] == ["episode", "t0", "start_x", "start_y", "goal_x", "goal_y",
                                  "status"]
    assert len(rows) == 2 and [r["episode"] for r in rows] == ["0", "1"]
    summary = json.loads((out / "summary.json").read_text())[0]
    assert summary["success_rate"] + summary["collision_rate"] + summary["timeout_rate"] == 1.0
    # Episode 1 again, alone, through hapf simulate: the same outcome and time.
    saved = json.loads((out / "episodes" / "navfn+dwa" / "episode_1" / "summary.json").read_text())
    again = subprocess.run([sys.executable, "-m", "hapf", "simulate",
                            str(out / "scenarios" / "episode_1.yaml"), "--method", "navfn+dwa",
                            "--out", str(tmp_path / "again"), "--no-animation"],
                           capture_output=True, text=True)
    alone = json.loads((tmp_path / "again" / "summary.json").read_text())
    assert (alone["status"], alone["duration"]) == (saved["status"], saved["duration"])
    row = next(r for r in rows if r["episode"] == "1")
    assert row["status"] == saved["status"]
    assert again.returncode == (0 if saved["status"] == "REACHED" else 1)


def _hall_scenario(obstacles: list[dict]) -> sim.Scenario:
    """A Jackal at 1 m/s standing at (5.5, 5.0) in the hall, a 360-degree lidar, and
    ``obstacles``."""
    return sim.parse_scenario({
        "map": "hall_map.yaml", "robot": {"preset": "jackal", "max_speed": 1.0},
        "start": [5.5, 5.0, 0.0], "goal": [12.5, 5.0], "dt": 0.1, "time_limit": 30,
        "sensor": {"type": "lidar", "beams": 90, "fov": 2 * math.pi, "range_min": 0.1,
                   "range_max": 10.0}, "obstacles": obstacles}, base=SCENARIOS)


def test_an_orca_walker_enters_only_once_clear_of_the_robot():
    from hapf.sim.orca import ENTRY_GAP, OrcaCrowd

    # Due at 0.5 s where the robot stands (0.3 m off its centre): it waits, unmoved,
    # while the robot stays, and steps in at the first step the robot is ENTRY_GAP clear.
    door = {"shape": "disc", "radius": 0.3, "position": [5.8, 5.0],
            "motion": {"type": "orca", "goal": [5.8, 9.0], "speed": 1.0, "start_time": 0.5}}
    scenario = _hall_scenario([door])
    world = World(scenario)
    r = scenario.robot_radius
    standing = (5.5, 5.0, 0.0, 0.0, r)
    for _ in range(20):
        world.move_obstacles(standing)
        assert not world.present[0]
    np.testing.assert_allclose(world.positions[0], (5.8, 5.0), atol=1e-6)
    # Just short of the gap, then just beyond it.
    near = (5.8 + 0.3 + r + ENTRY_GAP - 0.01, 5.0, 0.0, 0.0, r)
    world.move_obstacles(near)
    assert not world.present[0]
    world.move_obstacles((near[0] + 0.02, *near[1:]))
    assert world.present[0]
    with pytest.raises(ValueError, match=r"entry_gap"):
        OrcaCrowd([], entry_gap=-1.0)


def test_orca_walkers_avoid_a_standing_robot_and_leave_at_their_goal():
    # A walker heads through the robot's disc (0.1 m off its centre: ORCA stalls in a
    # perfectly symmetric meeting); with ORCA it goes round it.
    obstacle = {"shape": "disc", "radius": 0.3, "position": [3.0, 5.1],
                "motion": {"type": "orca", "goal": [8.0, 5.1], "speed": 1.0}}
    late = {"shape": "disc", "radius": 0.3, "position": [10.0, 8.0],
            "motion": {"type": "orca", "goal": [11.0, 8.0], "speed": 1.0, "start_time": 1.0}}
    scenario = _hall_scenario([obstacle, late])
    world = World(scenario)
    assert list(world.present) == [True, False]
    robot = (5.5, 5.0, 0.0, 0.0, scenario.robot_radius)
    least = math.inf
    for step in range(100):
        world.move_obstacles(robot)
        if world.present[0]:
            least = min(least, math.dist(world.positions[0], robot[:2]) - 0.3 - robot[4])
        if step == 9:
            assert world.present[1]  # it appears at 1.0 s
    assert least > 0.0
    # Both arrived and left.
    assert not world.present.any()
    assert math.dist(world.positions[0], (8.0, 5.1)) <= 0.2
    with pytest.raises(ValueError, match=r"motion.speed"):
        sim.parse_scenario({"map": "hall_map.yaml", "robot": {"preset": "jackal"},
                            "start": [5.5, 5.0], "goal": [12.5, 5.0], "dt": 0.1,
                            "time_limit": 30, "sensor_range": 5,
                            "obstacles": [{**obstacle, "motion": {"type": "orca",
                                                                   "goal": [8, 5]}}]},
                           base=SCENARIOS)
