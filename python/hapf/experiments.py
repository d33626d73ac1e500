"""Experiments: single runs, the paper's reproduction and parameter sweeps, as rows.

Every function returns plain rows (dicts) that load straight into pandas
(``pandas.DataFrame(rows)``). Path metrics in a row are measured on one yardstick for
every method, the Table 2 total field of the map and goal, so rows are comparable.
"""

from __future__ import annotations

import itertools
import json
import os
import sys
import time
from collections.abc import Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

import hapf_cpp
from hapf import maps, movingai

Cell = tuple[int, int]

#: Methods a run can use.
METHODS = ("apf", "astar", "hybrid")
_FIELD_KEYS = ("attractive_gain", "repulsive_gain", "influence_distance", "distance_scale",
               "distance_offset")
_APF_KEYS = ("step", "max_iterations", "goal_tolerance", "sampling", "gradient_tolerance",
             "oscillation_window", "oscillation_radius", "time_limit")
_ASTAR_KEYS = ("cost_model", "potential_weight", "connectivity", "corner_cutting",
               "heuristic_weight", "max_expansions", "time_limit")
#: Every parameter name a run accepts: the field preset, the field, APF and A* parameters.
PARAMETERS = tuple(dict.fromkeys(("fields", "potential", *_FIELD_KEYS, *_APF_KEYS,
                                  *_ASTAR_KEYS)))
#: Columns of a result row, in order.
COLUMNS = ("map", "method", "variant", "start", "goal", "status", "reached", "path_length",
           "min_clearance", "mean_clearance", "smoothness", "potential_cost", "iterations",
           "expansions", "time_ms", "params")


@dataclass
class Outcome:
    """One run: its row and the planner's result (for plots)."""

    row: dict[str, Any]
    result: Any


def field_params(method: str, params: dict[str, Any]) -> hapf_cpp.FieldParams:
    """The FieldParams of a run: the preset (Table 1 for APF, Table 2 otherwise) with overrides."""
    preset = params.get("fields", "table1" if method == "apf" else "table2")
    if preset not in ("table1", "table2"):
        raise ValueError(f"fields must be 'table1' or 'table2', got {preset!r}")
    if preset == "table1":
        p = hapf_cpp.FieldParams.paper_table1()
    else:
        p = hapf_cpp.FieldParams.paper_table2()
    for key in _FIELD_KEYS:
        if key in params:
            setattr(p, key, float(params[key]))
    return p


def _check_params(params: dict[str, Any]) -> None:
    unknown = sorted(set(params) - set(PARAMETERS))
    if unknown:
        raise ValueError(
            f"unknown parameter(s) {', '.join(unknown)}; known: {', '.join(PARAMETERS)}"
        )


def yardstick(occupancy: np.ndarray, goal: Cell) -> hapf_cpp.Fields:
    """The fields every row's metrics are measured on: Table 2 for the map and goal."""
    return hapf_cpp.compute_fields(occupancy, goal, hapf_cpp.FieldParams.paper_table2())


def variant_name(method: str, params: dict[str, Any]) -> str:
    """A short label: 'apf', 'astar (lambda 0)' or 'hybrid <cost_model>/<potential>'."""
    if method == "apf":
        return "apf"
    if method == "astar":
        return "astar (lambda 0)"
    cost_model = params.get("cost_model", "length_weighted")
    return f"hybrid {cost_model}/{params.get('potential', 'total')}"


def run(
    grid: hapf_cpp.GridMap,
    start: Cell,
    goal: Cell,
    method: str,
    params: dict[str, Any] | None = None,
    *,
    map_name: str = "",
    reference: hapf_cpp.Fields | None = None,
) -> Outcome:
    """Plan once with ``method`` ('apf', 'astar' = plain A* with lambda 0, 'hybrid').

    ``params`` takes any of :data:`PARAMETERS`. ``reference`` (default: the Table 2 fields
    of the map and goal) is the yardstick for the row's clearance and potential cost.
    """
    params = dict(params or {})
    _check_params(params)
    if method not in METHODS:
        raise ValueError(f"method must be one of {', '.join(METHODS)}, got {method!r}")
    occupancy = grid.occupancy
    astar = hapf_cpp.AStarParams(**{k: params[k] for k in _ASTAR_KEYS if k in params})
    t0 = time.perf_counter()
    if method == "apf":
        apf = hapf_cpp.ApfParams(**{k: params[k] for k in _APF_KEYS if k in params})
        fields = hapf_cpp.compute_fields(occupancy, goal, field_params(method, params))
        result = hapf_cpp.plan_apf(fields, start, goal, apf)
    elif method == "astar":
        astar.potential_weight = 0.0
        result = hapf_cpp.plan_astar(occupancy, np.zeros(grid.shape), start, goal, astar)
    else:
        result = hapf_cpp.plan_hybrid(occupancy, start, goal, field_params(method, params), astar,
                                      potential=params.get("potential", "total"))
    elapsed = time.perf_counter() - t0
    if reference is None:
        reference = yardstick(occupancy, goal)
    reached = result.status.name == "REACHED"
    # Measures of a path that did not reach the goal would compare unlike with like: absent.
    metrics = None
    if reached:
        path = np.asarray(result.path, dtype=float)
        metrics = hapf_cpp.path_metrics(path, reference.distance, reference.total)
    row = {
        "map": map_name,
        "method": method,
        "variant": variant_name(method, params),
        "start": list(start),
        "goal": list(goal),
        "status": result.status.name,
        "reached": reached,
        "path_length": metrics.length if metrics else None,
        "min_clearance": metrics.min_clearance if metrics else None,
        "mean_clearance": metrics.mean_clearance if metrics else None,
        "smoothness": metrics.smoothness if metrics else None,
        "potential_cost": metrics.potential_cost if metrics else None,
        "iterations": result.iterations if method == "apf" else None,
        "expansions": result.expansions if method != "apf" else None,
        "time_ms": 1e3 * elapsed,
        "params": params,
    }
    return Outcome(row, result)


