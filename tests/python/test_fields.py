from __future__ import annotations

import math
import pickle

import numpy as np
import pytest
from scipy import ndimage

import hapf

PARAMS = [
    hapf.FieldParams.paper_table1(),
    hapf.FieldParams.paper_table2(),
    hapf.FieldParams(attractive_gain=0.3, repulsive_gain=2.0, influence_distance=3.5),
    hapf.FieldParams(
        attractive_gain=0.0, repulsive_gain=5.0, influence_distance=math.inf, distance_offset=0.5
    ),
]


def numpy_fields(occupancy: np.ndarray, goal: tuple[int, int], p: hapf.FieldParams):
    """A direct numpy transcription of the paper's section 3.1 formulas."""
    if occupancy.any():
        d = ndimage.distance_transform_edt(~occupancy)
    else:
        d = np.full(occupancy.shape, np.inf)
    rows, cols = np.indices(occupancy.shape)
    attractive = 0.5 * p.attractive_gain * ((rows - goal[0]) ** 2 + (cols - goal[1]) ** 2)
    rho = d / p.distance_scale + p.distance_offset
    with np.errstate(divide="ignore", invalid="ignore"):
        repulsive = 0.5 * p.repulsive_gain * (1.0 / rho - 1.0 / p.influence_distance) ** 2
    repulsive = np.where(rho <= p.influence_distance, repulsive, 0.0)
    repulsive = np.where(rho == 0.0, np.inf, repulsive)
    total = attractive + repulsive
    return d, attractive, repulsive, total


