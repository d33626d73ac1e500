"""The simulator: scenario files, exact swept geometry, episodes, determinism, outputs,
and an independent re-check of the recorded steps for collisions."""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import numpy as np
import pytest

from hapf import sim
from hapf.cli import main
from hapf.sim.geometry import point_segment_distance, segment_box_distance

SCENARIOS = sorted(p for p in (Path(__file__).parents[2] / "maps" / "scenarios").glob("*.yaml")
                   if not p.name.endswith("_map.yaml"))


def test_five_scenarios_are_shipped_and_load():
    assert len(SCENARIOS) >= 5
    for path in SCENARIOS:
        s = sim.load_scenario(path)
        assert s.robot_radius > 0 and s.dt > 0 and s.obstacles


BASE = {"map": "open", "robot": {"radius": 1.0, "max_speed": 2.0}, "start": [10.5, 9.5],
        "goal": [140.5, 89.5], "dt": 0.5, "time_limit": 100, "sensor_range": 10}


@pytest.mark.parametrize("change, message", [
    ({"robot": {"radius": -1, "max_speed": 2}}, "robot.radius: must be > 0"),
    ({"dt": "fast"}, "dt: expected a finite number"),
    ({"start": [10]}, r"start: expected \[x, y\]"),
    ({"goal": [1e6, 5]}, r"goal: \(1000000.0, 5.0\) is off the map"),
    ({"map": "atlantis"}, "map: "),
    ({"colour": "red"}, "scenario: unknown field"),
    ({"obstacles": [{"shape": "star", "position": [5, 5]}]}, "obstacles.0..shape: must be disc"),
    ({"obstacles": [{"shape": "disc", "position": [5, 5]}]}, "obstacles.0..radius"),
    ({"obstacles": [{"shape": "rect", "position": [5, 5], "size": [0, 2]}]},
     "obstacles.0..size: width and height must be > 0"),
    ({"obstacles": [{"shape": "disc", "position": [5, 5], "radius": 1,
                     "motion": {"type": "linear"}}]}, "obstacles.0..motion.velocity"),
    ({"obstacles": [{"shape": "disc", "position": [5, 5], "radius": 1,
                     "motion": {"type": "patrol", "waypoints": [[1, 1]], "speed": 1}}]},
     "obstacles.0..motion.waypoints: a patrol needs at least two"),
    ({"obstacles": [{"shape": "disc", "position": [5, 5], "radius": 1, "hidden": "yes"}]},
     "obstacles.0..hidden"),
])
def test_a_malformed_scenario_names_the_field(change, message):
    with pytest.raises(ValueError, match=message.replace(".0.", r"\[0\]")):
        sim.parse_scenario({**BASE, **change})
    del_start = {k: v for k, v in BASE.items() if k != "start"}
    with pytest.raises(ValueError, match="start: missing"):
        sim.parse_scenario(del_start)


def test_swept_distances_are_exact():
    rng = np.random.default_rng(0)
    for _ in range(200):
        a, b = rng.uniform(-5, 5, 2), rng.uniform(-5, 5, 2)
        lo = rng.uniform(-3, 2, 2)
        hi = lo + rng.uniform(0.1, 3, 2)
        t = np.linspace(0, 1, 4001)[:, None]
        pts = a + t * (b - a)
        gap = np.maximum(np.maximum(lo - pts, pts - hi), 0.0)
        brute = np.linalg.norm(gap, axis=1).min()
        got = segment_box_distance(a, b, lo[None], hi[None])[0]
        # Sampling only overestimates, by at most half a sample's spacing.
        assert got <= brute + 1e-12 and brute - got <= np.linalg.norm(b - a) / 8000 + 1e-12
        c = rng.uniform(-5, 5, 2)
        assert point_segment_distance(c, a, b) == pytest.approx(
            np.linalg.norm(pts - c, axis=1).min(), abs=np.linalg.norm(b - a) / 4000 + 1e-9)
    # A segment through a box, with both ends outside it: 0, which sampling the ends misses.
    assert segment_box_distance(np.array([-1.0, 0.5]), np.array([2.0, 0.5]),
                                np.array([[0.0, 0.0]]), np.array([[1.0, 1.0]]))[0] == 0.0


