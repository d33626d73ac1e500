"""The ``hapf`` command line: reproduce, plan, fields, scenarios, sweep, study, simulate, serve."""

from __future__ import annotations

import argparse
import json
import os
import re
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

EXAMPLES = {
    "reproduce": "example: hapf reproduce --out results",
    "plan": "example: hapf plan map2 --method hybrid --cost-model additive --plot plan.png\n"
            "         hapf plan maps/narrow.yaml --start 20,10 --goal 80,140 --json",
    "fields": "example: hapf fields map1 --preset table1 --out results/fields",
    "scenarios": "example: hapf scenarios maps/map2.scen",
    "study": "example: hapf study --out study --pairs 5",
    "benchmark crowds": "example: hapf benchmark crowds --dataset biwi_eth.txt --episodes 10 "
                        "--methods hybrid+apf,navfn+dwa --reactive orca --out eth",
    "benchmark barn": "example: hapf benchmark barn --barn-dir barn --worlds 0-249 "
                      "--methods navfn+dwa,hybrid+apf --out barn_results",
    "simulate": "example: hapf simulate maps/scenarios/map1_walkers.yaml --method hybrid+apf "
                "--out sim",
    "serve": "example: hapf serve --open\n"
             "         hapf serve --host 0.0.0.0 --allow-remote --port 8080",
    "sweep": "example: hapf sweep --maps map1 map2 --methods apf hybrid "
             "--param potential_weight=0,0.5,1 --out sweep.csv\n"
             "         hapf sweep --maps map1 --engine dask --scheduler tcp://127.0.0.1:8786",
}


class UserError(Exception):
    """A mistake in the command line's input: one line, exit status 2."""


class _Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line and exit 2."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        # "-2.0,-0.5" (a pose west and south of the origin) is a value, not an option.
        self._negative_number_matcher = re.compile(r"^-\d+$|^-\d*\.\d+$|^-?[\d.]+,-?[\d.]+$")

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(2, f"{self.prog}: error: {message}\n")


