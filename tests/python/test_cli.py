from __future__ import annotations

import subprocess
import sys

from hapf.cli import main


def test_reproduce_writes_the_field_figures(tmp_path):
    out = tmp_path / "results"
    assert main(["reproduce", "--out", str(out)]) == 0
    assert sorted(p.name for p in out.iterdir()) == [
        "fig1_repulsive_map1.png",
        "fig2_attractive_map1.png",
        "fig3_total_map1.png",
        "map1.png",
    ]


def test_python_dash_m_and_usage_errors(tmp_path):
    ok = subprocess.run(
        [sys.executable, "-m", "hapf", "reproduce", "--help"], capture_output=True, text=True
    )
    assert ok.returncode == 0 and "example: hapf reproduce" in ok.stdout
    bad = subprocess.run(
        [sys.executable, "-m", "hapf", "no-such-command"], capture_output=True, text=True
    )
    assert bad.returncode == 2
    assert len(bad.stderr.strip().splitlines()) == 1 and "Traceback" not in bad.stderr
