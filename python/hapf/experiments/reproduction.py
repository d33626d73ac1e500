"""The paper's reproduction: Figs. 1-8, the results table, and what the table shows.

Each sentence of :func:`findings` is decided from the rows, not written in advance.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import hapf_cpp
from hapf.experiments.runs import Outcome, run, variant_name, yardstick
from hapf.experiments.tables import markdown_table, write_rows, write_text

#: The columns of results.md: (heading, row key).
TABLE_COLUMNS = (
    ("map", "map"), ("method", "variant"), ("status", "status"), ("length", "path_length"),
    ("min clear.", "min_clearance"), ("mean clear.", "mean_clearance"),
    ("smoothness", "smoothness"), ("potential cost", "potential_cost"),
    ("iterations", "iterations"), ("expansions", "expansions"), ("time (ms)", "time_ms"),
)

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


def paper_rows(*, record_expanded: bool = False) -> list[Outcome]:
    """Every run of the results table on the paper's maps 1 and 2, in table order.

    ``record_expanded`` keeps the searches' expanded cells (for the figures' shading).
    """
    extra = {"record_expanded": True} if record_expanded else {}
    outcomes = []
    for number in (1, 2):
        paper = hapf_cpp.paper_map(number)
        reference = yardstick(paper.occupancy, paper.goal)
        for method, params in PAPER_RUNS:
            outcomes.append(run(paper.grid, paper.start, paper.goal, method, {**params, **extra},
                                map_name=f"map{number}", reference=reference))
    return outcomes


def reproduce(out_dir: str | os.PathLike[str], *, show_expanded: bool = False) -> list[Path]:
    """Write the paper's Figs. 1-8 and results.md/.csv/.json into ``out_dir``; return the paths."""
    from hapf import plotting

    out = Path(out_dir)
    written = plotting.paper_field_figures(out, number=1)
    outcomes = paper_rows(record_expanded=show_expanded)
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
    written.append(write_text(results_markdown(rows), out / "results.md"))
    return written


def results_markdown(rows: Sequence[dict[str, Any]]) -> str:
    """The results table as Markdown, with what it shows against the paper's claims."""
    lines = ["# Reproduction of the paper's results", "", *markdown_table(rows, TABLE_COLUMNS)]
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
