"""The robot's motion model and footprint: arcs against the closed form, every step
within the dynamic window (a property over random commands), footprint clearances
against a sampling oracle at several headings, and bad input named."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import hapf
from hapf import sim

LIMITS = hapf.DiffDriveLimits(max_speed=0.5, min_speed=-0.2, max_angular_speed=1.5,
                              max_accel=1.0, max_decel=2.0, max_angular_accel=3.0)


def test_arcs_match_the_closed_form():
    rng = np.random.default_rng(1)
    for _ in range(100):
        x, y, yaw = rng.uniform(-3, 3, 3)
        v, t = rng.uniform(-1, 1), rng.uniform(0.05, 2)
        w = rng.uniform(0.2, 2) * rng.choice([-1, 1])
        ex, ey, eyaw = hapf.integrate_arc((x, y, yaw), (v, w), t)
        assert ex == pytest.approx(x + v / w * (math.sin(yaw + w * t) - math.sin(yaw)), abs=1e-9)
        assert ey == pytest.approx(y - v / w * (math.cos(yaw + w * t) - math.cos(yaw)), abs=1e-9)
        assert math.remainder(eyaw - yaw - w * t, 2 * math.pi) == pytest.approx(0, abs=1e-9)
    assert hapf.integrate_arc((0, 0, 0), (1.0, 0.0), 2.0) == pytest.approx((2.0, 0.0, 0.0))


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.floats(-10, 10), st.floats(-10, 10)), min_size=1, max_size=40),
       st.sampled_from([0.05, 0.1, 0.25]))
def test_every_step_is_within_the_dynamic_window(commands, dt):
    state = (0.0, 0.0, 0.0, 0.0, 0.0)
    for v, w in commands:
        nxt = hapf.step_diff_drive(state, (v, w), dt, LIMITS)
        dv, dw = nxt[3] - state[3], nxt[4] - state[4]
        assert abs(dv) <= max(LIMITS.max_accel, LIMITS.max_decel) * dt + 1e-12
        assert abs(dw) <= LIMITS.max_angular_accel * dt + 1e-12
        assert LIMITS.min_speed - 1e-12 <= nxt[3] <= LIMITS.max_speed + 1e-12
        assert abs(nxt[4]) <= LIMITS.max_angular_speed + 1e-12
        # The motion is the arc of the applied velocity.
        assert nxt[:3] == pytest.approx(hapf.integrate_arc(state[:3], nxt[3:], dt), abs=1e-12)
        state = nxt


def test_speeding_up_and_slowing_down_use_their_own_limits():
    assert hapf.clip_to_window((0, 0, 0, 0.0, 0), (5.0, 0.0), 0.1, LIMITS)[0] == pytest.approx(0.1)
    assert hapf.clip_to_window((0, 0, 0, 0.5, 0), (0.0, 0.0), 0.1, LIMITS)[0] == pytest.approx(0.3)
    # Reversing from 0.1 m/s: 0.05 s to stop at 2 m/s^2, then 0.05 s at 1 m/s^2 backwards.
    reverse = hapf.clip_to_window((0, 0, 0, 0.1, 0), (-1.0, 0.0), 0.1, LIMITS)
    assert reverse[0] == pytest.approx(-0.05)


def test_nan_commands_and_bad_limits_are_refused():
    with pytest.raises(ValueError, match=r"command\.v must be finite"):
        hapf.clip_to_window((0, 0, 0, 0, 0), (float("nan"), 0.0), 0.1, LIMITS)
    with pytest.raises(ValueError, match=r"Command\.w must be a finite number"):
        sim.Command(v=0.1, w=float("nan"))
    with pytest.raises(ValueError, match="max_accel must be finite and > 0"):
        hapf.DiffDriveLimits(max_accel=0.0)
    with pytest.raises(ValueError, match="min_speed must be finite and <= 0"):
        hapf.DiffDriveLimits(min_speed=0.1)


def _sampled_clearance(polygon: np.ndarray, box: tuple) -> float:
    """The oracle: dense samples of the placed polygon (inside and on its edges) against
    the box; the least distance, or minus when a sample is inside."""
    from matplotlib.path import Path

    lo, hi = np.array(box[:2]) - np.array(box[2:]) / 2, np.array(box[:2]) + np.array(box[2:]) / 2
    t = np.linspace(0, 1, 400)[:, None]
    edges = np.concatenate([polygon[i] + t * (polygon[(i + 1) % len(polygon)] - polygon[i])
                            for i in range(len(polygon))])
    gx, gy = np.meshgrid(np.linspace(polygon[:, 0].min(), polygon[:, 0].max(), 80),
                         np.linspace(polygon[:, 1].min(), polygon[:, 1].max(), 80))
    grid = np.stack([gx.ravel(), gy.ravel()], 1)
    inside = np.concatenate([edges, grid[Path(polygon).contains_points(grid)]])
    if ((inside >= lo) & (inside <= hi)).all(axis=1).any():
        return -1.0
    gap = np.maximum(np.maximum(lo - edges, edges - hi), 0.0)
    return float(np.hypot(gap[:, 0], gap[:, 1]).min())


@pytest.mark.parametrize("yaw", [0.0, 0.3, math.pi / 4, 1.2, math.pi / 2, 2.5, -2.0])
def test_polygon_clearance_against_a_sampling_oracle(yaw):
    jackal = sim.PRESETS["jackal"]["footprint"]
    fp = hapf.Footprint.polygon(jackal)
    rng = np.random.default_rng(int(yaw * 100) % 7)
    for _ in range(40):
        box = (rng.uniform(-0.8, 0.8), rng.uniform(-0.8, 0.8), rng.uniform(0.05, 0.3),
               rng.uniform(0.05, 0.3))
        got = fp.clearance_to_box((0.0, 0.0, yaw), box)
        want = _sampled_clearance(fp.placed((0.0, 0.0, yaw)), box)
        if want < 0:
            assert got < 0
        else:
            assert got == pytest.approx(want, abs=2e-3) and got >= 0
    # Hand-made: a box 0.5 m ahead of the centre; the nose is 0.21 m out at yaw 0 and the
    # corner hypot(0.21, 0.165) = 0.267 m out along the diagonal.
    assert fp.clearance_to_box((0, 0, 0), (0.6, 0.0, 0.2, 2.0)) == pytest.approx(0.29)
    assert fp.clearance_to_disc((0, 0, 0), (0.0, 0.5, 0.1)) == pytest.approx(0.5 - 0.165 - 0.1)


@pytest.mark.parametrize("vertices, message", [
    ([[-1, -1], [1, 1], [1, -1], [-1, 1]], "not a simple polygon"),
    ([[1, 1], [2, 1], [2, 2]], "contain the robot's centre"),
    ([[0, 0], [1, 0]], "at least 3 vertices"),
])
def test_bad_footprints_are_named(vertices, message):
    with pytest.raises(ValueError, match=message):
        hapf.Footprint.polygon(vertices)