# The reproduction.

#: The runs of the results table: (method, params), for each paper map.
PAPER_RUNS: tuple[tuple[str, dict[str, Any]], ...] = (
    ("apf", {}),
    ("astar", {}),
    ("hybrid", {"cost_model": "additive", "potential": "total"}),
    ("hybrid", {"cost_model": "length_weighted", "potential": "total"}),
    ("hybrid", {"cost_model": "trapezoid", "potential": "total"}),
    ("hybrid", {"cost_model": "length_weighted", "potential": "repulsive"}),
)
#: The paper's hybrid (C = g + U(n') + h on the total field) drawn in Figs. 6 and 7.
PAPER_HYBRID = {"cost_model": "additive", "potential": "total"}
#: The second successful hybrid of Fig. 8: clearance from the repulsive field alone.
SECOND_HYBRID = {"cost_model": "length_weighted", "potential": "repulsive"}


def paper_rows() -> list[Outcome]:
    """Every run of the results table on the paper's maps 1 and 2, in table order."""
    outcomes = []
    for number in (1, 2):
        paper = hapf_cpp.paper_map(number)
        reference = yardstick(paper.occupancy, paper.goal)
        for method, params in PAPER_RUNS:
            outcomes.append(run(paper.grid, paper.start, paper.goal, method, params,
                                map_name=f"map{number}", reference=reference))
    return outcomes


def reproduce(out_dir: str | os.PathLike[str], *, show_expanded: bool = False) -> list[Path]:
    """Write the paper's Figs. 1-8 and results.md/.csv/.json into ``out_dir``; return the paths."""
    from hapf import plotting

    out = Path(out_dir)
    written = plotting.paper_field_figures(out, number=1)
    outcomes = paper_rows()
    by_key = {(o.row["map"], o.row["variant"]): o for o in outcomes}
    paper_label = variant_name("hybrid", PAPER_HYBRID)
    second_label = variant_name("hybrid", SECOND_HYBRID)
    figures = [
        (4, "map1", "apf", "APF (Table 1)"),
        (5, "map2", "apf", "APF (Table 1)"),
        (6, "map1", paper_label, "hybrid, the paper's cost: additive on the total field (Table 2)"),
        (7, "map2", paper_label, "hybrid, the paper's cost: additive on the total field (Table 2)"),
        (8, "map2", second_label, "hybrid, length_weighted on the repulsive field (Table 2)"),
    ]
    for number, map_name, label, method_text in figures:
        outcome = by_key[(map_name, label)]
        paper = hapf_cpp.paper_map(int(map_name[-1]))
        written.append(plotting.trajectory_figure(
            paper, outcome, out / f"fig{number}_{map_name}_{outcome.row['method']}.png",
            caption=f"Fig. {number}: Trajectory - Map {map_name[-1]}", method_text=method_text,
            show_expanded=show_expanded,
        ))
    rows = [o.row for o in outcomes]
    written += write_rows(rows, out / "results")
    md = out / "results.md"
    maps.atomic_write(md, lambda f: f.write(results_markdown(rows).encode()))
    written.append(md)
    return written


def _fmt(value: Any) -> str:
    if value is None:
        return "-"
    return f"{value:.2f}" if isinstance(value, float) else str(value)