def _recheck(steps: list[dict], obstacles: list[dict], radius: float) -> float:
    """The least clearance of the recorded run, from the CSV rows alone: each obstacle's
    motion against the standing robot, then the robot's step against standing obstacles."""
    by_step: dict[int, list[dict]] = {}
    for o in obstacles:
        by_step.setdefault(int(o["step"]), []).append(o)
    xy = [np.array([float(s["x"]), float(s["y"])]) for s in steps]
    worst = np.inf
    for k in range(1, len(xy)):
        for o0, o1 in zip(by_step[k - 1], by_step[k]):
            p0 = np.array([float(o0["x"]), float(o0["y"])])
            p1 = np.array([float(o1["x"]), float(o1["y"])])
            for a, b, centre in ((xy[k - 1] - p0 + p1, xy[k - 1], p1), (xy[k - 1], xy[k], p1)):
                if o1["shape"] == "disc":
                    d = point_segment_distance(centre, a, b) - float(o1["radius"])
                else:
                    half = np.array([float(o1["width"]), float(o1["height"])]) / 2
                    d = segment_box_distance(a, b, (centre - half)[None], (centre + half)[None])[0]
                worst = min(worst, d - radius)
    return worst


def test_episodes_reach_without_collision_and_recheck_clean(tmp_path):
    path = next(p for p in SCENARIOS if p.name == "corridor_oncoming.yaml")
    scenario = sim.load_scenario(path)
    for method in ("hybrid+apf", "hybrid-dstar", "hybrid-replan"):
        episode = sim.run_episode(scenario, method)
        assert episode.status == "REACHED", method
        assert episode.metrics["min_clearance"] >= 0.0
        files = sim.write_episode(episode, scenario, tmp_path / method, animation=False)
        assert [f.name for f in files] == ["summary.json", "steps.csv", "obstacles.csv"]
        summary = json.loads(files[0].read_text())
        assert summary["status"] == "REACHED" and summary["robot_radius"] == 0.3
        steps = list(csv.DictReader(files[1].open()))
        obstacles = list(csv.DictReader(files[2].open()))
        assert list(steps[0])[:4] == ["step", "t", "x", "y"]
        assert list(obstacles[0])[:8] == ["step", "id", "shape", "x", "y", "radius", "width",
                                          "height"]
        assert _recheck(steps, obstacles, 0.3) >= 0.0, method
        assert summary["replans"] >= 1 and summary["replan_ms_p50"] is not None


def test_a_collision_is_found_between_steps():
    # A robot that drives straight at a wall: the episode must end in COLLISION at the
    # wall, not pass through it between two step ends.
    scenario = sim.parse_scenario({**BASE, "map": "narrow", "start": [10.5, 79.5],
                                   "goal": [140.5, 19.5], "robot": {"radius": 0.4,
                                                                     "max_speed": 6.0},
                                   "dt": 1.0})

    class Straight(sim.controllers.Controller):
        name = "straight"

        def act(self, obs):
            return sim.Command(v=6.0, direction=(1.0, 0.0))  # east

    episode = sim.run_episode(scenario, Straight())  # an instance runs as a name does
    assert episode.status == "COLLISION" and episode.method == "straight"
    assert episode.steps[-1]["x"] < 100


def test_runs_are_deterministic_and_apf_is_reported_as_it_is():
    path = next(p for p in SCENARIOS if p.name == "forest_walkers.yaml")
    scenario = sim.load_scenario(path, seed=3)
    a = sim.run_episode(scenario, "hybrid+apf")
    b = sim.run_episode(scenario, "hybrid+apf")
    assert a.steps == b.steps and a.obstacles == b.obstacles
    assert a.metrics["step_ms_median"] <= a.metrics["step_ms_max"]
    import hapf

    try:
        hapf.set_num_threads(1)
        one = sim.run_episode(scenario, "hybrid+apf")
    finally:
        hapf.set_num_threads(0)
    assert one.steps == a.steps  # any number of threads
    other = sim.run_episode(sim.load_scenario(path, seed=4), "hybrid+apf")
    assert other.obstacles != a.obstacles  # the random walks follow the seed
    # The paper's APF stalls among the trees: STUCK, which the recorded steps confirm (net
    # motion over the last STUCK_SECONDS below the robot's radius, from a recompute).
    apf = sim.run_episode(scenario, "apf")
    assert apf.status == "STUCK"
    window = round(sim.episode.STUCK_SECONDS / scenario.dt)
    last, before = apf.steps[-1], apf.steps[-1 - window]
    assert math.hypot(last["x"] - before["x"], last["y"] - before["y"]) < scenario.robot_radius
    assert sim.summarize([a, b])["reached_rate"] == (a.status == "REACHED")


