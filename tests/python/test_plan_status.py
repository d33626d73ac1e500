"""One outcome type and one result core for every planner."""

from __future__ import annotations

import numpy as np
import pytest

import hapf

CORE = ("status", "path", "metrics", "iterations", "expansions", "expanded")


def every_planner_result() -> dict[str, object]:
    m = hapf.paper_map(1)
    fields = hapf.compute_fields(m.occupancy, m.goal, hapf.FieldParams.paper_table1())
    total = hapf.compute_fields(m.occupancy, m.goal).total
    return {
        "plan_apf": hapf.plan_apf(fields, m.start, m.goal),
        "plan_astar": hapf.plan_astar(m.occupancy, total, m.start, m.goal),
        "AStarPlanner.plan": hapf.AStarPlanner(m.occupancy, total).plan(m.start, m.goal),
        "plan_hybrid": hapf.plan_hybrid(m.occupancy, m.start, m.goal),
        "plan_navfn": hapf.plan_navfn(m.occupancy, np.where(np.isfinite(total), total, 0.0),
                                      m.start, m.goal),
    }


@pytest.mark.parametrize("name", ["plan_apf", "plan_astar", "AStarPlanner.plan", "plan_hybrid",
                                  "plan_navfn"])
def test_every_planner_returns_plan_status_and_the_core(name):
    result = every_planner_result()[name]
    assert type(result.status) is hapf.PlanStatus
    assert result.status.name == "REACHED"
    for attribute in CORE:
        assert hasattr(result, attribute), (name, attribute)
    # A counter a planner does not keep is None: APF steps, searches expand, navfn does both
    # (the field's expansions, then the descent's steps).
    kept = {"plan_apf": {"iterations"}, "plan_navfn": {"iterations", "expansions"}}.get(
        name, {"expansions"})
    counted = {a for a in ("iterations", "expansions") if getattr(result, a) is not None}
    assert counted == kept and all(getattr(result, a) > 0 for a in counted)


def test_the_old_status_names_are_the_one_enum():
    assert hapf.AStarStatus is hapf.PlanStatus and hapf.ApfStatus is hapf.PlanStatus
    assert list(hapf.PlanStatus.__members__) == [
        "REACHED", "NO_PATH", "START_BLOCKED", "GOAL_BLOCKED", "LOCAL_MINIMUM", "OSCILLATION",
        "COLLISION", "MAX_ITERATIONS", "EXPANSION_LIMIT", "TIME_LIMIT", "START_IN_INFLATION",
        "GOAL_IN_INFLATION"]


def test_failures_share_the_enum_too():
    blocked = np.zeros((3, 3), bool)
    blocked[0, 0] = True
    zero = np.zeros((3, 3))
    assert hapf.plan_astar(blocked, zero, (0, 0), (2, 2)).status == hapf.PlanStatus.START_BLOCKED
    fields = hapf.compute_fields(blocked, (2, 2))
    assert hapf.plan_apf(fields, (0, 0), (2, 2)).status == hapf.PlanStatus.START_BLOCKED
    assert hapf.plan_hybrid(blocked, (2, 2), (0, 0)).status == hapf.PlanStatus.GOAL_BLOCKED
