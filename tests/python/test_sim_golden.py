"""Golden episodes: the exact outcome of every simulator method on every shipped scenario
of the holonomic robot (seed 0), recorded before the simulator was split into the truth,
the robot, its sensors, its belief and its controllers. A refactor must leave each
status, step count and trajectory as it was. Trajectories are compared through the
SHA-256 of their (x, y) rounded to 1e-9 m, so that a change of floating-point order in a
last digit is not a change of behaviour. ``HAPF_WRITE_GOLDEN=1 pytest
tests/python/test_sim_golden.py`` rewrites the file; do that only for an intended change
of behaviour, and say so.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path

import numpy as np
import pytest

from hapf import sim

GOLDEN = Path(__file__).resolve().parent / "golden" / "sim.json"
SCENARIOS = Path(__file__).resolve().parents[2] / "maps" / "scenarios"
#: The scenarios of the holonomic disc (issue 14's robot), pinned.
PINNED = ("corridor_oncoming", "forest_walkers", "map1_walkers", "map2_gap_closing",
          "room_door_blocked")
METHODS = ("apf", "apf+random_walk", "apf+virtual_obstacle", "apf+wall_following",
           "apf+subgoals", "hybrid-replan", "hybrid-dstar", "hybrid+apf")


def _record(name: str, method: str) -> dict:
    scenario = sim.load_scenario(SCENARIOS / f"{name}.yaml", seed=0)
    episode = sim.run_episode(scenario, method)
    xy = np.round(np.array([[s["x"], s["y"]] for s in episode.steps]), 9)
    return {"status": episode.status, "steps": len(episode.steps) - 1,
            "replans": episode.metrics["replans"],
            "last": xy[-1].tolist(),
            "sha256": hashlib.sha256(np.ascontiguousarray(xy).tobytes()).hexdigest()}


CASES = [(n, m) for n in PINNED for m in METHODS]


def test_write_golden():
    if not os.environ.get("HAPF_WRITE_GOLDEN"):
        pytest.skip("set HAPF_WRITE_GOLDEN=1 to rewrite the golden episodes")
    GOLDEN.write_text(json.dumps({f"{n}/{m}": _record(n, m) for n, m in CASES}, indent=1) + "\n")


@pytest.mark.parametrize("name, method", CASES)
def test_episode_is_as_recorded(name, method):
    golden = json.loads(GOLDEN.read_text())[f"{name}/{method}"]
    assert _record(name, method) == golden
