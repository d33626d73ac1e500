"""A short run of the BARN benchmark, every method side by side in one run.

    make bench            (or: .venv/bin/python benchmarks/bench_barn.py [--worlds 0-249])

20 of the shared BARN worlds (0, 13, 26, ..., 247: spread over the set's difficulty) under
the benchmark's protocol, one run each, for the methods the benchmark compares: the
paper's layered method (hybrid+apf, navfn+apf), BARN's baseline (navfn+dwa, hybrid+dwa),
Nav2's default stack (navfn+mppi) and navfn+rpp. The worlds are read from
``$HAPF_BARN_DIR``, else ``../shared/benchmarks/barn`` beside the checkout; without them
the benchmark says so and writes nothing.

Writes benchmarks/results/barn/ (rows, summary, results.md, gallery.png, difficulty.png)
and benchmarks/results/barn.md (the table, with the date, the commit and the seconds
each method took).
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import subprocess
import time
from pathlib import Path

from hapf.experiments.barn import TABLE, parse_worlds, run_barn_benchmark
from hapf.experiments.tables import markdown_table, write_text

ROOT = Path(__file__).resolve().parents[1]
METHODS = ("hybrid+apf", "navfn+apf", "navfn+dwa", "hybrid+dwa", "navfn+mppi", "navfn+rpp")
SHORT = ",".join(str(n) for n in range(0, 250, 13))


def barn_dir() -> Path | None:
    """Where the BARN worlds are, or None."""
    candidates = [os.environ.get("HAPF_BARN_DIR"), ROOT.parent / "shared" / "benchmarks" / "barn"]
    for c in candidates:
        if c and (Path(c) / "worlds").is_dir():
            return Path(c)
    return None


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--worlds", default=SHORT, help="world numbers (default: 20 of them)")
    parser.add_argument("--methods", default=",".join(METHODS))
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results" / "barn")
    args = parser.parse_args()
    source = barn_dir()
    if source is None:
        print("bench_barn: no BARN worlds (set HAPF_BARN_DIR); skipped")
        return 0
    methods = [m for m in args.methods.split(",") if m]
    seconds = {}
    for method in methods:  # one method at a time, so that each one's time is its own
        t0 = time.perf_counter()
        run_barn_benchmark(source, args.out / method, worlds=args.worlds, methods=[method],
                           workers=args.workers, progress=True)
        seconds[method] = time.perf_counter() - t0
    summary = [json.loads((args.out / m / "summary.json").read_text())[0] for m in methods]
    for row in summary:
        row["seconds"] = seconds[row["method"]]
    commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"],
                            capture_output=True, text=True).stdout.strip() or "unknown"
    worlds = len(parse_worlds(args.worlds))
    lines = [f"# BARN, a short run ({datetime.date.today().isoformat()}, commit {commit})", "",
             f"`benchmarks/bench_barn.py`: {worlds} worlds ({args.worlds}), one run each, "
             f"{args.workers} workers; the seconds are each method's wall time.", "",
             *markdown_table(summary, (*TABLE, ("seconds", "seconds"))), ""]
    path = write_text("\n".join(lines), ROOT / "benchmarks" / "results" / "barn.md")
    print("\n".join(lines))
    print(path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
