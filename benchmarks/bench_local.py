"""The local planners, side by side with python-motion-planning's DWA in one process.

    make bench            (or: .venv/bin/python benchmarks/bench_local.py [--rounds 7])

The map and state of every contestant: the 20 x 20 m room of bench_robot.py at 0.05 m
(400 x 400 cells) with its 20 discs of 0.3 m rasterised into the grid, a diff drive
(1 m/s, 2 rad/s, 2.5 m/s^2, 3.2 rad/s^2, a disc of 0.27 m) at (10, 10) heading 0.3 rad
and moving at (0.5 m/s, 0.1 rad/s), its global plan the straight line to (19, 19).

- ``dwa``: hapf_cpp.Dwa, 20 x 20 samples rolled out for sim_time 1.7 s at 0.1 s.
- ``pmp_dwa``: python-motion-planning's DWA (GPL-3, the bench extra only) on the same
  grid, state and plan, its velocity resolution set so that it samples 20 x 20 too, its
  predict_time 1.7 s at dt 0.1 s.
- ``mppi``: hapf_cpp.Mppi with Nav2's defaults (batch_size 2000, time_steps 56,
  model_dt 0.05), on the pool (both cores).
- ``step``: a whole simulator step of ``navfn+dwa`` on bench_robot.py's world (a Jackal
  held to 1 m/s, a 360-beam lidar and its costmap, 20 discs on random walks): the
  median step of one episode per round.
- The host control (bench_peers.control_kernel, about 1 ms) in the same rounds.

Each round runs the contestants in a shuffled order; a task's sample is the median of
its calls in that round. Writes benchmarks/results/local.md and local.json.
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import hapf_cpp
from hapf import sim

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_peers import control_kernel, fmt_ms, shuffled_rounds, write_results
from bench_robot import RES, room
from bench_robot import scenario as robot_scenario

STATE = (10.0, 10.0, 0.3, 0.5, 0.1)
GOAL = (19.0, 19.0)
RADIUS = 0.27
LIMITS = hapf_cpp.DiffDriveLimits(max_speed=1.0, max_angular_speed=2.0, max_accel=2.5,
                                  max_decel=2.5, max_angular_accel=3.2)
DT = 0.1


def world() -> np.ndarray:
    """The room with 20 discs of 0.3 m rasterised (at least 1 m from the state)."""
    occ = room()
    rng = np.random.default_rng(1)
    centres = rng.uniform(2, 18, (40, 2))
    far = np.hypot(*(centres - STATE[:2]).T) > 1.0
    grid = hapf_cpp.GridMap(occ, resolution=RES)
    for x, y in centres[far][:20]:
        rc = grid.world_to_cells(np.array([[x, y]]))[0]
        cells = hapf_cpp.disc_cells(rc, 0.3 / RES, occ.shape, inclusive=True)
        occ[cells[:, 0], cells[:, 1]] = True
    return occ


def plan_line(n: int = 200) -> np.ndarray:
    """The straight plan from the state to the goal, (n, 2) metres."""
    return np.linspace(STATE[:2], GOAL, n)


def pmp_dwa(occ: np.ndarray, samples: int = 20):
    """python-motion-planning's DWA on the same map, state and plan, and its observation;
    None when it is not installed."""
    try:
        import python_motion_planning as pmp
        from gymnasium import spaces
    except ImportError:
        return None
    rows = occ.shape[0]
    # Its grid is indexed (x, y); ours (row, col) with row 0 at the top.
    type_map = np.where(occ[::-1].T, pmp.TYPES.OBSTACLE, pmp.TYPES.FREE).astype(np.int8)
    grid = pmp.Grid(bounds=[[0, rows * RES], [0, rows * RES]], resolution=RES,
                    type_map=type_map)
    acc = np.array([LIMITS.max_accel, 0.0, LIMITS.max_angular_accel])
    robot = pmp.DiffDriveRobot(dim=2, radius=RADIUS, max_lin_speed=LIMITS.max_speed,
                               max_ang_speed=LIMITS.max_angular_speed, action_min=-acc,
                               action_max=acc)
    obs_space = spaces.Box(low=-np.inf, high=np.inf, shape=(6,))
    act_space = spaces.Box(low=-acc, high=acc)
    # Its window is v +- acc dt; np.arange(low, high, reso) plus the high end: 20 each.
    reso = np.array([2 * acc[0] * DT / (samples - 1) * 1.0001, 1.0,
                     2 * acc[2] * DT / (samples - 1) * 1.0001])
    path = [tuple(p) for p in plan_line()]
    dwa = pmp.DWA(observation_space=obs_space, action_space=act_space, dt=DT, path=path,
                  max_lin_speed=LIMITS.max_speed, max_ang_speed=LIMITS.max_angular_speed,
                  robot_model=robot, obstacle_grid=grid, vel_reso=reso, predict_time=1.7)
    x, y, yaw, v, w = STATE
    obs = np.array([x, y, yaw, v * math.cos(yaw), v * math.sin(yaw), w])
    return dwa, obs


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rounds", type=int, default=7)
    args = ap.parse_args()
    occ = world()
    grid = hapf_cpp.GridMap(occ, resolution=RES)
    distance = hapf_cpp.distance_transform(occ)
    footprint = hapf_cpp.Footprint.disc(RADIUS)
    path = plan_line()
    dwa = hapf_cpp.Dwa(hapf_cpp.DwaParams(vx_samples=20, vtheta_samples=20, sim_time=1.7,
                                          time_granularity=0.1))
    mppi = hapf_cpp.Mppi()
    peer = pmp_dwa(occ)
    folder = Path(tempfile.mkdtemp(prefix="hapf-bench-local-"))
    s = robot_scenario(folder)
    samples: dict[str, list[float]] = {"dwa": [], "pmp_dwa": [], "mppi": [], "step": [],
                                       "control": []}
    outcome: dict = {}

    def timed(call, n: int) -> float:
        ts = []
        for _ in range(n):
            t0 = time.perf_counter()
            call()
            ts.append(time.perf_counter() - t0)
        return statistics.median(ts)

    def run_dwa() -> None:
        samples["dwa"].append(timed(lambda: dwa.compute(grid, distance, footprint, STATE, path,
                                                        GOAL, DT, LIMITS), 200))
        outcome["dwa"] = dwa.compute(grid, distance, footprint, STATE, path, GOAL, DT,
                                     LIMITS).candidates

    def run_peer() -> None:
        controller, obs = peer
        samples["pmp_dwa"].append(timed(lambda: controller.get_action(obs), 5))

    def run_mppi() -> None:
        mppi.reset()
        samples["mppi"].append(timed(lambda: mppi.compute(grid, distance, footprint, STATE,
                                                          path, GOAL, DT, LIMITS), 20))

    def run_step() -> None:
        e = sim.run_episode(s, "navfn+dwa")
        outcome.update(status=e.status, steps=e.metrics["steps"])
        samples["step"].append(e.metrics["step_ms_median"] / 1e3)

    def run_control() -> None:
        samples["control"].append(timed(control_kernel, 20))

    tasks = {"dwa": run_dwa, "mppi": run_mppi, "step": run_step, "control": run_control}
    if peer is not None:
        tasks["pmp_dwa"] = run_peer
        controller, obs = peer
        controller.get_action(obs)  # numba's compilation, untimed
    med, lo_hi, rows = shuffled_rounds(tasks, samples, args.rounds, seed=32)
    ratio = med["pmp_dwa"] / med["dwa"] if med["pmp_dwa"] else None
    rows.append({"task": "pmp_dwa / dwa", "ratio": ratio, "episode": outcome})

    told = ("n/a (python-motion-planning not installed)" if ratio is None
            else f"{ratio:.0f}x")
    label = {"dwa": "hapf DWA, 20 x 20 samples, sim_time 1.7 s at 0.1 s | <= 0.5",
             "pmp_dwa": "python-motion-planning DWA, same map, state, plan and samples | ",
             "mppi": "hapf MPPI, Nav2 defaults (2000 x 56 x 0.05 s) | <= 10",
             "step": "simulator step, navfn+dwa, Jackal, lidar + costmap, 20 walkers | <= 1.0",
             "control": "host control (np.sin kernel) | "}
    lines = ["# The local planners", "",
             f"benchmarks/bench_local.py, {args.rounds} rounds, contestants in turn "
             f"(hapf_cpp threads: {hapf_cpp.get_num_threads()}).", "",
             "| task | median (ms) | fastest round | slowest round | target |",
             "|---|---|---|---|---|"]
    for k in samples:
        name, target = label[k].split(" | ")
        lines.append(f"| {name} | {fmt_ms(med[k])} | {fmt_ms(lo_hi[k][0])} | {fmt_ms(lo_hi[k][1])} "
                     f"| {target} |")
    lines += ["", f"python-motion-planning's DWA step over hapf's: {told} (target >= 20x). "
              f"hapf's DWA kept {outcome.get('dwa')} of 400 rollouts; the navfn+dwa "
              f"episode: {outcome.get('status')} in {outcome.get('steps')} steps."]
    write_results("local", "\n".join(lines) + "\n", rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
