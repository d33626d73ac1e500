from __future__ import annotations

import numpy as np
import pytest

import hapf


@pytest.fixture
def small_limit():
    hapf.set_memory_limit(1_000_000)
    yield
    hapf.set_memory_limit(0)


@pytest.mark.parametrize(
    "call",
    [
        lambda occ: hapf.distance_transform(occ),
        lambda occ: hapf.compute_fields(occ, (0, 0)),
        lambda occ: hapf.plan_hybrid(occ, (0, 0), (1, 1)),
        lambda occ: hapf.plan_astar(occ, np.zeros(occ.shape), (0, 0), (1, 1)),
        lambda occ: hapf.AStarPlanner(occ, np.zeros(occ.shape)),
    ],
    ids=["distance_transform", "compute_fields", "plan_hybrid", "plan_astar", "AStarPlanner"],
)
def test_too_large_is_refused_before_allocating_with_the_size(small_limit, call):
    occ = np.zeros((500, 400), bool)  # 200 000 cells: more than 1 MB at every entry point
    with pytest.raises(MemoryError, match=r"500 x 400 grid, more than the memory limit of 1\.0 MB"):
        call(occ)


def test_limit_defaults_to_available_memory_and_small_grids_pass(small_limit):
    assert hapf.get_memory_limit() == 1_000_000
    assert hapf.distance_transform(np.eye(20, dtype=bool))[0, 1] == 1.0
    hapf.set_memory_limit(0)
    assert hapf.get_memory_limit() > 10_000_000  # the machine's available memory
    with pytest.raises(ValueError, match="bytes"):
        hapf.set_memory_limit(-1)


def _address(a: np.ndarray) -> int:
    return a.__array_interface__["data"][0]


def test_a_dead_results_fields_serve_the_next_plan_and_a_live_view_keeps_its_own():
    occ = np.zeros((600, 900), dtype=bool)  # 4.3 MB a field: kept for reuse
    occ[100:500, 400:420] = True
    start, goal = (300, 100), (300, 800)
    hapf.release_kept_buffers()
    assert hapf.kept_buffer_bytes() == 0
    first = hapf.plan_hybrid(occ, start, goal)
    addresses = {_address(first.distance), _address(first.potential_field)}
    distance = first.distance.copy()
    field = first.potential_field.copy()
    del first
    assert hapf.kept_buffer_bytes() == 2 * occ.size * 8
    second = hapf.plan_hybrid(occ, start, goal)
    assert {_address(second.distance), _address(second.potential_field)} == addresses
    assert hapf.kept_buffer_bytes() == 0
    np.testing.assert_array_equal(second.distance, distance)
    np.testing.assert_array_equal(second.potential_field, field)
    # A view keeps its result alive: the next plans cannot write into it.
    view = second.potential_field
    del second
    assert hapf.kept_buffer_bytes() == 0
    third = hapf.plan_hybrid(occ, (300, 120), (250, 850))
    assert _address(third.potential_field) not in {_address(view)}
    np.testing.assert_array_equal(view, field)
    hapf.release_kept_buffers()
    assert hapf.kept_buffer_bytes() == 0
