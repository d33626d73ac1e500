"""Sweeps: maps x start/goal pairs x methods x a parameter grid, run on processes or Dask.

Every finished row goes to a journal first, so an interrupted sweep resumes where it
stopped; the progress bar is tqdm's.
"""

from __future__ import annotations

import itertools
import json
import os
import sys
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

import hapf_cpp
from hapf import planners
from hapf.experiments.runs import check_params, run, yardstick
from hapf.experiments.tables import write_rows
from hapf.maps import resolve_map

Cell = tuple[int, int]


def parameter_grid(grid: dict[str, Sequence[Any]]) -> list[dict[str, Any]]:
    """Every combination of the values in ``grid`` (one empty dict when it is empty)."""
    keys = list(grid)
    return [dict(zip(keys, values)) for values in itertools.product(*(grid[k] for k in keys))]


@dataclass(frozen=True)
class Task:
    """One run of a sweep."""

    map: str
    start: Cell
    goal: Cell
    method: str
    params: tuple[tuple[str, Any], ...]

    def key(self) -> str:
        """The run's identity, equal to the row_key of the row it produces."""
        return task_key(self.map, self.start, self.goal, self.method, dict(self.params))


def sweep_tasks(
    map_specs: Sequence[str],
    methods: Sequence[str],
    grid: dict[str, Sequence[Any]] | None = None,
    pairs: Sequence[tuple[Cell, Cell]] | None = None,
    pairs_xy: Sequence[tuple[tuple[float, float], tuple[float, float]]] | None = None,
) -> list[Task]:
    """The runs of a sweep: maps x start/goal pairs x methods x parameter combinations.

    ``pairs`` are (row, col) cells; ``pairs_xy`` world positions in metres, converted to
    each map's cells (IndexError for a position off a map). Without either, each map's
    own start and goal are used.
    """
    if pairs and pairs_xy:
        raise ValueError("give pairs in cells or pairs_xy in metres, not both")
    combos = parameter_grid(grid or {})
    for combo in combos:
        check_params(combo)
    methods = [planners.get(m).name for m in methods]  # ValueError for an unknown method
    tasks = []
    for spec in map_specs:
        g, start, goal = resolve_map(spec)
        if pairs_xy:
            map_pairs = [(g.world_to_cell(*s), g.world_to_cell(*t)) for s, t in pairs_xy]
        else:
            map_pairs = list(pairs) if pairs else ([(start, goal)] if start is not None else [])
        if not map_pairs:
            raise ValueError(f"{spec}: no start and goal (give pairs, or a .scen beside the map)")
        for (s, t), method, combo in itertools.product(map_pairs, methods, combos):
            for cell, what in ((s, "start"), (t, "goal")):
                if not g.in_bounds(cell):
                    raise IndexError(
                        f"{what} {tuple(cell)} is off the {g.rows} x {g.cols} grid of {spec}"
                    )
            tasks.append(Task(spec, tuple(s), tuple(t), method, tuple(sorted(combo.items()))))
    return tasks


def task_key(map_name: str, start: Any, goal: Any, method: str, params: dict[str, Any]) -> str:
    """The identity of a run, the same for a Task and for the row it produced."""
    return json.dumps([map_name, list(start), list(goal), method, dict(sorted(params.items()))])


def row_key(row: dict[str, Any]) -> str:
    """The task_key of a result row."""
    return task_key(row["map"], row["start"], row["goal"], row["method"], row["params"])


def journal_path(out: str | os.PathLike[str]) -> Path:
    """Where a sweep writing ``out`` keeps its finished rows until it is done."""
    out = Path(out)
    return out.with_name(out.stem + ".partial.jsonl")


def read_finished(out: str | os.PathLike[str]) -> dict[str, dict[str, Any]]:
    """Rows an earlier sweep into ``out`` finished: its JSON output and its journal.

    A journal line cut short by an interruption is ignored.
    """
    out = Path(out)
    rows: dict[str, dict[str, Any]] = {}
    final = out.with_suffix(".json")
    if final.is_file():
        for row in json.loads(final.read_text()):
            rows[row_key(row)] = row
    for row in read_journal(journal_path(out)):
        rows[row_key(row)] = row
    return rows


def read_journal(journal: str | os.PathLike[str]) -> Iterator[dict[str, Any]]:
    """The rows of a journal (JSON lines), none when it is absent; a line cut short by an
    interruption is skipped."""
    journal = Path(journal)
    if not journal.is_file():
        return
    for line in journal.read_text().splitlines():
        try:
            yield json.loads(line)
        except json.JSONDecodeError:
            continue  # the line being written when the run was stopped