def test_the_command_line(tmp_path):
    path = next(p for p in SCENARIOS if p.name == "corridor_oncoming.yaml")
    assert main(["simulate", str(path), "--method", "hybrid-dstar", "--out",
                 str(tmp_path)]) == 0
    for name in ("summary.json", "steps.csv", "obstacles.csv", "animation.gif"):
        assert (tmp_path / name).is_file(), name
    with pytest.raises(SystemExit) as exit_:
        main(["simulate", str(path), "--method", "teleport"])
    assert exit_.value.code == 2


def test_methods_are_one_registry_entry_each():
    from hapf.sim import controllers

    assert tuple(controllers.METHODS)[:8] == ("apf", "apf+random_walk", "apf+virtual_obstacle",
                                              "apf+wall_following", "apf+subgoals",
                                              "hybrid-replan", "hybrid-dstar", "hybrid+apf")
    # Then every <global>+<local> composition but hybrid+apf, each once.
    rest = tuple(controllers.METHODS)[8:]
    assert len(rest) == len(set(rest)) == 4 * 5 - 1
    assert controllers.METHODS["hybrid+apf"] is controllers.HybridApf
    assert controllers.summary("hybrid-dstar").startswith("The Replanner (D* Lite)")
    with pytest.raises(ValueError, match="new name"):
        controllers.register(controllers.HybridApf)
    with pytest.raises(ValueError, match="method must be one of apf, "):
        sim.make_controller("teleport")


def test_animations_gif_always_and_mp4_where_ffmpeg_is(tmp_path, monkeypatch):
    from hapf.sim import animation

    path = next(p for p in SCENARIOS if p.name == "corridor_oncoming.yaml")
    scenario = sim.load_scenario(path)
    episode = sim.run_episode(scenario, "hybrid-replan")
    made: list[str] = []
    monkeypatch.setattr(animation, "animate", lambda e, s, p, **k: made.append(p.name) or p)
    monkeypatch.setattr(animation, "ffmpeg_available", lambda: False)
    sim.write_episode(episode, scenario, tmp_path / "a")
    assert made == ["animation.gif"]
    monkeypatch.setattr(animation, "ffmpeg_available", lambda: True)
    sim.write_episode(episode, scenario, tmp_path / "b")
    assert made == ["animation.gif", "animation.gif", "animation.mp4"]
    monkeypatch.undo()
    with pytest.raises(ValueError, match=r"\.gif or \.mp4"):
        animation.animate(episode, scenario, tmp_path / "x.avi")
    if animation.ffmpeg_available():
        out = animation.animate(episode, scenario, tmp_path / "x.mp4")
        assert out.stat().st_size > 1000
    else:
        with pytest.raises(RuntimeError, match="needs ffmpeg"):
            animation.animate(episode, scenario, tmp_path / "x.mp4")


def test_the_dynamic_study(tmp_path):
    path = next(p for p in SCENARIOS if p.name == "corridor_oncoming.yaml")
    assert main(["study", "--dynamic", "--out", str(tmp_path), "--seeds", "2", "--scenarios",
                 str(path), "--methods", "hybrid+apf", "apf", "--workers", "1",
                 "--quiet"]) == 0
    summary = json.loads((tmp_path / "summary.json").read_text())
    overall = {s["method"]: s for s in summary if s["scenario"] == "all"}
    assert overall["hybrid+apf"]["success_rate"] == 1.0
    assert overall["hybrid+apf"]["collision_rate"] == 0.0
    assert 0.125 <= overall["hybrid+apf"]["barn_score"] <= 0.25
    for s in overall.values():
        assert s["episodes"] == 2
        assert s["success_rate"] + s["collision_rate"] + s["timeout_rate"] + s["stuck_rate"] \
            == pytest.approx(1.0)
    text = (tmp_path / "results.md").read_text()
    assert "## What it shows" in text and "hybrid+apf reaches the goal in 100 %" in text
    assert (tmp_path / "success_by_scenario.png").is_file()
    # The shipped scenarios are installed with the package.
    assert len(sim.study.shipped_scenarios()) >= 5
