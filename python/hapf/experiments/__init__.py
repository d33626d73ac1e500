"""The experiments API in one place: runs, the reproduction, tables and sweeps.

Each concept has its own module (:mod:`hapf.experiments.runs`, :mod:`hapf.planners`,
:mod:`hapf.experiments.reproduction`, :mod:`hapf.experiments.tables`,
:mod:`hapf.experiments.sweeps`); this module gathers
their public names, so that ``from hapf import experiments`` keeps working.
"""

from __future__ import annotations

from hapf.experiments.reproduction import (
    PAPER_HYBRID,
    PAPER_RUNS,
    SECOND_HYBRID,
    findings,
    paper_rows,
    reproduce,
    results_markdown,
)
from hapf.experiments.runs import COLUMNS, Outcome, run, variant_name, yardstick
from hapf.experiments.sweeps import (
    ENGINES,
    Task,
    journal_path,
    parameter_grid,
    read_finished,
    row_key,
    run_task,
    sweep,
    sweep_tasks,
    sweep_to_files,
    task_key,
)
from hapf.experiments.tables import write_rows
from hapf.maps import resolve_map
from hapf.planners import methods, parameters

#: Methods a run can use (the planner registry's names).
METHODS = methods()
#: Every parameter name a run accepts.
PARAMETERS = parameters()

__all__ = [
    "COLUMNS", "ENGINES", "METHODS", "PAPER_HYBRID", "PAPER_RUNS", "PARAMETERS", "SECOND_HYBRID",
    "Outcome", "Task", "findings", "journal_path", "paper_rows", "parameter_grid", "read_finished",
    "reproduce", "resolve_map", "results_markdown", "row_key", "run", "run_task", "sweep",
    "sweep_tasks", "sweep_to_files", "task_key", "variant_name", "write_rows", "yardstick",
]
