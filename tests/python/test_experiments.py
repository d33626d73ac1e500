from __future__ import annotations

import csv
import json
from pathlib import Path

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
    with pytest.raises(ValueError, match="neither a shipped map"):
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


def test_a_killed_sweep_resumes_without_redoing_or_duplicating_rows(tmp_path, monkeypatch):
    """A sweep killed while its tasks wait at a gate (so that the kill always lands
    mid-sweep, after exactly the open tasks) resumes from its journal."""
    import os
    import signal
    import subprocess
    import sys
    import time

    from gated_tasks import OPEN
    from hapf.experiments import sweeps

    journal = tmp_path / "rows.jsonl"
    gate = tmp_path / "gate"
    here = Path(__file__).resolve().parent
    env = {**os.environ, "HAPF_TEST_GATE": str(gate),
           "PYTHONPATH": os.pathsep.join([str(here), os.environ.get("PYTHONPATH", "")])}
    code = ("import sys; from gated_tasks import gated_row; from hapf import sweeps; "
            "sweeps.journaled_sweep(list(range(10)), sys.argv[1], task_key=str, "
            "row_key=lambda r: str(r['task']), workers=1, runner=gated_row)")
    child = subprocess.Popen([sys.executable, "-c", code, str(journal)], env=env,
                             stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        if journal.is_file() and journal.read_text().count("\n") >= OPEN:
            break
        assert child.poll() is None, child.stderr.read().decode()
        time.sleep(0.02)
    time.sleep(0.2)  # the next task is at the gate: no row can come now
    os.kill(child.pid, signal.SIGKILL)  # no chance to clean up
    child.wait()
    before = list(sweeps.read_journal(journal))
    assert [r["task"] for r in before] == list(range(OPEN))
    gate.touch()
    monkeypatch.setenv("HAPF_TEST_GATE", str(gate))
    from gated_tasks import gated_row

    rows = sweeps.journaled_sweep(list(range(10)), journal, task_key=str,
                                       row_key=lambda r: str(r["task"]), resume=True,
                                       workers=1, runner=gated_row)
    assert [r["task"] for r in rows] == list(range(10))
    assert rows[:OPEN] == before  # kept, not redone (the killed process's rows)
    assert all(r["pid"] != child.pid for r in rows[OPEN:])
    journaled = [r["task"] for r in sweeps.read_journal(journal)]
    assert sorted(journaled) == list(range(10))  # each row once


def test_the_command_line_resumes_a_sweep_from_its_journal(tmp_path):
    """hapf sweep --resume keeps the rows of a journal a killed run left and runs the rest."""
    import subprocess
    import sys

    out = tmp_path / "sweep.csv"
    weights = [str(i / 10) for i in range(6)]
    args = [sys.executable, "-m", "hapf", "sweep", "--maps", "maze", "narrow", "--methods",
            "hybrid", "--param", "potential_weight=" + ",".join(weights), "--workers", "1",
            "--quiet", "--out", str(out)]
    # The journal a run killed after its first four rows leaves (a last line cut short).
    first = subprocess.run([*args[:10], "potential_weight=" + ",".join(weights[:2]),
                            *args[11:]], capture_output=True, text=True)
    assert first.returncode == 0, first.stderr
    finished = json.loads(out.with_suffix(".json").read_text())
    assert len(finished) == 4
    journal = experiments.journal_path(out)
    journal.write_text("".join(json.dumps(r) + "\n" for r in finished) + '{"map": "ma')
    out.unlink()
    done = subprocess.run([*args, "--resume"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    rows = json.loads(out.with_suffix(".json").read_text())
    keys = [experiments.row_key(r) for r in rows]
    assert len(rows) == 12 and len(set(keys)) == 12
    kept = {experiments.row_key(r): r for r in finished}
    for row in rows:  # rows finished before the kill were kept, not redone
        if experiments.row_key(row) in kept:
            assert row["time_ms"] == kept[experiments.row_key(row)]["time_ms"]
    assert sum(experiments.row_key(r) in kept for r in rows) == 4
    assert not journal.exists()
    with open(out) as f:
        assert len(list(csv.DictReader(f))) == 12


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