@pytest.mark.parametrize("params", PARAMS, ids=repr)
def test_fields_match_numpy_transcription(rng, params):
    for _ in range(25):
        rows, cols = rng.integers(1, 70, size=2)
        occupancy = rng.random((rows, cols)) < rng.uniform(0, 0.3)
        goal = (int(rng.integers(rows)), int(rng.integers(cols)))
        f = hapf.compute_fields(occupancy, goal, params)
        d, attractive, repulsive, total = numpy_fields(occupancy, goal, params)
        np.testing.assert_allclose(f.distance, d, rtol=0, atol=1e-9)
        np.testing.assert_allclose(f.attractive, attractive, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(f.repulsive, repulsive, rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(f.total, total, rtol=1e-9, atol=1e-12)
        if rows >= 2 and cols >= 2:
            # numpy.gradient of hapf's own total: the same operations, so exactly equal.
            with np.errstate(invalid="ignore"):  # inf - inf next to obstacles at rho = 0
                g_row, g_col = np.gradient(f.total)
            np.testing.assert_array_equal(f.gradient_row, g_row)
            np.testing.assert_array_equal(f.gradient_col, g_col)


def test_gradient_of_infinite_obstacles_matches_numpy():
    occupancy = np.zeros((6, 6), bool)
    occupancy[2:4, 2:4] = True
    f = hapf.compute_fields(occupancy, (0, 0), hapf.FieldParams.paper_table2())
    assert np.isinf(f.total[2, 2])
    with np.errstate(invalid="ignore"):
        g_row, g_col = np.gradient(f.total)
    np.testing.assert_array_equal(f.gradient_row, g_row)
    np.testing.assert_array_equal(f.gradient_col, g_col)


def test_single_row_and_column_gradients():
    f = hapf.compute_fields(np.zeros((1, 5), bool), (0, 2), hapf.FieldParams())
    np.testing.assert_array_equal(f.gradient_row, np.zeros((1, 5)))
    np.testing.assert_array_equal(f.gradient_col[0], np.gradient(f.total[0]))
    f = hapf.compute_fields(np.zeros((4, 1), bool), (1, 0), hapf.FieldParams())
    np.testing.assert_array_equal(f.gradient_col, np.zeros((4, 1)))


def test_hand_computed_cells():
    occupancy = np.zeros((3, 5), bool)
    occupancy[1, 0] = True
    p = hapf.FieldParams(attractive_gain=2.0, repulsive_gain=8.0, influence_distance=2.0)
    f = hapf.compute_fields(occupancy, (1, 4), p)
    assert f.repulsive[0, 0] == 1.0  # 1/2 * 8 * (1/1 - 1/2)^2
    assert f.attractive[0, 0] == 17.0  # 1/2 * 2 * (1 + 16)
    assert f.total[0, 0] == 18.0
    assert f.repulsive[1, 2] == 0.0  # rho = rho0: inside, but zero
    assert f.repulsive[1, 0] == math.inf and f.total[1, 0] == math.inf
    assert f.gradient_col[0, 3] == -2.0


def test_paper_presets():
    t1 = hapf.FieldParams.paper_table1()
    assert (t1.influence_distance, t1.repulsive_gain, t1.attractive_gain) == (2.0, 450.0, 0.0025)
    assert (t1.distance_scale, t1.distance_offset) == (100.0, 1.0)
    t2 = hapf.FieldParams.paper_table2()
    assert (t2.influence_distance, t2.repulsive_gain, t2.attractive_gain) == (20.0, 1000.0, 0.0025)
    assert (t2.distance_scale, t2.distance_offset) == (1.0, 0.0)
    assert hapf.FieldParams() == t2
    assert t1.rho(100.0) == 2.0


def test_table1_on_map1_is_finite_and_reaches_100_cells():
    m = hapf.paper_map(1)
    f = hapf.compute_fields(m.occupancy, m.goal, hapf.FieldParams.paper_table1())
    assert np.isfinite(f.total).all()
    assert np.all(f.repulsive[f.distance > 100.0] == 0.0)
    assert np.all(f.repulsive[(f.distance < 100.0)] > 0.0)
    assert f.repulsive[m.occupancy].max() == pytest.approx(56.25)


@pytest.mark.parametrize(
    ("name", "value"),
    [
        ("attractive_gain", -1.0),
        ("attractive_gain", math.nan),
        ("attractive_gain", math.inf),
        ("repulsive_gain", -0.001),
        ("repulsive_gain", math.nan),
        ("influence_distance", 0.0),
        ("influence_distance", -3.0),
        ("influence_distance", math.nan),
        ("distance_scale", 0.0),
        ("distance_scale", -1.0),
        ("distance_scale", math.nan),
        ("distance_offset", -0.5),
        ("distance_offset", math.nan),
    ],
)
def test_invalid_parameters_name_the_parameter(name, value):
    with pytest.raises(ValueError, match=name):
        hapf.FieldParams(**{name: value})
    params = hapf.FieldParams()
    with pytest.raises(ValueError, match=name):
        setattr(params, name, value)
    assert params == hapf.FieldParams()  # a rejected value is not stored


def test_parameters_are_keyword_only():
    with pytest.raises(TypeError):
        hapf.FieldParams(0.1)  # type: ignore[misc]
    with pytest.raises(TypeError):
        hapf.FieldParams(attractive_gain="high")  # type: ignore[arg-type]


def test_goal_off_the_grid_is_index_error():
    occupancy = np.zeros((4, 6), bool)
    for goal in [(4, 0), (0, 6), (-1, 0), (0, -1), (10**6, 10**6)]:
        with pytest.raises(IndexError, match="goal"):
            hapf.compute_fields(occupancy, goal)


@pytest.mark.parametrize("goal", [(1.0, 2), (1, 2.5), (1,), (1, 2, 3), "ab", None, (True, 0)])
def test_goal_must_be_two_integers(goal):
    with pytest.raises(TypeError, match="goal"):
        hapf.compute_fields(np.zeros((4, 6), bool), goal)


def test_numpy_integers_are_accepted_as_goal():
    f = hapf.compute_fields(np.zeros((4, 6), bool), (np.int64(1), np.uint8(2)))
    assert f.goal == (1, 2)
    assert hapf.compute_fields(np.zeros((4, 6), bool), np.array([3, 5])).goal == (3, 5)


def test_invalid_occupancy_is_rejected():
    with pytest.raises(TypeError, match="occupancy"):
        hapf.compute_fields(np.zeros((3, 3)), (0, 0))
    with pytest.raises(ValueError, match="occupancy"):
        hapf.compute_fields(np.zeros((3, 3, 1), bool), (0, 0))
    with pytest.raises(ValueError, match="occupancy"):
        hapf.compute_fields(np.zeros((0, 3), bool), (0, 0))


def test_result_arrays_are_read_only_views_into_the_result():
    f = hapf.compute_fields(np.eye(8, dtype=bool), (7, 0))
    for name in ("distance", "attractive", "repulsive", "total", "gradient_row", "gradient_col"):
        a = getattr(f, name)
        assert a.shape == (8, 8) and a.dtype == np.float64 and a.flags.c_contiguous
        assert a.base is f and not a.flags.owndata and not a.flags.writeable
        # No copy per access: every access shows the same memory.
        assert getattr(f, name).ctypes.data == a.ctypes.data
    with pytest.raises(ValueError):
        f.total[0, 0] = 1.0
    # A view keeps the result alive after the last reference to it is gone.
    total = hapf.compute_fields(np.eye(8, dtype=bool), (7, 0)).total
    assert total[7, 0] == f.total[7, 0]


def test_result_metadata_and_repr():
    p = hapf.FieldParams.paper_table1()
    f = hapf.compute_fields(np.zeros((2, 3), bool), (1, 2), p)
    assert f.goal == (1, 2) and f.shape == (2, 3) and f.params == p
    assert repr(f) == f"Fields(shape=(2, 3), goal=(1, 2), params={p!r})"
    assert repr(p) == (
        "FieldParams(attractive_gain=0.0025, repulsive_gain=450.0, influence_distance=2.0, "
        "distance_scale=100.0, distance_offset=1.0)"
    )
    assert eval(repr(p), {"FieldParams": hapf.FieldParams}) == p


def test_params_pickle_round_trip():
    p = hapf.FieldParams(attractive_gain=0.5, influence_distance=math.inf)
    assert pickle.loads(pickle.dumps(p)) == p


def test_params_default_to_table2():
    occupancy = np.eye(5, dtype=bool)
    a = hapf.compute_fields(occupancy, (0, 4))
    b = hapf.compute_fields(occupancy, (0, 4), hapf.FieldParams.paper_table2())
    np.testing.assert_array_equal(a.total, b.total)
    c = hapf.compute_fields(occupancy=occupancy, goal=(0, 4), params=None)
    np.testing.assert_array_equal(a.total, c.total)


@pytest.mark.parametrize("params", PARAMS, ids=repr)
def test_potential_field_equals_compute_fields(rng, params):
    occupancy = rng.random((47, 61)) < 0.2
    f = hapf.compute_fields(occupancy, (3, 50), params)
    total = hapf.potential_field(f.distance, (3, 50), params)
    repulsive = hapf.potential_field(f.distance, (3, 50), params, attractive=False)
    np.testing.assert_array_equal(total, f.total)
    np.testing.assert_array_equal(repulsive, f.repulsive)
    assert total.flags.c_contiguous and total.dtype == np.float64


def test_potential_field_validates():
    d = np.ones((3, 3))
    with pytest.raises(IndexError, match="goal"):
        hapf.potential_field(d, (3, 0))
    with pytest.raises(TypeError, match="distance"):
        hapf.potential_field(d.astype(bool), (0, 0))
    with pytest.raises(ValueError, match="distance_scale"):
        hapf.FieldParams(distance_scale=0)