def results_markdown(rows: Sequence[dict[str, Any]]) -> str:
    """The results table as Markdown, with what it shows against the paper's claims."""
    head = ["map", "method", "status", "length", "min clear.", "mean clear.", "smoothness",
            "potential cost", "iterations", "expansions", "time (ms)"]
    keys = ["map", "variant", "status", "path_length", "min_clearance", "mean_clearance",
            "smoothness", "potential_cost", "iterations", "expansions", "time_ms"]
    lines = ["# Reproduction of the paper's results", "",
             "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    lines += ["| " + " | ".join(_fmt(r[k]) for k in keys) + " |" for r in rows]
    lines += ["", "Lengths and clearances are in cells. Clearance, smoothness (radians) and "
              "potential cost (the line integral of U) are measured for every method on the "
              "Table 2 total field of the map, so the rows compare. Times are wall-clock and "
              "vary between runs; everything else is deterministic.", "", "## What it shows", ""]
    lines += [f"- {sentence}" for sentence in findings(rows)]
    return "\n".join(lines) + "\n"


def findings(rows: Sequence[dict[str, Any]]) -> list[str]:
    """Sentences on the paper's claims, each decided from the rows, not assumed."""
    get = {(r["map"], r["variant"]): r for r in rows}
    out = []
    apf1, apf2 = get.get(("map1", "apf")), get.get(("map2", "apf"))
    if apf1 and apf2:
        claim = apf1["reached"] and apf2["status"] in ("LOCAL_MINIMUM", "OSCILLATION")
        out.append(
            f"APF {'reaches' if apf1['reached'] else 'does not reach'} the goal on map 1 "
            f"({apf1['status']}, {apf1['iterations']} steps) and ends {apf2['status']} on map 2 "
            f"after {apf2['iterations']} steps: the paper's claim that APF succeeds on map 1 and "
            f"is trapped in a local minimum on map 2 {'holds' if claim else 'does NOT hold'}."
        )
    hybrids = [r for r in rows if r["method"] == "hybrid"]
    if hybrids:
        failed = [f"{r['map']} {r['variant']}" for r in hybrids if not r["reached"]]
        out.append(
            "The hybrid reaches the goal on both maps under every cost model and field tried."
            if not failed else f"The hybrid fails on: {', '.join(failed)}."
        )
    for name in ("map1", "map2"):
        base = get.get((name, "astar (lambda 0)"))
        variants = [r for r in hybrids if r["map"] == name and r["reached"]]
        if base and base["reached"] and variants:
            best = max(variants, key=lambda r: r["min_clearance"])
            out.append(
                f"On {name}, plain A* (lambda 0) is shortest ({base['path_length']:.1f} cells) but "
                f"passes {base['min_clearance']:.1f} cells from an obstacle; the hybrid keeps "
                f"{min(r['min_clearance'] for r in variants):.1f} to {best['min_clearance']:.1f} "
                f"cells ({best['variant']} the most) for "
                f"{min(r['path_length'] for r in variants) - base['path_length']:.1f} to "
                f"{max(r['path_length'] for r in variants) - base['path_length']:.1f} extra cells "
                "of length: the clearance-length trade-off."
            )
    paper1 = get.get(("map1", variant_name("hybrid", PAPER_HYBRID)))
    repulsive1 = get.get(("map1", variant_name("hybrid", SECOND_HYBRID)))
    if paper1 and repulsive1 and paper1["reached"] and repulsive1["reached"]:
        out.append(
            "The paper's cost puts the attractive potential into every step, which pulls the "
            f"path toward the goal at the expense of clearance ({paper1['min_clearance']:.1f} "
            f"cells on map 1, against {repulsive1['min_clearance']:.1f} with the repulsive field "
            "alone, since A*'s heuristic already supplies the pull)."
        )
    return out


def write_rows(rows: Sequence[dict[str, Any]], stem: str | os.PathLike[str]) -> list[Path]:
    """Write rows as ``<stem>.csv`` and ``<stem>.json`` (atomically); return both paths."""
    import csv
    import io

    stem = Path(stem)
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=list(COLUMNS), lineterminator="\n")
    writer.writeheader()
    for r in rows:
        writer.writerow({k: json.dumps(v) if isinstance(v, (list, dict)) else v
                         for k, v in r.items() if k in COLUMNS})
    csv_path, json_path = stem.with_suffix(".csv"), stem.with_suffix(".json")
    maps.atomic_write(csv_path, lambda f: f.write(buffer.getvalue().encode()))
    text = json.dumps(list(rows), indent=1)
    maps.atomic_write(json_path, lambda f: f.write(text.encode()))
    return [csv_path, json_path]


# Maps by name or file, and sweeps.


