"""The gymnasium environment: gymnasium's own checker, seeding, the spaces, the reward's
terms on hand-made steps, and bad input."""

from __future__ import annotations

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")

from gymnasium.utils.env_checker import check_env  # noqa: E402

import hapf.sim.gym as hgym  # noqa: E402  (registers the environment)


def test_gymnasium_check_env_passes():
    env = gymnasium.make(hgym.ENV_ID, scenario="jackal_corridor_oncoming",
                         render_mode="rgb_array")
    check_env(env.unwrapped)
    frame = env.unwrapped.render()
    assert frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3


def test_seeding_and_the_observation():
    env = gymnasium.make(hgym.ENV_ID, scenario="jackal_corridor_oncoming")
    a, _ = env.reset(seed=3)
    b, _ = env.reset(seed=3)
    assert all(np.array_equal(a[k], b[k]) for k in a)
    assert a["scan"].shape == (720,) and a["scan"].dtype == np.float32
    assert (a["scan"] >= 0).all() and (a["scan"] <= 30.0).all()
    # The goal (28.5, 2.5) from the start (1.5, 2.5) facing +x: 27 m straight ahead.
    np.testing.assert_allclose(a["goal"], [27.0, 0.0], atol=1e-5)
    np.testing.assert_array_equal(a["velocity"], [0.0, 0.0])


def test_driving_ahead_earns_the_progress_less_the_step_cost():
    env = gymnasium.make(hgym.ENV_ID, scenario="jackal_corridor_oncoming").unwrapped
    env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(np.array([1.0, 0.0], np.float32))
    # 1 m/s ahead for 0.1 s (the Jackal's window allows it at once): 0.1 m of progress.
    assert reward == pytest.approx(0.1 - hgym.STEP_COST, abs=1e-9)
    assert not terminated and not truncated and info["status"] == "RUNNING"
    np.testing.assert_allclose(obs["velocity"], [1.0, 0.0], atol=1e-6)
    np.testing.assert_allclose(obs["goal"], [26.9, 0.0], atol=1e-5)
    # Straight on into the person coming down the corridor: a collision ends it.
    total = reward
    for _ in range(400):
        obs, reward, terminated, truncated, info = env.step(np.array([1.0, 0.0], np.float32))
        total += reward
        if terminated or truncated:
            break
    assert terminated and info["status"] == "COLLISION"
    assert reward < hgym.COLLISION_REWARD + 1.0


def test_bad_input_is_named():
    with pytest.raises(ValueError, match="needs a diff_drive robot with a lidar"):
        gymnasium.make(hgym.ENV_ID, scenario="map1_walkers")
    with pytest.raises(ValueError, match="scenario must be a file or one of"):
        gymnasium.make(hgym.ENV_ID, scenario="atlantis")
    env = gymnasium.make(hgym.ENV_ID, scenario="jackal_corridor_oncoming").unwrapped
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.zeros(2))
    env.reset(seed=0)
    with pytest.raises(ValueError, match="action must be two finite numbers"):
        env.step(np.array([np.nan, 0.0]))
