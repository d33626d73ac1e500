"""hapf.lidar_scan against an independent oracle: an analytic ray cast that intersects
every beam with every occupied cell's square (the slab test), every disc (the quadratic)
and every box, vectorised in numpy, with no grid traversal."""

from __future__ import annotations

import math

import numpy as np
import pytest

import hapf


def oracle(occ, pose, resolution, origin, beams, fov, range_min, range_max, discs, boxes):
    rows, _ = occ.shape
    x, y, yaw = pose
    a = yaw - fov / 2 + np.arange(beams) * fov / (beams - 1)
    dx, dy = np.cos(a)[:, None], np.sin(a)[:, None]
    r, c = np.nonzero(occ)
    lo = np.stack([origin[0] + c * resolution, origin[1] + (rows - 1 - r) * resolution], 1)
    boxes_all = [lo, lo + resolution]
    if boxes is not None and len(boxes):
        b = np.asarray(boxes, float)
        boxes_all = [np.concatenate([boxes_all[0], b[:, :2] - b[:, 2:] / 2]),
                     np.concatenate([boxes_all[1], b[:, :2] + b[:, 2:] / 2])]
    lo, hi = boxes_all
    with np.errstate(divide="ignore", invalid="ignore"):
        tx1, tx2 = (lo[None, :, 0] - x) / dx, (hi[None, :, 0] - x) / dx
        ty1, ty2 = (lo[None, :, 1] - y) / dy, (hi[None, :, 1] - y) / dy
    tx1, tx2 = np.where(dx == 0, np.where((x >= lo[None, :, 0]) & (x <= hi[None, :, 0]),
                                          -np.inf, np.inf), tx1), \
        np.where(dx == 0, np.where((x >= lo[None, :, 0]) & (x <= hi[None, :, 0]), np.inf,
                                   -np.inf), tx2)
    t0 = np.maximum(np.maximum(np.minimum(tx1, tx2), np.minimum(ty1, ty2)), 0.0)
    t1 = np.minimum(np.maximum(tx1, tx2), np.maximum(ty1, ty2))
    hit = np.where(t0 <= t1, t0, np.inf).min(axis=1) if len(lo) else np.full(beams, np.inf)
    if discs is not None and len(discs):
        d = np.asarray(discs, float)
        ox, oy = x - d[:, 0], y - d[:, 1]
        b = ox * dx + oy * dy
        cc = ox ** 2 + oy ** 2 - d[:, 2] ** 2
        disc = b ** 2 - cc
        t = np.where(cc <= 0, 0.0, np.where((disc >= 0) & (b < 0), -b - np.sqrt(np.maximum(
            disc, 0)), np.inf))
        hit = np.minimum(hit, t.min(axis=1))
    out = np.where(hit > range_max, np.inf, hit)
    return np.where(out < range_min, -np.inf, out)


@pytest.mark.parametrize("seed", range(6))
def test_the_scan_matches_an_analytic_ray_cast(seed):
    rng = np.random.default_rng(seed)
    occ = rng.random((60, 80)) < 0.03
    res, origin = 0.05, (-1.0, 2.0)
    free = np.argwhere(~occ)
    r, c = free[rng.integers(len(free))]
    x = origin[0] + (c + rng.random()) * res
    y = origin[1] + (60 - 1 - r + rng.random()) * res
    discs = np.c_[rng.uniform(-1, 3, 5), rng.uniform(2, 5, 5), rng.uniform(0.05, 0.3, 5)]
    boxes = np.c_[rng.uniform(-1, 3, 3), rng.uniform(2, 5, 3), rng.uniform(0.05, 0.4, (3, 2))]
    # Keep the sensor outside every shape (inside reads 0; checked apart below).
    discs = discs[np.hypot(discs[:, 0] - x, discs[:, 1] - y) > discs[:, 2] + 0.01]
    boxes = boxes[(np.abs(boxes[:, 0] - x) > boxes[:, 2] / 2 + 0.01)
                  | (np.abs(boxes[:, 1] - y) > boxes[:, 3] / 2 + 0.01)]
    pose = (x, y, rng.uniform(-math.pi, math.pi))
    kwargs = dict(beams=181, fov=2 * math.pi, range_min=0.0, range_max=3.0)
    got = hapf.lidar_scan(occ, pose, resolution=res, origin=origin, discs=discs, boxes=boxes,
                          **kwargs)
    want = oracle(occ, pose, res, origin, discs=discs, boxes=boxes, **kwargs)
    assert got.dtype == np.float64 and got.shape == (181,)
    assert np.array_equal(np.isinf(got), np.isinf(want))
    finite = np.isfinite(want)
    np.testing.assert_allclose(got[finite], want[finite], atol=1e-9)