@lru_cache(maxsize=32)
def resolve_map(spec: str) -> tuple[hapf_cpp.GridMap, Cell | None, Cell | None]:
    """(grid, start, goal) of a built-in name or a map file; start and goal come from a
    built-in map or the first row of a ``.scen`` beside the file (else None)."""
    if spec in maps.BUILTIN_NAMES:
        return maps.builtin_map(spec)
    path = Path(spec)
    if not path.is_file():
        raise ValueError(f"{spec}: neither a built-in map ({', '.join(maps.BUILTIN_NAMES)}) "
                         "nor a map file")
    grid = maps.load_map(path)
    for scen in (path.with_suffix(".scen"), path.with_name(path.name + ".scen")):
        if scen.is_file():
            rows = movingai.read_scenarios(scen)
            if rows:
                return grid, rows[0].start, rows[0].goal
    return grid, None, None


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
) -> list[Task]:
    """The runs of a sweep: maps x start/goal pairs x methods x parameter combinations.

    Without ``pairs``, each map's own start and goal are used.
    """
    combos = parameter_grid(grid or {})
    for combo in combos:
        _check_params(combo)
    tasks = []
    for spec in map_specs:
        g, start, goal = resolve_map(spec)
        map_pairs = list(pairs) if pairs else ([(start, goal)] if start is not None else [])
        if not map_pairs:
            raise ValueError(f"{spec}: no start and goal (give pairs, or a .scen beside the map)")
        for (s, t), method, combo in itertools.product(map_pairs, methods, combos):
            if method not in METHODS:
                raise ValueError(f"method must be one of {', '.join(METHODS)}, got {method!r}")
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
    journal = journal_path(out)
    if journal.is_file():
        for line in journal.read_text().splitlines():
            try:
                row = json.loads(line)
            except json.JSONDecodeError:
                continue  # the line being written when the sweep was stopped
            rows[row_key(row)] = row
    return rows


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
    todo = [t for t in tasks if t.key() not in done]
    journal = journal_path(out)
    journal.parent.mkdir(parents=True, exist_ok=True)
    with open(journal, "a" if resume else "w") as log:
        for row in sweep(todo, **sweep_options):
            log.write(json.dumps(row) + "\n")
            log.flush()
            os.fsync(log.fileno())
            done[row_key(row)] = row
    rows = [done[t.key()] for t in tasks]
    paths = write_rows(rows, out.with_suffix(""))
    journal.unlink()
    return paths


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
    tasks: Sequence[Task],
    *,
    workers: int | None = None,
    progress: bool = False,
    engine: str = "processes",
    scheduler: str | None = None,
) -> Iterator[dict[str, Any]]:
    """Run the tasks and yield their rows in task order.

    ``engine="processes"`` (the default) uses ``workers`` local processes (default: every
    core). ``engine="dask"`` sends them to the dask.distributed scheduler at ``scheduler``
    (``pip install 'hapf[dask]'``); the rows are the same.
    """
    if engine not in ENGINES:
        raise ValueError(f"engine must be one of {', '.join(ENGINES)}, got {engine!r}")
    bar = _Progress(len(tasks)) if progress else None
    if engine == "dask":
        rows = _dask_rows(tasks, scheduler)
    else:
        workers = workers or os.cpu_count() or 1
        if workers < 1:
            raise ValueError(f"workers must be >= 1, got {workers}")
        rows = _process_rows(tasks, workers)
    for row in rows:
        if bar:
            bar.step()
        yield row
    if bar:
        bar.close()


def _process_rows(tasks: Sequence[Task], workers: int) -> Iterator[dict[str, Any]]:
    if workers == 1 or len(tasks) <= 1:
        yield from map(run_task, tasks)
        return
    with ProcessPoolExecutor(max_workers=workers) as pool:
        yield from pool.map(run_task, tasks, chunksize=max(1, len(tasks) // (8 * workers)))


def _dask_rows(tasks: Sequence[Task], scheduler: str | None) -> Iterator[dict[str, Any]]:
    if not scheduler:
        raise ValueError("engine 'dask' needs a scheduler address (e.g. tcp://127.0.0.1:8786)")
    try:
        from distributed import Client
    except ImportError:
        raise ValueError("engine 'dask' needs dask.distributed: pip install 'hapf[dask]'") from None
    with Client(scheduler, timeout=30) as client:
        # pure=False: equal tasks are still separate runs (their times differ).
        for future in client.map(run_task, list(tasks), pure=False):
            yield future.result()


class _Progress:
    """A one-line progress bar on standard error."""

    def __init__(self, total: int) -> None:
        self.total, self.done, self.start = total, 0, time.perf_counter()
        self.draw()

    def step(self) -> None:
        self.done += 1
        if self.done == self.total or self.done % max(1, self.total // 50) == 0:
            self.draw()

    def draw(self) -> None:
        width = 30
        filled = width * self.done // max(1, self.total)
        elapsed = time.perf_counter() - self.start
        sys.stderr.write(f"\r[{'#' * filled}{'.' * (width - filled)}] {self.done}/{self.total} "
                         f"runs, {elapsed:.1f} s")
        sys.stderr.flush()

    def close(self) -> None:
        sys.stderr.write("\n")
        sys.stderr.flush()
