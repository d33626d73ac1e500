"""The real robot's simulator, side by side with IR-SIM in one process.

    make bench            (or: .venv/bin/python benchmarks/bench_robot.py [--rounds 7])

- ``lidar_scan``: 720 beams over 270 degrees to 30 m from the room's centre, on a 20 x 20
  m map at 0.05 m (400 x 400 cells, walls round it) with 20 discs of 0.3 m; the median
  of 200 scans per round.
- A whole simulator step, ``hybrid+apf`` on a diff drive (a Jackal held to 1 m/s) with a
  360-degree, 360-beam lidar and the costmap built from its scans, among 20 discs on
  random walks at 0.5 m/s in that room: the median step of one episode per round
  (motion, the sweeps, the scan, the costmap, the controller and the record).
- IR-SIM's ``env.step`` on the equivalent world: a diff robot with a 360-beam lidar
  dashing to its goal across a 20 x 20 m world among 20 discs of 0.3 m moving at up to
  0.5 m/s (``dash`` with ``wander``), with no grid map (its world is no harder than
  ours); the median of 200 steps per round.
- The host control (bench_peers.control_kernel, np.sin over 16,384 floats four times,
  about 1 ms) in the same rounds, so that a slow host shows as a slow control.

The contestants run in turn in every round, in a shuffled order. Writes
benchmarks/results/robot.md and robot.json.
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import hapf
from hapf import sim
from hapf.maps import save_map

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_peers import control_kernel, fmt_ms, shuffled_rounds, write_results

RES = 0.05
SIDE = 20.0

IRSIM_WORLD = """\
world: {height: 20, width: 20, step_time: 0.1, sample_time: 0.1, offset: [0, 0],
        collision_mode: 'stop', control_mode: 'auto'}
robot:
  - kinematics: {name: 'diff'}
    shape: {name: 'circle', radius: 0.27}
    state: [1, 1, 0]
    goal: [19, 19, 0]
    vel_max: [1.0, 1.0]
    behavior: {name: 'dash'}
    sensors:
      - {name: 'lidar2d', range_min: 0.1, range_max: 20, angle_range: 6.283185307179586,
         number: 360, noise: False}
obstacle:
  - number: 20
    distribution: {name: 'random', range_low: [3, 3, -3.14], range_high: [17, 17, 3.14]}
    kinematics: {name: 'omni'}
    behavior: {name: 'dash', wander: True, range_low: [3, 3, -3.14],
               range_high: [17, 17, 3.14]}
    vel_max: [0.5, 0.5]
    vel_min: [-0.5, -0.5]
    shape: {name: 'circle', radius: 0.3}
"""


def room() -> np.ndarray:
    """The 20 x 20 m room at 0.05 m, walls of two cells round it."""
    n = round(SIDE / RES)
    occ = np.zeros((n, n), dtype=bool)
    occ[:2], occ[-2:], occ[:, :2], occ[:, -2:] = True, True, True, True
    return occ


def scenario(folder: Path) -> sim.Scenario:
    """hapf's side of the world: the room, 20 random walkers, a Jackal with a lidar."""
    save_map(hapf.GridMap(room(), resolution=RES), folder / "room20.yaml")
    rng = np.random.default_rng(0)
    walkers = [{"shape": "disc", "position": [float(x), float(y)], "radius": 0.3,
                "motion": {"type": "random_walk", "speed": 0.5}}
               for x, y in rng.uniform(3, 17, (20, 2))]
    data = {"map": "room20.yaml", "robot": {"preset": "jackal", "max_speed": 1.0},
            "start": [1.0, 1.0, 0.78], "goal": [19.0, 19.0], "dt": 0.1, "time_limit": 60,
            "seed": 0, "goal_tolerance": 0.4,
            "sensor": {"type": "lidar", "beams": 360, "fov": 2 * math.pi, "range_max": 20.0},
            "obstacles": walkers}
    return sim.parse_scenario(data, folder, "room20")


