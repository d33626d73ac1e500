"""Every Moving AI scenario against its published optimal length (lambda = 0, one planner per map).

    .venv/bin/python benchmarks/movingai_agreement.py [--root DIR]

Prints one row per scenario file: rows checked, rows that agree within the benchmark's
tolerance, the largest |difference|, and the time per query. Exits 1 on any disagreement.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from hapf.experiments import movingai_check


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    repo = Path(__file__).resolve().parents[1]
    parser.add_argument("--root", type=Path, default=movingai_check.movingai_dir(repo))
    args = parser.parse_args()
    pairs = movingai_check.scenario_files(args.root)
    if not pairs:
        print(f"no scenario files under {args.root}", file=sys.stderr)
        return 2
    print("| scenario file | rows checked | agree | max abs diff | ms per query |")
    print("|---|---|---|---|---|")
    failures = 0
    for map_path, scen_path in pairs:
        start = time.perf_counter()
        checks = list(movingai_check.check_scenarios(map_path, scen_path))
        summary = movingai_check.summarize(checks, time.perf_counter() - start)
        failures += summary.rows - summary.agree
        name = scen_path.relative_to(args.root / "scen")
        print(f"| {name} | {summary.rows} | {summary.agree} | {summary.max_error:.3g} | "
              f"{summary.ms_per_query:.2f} |", flush=True)
    print(f"\n{'all agree' if failures == 0 else f'{failures} disagreements'}")
    return 0 if failures == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
