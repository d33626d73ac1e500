"""Golden results: the exact outcomes of every planner on the paper's maps and MovingAI rows.

They were recorded before the planning core was restructured (issue 10) and pin its
behaviour: a refactor must leave every path, cost, expansion count and status as it was.
Paths are compared through the SHA-256 of their array bytes (exact), with their length
and end points in the clear. ``HAPF_WRITE_GOLDEN=1 pytest tests/python/test_golden.py``
rewrites the file; do that only for an intended change of behaviour, and say so.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import hapf
from hapf.experiments import movingai_check
from hapf.io import movingai

GOLDEN = Path(__file__).resolve().parent / "golden" / "planners.json"
MOVINGAI_SAMPLE = {"arena2": 6, "den312d": 6, "maze512-1-0": 3, "8room_000": 3}


def _path_digest(path: Any) -> dict[str, Any]:
    array = np.ascontiguousarray(path)
    return {
        "dtype": str(array.dtype),
        "points": int(array.shape[0]),
        "first": array[0].tolist() if len(array) else None,
        "last": array[-1].tolist() if len(array) else None,
        "sha256": hashlib.sha256(array.tobytes()).hexdigest(),
    }


def _search_record(result: Any) -> dict[str, Any]:
    return {"status": result.status.name, "cost": result.cost, "length": result.length,
            "expansions": int(result.expansions), "path": _path_digest(result.path)}


def _hybrid_cases() -> list[tuple[str, dict[str, Any]]]:
    cases = []
    for model in ("additive", "length_weighted", "trapezoid"):
        for potential in ("total", "repulsive"):
            for connectivity in (8, 4):
                cases.append((f"{model}/{potential}/{connectivity}",
                              {"cost_model": model, "potential": potential,
                               "connectivity": connectivity}))
    cases.append(("length_weighted/total/8/w1.5",
                  {"cost_model": "length_weighted", "potential": "total",
                   "heuristic_weight": 1.5}))
    cases.append(("trapezoid/total/8/corner_cutting",
                  {"cost_model": "trapezoid", "potential": "total", "corner_cutting": True}))
    return cases


def _record_paper_map(number: int) -> dict[str, Any]:
    m = hapf.paper_map(number)
    out: dict[str, Any] = {}
    for preset in ("table1", "table2"):
        params = getattr(hapf.FieldParams, f"paper_{preset}")()
        fields = hapf.compute_fields(m.occupancy, m.goal, params)
        for sampling in ("nearest", "bilinear"):
            r = hapf.plan_apf(fields, m.start, m.goal, hapf.ApfParams(sampling=sampling))
            out[f"apf/{preset}/{sampling}"] = {
                "status": r.status.name, "iterations": int(r.iterations),
                "stop_point": list(r.stop_point), "path": _path_digest(r.path),
                "potential_cost": r.metrics.potential_cost,
            }
    for name, case in _hybrid_cases():
        case = dict(case)
        potential = case.pop("potential")
        r = hapf.plan_hybrid(m.occupancy, m.start, m.goal, hapf.FieldParams.paper_table2(),
                             hapf.AStarParams(**case), potential=potential)
        out[f"hybrid/{name}"] = _search_record(r)
        out[f"hybrid/{name}"]["min_clearance"] = r.metrics.min_clearance
    zero = np.zeros(m.occupancy.shape)
    out["astar/lambda0"] = _search_record(
        hapf.plan_astar(m.occupancy, zero, m.start, m.goal, hapf.AStarParams(potential_weight=0.0)))
    table2 = hapf.compute_fields(m.occupancy, m.goal, hapf.FieldParams.paper_table2())
    for gain in (0.0, 0.0025):
        r = hapf.plan_astar(m.occupancy, table2.total, m.start, m.goal,
                            hapf.AStarParams(cost_model="additive"), attractive_gain=gain)
        out[f"astar/total/additive/attractive_gain={gain}"] = _search_record(r)
    return out


def _record_movingai(root: Path) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for name, count in MOVINGAI_SAMPLE.items():
        occupancy = movingai.read_map(root / "maps" / f"{name}.map")
        scenarios = movingai.read_scenarios(root / "scen" / f"{name}.map.scen")
        planner = hapf.AStarPlanner(occupancy, np.zeros(occupancy.shape),
                                    hapf.AStarParams(potential_weight=0.0, compute_metrics=False))
        step = max(1, len(scenarios) // count)
        for index in range(0, step * count, step):
            s = scenarios[index]
            out[f"{name}/{index}"] = _search_record(planner.plan(s.start, s.goal))
    return out


def _record_paper_rows() -> list[dict[str, Any]]:
    """The results table of the reproduction, every column but the wall-clock time."""
    from hapf import experiments

    return [{k: v for k, v in o.row.items() if k != "time_ms"} for o in experiments.paper_rows()]


def _record(repo: Path) -> dict[str, Any]:
    record: dict[str, Any] = {f"map{n}": _record_paper_map(n) for n in (1, 2)}
    record["paper_rows"] = _record_paper_rows()
    root = movingai_check.movingai_dir(repo)
    if root.is_dir():
        record["movingai"] = _record_movingai(root)
    return record


@pytest.fixture(scope="module")
def recorded(repo: Path) -> dict[str, Any]:
    record = _record(repo)
    if os.environ.get("HAPF_WRITE_GOLDEN") == "1":
        GOLDEN.write_text(json.dumps(record, indent=1, sort_keys=True) + "\n")
    return record


@pytest.fixture(scope="module")
def golden(recorded: dict[str, Any]) -> dict[str, Any]:
    return json.loads(GOLDEN.read_text())


@pytest.mark.parametrize("number", [1, 2])
def test_paper_maps_unchanged(golden: dict[str, Any], recorded: dict[str, Any],
                              number: int) -> None:
    want, got = golden[f"map{number}"], recorded[f"map{number}"]
    assert sorted(got) == sorted(want)
    for key in want:
        assert got[key] == want[key], key


def test_movingai_rows_unchanged(golden: dict[str, Any], recorded: dict[str, Any]) -> None:
    if "movingai" not in recorded:
        pytest.skip("the MovingAI benchmark is not beside the repository")
    assert recorded["movingai"] == golden["movingai"]


def test_paper_rows_unchanged(golden: dict[str, Any], recorded: dict[str, Any]) -> None:
    """Every column the golden rows have is unchanged; columns added later may follow."""
    assert len(recorded["paper_rows"]) == len(golden["paper_rows"])
    for got, want in zip(recorded["paper_rows"], golden["paper_rows"]):
        assert {k: got[k] for k in want} == want


def test_golden_covers_every_outcome_kind(golden: dict[str, Any]) -> None:
    """The file pins both reaching and trapped runs, so it cannot pass vacuously."""
    statuses = {v["status"] for m in ("map1", "map2") for v in golden[m].values()}
    assert {"REACHED", "OSCILLATION"} <= statuses
    assert len(golden["map1"]) == len(golden["map2"]) == 4 + 14 + 3
    assert len(golden["movingai"]) == sum(MOVINGAI_SAMPLE.values())
    assert len(golden["paper_rows"]) == 12