def irsim_env(folder: Path):
    """IR-SIM's equivalent world, headless; None when IR-SIM is not installed."""
    try:
        import irsim
    except ImportError:
        return None
    os.environ.setdefault("MPLBACKEND", "Agg")
    path = folder / "irsim_world.yaml"
    path.write_text(IRSIM_WORLD)
    import logging

    logging.disable(logging.WARNING)
    return irsim.make(str(path), display=False, seed=0, log_level="ERROR")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rounds", type=int, default=7)
    args = ap.parse_args()
    folder = Path(tempfile.mkdtemp(prefix="hapf-bench-robot-"))
    s = scenario(folder)
    occ = room()
    rng = np.random.default_rng(1)
    discs = np.c_[rng.uniform(2, 18, (20, 2)), np.full(20, 0.3)]
    env = irsim_env(folder)
    samples: dict[str, list[float]] = {"lidar_scan": [], "step": [], "irsim": [],
                                       "control": []}
    outcome = {}

    def lidar() -> None:
        ts = []
        for _ in range(200):
            t0 = time.perf_counter()
            hapf.lidar_scan(occ, (10.0, 10.0, 0.3), resolution=RES, discs=discs)
            ts.append(time.perf_counter() - t0)
        samples["lidar_scan"].append(statistics.median(ts))

    def step() -> None:
        e = sim.run_episode(s, "hybrid+apf")
        outcome.update(status=e.status, steps=e.metrics["steps"])
        samples["step"].append(e.metrics["step_ms_median"] / 1e3)

    def irsim_step() -> None:
        env.reset()
        ts = []
        for _ in range(200):
            t0 = time.perf_counter()
            env.step()
            ts.append(time.perf_counter() - t0)
        samples["irsim"].append(statistics.median(ts))

    def control() -> None:
        ts = []
        for _ in range(20):
            t0 = time.perf_counter()
            control_kernel()
            ts.append(time.perf_counter() - t0)
        samples["control"].append(statistics.median(ts))

    tasks = {"lidar_scan": lidar, "step": step, "control": control}
    if env is not None:
        tasks["irsim"] = irsim_step
    med, lo_hi, rows = shuffled_rounds(tasks, samples, args.rounds, seed=31)
    ratio = med["irsim"] / med["step"] if med["irsim"] else None
    rows.append({"task": "irsim / step", "ratio": ratio, "episode": outcome})

    told = "n/a (IR-SIM not installed)" if ratio is None else f"{ratio:.1f}x"
    lines = ["# The real robot's simulator", "",
             f"benchmarks/bench_robot.py, {args.rounds} rounds, contestants in turn.", "",
             "| task | median (ms) | fastest round | slowest round | target |",
             "|---|---|---|---|---|",
             f"| lidar_scan, 720 beams / 270 deg / 30 m, 400 x 400 cells, 20 discs | "
             f"{fmt_ms(med['lidar_scan'])} | {fmt_ms(lo_hi['lidar_scan'][0])} | "
             f"{fmt_ms(lo_hi['lidar_scan'][1])} | <= 0.2 |",
             f"| simulator step, hybrid+apf, diff drive, lidar + costmap, 20 walkers | "
             f"{fmt_ms(med['step'])} | {fmt_ms(lo_hi['step'][0])} | {fmt_ms(lo_hi['step'][1])} "
             "| <= 1.0 |",
             f"| IR-SIM env.step, diff robot, 360-beam lidar, 20 moving discs | "
             f"{fmt_ms(med['irsim'])} | {fmt_ms(lo_hi['irsim'][0])} | "
             f"{fmt_ms(lo_hi['irsim'][1])} | |",
             f"| host control (np.sin kernel) | {fmt_ms(med['control'])} | "
             f"{fmt_ms(lo_hi['control'][0])} | {fmt_ms(lo_hi['control'][1])} | |", "",
             f"IR-SIM's step over hapf's: {told} (target >= 5x). hapf's episode: "
             f"{outcome.get('status')} in {outcome.get('steps')} steps."]
    write_results("robot", "\n".join(lines) + "\n", rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
