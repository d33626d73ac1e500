"""The trap suite: seeded maps where APF gets stuck, shipped for seed 0."""

from __future__ import annotations

import numpy as np
import pytest

import hapf
from hapf import maps
from hapf.maps import traps as trap_maps


@pytest.fixture(scope="module")
def suite() -> list[trap_maps.TrapMap]:
    return maps.trap_suite(0)


def test_every_family_once_sized_like_the_paper(suite):
    assert [t.family for t in suite] == list(trap_maps.FAMILIES)
    assert len(trap_maps.FAMILIES) >= 9
    for t in suite:
        assert t.grid.shape == (400, 600), t.name
        assert not t.grid.occupancy[t.start] and not t.grid.occupancy[t.goal], t.name
        assert hapf.reachable(t.grid.occupancy, t.start)[t.goal], t.name
    density = {t.family: t.grid.occupancy.mean() for t in suite}
    assert density["forest_sparse"] < density["forest_medium"] < density["forest_dense"]


def test_seeded_and_deterministic(suite):
    again = trap_maps.trap_suite(0)
    other = trap_maps.trap_suite(1)
    for a, b, c in zip(suite, again, other):
        assert np.array_equal(a.grid.occupancy, b.grid.occupancy) and a.start == b.start
        assert not np.array_equal(a.grid.occupancy, c.grid.occupancy), a.family
    with pytest.raises(ValueError, match="family must be one of"):
        trap_maps.trap_map("maze_of_mirrors")


def test_the_shipped_copies_are_seed_0(repo, suite):
    for t in suite:
        grid = hapf.load_map(repo / "maps" / "traps" / f"{t.family}.yaml")
        assert np.array_equal(grid.occupancy, t.grid.occupancy), t.family
        (scenario,) = hapf.load_scenarios(repo / "maps" / "traps" / f"{t.family}.scen")
        assert (scenario.start, scenario.goal) == (t.start, t.goal)


def test_the_traps_trap_apf_but_not_the_hybrid_or_navfn(suite):
    trapped = 0
    for t in suite:
        fields = hapf.compute_fields(t.grid.occupancy, t.goal, hapf.FieldParams.paper_table1())
        trapped += hapf.plan_apf(fields, t.start, t.goal).status != hapf.PlanStatus.REACHED
        assert hapf.plan_hybrid(t.grid.occupancy, t.start, t.goal).status == hapf.PlanStatus.REACHED
        assert hapf.plan(t.grid, t.start, t.goal, method="navfn").reached, t.name
    assert trapped >= len(suite) - 1  # they are traps
