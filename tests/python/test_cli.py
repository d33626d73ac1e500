from __future__ import annotations

import json
import subprocess
import sys

import pytest

from hapf import maps
from hapf.cli import EXAMPLES, main


def hapf_cli(*args):
    return subprocess.run([sys.executable, "-m", "hapf", *args], capture_output=True, text=True)


def test_reproduce_end_to_end(tmp_path):
    out = tmp_path / "results"
    done = hapf_cli("reproduce", "--out", str(out))
    assert done.returncode == 0, done.stderr
    names = {p.name for p in out.iterdir()}
    assert len([n for n in names if n.startswith("fig")]) == 8
    assert {"results.md", "results.csv", "results.json"} <= names
    statuses = {(r["map"], r["variant"]): r["status"]
                for r in json.loads((out / "results.json").read_text())}
    assert statuses[("map1", "apf")] == "REACHED"
    assert statuses[("map2", "apf")] in ("LOCAL_MINIMUM", "OSCILLATION")
    assert all(s == "REACHED" for (_, v), s in statuses.items() if v.startswith("hybrid"))


@pytest.mark.parametrize("name", maps.BUILTIN_NAMES)
def test_plan_on_every_shipped_map(repo, tmp_path, name, capsys):
    path = repo / "maps" / f"{name}.yaml"
    plot = tmp_path / f"{name}.png"
    assert main(["plan", str(path), "--method", "hybrid", "--potential", "repulsive",
                 "--json", "--plot", str(plot)]) == 0
    row = json.loads(capsys.readouterr().out)
    assert row["status"] == "REACHED" and len(row["path"]) >= 2 and plot.is_file()
    # The built-in name gives the same plan as the file.
    assert main(["plan", name, "--potential", "repulsive", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["path"] == row["path"]


def test_plan_leads_with_metres_on_a_metric_map(repo, capsys):
    # hall_map is a ROS map at 0.05 m a cell: metres first, cells beside them, in the line
    # and in the JSON.
    path = str(repo / "maps" / "scenarios" / "hall_map.yaml")
    where = ["--start-xy", "1.5,5.0", "--goal-xy", "12.5,5.0"]
    assert main(["plan", path, *where, "--json"]) == 0
    row = json.loads(capsys.readouterr().out)
    assert row["path_length_m"] == pytest.approx(row["path_length"] * 0.05)
    assert row["min_clearance_m"] == pytest.approx(row["min_clearance"] * 0.05)
    assert row["mean_clearance_m"] == pytest.approx(row["mean_clearance"] * 0.05)
    assert main(["plan", path, *where]) == 0
    line = capsys.readouterr().out
    assert (f"length {row['path_length_m']:.2f} m ({row['path_length']:.2f} cells), "
            f"min clearance {row['min_clearance_m']:.2f} m ({row['min_clearance']:.2f} cells)"
            ) in line


def test_plan_apf_trapped_exits_1(capsys):
    assert main(["plan", "map2", "--method", "apf"]) == 1
    out = capsys.readouterr().out
    assert "OSCILLATION" in out or "LOCAL_MINIMUM" in out


def test_sweep_on_a_tiny_grid(tmp_path):
    out = tmp_path / "sweep.csv"
    done = hapf_cli("sweep", "--maps", "open", "narrow", "--methods", "astar", "hybrid",
                    "--param", "potential_weight=0,2", "--workers", "2", "--out", str(out))
    assert done.returncode == 0, done.stderr
    rows = json.loads(out.with_suffix(".json").read_text())
    assert len(rows) == 8 and all(r["status"] == "REACHED" for r in rows)
    assert out.read_text().count("\n") == 9  # header + 8 rows


def test_fields_and_scenarios(repo, tmp_path, capsys):
    assert main(["fields", "u_trap", "--out", str(tmp_path)]) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "u_trap_attractive.png", "u_trap_repulsive.png", "u_trap_total.png"]
    assert main(["scenarios", str(repo / "maps" / "map1.scen")]) == 0
    assert "1/1 agree" in capsys.readouterr().out


@pytest.mark.parametrize(
    "args",
    [
        ["plan", "no_such_map"],
        ["plan", "map1", "--start", "999,0"],
        ["plan", "map1", "--start", "1.5,2"],
        ["plan", "map1", "--param", "repulsive_gain=-3"],
        ["plan", "map1", "--param", "colour=red"],
        ["scenarios", "missing.scen"],
        ["plan", "map1", "--memory-limit", "1000"],
        ["sweep", "--maps", "map1", "--param", "potential_weight"],
        ["no-such-command"],
    ],
)
def test_user_errors_are_one_line_and_exit_2(args):
    done = hapf_cli(*args)
    assert done.returncode == 2, (done.stdout, done.stderr)
    assert len(done.stderr.strip().splitlines()) == 1 and "Traceback" not in done.stderr


@pytest.mark.parametrize("command", sorted(EXAMPLES))
def test_help_has_an_example(command):
    done = hapf_cli(*command.split(), "--help")
    assert done.returncode == 0 and "example: hapf " + command in done.stdout


def test_plan_has_a_flag_for_every_declared_parameter(capsys):
    from hapf import params, planners

    with pytest.raises(SystemExit):
        main(["plan", "--help"])
    text = capsys.readouterr().out
    for spec in params.all_specs():
        assert "--" + spec.name.replace("_", "-") in text, spec.name
    for option in planners.options():
        assert "--" + option.replace("_", "-") in text
    for method in planners.methods():
        assert method in text


def test_generated_flags_reach_the_planner(capsys):
    assert main(["plan", "open", "--method", "astar", "--connectivity", "4", "--json"]) == 0
    row = json.loads(capsys.readouterr().out)
    assert row["params"] == {"connectivity": 4} and row["path_length"] == 80 + 130
    assert main(["plan", "open", "--method", "hybrid", "--no-corner-cutting",
                 "--cost-model", "additive", "--json"]) == 0
    row = json.loads(capsys.readouterr().out)
    assert row["params"] == {"corner_cutting": False, "cost_model": "additive"}
    assert row["variant"] == "hybrid additive/total"


def test_plan_in_metres_writes_the_path_in_cells_and_metres(repo, tmp_path, capsys):
    from hapf import maps as hmaps

    grid = hmaps.load_map(repo / "maps" / "narrow.yaml")
    start, goal = (20, 10), (80, 140)
    sx, sy = grid.cell_to_world(start)
    gx, gy = grid.cell_to_world(goal)
    csv_out, json_out = tmp_path / "p.csv", tmp_path / "p.json"
    args = ["plan", str(repo / "maps" / "narrow.yaml"), "--start-xy", f"{sx},{sy}",
            "--goal-xy", f"{gx},{gy}", "--json"]
    assert main([*args, "--path-out", str(csv_out)]) == 0
    row = json.loads(capsys.readouterr().out)
    assert row["start"] == list(start) and row["goal"] == list(goal)
    assert row["path"][0] == list(start) and row["path_xy"][0] == [sx, sy]
    lines = csv_out.read_text().splitlines()
    assert lines[0] == "row,col,x,y" and len(lines) == len(row["path"]) + 1
    assert main([*args, "--path-out", str(json_out)]) == 0
    capsys.readouterr()
    assert json.loads(json_out.read_text())["path_xy"] == row["path_xy"]
    # The same plan from cells.
    assert main(["plan", str(repo / "maps" / "narrow.yaml"), "--start", "20,10", "--goal",
                 "80,140", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["path"] == row["path"]


def test_negative_positions_tolerance_and_snapping_on_the_command_line(capsys):
    # "open" is 100 x 150 at resolution 1, origin (0, 0): x = col + 0.5, y = 100 - row - 0.5.
    assert main(["plan", "open", "--start-xy", "10.5,9.5", "--goal-xy", "140.5,89.5",
                 "--robot-radius", "1.5", "--json"]) == 0
    row = json.loads(capsys.readouterr().out)
    assert row["start_used"] == [90, 10] and row["goal_used"] == [10, 140]
    assert main(["plan", "open", "--start-xy", "-2.0,-0.5", "--goal", "10,140"]) == 2
    assert "off the map" in capsys.readouterr().err
    assert main(["plan", "u_trap", "--goal", "50,92", "--tolerance", "4", "--json"]) == 0
    row = json.loads(capsys.readouterr().out)
    assert row["goal_used"] != [50, 92] and row["status"] == "REACHED"
    assert main(["plan", "u_trap", "--goal", "50,92", "--json"]) == 1


def test_a_closed_pipe_ends_quietly():
    done = subprocess.run(f"{sys.executable} -m hapf plan map2 --json | head -c 20",
                          shell=True, capture_output=True, text=True)
    assert done.stdout and done.stderr == "", done.stderr


def test_sweep_takes_pairs_in_metres(tmp_path):
    from hapf.experiments import sweeps

    tasks = sweeps.sweep_tasks(["open"], ["astar"], pairs_xy=[((10.5, 9.5), (140.5, 89.5))])
    assert (tasks[0].start, tasks[0].goal) == ((90, 10), (10, 140))
    out = tmp_path / "s.csv"
    done = hapf_cli("sweep", "--maps", "open", "--methods", "astar", "--start-xy", "10.5,9.5",
                    "--goal-xy", "140.5,89.5", "--quiet", "--out", str(out))
    assert done.returncode == 0, done.stderr
    rows = json.loads(out.with_suffix(".json").read_text())
    assert rows[0]["start"] == [90, 10] and rows[0]["status"] == "REACHED"
