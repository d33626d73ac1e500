from __future__ import annotations

import csv
import json

import pytest

import hapf
from hapf import experiments

FIGURES = [
    "fig1_repulsive_map1.png", "fig2_attractive_map1.png", "fig3_total_map1.png",
    "fig4_map1_apf.png", "fig5_map2_apf.png", "fig6_map1_hybrid.png", "fig7_map2_hybrid.png",
    "fig8_map2_hybrid.png",
]


@pytest.fixture(scope="module")
def reproduced(tmp_path_factory):
    out = tmp_path_factory.mktemp("repro")
    experiments.reproduce(out)
    return out


def test_reproduce_writes_figures_and_tables(reproduced):
    names = {p.name for p in reproduced.iterdir()}
    assert set(FIGURES) <= names
    assert {"results.md", "results.csv", "results.json"} <= names
    rows = json.loads((reproduced / "results.json").read_text())
    by = {(r["map"], r["variant"]): r for r in rows}
    assert by[("map1", "apf")]["status"] == "REACHED"
    assert by[("map2", "apf")]["status"] in ("LOCAL_MINIMUM", "OSCILLATION")
    hybrids = [r for r in rows if r["method"] == "hybrid"]
    assert {r["variant"].split()[1].split("/")[0] for r in hybrids} == {
        "additive", "length_weighted", "trapezoid"}
    assert all(r["status"] == "REACHED" for r in hybrids)
    assert {r["map"] for r in rows} == {"map1", "map2"} and len(rows) == 12
    with open(reproduced / "results.csv") as f:
        csv_rows = list(csv.DictReader(f))
    assert [r["status"] for r in csv_rows] == [r["status"] for r in rows]
    text = (reproduced / "results.md").read_text()
    claim = "APF succeeds on map 1 and is trapped in a local minimum on map 2 holds"
    assert claim in text
    assert "reaches the goal on both maps under every cost model" in text


def test_reproduce_is_deterministic(reproduced, tmp_path):
    experiments.reproduce(tmp_path)
    for name in FIGURES:
        assert (tmp_path / name).read_bytes() == (reproduced / name).read_bytes(), name
    first = json.loads((reproduced / "results.json").read_text())
    second = json.loads((tmp_path / "results.json").read_text())
    for a, b in zip(first, second):
        a.pop("time_ms"), b.pop("time_ms")
        assert a == b


def test_run_rows_compare_on_one_yardstick():
    m = hapf.paper_map(1)
    base = experiments.run(m.grid, m.start, m.goal, "astar", map_name="map1").row
    hybrid = experiments.run(m.grid, m.start, m.goal, "hybrid",
                             {"potential": "repulsive"}, map_name="map1").row
    assert base["variant"] == "astar (lambda 0)" and base["min_clearance"] == 1.0
    assert hybrid["min_clearance"] > base["min_clearance"]
    assert hybrid["path_length"] > base["path_length"]
    apf = experiments.run(m.grid, m.start, m.goal, "apf", {"max_iterations": 10}).row
    assert apf["status"] == "MAX_ITERATIONS" and apf["path_length"] is None
    with pytest.raises(ValueError, match="unknown parameter"):
        experiments.run(m.grid, m.start, m.goal, "hybrid", {"speed": 3})
    with pytest.raises(ValueError, match="method"):
        experiments.run(m.grid, m.start, m.goal, "rrt")


def test_sweep_rows_are_the_same_for_one_and_many_workers():
    tasks = experiments.sweep_tasks(["map1", "u_trap"], ["apf", "hybrid"],
                                    {"potential_weight": [0.0, 1.0]})
    assert len(tasks) == 8
    serial = list(experiments.sweep(tasks, workers=1))
    parallel = list(experiments.sweep(tasks, workers=2))
    for a, b in zip(serial, parallel):
        a.pop("time_ms"), b.pop("time_ms")
        assert a == b
    assert [r["map"] for r in serial] == ["map1"] * 4 + ["u_trap"] * 4


def test_sweep_task_errors():
    with pytest.raises(IndexError, match="off the"):
        experiments.sweep_tasks(["map1"], ["hybrid"], pairs=[((0, 0), (999, 0))])
    with pytest.raises(ValueError, match="unknown parameter"):
        experiments.sweep_tasks(["map1"], ["hybrid"], {"colour": ["red"]})
    with pytest.raises(ValueError, match="neither a built-in"):
        experiments.sweep_tasks(["no_such_map"], ["hybrid"])


def test_dask_engine_yields_the_same_rows_as_local_processes():
    from distributed import LocalCluster

    tasks = experiments.sweep_tasks(["open", "u_trap"], ["astar", "hybrid"],
                                    {"potential_weight": [0.0, 2.0]})
    local = list(experiments.sweep(tasks, workers=1))
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None, host="127.0.0.1") as cluster:
        remote = list(experiments.sweep(tasks, engine="dask", scheduler=cluster.scheduler_address))
    assert len(remote) == len(local) == 8
    for a, b in zip(local, remote):
        a.pop("time_ms"), b.pop("time_ms")
        assert a == b


def test_dask_engine_needs_a_scheduler():
    tasks = experiments.sweep_tasks(["open"], ["astar"])
    with pytest.raises(ValueError, match="scheduler"):
        list(experiments.sweep(tasks, engine="dask"))
    with pytest.raises(ValueError, match="engine"):
        list(experiments.sweep(tasks, engine="spark"))


def test_interrupted_sweep_resumes_without_redoing_or_duplicating_rows(tmp_path):
    import os
    import signal
    import subprocess
    import sys
    import time

    out = tmp_path / "sweep.csv"
    args = [sys.executable, "-m", "hapf", "sweep", "--maps", "maze", "narrow", "--methods",
            "hybrid", "--param", "potential_weight=" + ",".join(str(i / 10) for i in range(30)),
            "--workers", "1", "--quiet", "--out", str(out)]
    journal = experiments.journal_path(out)
    child = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 60
    while time.time() < deadline:
        if journal.is_file() and journal.read_text().count("\n") >= 5:
            break
        time.sleep(0.02)
    os.kill(child.pid, signal.SIGKILL)  # no chance to clean up
    child.wait()
    assert not out.exists(), "the final CSV appears only once the sweep is complete"
    before = {experiments.row_key(r): r for r in
              (json.loads(line) for line in journal.read_text().splitlines() if line.endswith("}"))}
    assert 5 <= len(before) < 60
    done = subprocess.run([*args, "--resume"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    rows = json.loads(out.with_suffix(".json").read_text())
    keys = [experiments.row_key(r) for r in rows]
    assert len(rows) == 60 and len(set(keys)) == 60
    for row in rows:  # rows finished before the kill were kept, not redone
        if experiments.row_key(row) in before:
            assert row["time_ms"] == before[experiments.row_key(row)]["time_ms"]
    assert not journal.exists()
    with open(out) as f:
        assert len(list(csv.DictReader(f))) == 60


def test_expanded_cells_are_recorded_only_when_asked():
    plain = experiments.paper_rows()
    shaded = experiments.paper_rows(record_expanded=True)
    for a, b in zip(plain, shaded):
        assert a.result.expanded is None
        searched = b.row["method"] != "apf"
        assert (b.result.expanded is not None) == searched
        if searched:
            assert int(b.result.expanded.sum()) == b.row["expansions"]
        assert {k: v for k, v in a.row.items() if k not in ("time_ms", "params")} == {
            k: v for k, v in b.row.items() if k not in ("time_ms", "params")}
