"""A short run of the crowd benchmark: each shared ETH/UCY scene, replayed and with ORCA.

    make bench            (or: .venv/bin/python benchmarks/bench_crowds.py [--episodes 10])

10 episodes (seed 0) of each scene (ETH, HOTEL, ZARA1), with the pedestrians replayed
unaware of the robot and walking with ORCA, for the methods the benchmark compares side
by side in one run (hybrid+apf, navfn+apf, navfn+dwa, hybrid+dwa, navfn+mppi, navfn+rpp).
The scenes are read from ``$HAPF_CROWDS_DIR``, else ``../shared/benchmarks/crowds`` beside
the checkout; without them the benchmark says so and writes nothing.

Writes benchmarks/results/crowds/<scene>_<mode>/ and benchmarks/results/crowds.md (every
scene's table, with the date and the commit); ``--out`` and ``--report`` put a longer run
elsewhere (the full run: ``--episodes 50 --methods hybrid+apf,navfn+dwa,navfn+mppi --out
benchmarks/results/crowds_full --report benchmarks/results/crowds_full.md``).
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import subprocess
from pathlib import Path

from hapf.experiments.crowd_benchmark import TABLE, run_crowd_benchmark
from hapf.experiments.tables import markdown_table, write_text

ROOT = Path(__file__).resolve().parents[1]
METHODS = ("hybrid+apf", "navfn+apf", "navfn+dwa", "hybrid+dwa", "navfn+mppi", "navfn+rpp")
SCENES = {"ETH": "biwi_eth.txt", "HOTEL": "biwi_hotel.txt", "ZARA1": "crowds_zara01.txt"}


def crowds_dir() -> Path | None:
    """Where the ETH/UCY files are, or None."""
    for c in (os.environ.get("HAPF_CROWDS_DIR"), ROOT.parent / "shared" / "benchmarks" / "crowds"):
        if c and all((Path(c) / f).is_file() for f in SCENES.values()):
            return Path(c)
    return None


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--episodes", type=int, default=10)
    parser.add_argument("--methods", default=",".join(METHODS))
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results" / "crowds")
    parser.add_argument("--report", type=Path,
                        default=ROOT / "benchmarks" / "results" / "crowds.md")
    args = parser.parse_args()
    source = crowds_dir()
    if source is None:
        print("bench_crowds: no ETH/UCY scenes (set HAPF_CROWDS_DIR); skipped")
        return 0
    methods = [m for m in args.methods.split(",") if m]
    commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"],
                            capture_output=True, text=True).stdout.strip() or "unknown"
    run = "a short run" if args.episodes == 10 else f"{args.episodes} episodes a scene"
    lines = [f"# Crowds, {run} ({datetime.date.today().isoformat()}, commit {commit})", "",
             f"`benchmarks/bench_crowds.py`: {args.episodes} episodes (seed 0) of each scene, "
             "replayed and with ORCA, every method on the same episodes.", ""]
    for scene, name in SCENES.items():
        for reactive in ("none", "orca"):
            out = args.out / f"{scene.lower()}_{reactive}"
            run_crowd_benchmark(source / name, out, methods=methods, episodes=args.episodes,
                                reactive=reactive, workers=args.workers, progress=True)
            summary = json.loads((out / "summary.json").read_text())
            mode = "replayed" if reactive == "none" else "ORCA"
            lines += [f"## {scene}, {mode}", "", *markdown_table(summary, TABLE), ""]
    path = write_text("\n".join(lines), args.report)
    print("\n".join(lines))
    print(path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