def test_occlusion_rep117_and_the_beam_geometry():
    occ = np.zeros((20, 100), bool)
    occ[:, 50] = True  # a wall at x in [5.0, 5.1]
    person = [[7.0, 1.0, 0.3]]
    r = hapf.lidar_scan(occ, (2.0, 1.0, 0.0), resolution=0.1, discs=person, beams=3, fov=0.2)
    assert r[1] == pytest.approx(3.0)  # the wall hides the person
    r = hapf.lidar_scan(np.zeros_like(occ), (2.0, 1.0, 0.0), resolution=0.1, discs=person,
                        beams=3, fov=0.2)
    assert r[1] == pytest.approx(4.7)
    # Beam i points at yaw - fov/2 + i fov/(beams - 1): the last beam of a half turn
    # facing +y points along -x, and sees the map's edge as nothing (+inf).
    r = hapf.lidar_scan(np.zeros_like(occ), (2.0, 1.0, math.pi / 2), resolution=0.1,
                        discs=[[1.0, 1.0, 0.2]], beams=3, fov=math.pi)
    assert r[2] == pytest.approx(0.8) and r[0] == math.inf and r[1] == math.inf
    # Nearer than range_min: -inf; inside a disc: 0, hence -inf.
    r = hapf.lidar_scan(np.zeros_like(occ), (2.0, 1.0, 0.0), resolution=0.1,
                        discs=[[2.05, 1.0, 0.2]], beams=3, fov=0.2)
    assert (r == -math.inf).all()


def test_noise_is_gaussian_and_seeded():
    occ = np.zeros((10, 10), bool)
    kw = dict(discs=[[8.0, 5.0, 1.0]], beams=4000, fov=1e-3, noise_std=0.02)
    a = hapf.lidar_scan(occ, (2.0, 5.0, 0.0), seed=3, **kw)
    b = hapf.lidar_scan(occ, (2.0, 5.0, 0.0), seed=3, **kw)
    c = hapf.lidar_scan(occ, (2.0, 5.0, 0.0), seed=4, **kw)
    assert np.array_equal(a, b) and not np.array_equal(a, c)
    assert a.mean() == pytest.approx(5.0, abs=2e-3)
    assert a.std() == pytest.approx(0.02, rel=0.05)


@pytest.mark.parametrize("kwargs, error, message", [
    ({"pose": (1.0, 2.0)}, ValueError, "pose must be"),
    ({"beams": 1}, ValueError, "beams must be >= 2"),
    ({"fov": 7.0}, ValueError, "fov must be"),
    ({"range_min": 5.0, "range_max": 2.0}, ValueError, "range_min must be < range_max"),
    ({"discs": [[1.0, 2.0]]}, ValueError, r"discs must be an \(N, 3\)"),
    ({"boxes": [[1.0, 2.0, 3.0]]}, ValueError, r"boxes must be an \(N, 4\)"),
    ({"discs": [[1.0, 2.0, -1.0]]}, ValueError, "radius"),
    ({"pose": (float("nan"), 0.0, 0.0)}, ValueError, "pose x must be finite"),
    ({"noise_std": -1.0}, ValueError, "noise_std"),
    ({"resolution": 0.0}, ValueError, "resolution"),
])
def test_bad_input_is_named(kwargs, error, message):
    args = {"pose": (1.0, 1.0, 0.0), **kwargs}
    pose = args.pop("pose")
    with pytest.raises(error, match=message):
        hapf.lidar_scan(np.zeros((5, 5), bool), pose, **args)
    with pytest.raises(TypeError, match="bool or uint8"):
        hapf.lidar_scan(np.zeros((5, 5)), (1.0, 1.0, 0.0))