def sweep_to_files(
    tasks: Sequence[Task],
    out: str | os.PathLike[str],
    *,
    resume: bool = False,
    **sweep_options: Any,
) -> list[Path]:
    """Run a sweep into ``out`` (.csv, with .json beside it) without losing finished rows.

    Every finished row is appended and flushed to a journal (``<out>.partial.jsonl``); the
    CSV and JSON are written atomically at the end and the journal removed. With
    ``resume``, rows already finished by an earlier, interrupted run are kept, not redone.
    """
    out = Path(out)
    done = read_finished(out) if resume else {}
    journal = journal_path(out)
    rows = journaled_sweep(tasks, journal, task_key=Task.key, row_key=row_key, done=done,
                           resume=resume, **sweep_options)
    paths = write_rows(rows, out.with_suffix(""))
    journal.unlink()
    return paths


def journaled_sweep(tasks: Sequence[Any], journal: str | os.PathLike[str], *,
                    task_key: Callable[[Any], str], row_key: Callable[[dict[str, Any]], str],
                    done: dict[str, dict[str, Any]] | None = None, resume: bool = False,
                    **sweep_options: Any) -> list[dict[str, Any]]:
    """The rows of ``tasks`` in their order, every finished row appended and flushed to
    ``journal`` (JSON lines) as it comes, so that a killed run loses none.

    With ``resume``, the rows the journal already holds (a line cut short by the kill is
    ignored) and those in ``done`` are kept, not run again. ``task_key`` and ``row_key``
    give a task and the row it produces the same identity. The journal is left for the
    caller to remove once its own outputs are written."""
    journal = Path(journal)
    done = dict(done or {})
    if resume:
        for row in read_journal(journal):
            done[row_key(row)] = row
    todo = [t for t in tasks if task_key(t) not in done]
    journal.parent.mkdir(parents=True, exist_ok=True)
    with open(journal, "a" if resume else "w") as log:
        for row in sweep(todo, **sweep_options):
            log.write(json.dumps(row) + "\n")
            log.flush()
            os.fsync(log.fileno())
            done[row_key(row)] = row
    return [done[task_key(t)] for t in tasks]


def run_task(task: Task) -> dict[str, Any]:
    """The row of one sweep task (used in worker processes)."""
    g, _, _ = resolve_map(task.map)
    reference = _reference(task.map, task.goal)
    return run(g, task.start, task.goal, task.method, dict(task.params),
               map_name=task.map, reference=reference).row


@lru_cache(maxsize=64)
def _reference(spec: str, goal: Cell) -> hapf_cpp.Fields:
    g, _, _ = resolve_map(spec)
    return yardstick(g.occupancy, goal)


#: Where a sweep's runs execute.
ENGINES = ("processes", "dask")


def sweep(
    tasks: Sequence[Any],
    *,
    workers: int | None = None,
    progress: bool = False,
    engine: str = "processes",
    scheduler: str | None = None,
    runner: Callable[[Any], dict[str, Any]] = run_task,
) -> Iterator[dict[str, Any]]:
    """Run the tasks and yield their rows in task order.

    ``engine="processes"`` (the default) uses ``workers`` local processes (default: every
    core). ``engine="dask"`` sends them to the dask.distributed scheduler at ``scheduler``
    (``pip install 'hapf[dask]'``); the rows are the same. ``runner`` turns a task into
    its row (default: a planning run, :func:`run_task`; it must be a module-level
    function, so that processes and Dask workers can import it).
    """
    if engine not in ENGINES:
        raise ValueError(f"engine must be one of {', '.join(ENGINES)}, got {engine!r}")
    if engine == "dask":
        rows = _dask_rows(tasks, scheduler, runner)
    else:
        workers = workers or os.cpu_count() or 1
        if workers < 1:
            raise ValueError(f"workers must be >= 1, got {workers}")
        rows = _process_rows(tasks, workers, runner)
    if progress:
        from tqdm import tqdm

        rows = tqdm(rows, total=len(tasks), unit="run", file=sys.stderr, dynamic_ncols=True)
    yield from rows


def _process_rows(tasks: Sequence[Any], workers: int,
                  runner: Callable[[Any], dict[str, Any]]) -> Iterator[dict[str, Any]]:
    if workers == 1 or len(tasks) <= 1:
        yield from map(runner, tasks)
        return
    with ProcessPoolExecutor(max_workers=workers) as pool:
        yield from pool.map(runner, tasks, chunksize=max(1, len(tasks) // (8 * workers)))


def _dask_rows(tasks: Sequence[Any], scheduler: str | None,
               runner: Callable[[Any], dict[str, Any]]) -> Iterator[dict[str, Any]]:
    if not scheduler:
        raise ValueError("engine 'dask' needs a scheduler address (e.g. tcp://127.0.0.1:8786)")
    try:
        from distributed import Client
    except ImportError:
        raise ValueError("engine 'dask' needs dask.distributed: pip install 'hapf[dask]'") from None
    with Client(scheduler, timeout=30) as client:
        # pure=False: equal tasks are still separate runs (their times differ).
        for future in client.map(runner, list(tasks), pure=False):
            yield future.result()
