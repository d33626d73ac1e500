"""The C++ local planners through hapf_cpp (DWA, MPPI, RPP), and the simulator's
``<global>+<local>`` methods: bad parameters, the dynamic window, determinism, and the
compositions on both robot models."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import hapf_cpp
from hapf import sim
from hapf.sim.controllers import LOCAL_NAMES, METHODS
from hapf.sim.global_planners import GLOBAL_PLANNERS

SCENARIOS = Path(__file__).resolve().parents[2] / "maps" / "scenarios"


def _world(rows: int = 60, cols: int = 60, res: float = 0.05, seed: int = 0):
    rng = np.random.default_rng(seed)
    occ = np.zeros((rows, cols), dtype=bool)
    for r, c in rng.integers(0, [rows, cols], size=(25, 2)):
        occ[r:r + 3, c:c + 3] = True
    grid = hapf_cpp.GridMap(occ, resolution=res)
    return grid, hapf_cpp.distance_transform(occ)


@pytest.mark.parametrize("cls, name, value, message", [
    (hapf_cpp.DwaParams, "vx_samples", 0, "vx_samples must be >= 1"),
    (hapf_cpp.DwaParams, "sim_time", -1.0, "sim_time must be finite and > 0"),
    (hapf_cpp.MppiParams, "temperature", 0.0, "temperature must be finite and > 0"),
    (hapf_cpp.MppiParams, "batch_size", 0, "batch_size must be >= 1"),
    (hapf_cpp.MppiParams, "vx_std", float("nan"), "vx_std must be finite and >= 0"),
    (hapf_cpp.RppParams, "lookahead_dist", 0.0, "lookahead_dist must be finite and > 0"),
    (hapf_cpp.LocalCostmapParams, "inflation_radius", -1.0,
     "inflation_radius must be finite and >= 0"),
])
def test_bad_parameters_get_a_value_error_naming_them(cls, name, value, message):
    with pytest.raises(ValueError, match=message):
        cls(**{name: value})
    with pytest.raises(TypeError, match=name):
        cls(**{name: "fast"})


def test_params_are_nav2s_defaults_and_round_trip():
    dwa, mppi, rpp = hapf_cpp.DwaParams(), hapf_cpp.MppiParams(), hapf_cpp.RppParams()
    assert (dwa.vx_samples, dwa.vtheta_samples, dwa.sim_time) == (20, 20, 1.7)
    assert (dwa.path_dist_scale, dwa.goal_dist_scale, dwa.base_obstacle_scale) == (32, 24, 0.02)
    assert (mppi.batch_size, mppi.time_steps, mppi.model_dt) == (2000, 56, 0.05)
    assert (mppi.temperature, mppi.gamma, mppi.vx_std, mppi.wz_std) == (0.3, 0.015, 0.2, 0.4)
    assert (rpp.lookahead_dist, rpp.regulated_linear_scaling_min_radius) == (0.6, 0.9)
    import pickle

    p = hapf_cpp.MppiParams(batch_size=100, seed=3)
    assert pickle.loads(pickle.dumps(p)) == p
    assert eval(repr(p), {"MppiParams": hapf_cpp.MppiParams}) == p


def test_mppi_is_sized_to_the_robot_from_the_speed_nav2_tuned_it_for():
    from hapf.sim.local_planners import MppiPlanner, mppi_params_for

    nav2 = hapf_cpp.MppiParams(seed=7)
    # At or below Nav2's 0.5 m/s (a TurtleBot3 at 0.22 m/s) it is Nav2's defaults.
    assert mppi_params_for(0.22, seed=7) == nav2
    assert mppi_params_for(0.5, seed=7) == nav2
    # A Jackal at 1 m/s: the pruned plan and the speed noise twice Nav2's.
    fast = mppi_params_for(1.0, seed=7)
    assert (fast.prune_distance, fast.vx_std) == (3.4, 0.4)
    assert fast.seed == 7 and (fast.batch_size, fast.wz_std) == (2000, 0.4)
    for bad in (0.0, -1.0, math.nan, math.inf):
        with pytest.raises(ValueError, match="max_speed"):
            mppi_params_for(bad)
    # In the simulator, the Jackal of a shipped scenario (held to 1 m/s) gets the sized ones.
    scenario = sim.load_scenario(SCENARIOS / "jackal_crowd_crossing.yaml", seed=7)
    simulation = sim.Simulation(scenario, "navfn+mppi")
    for _ in range(3):
        simulation.step()
    assert simulation.controller.local.planner.params == mppi_params_for(1.0, seed=7)
    # Parameters given by the caller are used as they are.
    given = hapf_cpp.MppiParams(batch_size=50)
    assert MppiPlanner(seed=7, params=given).planner.params == given


def test_a_bad_problem_gets_a_value_error():
    grid, d = _world()
    fp = hapf_cpp.Footprint.disc(0.105)
    lim = hapf_cpp.DiffDriveLimits()
    dwa = hapf_cpp.Dwa()
    path = np.array([[0.5, 0.5], [2.0, 2.0]])
    with pytest.raises(ValueError, match="dt"):
        dwa.compute(grid, d, fp, (0.5, 0.5, 0, 0, 0), path, (2, 2), 0.0, lim)
    with pytest.raises(ValueError, match="path"):
        dwa.compute(grid, d, fp, (0.5, 0.5, 0, 0, 0), np.zeros((3, 3)), (2, 2), 0.1, lim)
    with pytest.raises(ValueError, match="distance"):
        dwa.compute(grid, d[:10], fp, (0.5, 0.5, 0, 0, 0), path, (2, 2), 0.1, lim)
    with pytest.raises(ValueError, match="state"):
        dwa.compute(grid, d, fp, (0.5, 0.5, 0), path, (2, 2), 0.1, lim)
    with pytest.raises(ValueError, match="min_lookahead_dist"):
        hapf_cpp.rpp_compute(hapf_cpp.RppParams(min_lookahead_dist=2.0), grid, d, fp,
                             (0.5, 0.5, 0, 0, 0), path, (2, 2), 0.1, lim)


def _window_ok(state, command, dt, lim) -> bool:
    v_lo, v_hi, w_lo, w_hi = hapf_cpp.dynamic_window(state, dt, lim)
    return (v_lo - 1e-12 <= command[0] <= v_hi + 1e-12
            and w_lo - 1e-12 <= command[1] <= w_hi + 1e-12)


def test_dwa_and_mppi_commands_stay_in_the_window_and_dwa_picks_a_free_rollout():
    fp = hapf_cpp.Footprint.polygon([[-0.205, -0.155], [-0.205, 0.155], [0.077, 0.155],
                                     [0.077, -0.155]])
    lim = hapf_cpp.DiffDriveLimits(max_speed=0.26, max_angular_speed=1.82)
    rng = np.random.default_rng(4)
    free_choices = 0
    for seed in range(6):
        grid, d = _world(seed=seed)
        dwa, mppi = hapf_cpp.Dwa(), hapf_cpp.Mppi(hapf_cpp.MppiParams(batch_size=300))
        for _ in range(5):
            x, y, goal = *rng.uniform(0.5, 2.5, 2), rng.uniform(0.5, 2.5, 2)
            state = (x, y, rng.uniform(-3, 3), rng.uniform(0, 0.26), rng.uniform(-1.5, 1.5))
            path = np.linspace((x, y), goal, 30)
            for planner in (dwa, mppi):
                plan = planner.compute(grid, d, fp, state, path, goal, 0.1, lim)
                assert _window_ok(state, plan.command, 0.1, lim)
            plan = dwa.compute(grid, d, fp, state, path, goal, 0.1, lim)
            if plan.status == hapf_cpp.PlanStatus.REACHED and not hapf_cpp.local_collision(
                    grid, d, fp, state[:3]):
                free_choices += 1
                assert not any(hapf_cpp.local_collision(grid, d, fp, p)
                               for p in plan.trajectory)
    assert free_choices > 10


def test_mppi_is_deterministic_under_a_seed_on_any_number_of_threads():
    grid, d = _world(seed=2)
    fp = hapf_cpp.Footprint.disc(0.105)
    lim = hapf_cpp.DiffDriveLimits()
    path = np.linspace((0.4, 0.4), (2.6, 2.6), 40)

    def commands(threads: int, seed: int = 5) -> list[tuple[float, float]]:
        hapf_cpp.set_num_threads(threads)
        try:
            mppi = hapf_cpp.Mppi(hapf_cpp.MppiParams(batch_size=400, seed=seed))
            state = (0.4, 0.4, 0.8, 0.0, 0.0)
            out = []
            for _ in range(4):
                c = mppi.compute(grid, d, fp, state, path, (2.6, 2.6), 0.1, lim).command
                out.append(c)
                state = hapf_cpp.step_diff_drive(state, c, 0.1, lim)
            return out
        finally:
            hapf_cpp.set_num_threads(0)

    assert commands(1) == commands(2) == commands(3)
    assert commands(2) != commands(2, seed=6)


def test_rpp_regulates_on_hand_made_curvatures_and_proximities():
    p = hapf_cpp.RppParams()
    assert hapf_cpp.regulated_linear_velocity(p, 0.0, 5.0, 10.0) == 0.5
    assert hapf_cpp.regulated_linear_velocity(p, 1 / 0.45, 5.0, 10.0) == pytest.approx(0.25)
    assert hapf_cpp.regulated_linear_velocity(p, 0.0, 0.15, 10.0) == pytest.approx(0.25)
    q = hapf_cpp.RppParams(regulated_linear_scaling_min_speed=0.0)
    assert hapf_cpp.regulated_linear_velocity(q, 1 / 0.3, 0.24, 10.0) == pytest.approx(0.5 / 3)
    assert hapf_cpp.regulated_linear_velocity(p, 0.0, 5.0, 0.01) == pytest.approx(0.05)


def test_every_composition_is_registered_and_listed_by_the_command_line():
    for g in GLOBAL_PLANNERS:
        for local in LOCAL_NAMES:
            assert f"{g}+{local}" in METHODS
    for name in ("hybrid+apf", "hybrid+dwa", "navfn+dwa", "hybrid+mppi", "navfn+mppi",
                 "hybrid+rpp", "navfn+rpp", "hybrid-replan", "hybrid-dstar", "apf"):
        assert name in METHODS
    out = subprocess.run([sys.executable, "-m", "hapf", "simulate", "--help"],
                         capture_output=True, text=True, check=True).stdout
    for name in METHODS:
        assert name in out


@pytest.mark.parametrize("method", ["navfn+dwa", "hybrid+mppi", "navfn+rpp", "astar+dwa",
                                    "dstar+pure_pursuit", "navfn+apf"])
def test_compositions_run_on_both_robot_models(method):
    holonomic = sim.load_scenario(SCENARIOS / "map1_walkers.yaml")
    diff = sim.load_scenario(SCENARIOS / "tb3_house_walkers.yaml")
    for scenario in (holonomic, diff):
        simulation = sim.Simulation(scenario, method, record_plans=True)
        for _ in range(30):
            if simulation.done:
                break
            simulation.step()
        episode = simulation.episode()
        assert episode.status in ("TIMEOUT", "REACHED")
        assert episode.metrics["planner_step_ms_p50"] is not None
        assert episode.metrics["planner_step_ms_p95"] >= episode.metrics["planner_step_ms_p50"]
        moved = math.hypot(episode.steps[-1]["x"] - episode.steps[0]["x"],
                           episode.steps[-1]["y"] - episode.steps[0]["y"])
        assert moved > 0.0, (method, scenario.robot.model)
        if method.split("+")[1] in ("dwa", "mppi", "rpp"):
            assert any(t is not None and len(t) > 1 for t in episode.trajectories)
