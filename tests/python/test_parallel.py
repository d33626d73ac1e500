from __future__ import annotations

import multiprocessing
import threading

import numpy as np

import hapf


def _child(queue):
    occ = hapf.paper_map(1).occupancy
    queue.put(float(hapf.distance_transform(occ).sum()))


def test_fork_after_the_thread_pool_started_does_not_hang():
    # Regression: a forked child inherited the pool's state without its threads and waited
    # forever in its first parallel loop (multiprocessing forks on Linux). A set count,
    # because with the automatic one a map this small is transformed serially; the child
    # inherits it, so its first loop uses the pool too.
    occ = hapf.paper_map(1).occupancy
    hapf.set_num_threads(2)
    try:
        expected = float(hapf.distance_transform(occ).sum())  # the pool is running now
        ctx = multiprocessing.get_context("fork")
        queue = ctx.Queue()
        child = ctx.Process(target=_child, args=(queue,))
        child.start()
        child.join(timeout=60)
        assert child.exitcode == 0, "child hung or failed"
        assert queue.get(timeout=5) == expected
    finally:
        hapf.set_num_threads(0)


def test_results_do_not_depend_on_the_thread_count(rng):
    occ = rng.random((300, 257)) < 0.1
    want = hapf.distance_transform(occ)
    fields = hapf.compute_fields(occ, (5, 7))
    try:
        for threads in (1, 2, 3):
            hapf.set_num_threads(threads)
            assert hapf.get_num_threads() == threads
            np.testing.assert_array_equal(hapf.distance_transform(occ), want)
            np.testing.assert_array_equal(hapf.compute_fields(occ, (5, 7)).total, fields.total)
    finally:
        hapf.set_num_threads(0)


def test_concurrent_calls_from_python_threads_agree():
    occ = hapf.paper_map(2).occupancy
    want = hapf.distance_transform(occ)
    out = []
    threads = [threading.Thread(target=lambda: out.append(hapf.distance_transform(occ)))
               for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(out) == 4
    for d in out:
        np.testing.assert_array_equal(d, want)


def test_set_num_threads_rejects_negative():
    import pytest

    with pytest.raises(ValueError, match="threads"):
        hapf.set_num_threads(-1)


def test_the_same_plans_from_many_threads_are_identical():
    from concurrent.futures import ThreadPoolExecutor

    m = hapf.paper_map(2)
    fields = hapf.compute_fields(m.occupancy, m.goal, hapf.FieldParams.paper_table1())
    total = hapf.compute_fields(m.occupancy, m.goal).total  # shared, read-only inputs

    def plans(_):
        hybrid = hapf.plan_hybrid(m.occupancy, m.start, m.goal)
        apf = hapf.plan_apf(fields, m.start, m.goal)
        astar = hapf.plan_astar(m.occupancy, total, m.start, m.goal,
                                hapf.AStarParams(cost_model="trapezoid"))
        return hybrid.cost, hybrid.path.tobytes(), apf.status, apf.path.tobytes(), astar.cost

    want = plans(0)
    for workers in (2, 4, 8):
        with ThreadPoolExecutor(workers) as pool:
            assert list(pool.map(plans, range(2 * workers))) == [want] * (2 * workers)