def _cell(text: str) -> tuple[int, int]:
    """'row,col' as a cell."""
    try:
        row, col = (int(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected ROW,COL integers, got {text!r}") from None
    return row, col


def _xy(text: str) -> tuple[float, float]:
    """'x,y' in metres as a world position."""
    try:
        x, y = (float(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected X,Y in metres, got {text!r}") from None
    return x, y


def _value(text: str) -> Any:
    """A parameter value: a number or bool where it reads as one, else the string."""
    if text.lower() in ("true", "false"):
        return text.lower() == "true"
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def _param(text: str) -> tuple[str, list[Any]]:
    """'name=v1,v2,...' as (name, [values])."""
    name, sep, values = text.partition("=")
    if not sep or not name or not values:
        raise argparse.ArgumentTypeError(f"expected NAME=V1[,V2...], got {text!r}")
    return name.strip(), [_value(v.strip()) for v in values.split(",")]


def _flag(name: str) -> str:
    return "--" + name.replace("_", "-")


def _add_parameter_flags(p: argparse.ArgumentParser) -> None:
    """A flag for every declared parameter and planner option (:mod:`hapf.params`)."""
    from hapf import params, planners

    p.add_argument("--preset", dest="fields", choices=tuple(planners.FIELD_PRESETS),
                   help="field parameters (default: table1 for apf, table2 otherwise)")
    for name, option in planners.options().items():
        p.add_argument(_flag(name), dest=name, type=option.kind, choices=option.choices or None,
                       help=f"{option.doc} (default {option.default!r})")
    p.add_argument("--robot-radius-m", dest="robot_radius_m", type=float, metavar="METRES",
                   help="the robot's radius in metres (instead of --robot-radius in cells)")
    kinds = {"float": float, "int": int, "str": str}
    for spec in params.all_specs():
        text = f"{spec.doc} ({spec.owner}; default {spec.default!r})"
        if spec.kind == "bool":
            p.add_argument(_flag(spec.name), dest=spec.name, action=argparse.BooleanOptionalAction,
                           default=None, help=text)
        else:
            p.add_argument(_flag(spec.name), dest=spec.name, type=kinds[spec.kind],
                           choices=spec.choices or None, help=text)


def _plan_params(args: argparse.Namespace) -> dict[str, Any]:
    from hapf import planners

    params: dict[str, Any] = {}
    for key in planners.parameters():
        value = getattr(args, key, None)
        if value is not None:
            params[key] = value
    if getattr(args, "robot_radius_m", None) is not None:
        params["robot_radius_m"] = args.robot_radius_m
    for name, values in args.param or []:
        if len(values) != 1:
            raise UserError(f"--param {name} takes one value in 'plan', got {len(values)}")
        params[name] = values[0]
    return params


def _reproduce(args: argparse.Namespace) -> int:
    from hapf.experiments import reproduction

    for path in reproduction.reproduce(args.out, show_expanded=args.expanded):
        print(path)
    return 0


def _plan_options(args: argparse.Namespace) -> dict[str, Any]:
    """The options of hapf.plan given on the command line: tolerances and snapping."""
    options: dict[str, Any] = {"snap_start": args.snap_start, "smooth": args.smooth}
    if args.tolerance is not None:
        options["goal_tolerance"] = args.tolerance
    if args.tolerance_m is not None:
        options["goal_tolerance_m"] = args.tolerance_m
    return options


def _write_path(outcome: Any, path: Path) -> None:
    """The path in cells and metres: CSV (row, col, x, y), or JSON (the plan's to_dict)."""
    from hapf.io.files import atomic_write

    plan = outcome.plan
    if path.suffix.lower() == ".json":
        text = json.dumps(plan.to_dict())
    elif path.suffix.lower() == ".csv":
        lines = ["row,col,x,y"] + [f"{r!r},{c!r},{x!r},{y!r}" for (r, c), (x, y)
                                   in zip(np.asarray(plan.path).tolist(), plan.path_xy.tolist())]
        text = "\n".join(lines) + "\n"
    else:
        raise UserError(f"--path-out {path}: use a .csv or .json file")
    atomic_write(path, lambda f: f.write(text.encode()))


def _plan(args: argparse.Namespace) -> int:
    from hapf import maps
    from hapf.experiments import runs

    grid, start, goal = maps.resolve_map(args.map)
    start = args.start or (None if args.start_xy else start)
    goal = args.goal or (None if args.goal_xy else goal)
    if (start is None and args.start_xy is None) or (goal is None and args.goal_xy is None):
        raise UserError(f"{args.map}: give --start/--start-xy and --goal/--goal-xy "
                        "(no scenario beside the map)")
    outcome = runs.run(grid, start, goal, args.method, _plan_params(args), map_name=args.map,
                       start_xy=args.start_xy, goal_xy=args.goal_xy, **_plan_options(args))
    row, plan = outcome.row, outcome.plan
    if args.plot:
        _plot_plan(grid, outcome, args)
    if args.path_out:
        _write_path(outcome, args.path_out)
    if args.json:
        # The run's row, then the plan as Plan.to_dict gives it (start and goal: the cells
        # planned from and to; requested_start, requested_goal: those asked for), the
        # cells' world positions, and start_used / goal_used, the names this output had.
        row = {**row, **plan.to_dict(), "start_xy": list(grid.cell_to_world(plan.start)),
               "goal_xy": list(grid.cell_to_world(plan.goal)),
               "start_used": list(plan.start), "goal_used": list(plan.goal)}
        print(json.dumps(row))
    else:
        length = ("-" if row["path_length"] is None else
                  f"{row['path_length_m']:.2f} m ({row['path_length']:.2f} cells)")
        clearance = ("-" if row["min_clearance"] is None else
                     f"{row['min_clearance_m']:.2f} m ({row['min_clearance']:.2f} cells)")
        moved = ""
        if plan.start_snapped:
            moved += f", start snapped to {plan.start}"
        if plan.goal_adjusted:
            moved += f", goal within tolerance at {plan.goal}"
        if plan.smoothing is not None:
            moved += (f", smoothed: turning {plan.smoothing.before.smoothness:.1f} -> "
                      f"{plan.smoothing.after.smoothness:.1f} rad")
        print(f"{row['variant']} on {args.map} {plan.requested_start} -> {plan.requested_goal}: "
              f"{row['status']}{moved}, length {length}, min clearance {clearance}, "
              f"{row['time_ms']:.1f} ms")
    return 0 if row["reached"] else 1


def _plot_plan(grid: Any, outcome: Any, args: argparse.Namespace) -> None:
    import matplotlib.pyplot as plt

    from hapf import plotting

    plan = outcome.plan
    fig, ax = plt.subplots(figsize=(7, 4.8))
    plotting.plot_grid(grid, plan.start, plan.goal, ax=ax)
    if len(plan.path):
        plotting.plot_path_xy(plan.path_xy, ax=ax, label=outcome.row["variant"])
    ax.set_title(f"{args.map}: {outcome.row['variant']}, {outcome.row['status']}")
    plotting.legend_outside(ax)
    plotting.save_figure(fig, args.plot)


def _fields(args: argparse.Namespace) -> int:
    import matplotlib.pyplot as plt

    import hapf_cpp
    from hapf import maps, planners, plotting

    grid, _, goal = maps.resolve_map(args.map)
    goal = args.goal or goal
    if goal is None:
        raise UserError(f"{args.map}: give --goal (no scenario beside the map)")
    params = planners.FIELD_PRESETS[args.preset]()
    fields = hapf_cpp.compute_fields(grid.occupancy, goal, params)
    name = Path(args.map).stem
    for field in ("repulsive", "attractive", "total"):
        fig = plt.figure(figsize=(8, 6))
        ax = fig.add_subplot(projection="3d")
        plotting.plot_field_surface(getattr(fields, field), ax=ax,
                                    title=f"{field.capitalize()} potential - {name}")
        print(plotting.save_figure(fig, Path(args.out) / f"{name}_{field}.png"))
    return 0


def _scenarios(args: argparse.Namespace) -> int:
    import time

    from hapf.experiments import movingai_check

    scen = Path(args.scen)
    if not scen.is_file():
        raise UserError(f"{scen}: no such scenario file")
    map_path = Path(args.map) if args.map else movingai_check.map_for_scenarios(scen)
    start = time.perf_counter()
    checks = list(movingai_check.check_scenarios(map_path, scen))
    summary = movingai_check.summarize(checks, time.perf_counter() - start)
    if args.json:
        print(json.dumps([{"start": list(c.scenario.start), "goal": list(c.scenario.goal),
                           "optimal_length": c.scenario.optimal_length, "length": c.length,
                           "error": c.error, "agrees": c.agrees} for c in checks]))
    else:
        print(f"{scen.name}: {summary.agree}/{summary.rows} agree with the published optimal "
              f"length (max |diff| {summary.max_error:.3g}), "
              f"{summary.ms_per_query:.2f} ms per query")
    return 0 if summary.all_agree else 1


def _sweep(args: argparse.Namespace) -> int:
    from hapf.experiments import sweeps

    grid = dict(args.param or [])
    pairs = list(zip(args.start, args.goal)) if args.start else None
    if args.start and len(args.start) != len(args.goal or []):
        raise UserError("give as many --goal as --start")
    pairs_xy = list(zip(args.start_xy, args.goal_xy)) if args.start_xy else None
    if args.start_xy and len(args.start_xy) != len(args.goal_xy or []):
        raise UserError("give as many --goal-xy as --start-xy")
    tasks = sweeps.sweep_tasks(args.maps, args.methods, grid, pairs, pairs_xy)
    paths = sweeps.sweep_to_files(tasks, args.out, resume=args.resume, workers=args.workers,
                                       progress=not args.quiet, engine=args.engine,
                                       scheduler=args.scheduler)
    for path in paths:
        print(path)
    return 0


def _study(args: argparse.Namespace) -> int:
    from hapf.experiments import study

    if args.dynamic:
        from hapf.sim.study import run_dynamic_study

        for path in run_dynamic_study(args.out, seeds=args.seeds, scenarios=args.scenarios,
                                      methods=args.methods, workers=args.workers,
                                      engine=args.engine, scheduler=args.scheduler,
                                      progress=not args.quiet):
            print(path)
        return 0
    for path in study.run_study(args.out, seed=args.seed, pairs_per_map=args.pairs,
                                families=args.families, workers=args.workers,
                                engine=args.engine, scheduler=args.scheduler,
                                progress=not args.quiet):
        print(path)
    return 0


def _methods(text: str) -> list[str]:
    """--methods M[,M...]: names split at commas (and spaces)."""
    return [m for part in text.replace(",", " ").split() for m in [part.strip()] if m]


def _benchmark_barn(args: argparse.Namespace) -> int:
    from hapf.experiments.barn import run_barn_benchmark

    for path in run_barn_benchmark(args.barn_dir, args.out, worlds=args.worlds,
                                   methods=_methods(args.methods), runs=args.runs,
                                   save_episodes=args.save_episodes, workers=args.workers,
                                   engine=args.engine, scheduler=args.scheduler,
                                   progress=not args.quiet):
        print(path)
    return 0


def _benchmark_crowds(args: argparse.Namespace) -> int:
    from hapf.experiments.crowd_benchmark import run_crowd_benchmark

    for path in run_crowd_benchmark(args.dataset, args.out, methods=_methods(args.methods),
                                    episodes=args.episodes, seed=args.seed, robot=args.robot,
                                    reactive=args.reactive, save_episodes=args.save_episodes,
                                    workers=args.workers, engine=args.engine,
                                    scheduler=args.scheduler, progress=not args.quiet):
        print(path)
    return 0


def _simulate(args: argparse.Namespace) -> int:
    from hapf import sim

    args.scenario = _scenario_file(args.scenario)
    scenario = sim.load_scenario(args.scenario, seed=args.seed)
    episode = sim.run_episode(scenario, args.method, record_plans=not args.no_animation)
    for path in sim.write_episode(episode, scenario, args.out, animation=not args.no_animation):
        print(path)
    m = episode.metrics
    print(f"{args.method} on {args.scenario}: {episode.status} after {m['duration']:.1f} s, "
          f"path {m['path_length']:.1f} m, min clearance {m['min_clearance']:.2f} m, "
          f"{m['replans']} replans", file=sys.stderr)
    return 0 if episode.status == "REACHED" else 1


def _serve(args: argparse.Namespace) -> int:
    try:
        import starlette  # noqa: F401
        import uvicorn  # noqa: F401
    except ModuleNotFoundError as error:
        raise UserError(f"{error.name} is not installed (pip install 'hapf[web]')") from None
    from hapf import web

    web.serve(args.host, args.port, open_browser=args.open, allow_remote=args.allow_remote)
    return 0


def _version() -> str:
    """The installed distribution's version (its metadata), else the module's."""
    import importlib.metadata

    try:
        return importlib.metadata.version("hapf")
    except importlib.metadata.PackageNotFoundError:
        import hapf_cpp

        return hapf_cpp.__version__


def _scenario_file(name: str) -> str:
    """A scenario file, or the name of a shipped scenario (``tb3_house_walkers``)."""
    from hapf.sim.study import SHIPPED

    path = Path(name)
    if path.exists() or path.suffix:
        return name
    shipped = SHIPPED / f"{name}.yaml"
    if shipped.is_file():
        return str(shipped)
    names = sorted(p.stem for p in SHIPPED.glob("*.yaml") if not p.stem.endswith("_map"))
    raise UserError(f"no scenario file {name!r}, and no shipped scenario of that name "
                    f"(shipped: {', '.join(names)})")


def build_parser() -> argparse.ArgumentParser:
    """The parser for ``hapf`` and its subcommands."""
    from hapf import planners
    from hapf.experiments import sweeps
    from hapf.maps import builtin as builtin_maps

    parser = _Parser(
        prog="hapf",
        description="Path planning on occupancy grids with artificial potential fields.",
        epilog="Cells are ROW,COL. Maps are a built-in name ("
        + ", ".join(builtin_maps.BUILTIN_NAMES) + ") or a file (.yaml, .png/.pgm, .map, .npy).",
    )
    parser.add_argument("--version", action="version", version=f"hapf {_version()}",
                        help="print the version in the package's metadata and exit")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    fmt = argparse.RawDescriptionHelpFormatter

    p = sub.add_parser("reproduce", help="regenerate the paper's figures and results table",
                       description="Write the paper's Figs. 1-8 and results.md/.csv/.json.",
                       epilog=EXAMPLES["reproduce"], formatter_class=fmt)
    p.add_argument("--out", type=Path, default=Path("results"), help="output folder")
    p.add_argument("--expanded", action="store_true", help="shade A*'s expanded cells")
    p.set_defaults(run=_reproduce)

    p = sub.add_parser("plan", help="plan one path", epilog=EXAMPLES["plan"], formatter_class=fmt,
                       description="Plan one path and print its outcome (exit 1 if not reached).")
    p.add_argument("map", help="built-in map name or map file")
    p.add_argument("--start", type=_cell, help="ROW,COL (default: the map's scenario)")
    p.add_argument("--goal", type=_cell, help="ROW,COL (default: the map's scenario)")
    p.add_argument("--start-xy", dest="start_xy", type=_xy, metavar="X,Y",
                   help="the start in metres, in the map's ROS frame (instead of --start)")
    p.add_argument("--goal-xy", dest="goal_xy", type=_xy, metavar="X,Y",
                   help="the goal in metres, in the map's ROS frame (instead of --goal)")
    p.add_argument("--tolerance", type=float, metavar="CELLS",
                   help="a blocked or unreachable goal: plan to the reachable free cell nearest "
                        "it within this distance, as NavFn does")
    p.add_argument("--tolerance-m", dest="tolerance_m", type=float, metavar="METRES",
                   help="--tolerance in metres")
    p.add_argument("--snap-start", dest="snap_start", action="store_true",
                   help="a start in an obstacle or its inflation steps out to the nearest free "
                        "cell")
    p.add_argument("--smooth", action="store_true",
                   help="shortcut and smooth the path, never closer to an obstacle than it was")
    p.add_argument("--method", choices=planners.methods(), default="hybrid",
                   help="; ".join(f"{n}: {planners.get(n).summary}" for n in planners.methods()))
    p.add_argument("--param", type=_param, action="append", metavar="NAME=VALUE",
                   help="any other parameter, e.g. repulsive_gain=500")
    _add_parameter_flags(p)
    p.add_argument("--plot", type=Path, metavar="FILE", help="draw the path into a PNG")
    p.add_argument("--json", action="store_true",
                   help="print the result row as JSON, the path in cells and metres")
    p.add_argument("--path-out", dest="path_out", type=Path, metavar="FILE",
                   help="write the path in cells and metres to FILE.csv or FILE.json")
    p.add_argument("--memory-limit", dest="memory_limit", type=int, metavar="BYTES",
                   help="refuse a plan needing more memory (default: what is available)")
    p.set_defaults(run=_plan)

    p = sub.add_parser("fields", help="plot a map's potential fields", epilog=EXAMPLES["fields"],
                       formatter_class=fmt,
                       description="Write the repulsive, attractive and total fields as 3-D PNGs.")
    p.add_argument("map", help="built-in map name or map file")
    p.add_argument("--goal", type=_cell, help="ROW,COL (default: the map's scenario)")
    p.add_argument("--preset", choices=tuple(planners.FIELD_PRESETS), default="table1")
    p.add_argument("--out", type=Path, default=Path("results"), help="output folder")
    p.set_defaults(run=_fields)

    p = sub.add_parser("scenarios", help="check a MovingAI .scen against its optimal lengths",
                       epilog=EXAMPLES["scenarios"], formatter_class=fmt,
                       description="Plan every scenario row with lambda 0 and compare with the "
                                   "published optimal length (exit 1 on a disagreement).")
    p.add_argument("scen", help="the .scen file")
    p.add_argument("--map", help="the map (default: ../maps/<name>.map beside the scen, or "
                                 "the file the scenario names next to it)")
    p.add_argument("--json", action="store_true", help="print every row as JSON")
    p.set_defaults(run=_scenarios)

    p = sub.add_parser("sweep", help="run maps x pairs x methods x a parameter grid",
                       epilog=EXAMPLES["sweep"], formatter_class=fmt,
                       description="One row per run into CSV and JSON, runs spread over all cores.")
    p.add_argument("--maps", nargs="+", required=True, help="built-in names or map files")
    p.add_argument("--methods", nargs="+", choices=planners.methods(), default=["hybrid"])
    p.add_argument("--start", type=_cell, action="append", help="ROW,COL (repeat for pairs)")
    p.add_argument("--goal", type=_cell, action="append", help="ROW,COL, one per --start")
    p.add_argument("--start-xy", dest="start_xy", type=_xy, action="append", metavar="X,Y",
                   help="a start in metres in each map's ROS frame (repeat for pairs)")
    p.add_argument("--goal-xy", dest="goal_xy", type=_xy, action="append", metavar="X,Y",
                   help="X,Y in metres, one per --start-xy")
    p.add_argument("--param", type=_param, action="append", metavar="NAME=V1,V2",
                   help="a parameter and its values; the grid is every combination")
    p.add_argument("--workers", type=int, help="processes (default: every core)")
    p.add_argument("--engine", choices=sweeps.ENGINES, default="processes",
                   help="where runs execute: local processes, or a Dask cluster")
    p.add_argument("--scheduler", metavar="ADDRESS",
                   help="the dask.distributed scheduler, with --engine dask")
    p.add_argument("--out", type=Path, default=Path("sweep.csv"), help="CSV path (JSON beside it)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--resume", action="store_true",
                   help="keep the rows an interrupted sweep into --out finished; run the rest")
    p.set_defaults(run=_sweep)

    from hapf.maps import traps as trap_maps

    p = sub.add_parser("study", help="every method on the trap suite: success, quality, figures",
                       epilog=EXAMPLES["study"], formatter_class=fmt,
                       description="Run every method on N start/goal pairs of every trap map "
                                   "and write rows, a summary with Wilson intervals, figures "
                                   "and results.md.")
    p.add_argument("--out", type=Path, default=Path("study"), help="output folder")
    p.add_argument("--seed", type=int, default=0, help="the trap suite's seed")
    p.add_argument("--pairs", type=int, default=5, help="start/goal pairs per map")
    p.add_argument("--families", nargs="+", choices=trap_maps.FAMILIES,
                   help="a subset of the families (default: all)")
    p.add_argument("--workers", type=int, help="processes (default: every core)")
    p.add_argument("--engine", choices=sweeps.ENGINES, default="processes")
    p.add_argument("--scheduler", metavar="ADDRESS", help="with --engine dask")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--dynamic", action="store_true",
                   help="the dynamic study instead: scenarios x methods x seeds in the simulator")
    p.add_argument("--seeds", type=int, default=5, help="with --dynamic: seeds per scenario")
    p.add_argument("--scenarios", nargs="+", help="with --dynamic: scenario files (default: "
                   "maps/scenarios/)")
    p.add_argument("--methods", nargs="+", help="with --dynamic: simulator methods (default: all)")
    p.set_defaults(run=_study)

    p = sub.add_parser("benchmark", help="benchmarks the field shares: BARN's worlds and "
                       "real crowds",
                       description="Run simulator methods on a shared benchmark and write "
                                   "rows, a summary with Wilson intervals, figures and "
                                   "results.md.")
    bench = p.add_subparsers(dest="benchmark", required=True, parser_class=_Parser)
    p = bench.add_parser("barn", help="BARN's Gazebo worlds under its protocol",
                         epilog=EXAMPLES["benchmark barn"], formatter_class=fmt,
                         description="A Jackal from (-2.25, 3.0) to 10 m ahead in each BARN "
                                     "world: success within 1 m, a collision ends the run, "
                                     "100 s limit; the metric success * OT / clip(AT, 2 OT, "
                                     "8 OT) with OT from the world's path file. A killed run "
                                     "resumes from --out's journal.")
    p.add_argument("--barn-dir", type=Path, required=True,
                   help="a folder of worlds/world_N.world[.gz] and path_files/path_N.npy")
    p.add_argument("--worlds", default="0-249", help="world numbers: 0-249, 0,6,12 or a mix")
    p.add_argument("--methods", required=True, help="simulator methods, M[,M...]")
    p.add_argument("--runs", type=int, default=1, help="runs of each world and method "
                   "(run r draws the lidar's noise from seed r)")
    p.add_argument("--workers", type=int, help="processes (default: every core)")
    p.add_argument("--engine", choices=sweeps.ENGINES, default="processes")
    p.add_argument("--scheduler", metavar="ADDRESS", help="with --engine dask")
    p.add_argument("--out", type=Path, required=True, help="output folder")
    p.add_argument("--save-episodes", action="store_true",
                   help="each run's steps.csv and summary.json in episodes/<method>/world_N/")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(run=_benchmark_barn)
    from hapf.experiments.crowd_benchmark import REACTIVE

    p = bench.add_parser("crowds", help="a robot across real pedestrians (ETH/UCY)",
                         epilog=EXAMPLES["benchmark crowds"], formatter_class=fmt,
                         description="A robot crosses a scene of recorded pedestrians, "
                                     "replayed unaware of it or walking with ORCA, as "
                                     "SocNavBench runs it; CrowdNav's metrics. Each episode "
                                     "is written as a scenario that hapf simulate runs alone.")
    p.add_argument("--dataset", type=Path, required=True,
                   help="an ETH/UCY text file (frame, pedestrian, x, y)")
    p.add_argument("--episodes", type=int, default=10, help="episodes to draw")
    p.add_argument("--seed", type=int, default=0, help="the episodes' seed")
    p.add_argument("--methods", required=True, help="simulator methods, M[,M...]")
    p.add_argument("--robot", help="a preset (turtlebot3_burger, turtlebot3_waffle, jackal) "
                   "or a YAML file of robot fields (default: CrowdNav's disc of 0.3 m at 1 m/s)")
    p.add_argument("--reactive", choices=REACTIVE, default="none",
                   help="none: the recorded tracks; orca: each walks to its last position "
                   "with ORCA, the robot an agent (needs hapf[crowds])")
    p.add_argument("--workers", type=int, help="processes (default: every core)")
    p.add_argument("--engine", choices=sweeps.ENGINES, default="processes")
    p.add_argument("--scheduler", metavar="ADDRESS", help="with --engine dask")
    p.add_argument("--out", type=Path, required=True, help="output folder")
    p.add_argument("--save-episodes", action="store_true", help="each episode's steps.csv, "
                   "obstacles.csv and summary.json in episodes/<method>/episode_<k>/, and an "
                   "animation of episode 0")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(run=_benchmark_crowds)

    from hapf.sim import METHODS
    from hapf.sim.controllers import summary

    p = sub.add_parser("simulate", help="run a method on a scenario of moving and hidden "
                       "obstacles", epilog=EXAMPLES["simulate"], formatter_class=fmt,
                       description="Simulate a robot on a scenario file (the format is in the "
                                   "documentation's simulator page) and write summary.json, "
                                   "steps.csv, obstacles.csv "
                                   "and animation.gif (and animation.mp4 where ffmpeg is "
                                   "installed). Exit status 0 when it reached the goal. "
                                   "A method is a single name (apf, apf+<escape>, hybrid-replan, "
                                   "hybrid-dstar) or <global>+<local>: a "
                                   "global planner (hybrid, navfn, astar, dstar) and a "
                                   "local planner (apf, dwa, mppi, rpp, pure_pursuit); "
                                   "hybrid+apf is the paper's layered form, navfn+mppi "
                                   "Nav2's default stack.")
    p.add_argument("scenario", help="a scenario YAML file, or a shipped scenario's name "
                   "(tb3_house_walkers; maps/scenarios/ has the shipped "
                   "ones)")
    p.add_argument("--method", choices=tuple(METHODS), default="hybrid+apf",
                   help="; ".join(f"{m}: {summary(m)}" for m in METHODS))
    p.add_argument("--seed", type=int, help="overrides the scenario's seed")
    p.add_argument("--out", type=Path, default=Path("sim"), help="output folder")
    p.add_argument("--no-animation", action="store_true", help="skip the animations")
    p.set_defaults(run=_simulate)

    p = sub.add_parser("serve", help="the playground in the browser: draw a map, plan, compare, "
                       "simulate", epilog=EXAMPLES["serve"], formatter_class=fmt,
                       description="Start the local web app (needs pip install 'hapf[web]'): the "
                                   "page at / and the JSON API under /api (see the documentation).")
    p.add_argument("--host", default="127.0.0.1",
                   help="address to bind (default 127.0.0.1, this machine only)")
    p.add_argument("--port", type=int, default=8765, help="port (default 8765)")
    p.add_argument("--open", action="store_true", help="open the page in a browser")
    p.add_argument("--allow-remote", action="store_true",
                   help="allow a host other than loopback (prints a warning)")
    p.set_defaults(run=_serve)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; a user error prints one line and returns 2."""
    args = build_parser().parse_args(argv)
    if getattr(args, "memory_limit", None):
        import hapf_cpp

        hapf_cpp.set_memory_limit(args.memory_limit)
    try:
        return int(args.run(args))
    except BrokenPipeError:
        # The reader went away (hapf plan ... | head): end quietly, as Unix tools do, and
        # keep Python from complaining while it flushes standard output at exit.
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 141  # 128 + SIGPIPE
    except ModuleNotFoundError as error:
        print(f"hapf {args.command}: error: {error.name} is not installed "
              "(pip install 'hapf[plot]' for figures)", file=sys.stderr)
        return 2
    except (UserError, ValueError, IndexError, TypeError, MemoryError, OSError) as error:
        message = str(error).strip().splitlines()[0] if str(error).strip() else type(error).__name__
        print(f"hapf {args.command}: error: {message}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
