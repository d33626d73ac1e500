"""The package's layout (hapf.io, hapf.maps, hapf.experiments, hapf.sim, hapf.web) and the
import paths that moved: each old path is the very module of its new one."""

from __future__ import annotations

import importlib
import subprocess
import sys

import pytest

import hapf


@pytest.mark.parametrize("old, new", sorted(hapf.MOVED_MODULES.items()))
def test_a_moved_module_is_the_same_module_under_its_old_path(old, new):
    moved = importlib.import_module(new)
    assert importlib.import_module(old) is moved
    assert getattr(hapf, old.split(".", 1)[1]) is moved
    assert moved.__name__ == new


def test_the_names_the_readme_and_the_guide_show_keep_working():
    from hapf import maps, runs, sweeps
    from hapf.crowds import load_eth_ucy
    from hapf.experiments import runs as new_runs

    assert runs is new_runs and callable(runs.run) and callable(sweeps.sweep_tasks)
    assert maps.builtin_map("map2")[1] == hapf.paper_map(2).start
    assert maps.load_map is hapf.load_map and callable(maps.load_costmap)
    assert maps.trap_map("u_trap").grid.rows > 0 and callable(load_eth_ucy)
    assert maps.resolve_map("map1")[1] == hapf.paper_map(1).start


def test_an_unknown_attribute_is_still_an_attribute_error():
    with pytest.raises(AttributeError, match="no attribute 'nowhere'"):
        hapf.nowhere  # noqa: B018
    with pytest.raises(ModuleNotFoundError):
        importlib.import_module("hapf.nowhere")


def test_an_old_path_imports_in_a_fresh_interpreter():
    # Nothing imported beforehand: the old path alone finds the module.
    code = "import hapf.sweeps as s, hapf.experiments.sweeps as n; assert s is n; print(s.__name__)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "hapf.experiments.sweeps"
